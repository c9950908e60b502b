#pragma once
// The summary.json values that describe the machine, the build or the timing rather than the
// results (tests/regression/golden/volatile_keys.txt): JSON pointers whose segments may be '*'.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cobeam::test {

using KeyPatterns = std::vector<std::vector<std::string>>;

inline KeyPatterns read_volatile_keys() {
  KeyPatterns patterns;
  std::ifstream in(std::filesystem::path(COBEAM_SOURCE_DIR) / "tests/regression/golden/volatile_keys.txt");
  for (std::string line; std::getline(in, line);) {
    line.erase(0, line.find_first_not_of(" \t"));
    line.erase(line.find_last_not_of(" \t\r") + 1);
    if (line.empty() || line[0] != '/') continue;
    std::vector<std::string> segments;
    std::stringstream s(line.substr(1));
    for (std::string seg; std::getline(s, seg, '/');) segments.push_back(seg);
    patterns.push_back(segments);
  }
  return patterns;
}

/// Whether the flattened JSON pointer is one of the patterns or below one.
inline bool is_volatile(const std::string& pointer, const KeyPatterns& patterns) {
  std::vector<std::string> path;
  std::stringstream s(pointer.substr(1));
  for (std::string seg; std::getline(s, seg, '/');) path.push_back(seg);
  return std::any_of(patterns.begin(), patterns.end(), [&](const auto& p) {
    if (p.size() > path.size()) return false;
    for (std::size_t k = 0; k < p.size(); ++k)
      if (p[k] != "*" && p[k] != path[k]) return false;
    return true;
  });
}

}  // namespace cobeam::test

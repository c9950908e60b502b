#include "cobeam/core/case_values.hpp"

#include <filesystem>

#include <fmt/format.h>

namespace cobeam {

std::optional<PiecewiseLinear> read_history(const config::Config& c, const std::string& key,
                                            config::Problems& problems) {
  const auto rows = c.table(key);
  std::vector<double> t, v;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (rows[r][0] < 0 || (r > 0 && rows[r][0] <= rows[r - 1][0])) {
      problems.add(c.where(key), key, fmt::format("times must start at >= 0 and increase strictly (row {})", r + 1));
      return std::nullopt;
    }
    t.push_back(rows[r][0]);
    v.push_back(rows[r][1]);
  }
  return PiecewiseLinear(t, v);
}

std::string relative_to_case(const config::Config& c, const std::string& path) {
  std::filesystem::path file(path);
  if (file.is_relative() && c.file().find('/') != std::string::npos)
    file = std::filesystem::path(c.file()).parent_path() / file;
  return file.string();
}

}  // namespace cobeam

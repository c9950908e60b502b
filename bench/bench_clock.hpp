#pragma once
// Wall clock and peak memory for the benchmark programs.
#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <string>

namespace cobeam::bench {

inline double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// Peak resident memory of the process so far, MiB: VmHWM from /proc, else getrusage (KiB on Linux).
inline double peak_rss_mib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace cobeam::bench

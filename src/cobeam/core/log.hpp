#pragma once
// The one logger of the library: library code never prints to stdout directly. The app sets the
// level; tests may silence it. Messages go to stderr so stdout stays clean for results, and, while
// a run log is open (core/run_log below), to that file too, time-stamped, at the info level
// whatever the terminal's level.
#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>

namespace cobeam::log {

enum class Level { quiet = 0, warn = 1, info = 2, debug = 3 };

Level level();
void set_level(Level l);

/// One line: to stderr when the level allows, and to the run log (info and warnings).
void emit(Level at, std::string_view prefix, const std::string& text);

template <typename... Args>
void info(fmt::format_string<Args...> f, Args&&... args) {
  emit(Level::info, "", fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) {
  emit(Level::warn, "warning: ", fmt::format(f, std::forward<Args>(args)...));
}
template <typename... Args>
void debug(fmt::format_string<Args...> f, Args&&... args) {
  emit(Level::debug, "", fmt::format(f, std::forward<Args>(args)...));
}
/// A line for the run log only (the app prints its errors itself).
void record(const std::string& text);

/// The run log of one command (DIR/run.log). While it lives, every line is kept: in memory until
/// open_run_log (the run folder may not exist yet when the command starts), then in the file.
/// Lines kept but never written are dropped with it (a run refused before its folder was made).
class RunLog {
 public:
  RunLog();
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
};

/// With a RunLog alive: writes the kept lines to `file` and the next ones as they come (`append`
/// for a resumed run); without one, nothing. A log that cannot be written is a warning, not a
/// reason to stop the run.
void open_run_log(const std::filesystem::path& file, bool append);

}  // namespace cobeam::log

#include "cobeam/core/log.hpp"

#include <atomic>
#include <chrono>
#include <ctime>
#include <fstream>
#include <mutex>
#include <vector>

namespace cobeam::log {
namespace {

std::atomic<Level> g_level{Level::info};

// The run log's state: whether lines are kept, those kept before the file opened, the file.
struct Sink {
  std::mutex mutex;
  bool active = false;
  std::vector<std::string> pending;
  std::ofstream file;
};
Sink& sink() {
  static Sink s;
  return s;
}

std::string timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &local);
  return text;
}

void keep(const std::string& line) {
  Sink& s = sink();
  std::lock_guard lock(s.mutex);
  if (!s.active) return;
  const std::string stamped = timestamp() + "  " + line + "\n";
  if (s.file.is_open()) {
    s.file << stamped;
    s.file.flush();
  } else {
    s.pending.push_back(stamped);
  }
}

}  // namespace

Level level() { return g_level.load(std::memory_order_relaxed); }
void set_level(Level l) { g_level.store(l, std::memory_order_relaxed); }

void emit(Level at, std::string_view prefix, const std::string& text) {
  const std::string line = std::string(prefix) + text;
  if (level() >= at) fmt::print(stderr, "{}\n", line);
  if (at <= Level::info) keep(line);
}

void record(const std::string& text) { keep(text); }

RunLog::RunLog() {
  Sink& s = sink();
  std::lock_guard lock(s.mutex);
  s.active = true;
  s.pending.clear();
}

RunLog::~RunLog() {
  Sink& s = sink();
  std::lock_guard lock(s.mutex);
  s.active = false;
  s.pending.clear();
  if (s.file.is_open()) s.file.close();
}

void open_run_log(const std::filesystem::path& file, bool append) {
  Sink& s = sink();
  {
    std::lock_guard lock(s.mutex);
    if (!s.active) return;
    s.file.open(file, append ? std::ios::app : std::ios::trunc);
    if (s.file) {
      for (const std::string& line : s.pending) s.file << line;
      s.file.flush();
      s.pending.clear();
      return;
    }
  }
  warn("cannot write the run log '{}': the run goes on without it", file.string());
}

}  // namespace cobeam::log

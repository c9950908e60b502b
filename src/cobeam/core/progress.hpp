#pragma once
// Terminal progress for long loops: at most one line every `interval` seconds on stderr, and only
// once the loop has run for `delay` seconds (short runs stay quiet).
#include <chrono>
#include <cstdint>
#include <functional>

namespace cobeam {

/// Where a run's loop stands, for a caller that watches it (the Python module's callback).
struct ProgressReport {
  const char* stage;  // "explicit" (done: steps) or "static" (done: increments)
  std::int64_t done, total;
  double simulated_time;  // s
};
/// Called after every step or increment, outside any parallel region; it may throw to stop a static
/// run, and stops an explicit run through request_interrupt (core/interrupt.hpp) at a checkpoint.
using ProgressHook = std::function<void(const ProgressReport&)>;

/// For progress reported by the work itself (a packing's events, a calibration's tests): whether a
/// report at `seconds` since the start should print, every `interval` seconds and not before it.
class ProgressThrottle {
 public:
  explicit ProgressThrottle(double interval = 2.0) : interval_(interval) {}
  bool due(double seconds) {
    if (seconds < last_ + interval_) return false;
    last_ = seconds;
    return true;
  }

 private:
  double interval_, last_ = 0;
};

class Progress {
 public:
  explicit Progress(std::int64_t total_steps, bool enabled = true, double delay = 2.0, double interval = 2.0);
  /// Call after each step with the step count done and the simulated time.
  void update(std::int64_t steps_done, double simulated_time);
  double elapsed() const;
  /// A run resumed after `steps_done`: the rate counts the steps from there.
  void start_at(std::int64_t steps_done) { first_ = steps_done; }

 private:
  using Clock = std::chrono::steady_clock;
  std::int64_t total_;
  bool enabled_;
  double delay_, interval_;
  Clock::time_point start_;
  double last_print_ = 0;
  std::int64_t first_ = 0;
};

}  // namespace cobeam

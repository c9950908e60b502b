#include "cobeam/core/progress.hpp"

#include <fmt/format.h>

#include "cobeam/core/log.hpp"

namespace cobeam {

Progress::Progress(std::int64_t total_steps, bool enabled, double delay, double interval)
    : total_(total_steps), enabled_(enabled), delay_(delay), interval_(interval), start_(Clock::now()) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void Progress::update(std::int64_t steps_done, double simulated_time) {
  if (!enabled_ || (steps_done & 15) != 0) return;  // the clock is read every 16 steps only
  const double now = elapsed();
  if (now < delay_ || now - last_print_ < interval_) return;
  last_print_ = now;
  const double rate = static_cast<double>(steps_done - first_) / now;
  const double eta = rate > 0 ? static_cast<double>(total_ - steps_done) / rate : 0.0;
  log::info("step {}/{} ({:.0f}%)  t = {:.4g} s  {:.0f} steps/s  ETA {:.0f} s", steps_done, total_,
            100.0 * static_cast<double>(steps_done) / static_cast<double>(total_), simulated_time, rate, eta);
}

}  // namespace cobeam

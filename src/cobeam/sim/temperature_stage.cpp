#include "cobeam/sim/temperature_stage.hpp"

#include <cmath>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/thermal/uniform_history.hpp"

namespace cobeam {

std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& s, double dt, std::int64_t steps) {
  if (!s.temperature_ramp_per_step) return std::make_shared<UniformHistory>(s.temperature_change);
  COBEAM_VERIFY(dt > 0, "a ramp per time step needs the time step");
  const RunSettings::StepRamp& r = *s.temperature_ramp_per_step;
  const double ramp_steps = std::abs(r.to) / r.per_step;
  auto source = std::make_shared<UniformHistory>(PiecewiseLinear({0.0, ramp_steps * dt}, {0.0, r.to}));
  log::info("temperature: ramp of {:g} K per step to {:g} K, reached after {:.0f} steps ({:.4g} s), then held",
            r.per_step, r.to, ramp_steps, ramp_steps * dt);
  if (static_cast<double>(steps) < ramp_steps)
    log::info("the run stops after {} steps, at dT = {:.4g} K", steps,
              source->history().value(static_cast<double>(steps) * dt));
  return source;
}

}  // namespace cobeam

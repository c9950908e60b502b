#include "cobeam/thermal/uniform_history.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/thermal/temperature_sources.hpp"

namespace cobeam {

std::string UniformHistory::describe() const {
  const auto& t = change_.times();
  const auto& v = change_.values();
  if (t.size() == 1) return fmt::format("uniform dT = {:g} K", v[0]);
  return fmt::format("uniform dT(t), {} points from {:g} K at {:g} s to {:g} K at {:g} s, then held", t.size(),
                     v.front(), t.front(), v.back(), t.back());
}

TemperatureSourceMaker uniform_temperature_maker(PiecewiseLinear change) {
  return [change = std::move(change)](const TemperatureContext&) { return std::make_shared<UniformHistory>(change); };
}

namespace {

struct StepRamp {
  double to = 0;        // K
  double per_step = 0;  // K per step, > 0
};

// A ramp given per time step: its time table needs dt, known only when the run starts (dt may be
// "auto"): to / per_step steps, then held.
TemperatureSourceMaker step_ramp_maker(StepRamp r) {
  return [r](const TemperatureContext& context) {
    COBEAM_VERIFY(context.dt > 0, "a ramp per time step needs the time step");
    const double ramp_steps = std::abs(r.to) / r.per_step;
    auto source = std::make_shared<UniformHistory>(PiecewiseLinear({0.0, ramp_steps * context.dt}, {0.0, r.to}));
    log::info("temperature: ramp of {:g} K per step to {:g} K, reached after {:.0f} steps ({:.4g} s), then held",
              r.per_step, r.to, ramp_steps, ramp_steps * context.dt);
    if (static_cast<double>(context.steps) < ramp_steps)
      log::info("the run stops after {} steps, at dT = {:.4g} K", context.steps,
                source->history().value(static_cast<double>(context.steps) * context.dt));
    return source;
  };
}

void declare_keys(config::Schema& s, const std::string& t) {
  using namespace config;
  // |dT| <= 1e4 K: beyond it no solid is left, and with |alpha| <= 1e-3 1/K the thermal strain
  // stays finite in the small-strain beam law.
  s.add(real(t + ".ramp_to", "K", "Ramp: final temperature change, then held").optional().range(-1e4, 1e4));
  s.add(real(t + ".ramp_rate", "K/s", "Ramp: rate (give ramp_rate or ramp_time)").optional().positive());
  s.add(real(t + ".ramp_time", "s", "Ramp: duration (give ramp_rate or ramp_time)").optional().positive());
  s.add(real(t + ".ramp_per_step", "K/step",
             "Ramp: change per time step, as the paper's damage runs (1e-4); needs the explicit solver")
            .optional()
            .positive());
  s.add(real_table(t + ".table", "s, K", "Piecewise-linear dT(t): [[t0, dT0], [t1, dT1], ...], held after")
            .optional()
            .row_length(2)
            .min_length(1));
}

// A ramp (ramp_to with one of ramp_rate, ramp_time, ramp_per_step), a table, or neither (dT = 0).
TemperatureSourceMaker read_keys(const config::Config& c, const std::string& t, config::Problems& problems) {
  const int speeds = int(c.has(t + ".ramp_rate")) + int(c.has(t + ".ramp_time")) + int(c.has(t + ".ramp_per_step"));
  const bool ramp = c.has(t + ".ramp_to") || speeds > 0;
  if (ramp && c.has(t + ".table")) {
    problems.add(c.where(t + ".table"), t,
                 "give either a ramp (ramp_to with ramp_rate, ramp_time or ramp_per_step) or a table, not both");
  } else if (c.has(t + ".table")) {
    if (auto table = read_history(c, t + ".table", problems)) {
      for (double dT : table->values())
        if (!(std::abs(dT) <= 1e4)) {
          problems.add(c.where(t + ".table"), t + ".table",
                       fmt::format("a temperature change of {:g} K: the table's values must lie in [-1e4, 1e4] K", dT));
          break;
        }
      return uniform_temperature_maker(*table);
    }
  } else if (ramp) {
    if (!c.has(t + ".ramp_to")) {
      problems.add(c.where(t), t + ".ramp_to", "a ramp needs temperature.ramp_to");
    } else if (speeds != 1) {
      problems.add(c.where(t), t, "a ramp needs exactly one of ramp_rate, ramp_time and ramp_per_step");
    } else if (c.real(t + ".ramp_to") == 0) {
      problems.add(c.where(t + ".ramp_to"), t + ".ramp_to", "a ramp to 0 K is no ramp");
    } else if (c.has(t + ".ramp_per_step")) {
      if (c.string("solver") == "static")
        problems.add(
            c.where(t + ".ramp_per_step"), t + ".ramp_per_step",
            "a ramp per time step needs solver = \"explicit\" (use ramp_rate or ramp_time with the static solver)");
      return step_ramp_maker({c.real(t + ".ramp_to"), c.real(t + ".ramp_per_step")});
    } else {
      const double to = c.real(t + ".ramp_to");
      const double time = c.has(t + ".ramp_time") ? c.real(t + ".ramp_time") : std::abs(to) / c.real(t + ".ramp_rate");
      return uniform_temperature_maker(PiecewiseLinear({0.0, time}, {0.0, to}));
    }
  }
  return uniform_temperature_maker(PiecewiseLinear::constant(0.0));
}

}  // namespace

Component<TemperatureSourceMaker> uniform_history_component() {
  return {"uniform", "every particle at one dT(t): a ramp or a table", declare_keys, read_keys};
}

}  // namespace cobeam

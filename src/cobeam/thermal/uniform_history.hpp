#pragma once
// The temperature source of a uniform history: every particle at the same dT(t), piecewise linear
// in time and held after its last point (a ramp, a table, or a ramp per time step once dt is known).
#include <string>
#include <utility>

#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/thermal/temperature_source.hpp"

namespace cobeam {

class UniformHistory final : public TemperatureSource {
 public:
  explicit UniformHistory(PiecewiseLinear change) : change_(std::move(change)) {}
  void apply(double time, Particles& particles) override { particles.temperature.set_uniform(change_.value(time)); }
  double settled_time() const override { return change_.end_time(); }
  std::string describe() const override;
  const PiecewiseLinear& history() const { return change_; }

 private:
  PiecewiseLinear change_;  // dT(t), K
};

}  // namespace cobeam

#pragma once
// The run's temperature field: the source the case asks for, which the solvers call before each
// force evaluation (thermal/temperature_source.hpp).
#include <cstdint>
#include <memory>

#include "cobeam/io/run_settings.hpp"
#include "cobeam/thermal/temperature_source.hpp"

namespace cobeam {

/// `dt` (s) and `steps`: the explicit run's time step and step count, which a ramp per time step
/// needs (0 for the static solver, which refuses such a ramp at input). Logs the source.
std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& settings, double dt = 0,
                                                           std::int64_t steps = 0);

}  // namespace cobeam

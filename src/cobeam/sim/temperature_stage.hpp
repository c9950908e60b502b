#pragma once
// The run's temperature field: the source the case chose, which the solvers call before each
// force evaluation (thermal/temperature_source.hpp).
#include <cstdint>
#include <memory>

#include "cobeam/io/run_settings.hpp"
#include "cobeam/thermal/temperature_source.hpp"

namespace cobeam {

/// `dt` (s) and `steps`: the explicit run's time step and step count (0 for the static solver).
/// Logs the source.
std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& settings, double dt = 0,
                                                           std::int64_t steps = 0);

}  // namespace cobeam

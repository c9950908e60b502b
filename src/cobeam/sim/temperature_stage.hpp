#pragma once
// The run's temperature field: the source the case chose, which the solvers call before each
// force evaluation (thermal/temperature_source.hpp).
#include <cstdint>
#include <memory>

#include "cobeam/io/run_settings.hpp"
#include "cobeam/thermal/temperature_sources.hpp"

namespace cobeam {

/// The static solver's source: the model and its face layers for a source that conducts (its
/// field then advances from one increment's load time to the next). Logs it.
std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& settings, const Model& model,
                                                           const FaceLayers& layers);
/// An explicit run's: `dt` (s) and `steps` its time step and step count, the model and its face
/// layers for a source that conducts. Logs it.
std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& settings, double dt, std::int64_t steps,
                                                           const Model& model, const FaceLayers& layers);

}  // namespace cobeam

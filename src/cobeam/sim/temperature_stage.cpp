#include "cobeam/sim/temperature_stage.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {

namespace {

std::shared_ptr<TemperatureSource> make_logged(const RunSettings& s, const TemperatureContext& context) {
  COBEAM_VERIFY(s.temperature != nullptr, "no temperature source in the settings");
  std::shared_ptr<TemperatureSource> source = s.temperature(context);
  log::info("temperature source: {}", source->describe());
  return source;
}

}  // namespace

std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& s, const Model& model,
                                                           const FaceLayers& layers) {
  TemperatureContext context;
  context.model = &model, context.layers = &layers;
  return make_logged(s, context);
}

std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& s, double dt, std::int64_t steps,
                                                           const Model& model, const FaceLayers& layers) {
  TemperatureContext context;
  context.dt = dt, context.steps = steps, context.model = &model, context.layers = &layers;
  return make_logged(s, context);
}

}  // namespace cobeam

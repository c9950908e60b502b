#include "cobeam/sim/temperature_stage.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {

std::shared_ptr<TemperatureSource> make_temperature_source(const RunSettings& s, double dt, std::int64_t steps) {
  COBEAM_VERIFY(s.temperature != nullptr, "no temperature source in the settings");
  std::shared_ptr<TemperatureSource> source = s.temperature(TemperatureContext{dt, steps});
  log::info("temperature source: {}", source->describe());
  return source;
}

}  // namespace cobeam

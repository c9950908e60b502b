#include "cobeam/thermal/temperature_sources.hpp"

namespace cobeam {

// One line per temperature source; each is defined, with its keys, in its own file.
Component<TemperatureSourceMaker> uniform_history_component();
Component<TemperatureSourceMaker> conduction_component();

const ComponentTable<TemperatureSourceMaker>& temperature_sources() {
  static const ComponentTable<TemperatureSourceMaker> table("temperature source", "source",
                                                            {uniform_history_component(), conduction_component()});
  return table;
}

}  // namespace cobeam

#pragma once
// The temperature sources a case can choose (temperature.source). Reading a source's keys gives
// a maker: the source itself needs what only the run knows (the explicit time step).
#include <cstdint>
#include <functional>
#include <memory>

#include "cobeam/core/component_table.hpp"
#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/geometry/face_layers.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/thermal/temperature_source.hpp"

namespace cobeam {

/// What a run knows when it makes its temperature source.
struct TemperatureContext {
  double dt = 0;           // s, explicit runs; 0 for the static solver
  std::int64_t steps = 0;  // explicit runs: the steps the run will make
  // The model and its face layers (a conducting source builds its network on them; both outlive
  // the source).
  const Model* model = nullptr;
  const FaceLayers* layers = nullptr;
};

using TemperatureSourceMaker = std::function<std::shared_ptr<TemperatureSource>(const TemperatureContext&)>;

const ComponentTable<TemperatureSourceMaker>& temperature_sources();

/// The maker of a uniform history dT(t) (thermal/uniform_history.hpp), for code that sets one.
TemperatureSourceMaker uniform_temperature_maker(PiecewiseLinear change);

}  // namespace cobeam

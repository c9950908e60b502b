#pragma once
// What a solver stage leaves for the run's results: the last observed state and the solver's own
// record (static increments or the explicit loop), with the ledger and damage when kept.
#include <cstdint>
#include <optional>

#include "cobeam/io/run_results.hpp"
#include "cobeam/measure/face_measure.hpp"

namespace cobeam {

struct SolveOutcome {
  std::int64_t steps = 0;           // explicit steps or static increments
  double time = 0;                  // s, simulated
  double temperature_change = 0;    // K, mean of the field at the end
  double kinetic = 0, elastic = 0;  // J, at the end
  FaceMeasures faces;               // at the last series row (the end)
  Vec3 cte = Vec3::Zero();
  std::optional<StaticRun> static_run;
  std::optional<ExplicitRun> explicit_run;
  std::optional<CellResult> cell;
  std::optional<EnergyResult> energy;
  std::optional<DamageResult> damage;
  double loop_seconds = 0;
};

}  // namespace cobeam

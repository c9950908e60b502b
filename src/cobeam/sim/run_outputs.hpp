#pragma once
// The run folder: cleared of an earlier run's results before a run, and the writers that fill it
// while the run goes (series.csv, the VTU frames and slices).
#include <filesystem>
#include <optional>

#include "cobeam/io/run_settings.hpp"
#include "cobeam/measure/slice.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/sim/observers.hpp"

namespace cobeam {

/// Creates the folder (UserError when it cannot) and removes the results an earlier run left in it,
/// which would otherwise look like this run's.
void prepare_run_folder(const std::filesystem::path& out);

struct RunOutputs {
  RunOutputs(const std::filesystem::path& out, const RunSettings& settings, const Model& model);
  bool energy_ledger = false;  // explicit runs that keep the ledger (always with damage)
  bool damage = false;         // explicit runs with a damage criterion
  std::optional<SliceSettings> slice;
  SeriesWriter series;
  FrameWriter frames;
};

}  // namespace cobeam

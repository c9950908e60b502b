#pragma once
// One `cobeam run`, from settings to the run folder, as named stages (each in a file of its own):
// the model, its regions and constraints, the outputs, the solver with its temperature field,
// the results, and summary.json.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "cobeam/core/progress.hpp"
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/sim/checkpoint.hpp"

namespace cobeam {

/// What a run takes besides its settings.
struct RunContext {
  std::filesystem::path out_dir;  // created; an earlier run's results in it are removed first
  nlohmann::json resolved_case;   // the input with every default applied, copied into summary.json
  nlohmann::json calibration;     // the record of an automatic calibration, or null
  // How the run was started (the command line fills it): with it an explicit run writes
  // checkpoints and can be resumed; without it (sweeps, tests) it writes none.
  std::optional<RunOrigin> origin;
  bool resume = false;  // continue the folder's checkpoint instead of starting
  ProgressHook progress;  // called after every step or increment (the Python module's callback), or none
};

RunResults run_simulation(const RunSettings& settings, const RunContext& context);

}  // namespace cobeam

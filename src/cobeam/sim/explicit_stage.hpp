#pragma once
// The explicit solver's stage: the time step from the critical estimate, the temperature source,
// velocity Verlet with the damage hook when the case has damage, and the loop's outputs (series
// rows, VTU frames, progress) at their steps.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "cobeam/core/progress.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/run_outputs.hpp"
#include "cobeam/sim/solve_outcome.hpp"

namespace cobeam {

struct ExplicitContext {
  std::filesystem::path out;               // the run folder (the damage files, the checkpoints)
  std::optional<std::uint64_t> case_hash;  // with it the run writes checkpoints (sim/checkpoint.hpp)
  bool resume = false;                     // from the folder's checkpoint, not from the start
  ProgressHook progress;                   // called after every step, when set
};

/// dt from the critical estimate (or the case's, refused above the estimate unless allowed) and
/// the number of steps (--max-steps may truncate it); UserError for a step count that cannot run.
/// Before anything is written: the loop's plan.
ExplicitRun plan_explicit_run(const RunSettings& settings, Model& model);

SolveOutcome solve_explicit(const RunSettings& settings, Model& model, RunBoundary& boundary, RunOutputs& outputs,
                            const ExplicitRun& plan, const ExplicitContext& context);

}  // namespace cobeam

#pragma once
// The static solver's stage: equilibria at evenly spaced load times up to the end of the load
// tables (or static.load_time), each observed like an explicit run's series row and frame.
#include "cobeam/core/progress.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/run_outputs.hpp"
#include "cobeam/sim/solve_outcome.hpp"

namespace cobeam {

/// Throws UserError when an increment does not converge; `progress`, when set, hears after each
/// increment (and may throw to stop the run).
SolveOutcome solve_static_increments(const RunSettings& settings, Model& model, RunBoundary& boundary,
                                     RunOutputs& outputs, const ProgressHook& progress = {});

}  // namespace cobeam

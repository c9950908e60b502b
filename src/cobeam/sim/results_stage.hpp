#pragma once
// The run's last stage: its typed results from the model, the boundaries and what the solver
// stage left (the CTEs, the composite's axial and transverse values with their closed-form
// references, the probes, the counts and the final state).
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/model_stage.hpp"
#include "cobeam/sim/solve_outcome.hpp"

namespace cobeam {

RunResults collect_results(const RunSettings& settings, const RunModel& built, const RunBoundary& boundary,
                           SolveOutcome&& outcome);

}  // namespace cobeam

#pragma once
// The explicit solver's stage: the time step from the critical estimate, the temperature source,
// velocity Verlet with the damage hook when the case has damage, and the loop's outputs (series
// rows, VTU frames, progress) at their steps.
#include <filesystem>

#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/run_outputs.hpp"
#include "cobeam/sim/solve_outcome.hpp"

namespace cobeam {

/// `out`: the run folder, for the damage files written at the end.
SolveOutcome solve_explicit(const RunSettings& settings, Model& model, RunBoundary& boundary, RunOutputs& outputs,
                            const std::filesystem::path& out);

}  // namespace cobeam

#include "cobeam/sim/simulation.hpp"

#include <chrono>

#include "cobeam/core/log.hpp"
#include "cobeam/io/summary_json.hpp"
#include "cobeam/model/memory_footprint.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/explicit_stage.hpp"
#include "cobeam/sim/model_stage.hpp"
#include "cobeam/sim/results_stage.hpp"
#include "cobeam/sim/run_outputs.hpp"
#include "cobeam/sim/static_stage.hpp"

namespace cobeam {
namespace {

// The model's own arrays against the process's memory (the rest is set-up left-overs, the packing,
// and output buffers to come). Returns the resident set size now.
std::size_t log_memory(const RunModel& built) {
  const MemoryFootprint footprint = memory_footprint(built.model);
  const std::size_t rss = current_rss_bytes();
  const auto total = static_cast<double>(footprint.total());
  log::info("memory: model {:.1f} MiB ({:.0f} B per particle, {:.0f} B per bond), process {:.1f} MiB now",
            total / 1048576.0, total / static_cast<double>(built.model.particles.size()),
            total / static_cast<double>(std::max<std::size_t>(built.stats.bonds, 1)),
            static_cast<double>(rss) / 1048576.0);
  return rss;
}

}  // namespace

RunResults run_simulation(const RunSettings& s, const RunContext& context) {
  const auto start = std::chrono::steady_clock::now();
  prepare_run_folder(context.out_dir);
  RunModel built = build_run_model(s);
  RunBoundary boundary = set_up_boundaries(s, built.model);
  RunOutputs outputs(context.out_dir, s, built.model);
  const std::size_t rss_before_loop = log_memory(built);
  SolveOutcome outcome = s.solver == SolverKind::static_equilibrium
                             ? solve_static_increments(s, built.model, boundary, outputs)
                             : solve_explicit(s, built.model, boundary, outputs, context.out_dir);
  RunResults results = collect_results(s, built, boundary, std::move(outcome));
  outputs.record(results);  // what the writers wrote (the slice's plane)
  results.rss_before_loop_bytes = rss_before_loop;
  results.calibration = context.calibration;
  results.resolved_case = context.resolved_case;
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_summary(context.out_dir / "summary.json", results);
  return results;
}

}  // namespace cobeam

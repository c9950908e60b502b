#include "cobeam/sim/simulation.hpp"

#include <chrono>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/io/checkpoint_file.hpp"
#include "cobeam/io/summary_json.hpp"
#include "cobeam/model/memory_footprint.hpp"
#include "cobeam/sim/boundary_stage.hpp"
#include "cobeam/sim/explicit_stage.hpp"
#include "cobeam/sim/model_stage.hpp"
#include "cobeam/sim/results_stage.hpp"
#include "cobeam/sim/run_outputs.hpp"
#include "cobeam/sim/static_stage.hpp"

namespace cobeam {
namespace fs = std::filesystem;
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

// A new run clears the folder of an earlier run's results and records how it was started.
void start_run_folder(const RunContext& context) {
  prepare_run_folder(context.out_dir);
  log::open_run_log(context.out_dir / "run.log", false);
  if (context.origin) write_run_origin(context.out_dir, *context.origin);
}

// A resumed run first checks, from the checkpoint's header, that it continues this case (before
// the model is built).
void check_resumable(const RunSettings& s, const RunContext& context) {
  COBEAM_VERIFY(context.origin, "resuming without the run's origin");
  if (s.solver != SolverKind::explicit_dynamics)
    throw UserError("only explicit runs write checkpoints: a static run has nothing to resume");
  const fs::path file = checkpoint_folder(context.out_dir) / "state.bin";
  if (!fs::exists(file) && fs::exists(context.out_dir / "summary.json"))
    throw UserError(fmt::format("the run in '{}' has finished (summary.json): there is nothing to resume",
                                context.out_dir.string()));
  const io::CheckpointHeader h = io::read_checkpoint_file(file, true).header;
  if (h.case_hash != case_hash(context.resolved_case))
    throw UserError(fmt::format("checkpoint '{}' belongs to another case: the case file '{}' or its --set values "
                                "have changed since the run started; restore them, or start the run again",
                                file.string(), context.origin->case_file.string()));
  fs::remove(context.out_dir / "summary.json");
  log::open_run_log(context.out_dir / "run.log", true);
  log::info("resuming the run in {}", context.out_dir.string());
}

ExplicitContext explicit_context(const RunContext& context) {
  ExplicitContext e{context.out_dir, std::nullopt, context.resume, context.progress};
  if (context.origin) e.case_hash = case_hash(context.resolved_case);
  return e;
}

}  // namespace

RunResults run_simulation(const RunSettings& s, const RunContext& context) {
  const auto start = std::chrono::steady_clock::now();
  if (context.resume) check_resumable(s, context);
  RunModel built = build_run_model(s);
  RunBoundary boundary = set_up_boundaries(s, built.model);
  std::optional<ExplicitRun> plan;
  if (s.solver == SolverKind::explicit_dynamics) plan = plan_explicit_run(s, built.model);
  if (!context.resume) start_run_folder(context);  // every input check has passed: now the folder
  RunOutputs outputs(context.out_dir, s, built.model, context.resume);
  const std::size_t rss_before_loop = log_memory(built);
  SolveOutcome outcome = s.solver == SolverKind::static_equilibrium
                             ? solve_static_increments(s, built.model, boundary, outputs, context.progress)
                             : solve_explicit(s, built.model, boundary, outputs, *plan, explicit_context(context));
  RunResults results = collect_results(s, built, boundary, std::move(outcome));
  outputs.record(results);  // what the writers wrote (the slice's plane)
  results.rss_before_loop_bytes = rss_before_loop;
  results.calibration = context.calibration;
  results.resolved_case = context.resolved_case;
  results.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  io::write_summary(context.out_dir / "summary.json", results);
  fs::remove(checkpoint_folder(context.out_dir) / "state.bin");  // the run is complete: nothing to resume
  return results;
}

}  // namespace cobeam

#include "cobeam/sim/case_run.hpp"

#include "cobeam/io/case_reader.hpp"
#include "cobeam/sim/calibration_run.hpp"
#include "cobeam/sim/checkpoint.hpp"
#include "cobeam/sim/simulation.hpp"

namespace cobeam {

RunResults run_case_file(const std::string& case_file, const std::vector<std::string>& overrides,
                         const std::filesystem::path& out_dir, const CaseRunOptions& options) {
  io::RunCase rc = io::read_run_case(case_file, overrides);
  rc.settings.max_steps = options.max_steps;
  rc.settings.stop_at_step = options.stop_at_step;
  nlohmann::json calibration;
  if (rc.settings.auto_calibration.enabled())
    rc.settings.materials = resolve_auto_calibration(rc.settings, rc.config.resolved(), calibration);
  RunContext context;
  context.out_dir = out_dir, context.resolved_case = rc.config.resolved(), context.calibration = calibration;
  if (options.resumable)
    context.origin = RunOrigin{std::filesystem::absolute(case_file), overrides, options.max_steps};
  context.resume = options.resume;
  context.progress = options.progress;
  return run_simulation(rc.settings, context);
}

RunResults resume_case_run(const std::filesystem::path& out_dir, CaseRunOptions options) {
  const RunOrigin origin = read_run_origin(out_dir);
  options.max_steps = origin.max_steps;
  options.resumable = options.resume = true;
  return run_case_file(origin.case_file.string(), origin.overrides, out_dir, options);
}

}  // namespace cobeam

#pragma once
// A run as `cobeam run` starts one, from a case file: read and validate it with its --set values,
// calibrate first when it asks for calibration = "auto", then run_simulation. The command line and
// the Python module both start runs here.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/io/run_results.hpp"

namespace cobeam {

struct CaseRunOptions {
  std::int64_t max_steps = 0;     // 0: the whole run (--max-steps)
  std::int64_t stop_at_step = 0;  // 0: none (--stop-at-step)
  bool resumable = false;         // record the origin and write checkpoints
  bool resume = false;            // continue the folder's checkpoint
  ProgressHook progress;          // none: only the terminal's progress lines
};

RunResults run_case_file(const std::string& case_file, const std::vector<std::string>& overrides,
                         const std::filesystem::path& out_dir, const CaseRunOptions& options = {});

/// Continues the stopped run in `out_dir` with the case and options it was started with.
RunResults resume_case_run(const std::filesystem::path& out_dir, CaseRunOptions options = {});

/// `work` (one of the two above) with the run's DIR/run.log kept (core/log's RunLog), whose last
/// line says how it ended: "stopped: ..." after a RunInterrupted, "error: ..." after any other
/// exception; both are thrown on.
template <class Work>
RunResults run_with_log(Work&& work) {
  const log::RunLog run_log;
  try {
    return work();
  } catch (const RunInterrupted& e) {
    log::record(std::string("stopped: ") + e.what());
    throw;
  } catch (const std::exception& e) {
    log::record(std::string("error: ") + e.what());
    throw;
  }
}

}  // namespace cobeam

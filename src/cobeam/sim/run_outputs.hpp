#pragma once
// The run folder: cleared of an earlier run's results before a run, and the output writers the
// case asks for (io/output_writers.cpp), which fill it while the run goes.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_results.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

/// Creates the folder (UserError when it cannot) and removes the results an earlier run left in it,
/// which would otherwise look like this run's.
void prepare_run_folder(const std::filesystem::path& out);

class RunOutputs {
 public:
  /// resuming: the writers open their files at restore(), as a checkpoint left them.
  RunOutputs(const std::filesystem::path& out, const RunSettings& settings, const Model& model, bool resuming = false);
  bool energy_ledger = false;  // explicit runs that keep the ledger (always with damage)
  bool damage = false;         // explicit runs with a damage criterion

  /// Whether any writer writes at `step` of a run of `last` steps.
  bool any_due(std::int64_t step, std::int64_t last) const;
  /// Every writer due at the state's step (all of them when `all`), in table order; the seconds
  /// each took are added to its entry in seconds().
  void write(const WriterState& state, std::int64_t last, bool all = false);
  /// Each writer's name and the seconds it has spent writing.
  const std::vector<std::pair<std::string, double>>& seconds() const { return seconds_; }
  /// What the writers record in the results (the slice's plane, ...).
  void record(RunResults& results) const;
  /// Each writer's place, by name, for a checkpoint.
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);

 private:
  std::vector<std::unique_ptr<OutputWriter>> writers_;
  std::vector<std::pair<std::string, double>> seconds_;
};

}  // namespace cobeam

#pragma once
// Checkpoints of an explicit run and what resuming needs. A run folder that can be resumed holds
// checkpoint/run.json (how the run was started: the case file, its --set values and --max-steps)
// and checkpoint/state.bin (io/checkpoint_file.hpp: the state after one step). The model itself is
// not stored: resuming builds it again from the case, which is deterministic, and the model hash
// proves it is the same model. docs/resume.md tells the user's side.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/io/checkpoint_file.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

/// How a run was started: what `cobeam resume` reads the case again with.
struct RunOrigin {
  std::filesystem::path case_file;     // absolute
  std::vector<std::string> overrides;  // --set values, in order
  std::int64_t max_steps = 0;
};

std::filesystem::path checkpoint_folder(const std::filesystem::path& out);
void write_run_origin(const std::filesystem::path& out, const RunOrigin& origin);
/// UserError (with the path) when the folder has no run.json or it cannot be read.
RunOrigin read_run_origin(const std::filesystem::path& out);

/// Fingerprints: the resolved case (every key, defaults applied) and the model as built.
std::uint64_t case_hash(const nlohmann::json& resolved_case);
std::uint64_t model_hash(const Model& model);

/// What changes in a model while it runs: the particles' kinematics, loads, life and temperature
/// field, the bonds' broken flags and the interface springs' state.
void save_model_state(const Model& model, ArchiveWriter& out);
void restore_model_state(Model& model, ArchiveReader& in);

/// When the explicit loop writes checkpoints, and the writing.
class Checkpointer {
 public:
  Checkpointer(const RunSettings& settings, std::filesystem::path out, std::uint64_t case_hash,
               std::uint64_t model_hash);
  /// Whether a checkpoint is due after `step` of `last`: every checkpoint_every steps, once
  /// checkpoint_minutes have passed since the last one, at --stop-at-step, or when a signal asked
  /// to stop. Asked once per step, before it (the step before a checkpoint must be a step(true)).
  bool due(std::int64_t step, std::int64_t last);
  /// Whether the run must stop after the checkpoint of this step.
  bool stop_after(std::int64_t step) const;
  void write(std::int64_t step, double time, const std::string& state);
  /// Refuses (UserError) a checkpoint of another run or build; returns its state.
  io::CheckpointContents read() const;

 private:
  std::filesystem::path file_;
  std::int64_t every_steps_, stop_at_step_;
  std::chrono::steady_clock::duration every_;
  std::chrono::steady_clock::time_point last_;
  std::uint64_t case_hash_, model_hash_;
};

}  // namespace cobeam

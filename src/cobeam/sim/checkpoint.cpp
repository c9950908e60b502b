#include "cobeam/sim/checkpoint.hpp"

#include <fstream>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/hash.hpp"
#include "cobeam/core/interrupt.hpp"
#include "cobeam/core/log.hpp"

namespace cobeam {
namespace fs = std::filesystem;

fs::path checkpoint_folder(const fs::path& out) { return out / "checkpoint"; }

void write_run_origin(const fs::path& out, const RunOrigin& origin) {
  fs::create_directories(checkpoint_folder(out));
  write_json_atomically(checkpoint_folder(out) / "run.json",
                        {{"case_file", origin.case_file.string()},
                         {"overrides", origin.overrides},
                         {"max_steps", origin.max_steps},
                         {"cobeam_version", COBEAM_VERSION}});
}

RunOrigin read_run_origin(const fs::path& out) {
  const fs::path file = checkpoint_folder(out) / "run.json";
  std::ifstream in(file);
  if (!in)
    throw UserError(fmt::format("'{}' is not a run folder that can be resumed: it has no {}", out.string(),
                                file.string()));
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    return {j.at("case_file").get<std::string>(), j.at("overrides").get<std::vector<std::string>>(),
            j.at("max_steps").get<std::int64_t>()};
  } catch (const nlohmann::json::exception& e) {
    throw UserError(fmt::format("'{}' cannot be read: {}", file.string(), e.what()));
  }
}

std::uint64_t case_hash(const nlohmann::json& resolved_case) {
  const std::string text = resolved_case.dump();
  return fnv1a(text.data(), text.size());
}

namespace {
template <class T>
std::uint64_t hash_array(const std::vector<T>& v, std::uint64_t h) {
  return fnv1a(v.data(), v.size() * sizeof(T), h);
}
}  // namespace

std::uint64_t model_hash(const Model& m) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  std::uint64_t h = fnv1a_seed;
  h = hash_array(p.initial_position, h), h = hash_array(p.radius, h), h = hash_array(p.mass, h);
  h = hash_array(p.inertia, h), h = hash_array(p.phase, h);
  h = hash_array(b.i, h), h = hash_array(b.j, h), h = hash_array(b.rest_length, h), h = hash_array(b.cte, h);
  h = hash_array(b.cte_end_i, h), h = hash_array(b.axial_stiffness, h), h = hash_array(b.bending_stiffness, h);
  h = hash_array(b.torsion_stiffness, h), h = hash_array(b.law, h), h = hash_array(m.springs.bond, h);
  for (const SpringParameters& s : m.springs.parameters) h = fnv1a(&s, sizeof s, h);
  return h;
}

void save_model_state(const Model& m, ArchiveWriter& out) {
  const Particles& p = m.particles;
  out.put(p.position), out.put(p.velocity), out.put(p.orientation), out.put(p.angular_velocity);
  out.put(p.force), out.put(p.torque), out.put(p.alive);
  save_field(p.temperature, out);
  out.put(m.bonds.broken);
  out.put(m.springs.state), out.put(m.springs.dissipated);
}

void restore_model_state(Model& m, ArchiveReader& in) {
  Particles& p = m.particles;
  in.get_into(p.position, "positions"), in.get_into(p.velocity, "velocities");
  in.get_into(p.orientation, "orientations"), in.get_into(p.angular_velocity, "angular velocities");
  in.get_into(p.force, "forces"), in.get_into(p.torque, "torques"), in.get_into(p.alive, "alive flags");
  restore_field(p.temperature, in, p.size());
  in.get_into(m.bonds.broken, "broken flags");
  in.get_into(m.springs.state, "spring states"), in.get_into(m.springs.dissipated, "spring dissipation");
}

Checkpointer::Checkpointer(const RunSettings& s, fs::path out, std::uint64_t case_hash, std::uint64_t model_hash)
    : file_(checkpoint_folder(out) / "state.bin"),
      every_steps_(s.checkpoint.every_steps),
      stop_at_step_(s.stop_at_step),
      every_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double, std::ratio<60>>(s.checkpoint.every_minutes))),
      last_(std::chrono::steady_clock::now()),
      case_hash_(case_hash),
      model_hash_(model_hash) {}

bool Checkpointer::due(std::int64_t step, std::int64_t last) {
  if (step >= last) return false;  // the run ends there and writes its results
  if (interrupt_signal() != 0 || step == stop_at_step_) return true;
  if (every_steps_ > 0 && step % every_steps_ == 0) return true;
  return every_.count() > 0 && std::chrono::steady_clock::now() - last_ >= every_;
}

bool Checkpointer::stop_after(std::int64_t step) const { return interrupt_signal() != 0 || step == stop_at_step_; }

void Checkpointer::write(std::int64_t step, double time, const std::string& state) {
  io::CheckpointHeader h{io::checkpoint_format, COBEAM_VERSION, COBEAM_GIT_COMMIT, case_hash_, model_hash_, step, time};
  const auto start = std::chrono::steady_clock::now();
  io::write_checkpoint_file(file_, h, state);
  last_ = std::chrono::steady_clock::now();
  log::info("checkpoint after step {} (t = {:.6g} s): {}, {:.1f} MB in {:.2f} s", step, time, file_.string(),
            static_cast<double>(state.size()) / 1e6, std::chrono::duration<double>(last_ - start).count());
}

io::CheckpointContents Checkpointer::read() const {
  io::CheckpointContents c = io::read_checkpoint_file(file_);
  const io::CheckpointHeader& h = c.header;
  if (h.cobeam_version != COBEAM_VERSION)
    throw UserError(fmt::format("checkpoint '{}' was written by cobeam {}; this is cobeam {}: resume it with that "
                                "version, or start the run again",
                                file_.string(), h.cobeam_version, COBEAM_VERSION));
  if (h.case_hash != case_hash_)
    throw UserError(fmt::format("checkpoint '{}' belongs to another case: the case file or its --set values have "
                                "changed since the run started (see checkpoint/run.json); restore them, or start the "
                                "run again",
                                file_.string()));
  if (h.model_hash != model_hash_)
    throw UserError(fmt::format("checkpoint '{}' belongs to another model: the packing or calibration files the case "
                                "reads have changed since the run started",
                                file_.string()));
  if (h.git_commit != COBEAM_GIT_COMMIT)
    log::warn("checkpoint '{}' was written by build {}, this is {}: the resumed run may differ in the last bits",
              file_.string(), h.git_commit, COBEAM_GIT_COMMIT);
  return c;
}

}  // namespace cobeam

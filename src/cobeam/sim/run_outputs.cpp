#include "cobeam/sim/run_outputs.hpp"

#include <chrono>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {
namespace fs = std::filesystem;

void prepare_run_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create output folder '{}': {}", out.string(), ec.message()));
  fs::remove(out / "summary.json");
  fs::remove(out / "series.csv");
  fs::remove_all(out / "checkpoint");
  fs::remove(out / "particles.pvd");
  fs::remove(out / "damage" / "removals.csv");
  fs::remove(out / "damage" / "crack_analysis.json");
  fs::remove(out / "damage" / "interface_springs.csv");
  for (const auto& [folder, prefix] : {std::pair{"vtu", "particles_"}, std::pair{"slices", "slice_"}})
    if (fs::is_directory(out / folder))
      for (const auto& entry : fs::directory_iterator(out / folder))
        if (entry.path().filename().string().starts_with(prefix)) fs::remove(entry.path());
}

namespace {
bool explicit_with_damage(const RunSettings& s) { return s.solver == SolverKind::explicit_dynamics && s.damage.any(); }
bool explicit_with_ledger(const RunSettings& s) {
  return s.solver == SolverKind::explicit_dynamics && (s.damage.any() || s.energy_balance);
}
}  // namespace

RunOutputs::RunOutputs(const fs::path& out, const RunSettings& s, const Model& model, bool resuming)
    : energy_ledger(explicit_with_ledger(s)), damage(explicit_with_damage(s)) {
  const OutputContext context{s,      model, out, energy_ledger, damage,
                              s.heat_conduction, resuming};
  for (const OutputWriterEntry& entry : output_writers())
    if (auto writer = entry.make(context)) {
      writers_.push_back(std::move(writer));
      seconds_.emplace_back(entry.name, 0.0);
    }
}

bool RunOutputs::any_due(std::int64_t step, std::int64_t last) const {
  for (const auto& w : writers_)
    if (w->due(step, last)) return true;
  return false;
}

void RunOutputs::write(const WriterState& state, std::int64_t last, bool all) {
  for (std::size_t k = 0; k < writers_.size(); ++k) {
    if (!all && !writers_[k]->due(state.step, last)) continue;
    const auto t0 = std::chrono::steady_clock::now();
    writers_[k]->write(state);
    seconds_[k].second += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
}

void RunOutputs::record(RunResults& results) const {
  for (const auto& w : writers_) w->record(results);
}

void RunOutputs::save(ArchiveWriter& out) const {
  out.put<std::uint64_t>(writers_.size());
  for (std::size_t k = 0; k < writers_.size(); ++k) {
    out.put(seconds_[k].first);
    writers_[k]->save(out);
  }
}

void RunOutputs::restore(ArchiveReader& in) {
  if (in.get<std::uint64_t>("writer count") != writers_.size())
    in.fail("output writers", "the checkpoint has other output writers than this run");
  for (std::size_t k = 0; k < writers_.size(); ++k) {
    if (in.get_string("writer name", 256) != seconds_[k].first)
      in.fail("output writers", "the checkpoint has other output writers than this run");
    writers_[k]->restore(in);
  }
}

}  // namespace cobeam

#include "cobeam/sim/run_outputs.hpp"

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {
namespace fs = std::filesystem;

void prepare_run_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create output folder '{}': {}", out.string(), ec.message()));
  fs::remove(out / "summary.json");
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

RunOutputs::RunOutputs(const fs::path& out, const RunSettings& s, const Model& model)
    : energy_ledger(explicit_with_ledger(s)),
      damage(explicit_with_damage(s)),
      slice(resolve_slice(s, model)),
      series(out / "series.csv", energy_ledger, damage),
      frames(out, slice, s.stress_volume) {}

}  // namespace cobeam

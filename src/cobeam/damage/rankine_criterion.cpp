// Rankine bond failure as a damage criterion: every check_every steps, each beam whose peak
// tensile fibre stress passes the strength of its type breaks, alone (damage/bond_failure.hpp).
// The stresses are computed in parallel, the deletions made serially in bond order.
#include <limits>

#include "cobeam/core/parallel.hpp"
#include "cobeam/damage/bond_failure.hpp"
#include "cobeam/damage/damage_criterion.hpp"

namespace cobeam {
namespace {

class RankineCriterion final : public DamageCriterion {
 public:
  RankineCriterion(const BondFailureSettings& settings, const Model& model)
      : check_every_(settings.check_every), strength_(rankine_strengths(model, settings)) {}

  bool apply(std::int64_t step, DamageActions& actions) override {
    if (step % check_every_ != 0) return false;
    const Model& m = actions.model();
    const Bonds& b = m.bonds;
    const auto n = static_cast<std::ptrdiff_t>(b.size());
    failing_.assign(b.size(), 0);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
    for (std::ptrdiff_t k = 0; k < n; ++k)
      if (!b.broken[k] && strength_[k] < std::numeric_limits<double>::infinity())
        failing_[k] = peak_fibre_stress(m.particles, b, static_cast<std::size_t>(k)) > strength_[k];
    bool changed = false;
    for (std::size_t k = 0; k < b.size(); ++k)
      if (failing_[k]) {
        actions.break_beam(k);
        changed = true;
      }
    return changed;
  }

 private:
  std::int64_t check_every_;
  std::vector<double> strength_;       // per bond
  std::vector<std::uint8_t> failing_;  // scratch, per bond
};

}  // namespace

DamageCriterionMaker rankine_criterion() {
  return [](const DamageSettings& s, const Model& model, StressVolume) -> std::unique_ptr<DamageCriterion> {
    if (!s.rankine.enabled) return nullptr;
    return std::make_unique<RankineCriterion>(s.rankine, model);
  };
}

}  // namespace cobeam

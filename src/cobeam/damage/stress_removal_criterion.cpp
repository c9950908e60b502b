// RDEF as a damage criterion: every check_every steps, every live particle whose stress measure
// passes the limit is removed with its bonds, all from the same loads (damage/particle_removal.hpp).
#include "cobeam/damage/damage_criterion.hpp"
#include "cobeam/damage/particle_removal.hpp"

namespace cobeam {
namespace {

class StressRemovalCriterion final : public DamageCriterion {
 public:
  StressRemovalCriterion(const ParticleRemovalSettings& settings, const Model& model, StressVolume volume)
      : settings_(settings), packing_fraction_(particle_packing_fraction(model, volume)) {}

  bool apply(std::int64_t step, DamageActions& actions) override {
    if (step % settings_.check_every != 0) return false;
    const Model& m = actions.model();
    particle_stress_measure(m, packing_fraction_, settings_.measure, measure_);
    std::vector<std::uint32_t> over;  // all removed together, from the same loads
    for (std::uint32_t q = 0; q < m.particles.size(); ++q)
      if (m.particles.alive[q] && measure_[q] > settings_.limit) over.push_back(q);
    for (std::uint32_t q : over) actions.remove_particle(q, measure_[q]);
    return !over.empty();
  }

 private:
  ParticleRemovalSettings settings_;
  std::vector<double> packing_fraction_;  // per particle, for Omega_i
  std::vector<double> measure_;           // scratch
};

}  // namespace

DamageCriterionMaker stress_removal_criterion() {
  return [](const DamageSettings& s, const Model& model, StressVolume volume) -> std::unique_ptr<DamageCriterion> {
    if (!s.removal.enabled) return nullptr;
    return std::make_unique<StressRemovalCriterion>(s.removal, model, volume);
  };
}

}  // namespace cobeam

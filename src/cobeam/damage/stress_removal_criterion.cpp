// RDEF as a damage criterion: every check_every steps, every live particle whose stress measure
// passes the limit is removed with its bonds, all from the same loads (damage/particle_removal.hpp).
#include "cobeam/core/case_values.hpp"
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

void declare_keys(config::Schema& s) {
  using namespace config;
  s.add(table("damage.removal",
              "RDEF (paper section 4.3): a live particle whose stress measure exceeds the limit is "
              "removed with all its bonds; present = on"));
  s.add(choice("damage.removal.measure", {"trace", "mean"},
               "trace = tr(sigma), what the paper calls hydrostatic stress; mean = tr(sigma)/3")
            .default_value("trace"));
  s.add(real("damage.removal.limit", "Pa", "Stress limit (the paper: 200e6 on the trace)").required().positive());
  s.add(integer("damage.removal.check_every", "steps", "Steps between checks").default_value(1).min(1));
}

void read_keys(const config::Config& c, const std::vector<Material>&, DamageSettings& d, config::Problems&) {
  d.removal.enabled = true;
  d.removal.measure = choose<StressMeasure>(c, "damage.removal.measure",
                                            {{"trace", StressMeasure::first_invariant}, {"mean", StressMeasure::mean}});
  d.removal.limit = c.real("damage.removal.limit");
  d.removal.check_every = c.integer("damage.removal.check_every");
}

}  // namespace

DamageCriterionEntry stress_removal_criterion() {
  return {"damage.removal", declare_keys, read_keys,
          [](const DamageSettings& s, const Model& model, StressVolume volume) -> std::unique_ptr<DamageCriterion> {
            if (!s.removal.enabled) return nullptr;
            return std::make_unique<StressRemovalCriterion>(s.removal, model, volume);
          }};
}

}  // namespace cobeam

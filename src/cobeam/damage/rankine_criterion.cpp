// Rankine bond failure as a damage criterion: every check_every steps, each beam whose peak
// tensile fibre stress passes the strength of its type breaks, alone (damage/bond_failure.hpp).
// The stresses are computed in parallel, the deletions made serially in bond order.
#include <limits>
#include <string>

#include <fmt/format.h>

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

void declare_keys(config::Schema& s) {
  using namespace config;
  s.add(table("damage.rankine",
              "Rankine bond failure: a beam breaks alone when its peak tensile fibre stress exceeds "
              "the strength of its bond type; present = on"));
  s.add(real("damage.rankine.strength.*", "Pa",
             "Strength of the beams inside the material of this name, or of those between phases (key "
             "\"interface\"); a bond type without a strength does not fail")
            .optional()
            .positive());
  s.add(integer("damage.rankine.check_every", "steps", "Steps between checks").default_value(1).min(1));
}

void read_keys(const config::Config& c, const std::vector<Material>& materials, DamageSettings& d,
               config::Problems& problems) {
  d.rankine.enabled = true;
  d.rankine.check_every = c.integer("damage.rankine.check_every");
  d.rankine.strength_within.assign(materials.size(), std::nullopt);
  for (const std::string& name : c.names("damage.rankine.strength")) {
    const std::string key = "damage.rankine.strength." + name;
    if (name == "interface") {
      d.rankine.strength_between = c.real(key);
      continue;
    }
    bool found = false;
    for (std::size_t m = 0; m < materials.size(); ++m)
      if (materials[m].name == name) {
        d.rankine.strength_within[m] = c.real(key);
        found = true;
      }
    if (!found) {
      std::string known = "\"interface\"";
      for (const Material& m : materials) known += ", \"" + m.name + "\"";
      problems.add(c.where(key), key,
                   fmt::format("no phase uses a material named '{}' (expected one of {})", name, known));
    }
  }
  if (c.names("damage.rankine.strength").empty())
    problems.add(c.where("damage.rankine"), "damage.rankine.strength",
                 "Rankine failure needs at least one strength (damage.rankine.strength.MATERIAL or .interface)");
}

}  // namespace

DamageCriterionEntry rankine_criterion() {
  return {"damage.rankine", declare_keys, read_keys,
          [](const DamageSettings& s, const Model& model, StressVolume) -> std::unique_ptr<DamageCriterion> {
            if (!s.rankine.enabled) return nullptr;
            return std::make_unique<RankineCriterion>(s.rankine, model);
          }};
}

}  // namespace cobeam

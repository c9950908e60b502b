#include "cobeam/damage/damage_criterion.hpp"

namespace cobeam {

// One line per criterion, each defined in its own file. The order is the hook's: Rankine first,
// so that RDEF judges the stresses without the beams Rankine has just deleted.
DamageCriterionEntry rankine_criterion();
DamageCriterionEntry stress_removal_criterion();

const std::vector<DamageCriterionEntry>& damage_criteria() {
  static const std::vector<DamageCriterionEntry> table = {rankine_criterion(), stress_removal_criterion()};
  return table;
}

std::vector<std::unique_ptr<DamageCriterion>> make_damage_criteria(const DamageSettings& settings, const Model& model,
                                                                   StressVolume volume) {
  std::vector<std::unique_ptr<DamageCriterion>> criteria;
  for (const DamageCriterionEntry& entry : damage_criteria())
    if (auto c = entry.make(settings, model, volume)) criteria.push_back(std::move(c));
  return criteria;
}

}  // namespace cobeam

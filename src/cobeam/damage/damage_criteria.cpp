#include "cobeam/damage/damage_criterion.hpp"

namespace cobeam {

// One line per criterion, each defined in its own file. The order is the hook's: Rankine first,
// so that RDEF judges the stresses without the beams Rankine has just deleted.
DamageCriterionMaker rankine_criterion();
DamageCriterionMaker stress_removal_criterion();

std::vector<std::unique_ptr<DamageCriterion>> make_damage_criteria(const DamageSettings& settings, const Model& model,
                                                                   StressVolume volume) {
  static const std::vector<DamageCriterionMaker> table = {rankine_criterion(), stress_removal_criterion()};
  std::vector<std::unique_ptr<DamageCriterion>> criteria;
  for (const DamageCriterionMaker& make : table)
    if (auto c = make(settings, model, volume)) criteria.push_back(std::move(c));
  return criteria;
}

}  // namespace cobeam

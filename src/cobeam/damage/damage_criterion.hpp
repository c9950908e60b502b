#pragma once
// A damage criterion: what the after-loads hook asks, each step, of the loads just computed, and
// what it does when they pass a limit (delete a beam, remove a particle). A criterion decides; the
// process (damage/damage_process.hpp) carries out its decisions through DamageActions and keeps
// the books: the ledger, the removal log, the orphans, the first events. The criteria and their
// order: damage/damage_criteria.cpp.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/material.hpp"
#include "cobeam/model/model.hpp"

namespace cobeam {

class DamageActions {
 public:
  virtual const Model& model() const = 0;
  /// Deletes beam k alone: its stored energy to the ledger, its d.f taken off both ends' gathered
  /// virials (for a criterion after this one that reads them), its ends checked for orphans.
  virtual void break_beam(std::size_t k) = 0;
  /// Removes particle q and its bonds, recorded with its stress measure (Pa); its neighbours are
  /// checked for orphans.
  virtual void remove_particle(std::uint32_t q, double stress) = 0;

 protected:
  ~DamageActions() = default;
};

class DamageCriterion {
 public:
  virtual ~DamageCriterion() = default;
  /// Applies the criterion if it is due at `step`; true when it deleted or removed anything.
  virtual bool apply(std::int64_t step, DamageActions& actions) = 0;
};

/// Makes a criterion for a model when the case enables it (null otherwise).
using DamageCriterionMaker =
    std::function<std::unique_ptr<DamageCriterion>(const DamageSettings&, const Model&, StressVolume)>;

/// One criterion as a case file knows it: its table (present = on), its keys, how they are read
/// into its part of DamageSettings (`materials` in phase order, for keys that name them), and its
/// maker.
struct DamageCriterionEntry {
  std::string table;  // e.g. "damage.rankine"
  std::function<void(config::Schema&)> declare_keys;
  std::function<void(const config::Config&, const std::vector<Material>&, DamageSettings&, config::Problems&)> read;
  DamageCriterionMaker make;
};

/// Every criterion, in the order the hook applies them.
const std::vector<DamageCriterionEntry>& damage_criteria();

/// The criteria the case enables, in that order.
std::vector<std::unique_ptr<DamageCriterion>> make_damage_criteria(const DamageSettings& settings, const Model& model,
                                                                   StressVolume volume);

}  // namespace cobeam

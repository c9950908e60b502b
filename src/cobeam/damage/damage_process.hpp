#pragma once
// Applies the damage criteria of a run after the loads of each step (VerletIntegrator's
// after-loads hook): RDEF particle removal, Rankine bond failure, and the removal of particles
// left without an intact bond ("orphans", by any cause, DDZM breakage included). It keeps the log
// of removals, the counts for series.csv and the energy taken out by deletions. Every decision is
// made serially in particle / bond order from values computed per element, so the outcome is the
// same for any thread count. Removed particles never come back and deleted bonds never heal.
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/damage/crack_analysis.hpp"
#include "cobeam/damage/damage_criterion.hpp"
#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/solver/energy_ledger.hpp"

namespace cobeam {

struct DamageCounts {
  std::size_t removed_particles = 0;  // criterion + orphans
  std::size_t orphan_particles = 0;
  double removed_mass_fraction = 0;
  std::size_t broken_bonds = 0;  // beams deleted by Rankine (not by removals)
  std::size_t springs_total = 0, springs_damaged = 0, springs_broken = 0;
};

class DamageProcess final : public DamageActions {
 public:
  DamageProcess(Model& model, const DamageSettings& settings, StressVolume volume, EnergyLedger& ledger);

  /// Runs the criteria due at this step on the current loads (damage/damage_criteria.cpp, in their
  /// order), then removes the orphans. Returns true if bonds were deleted.
  bool after_loads(std::int64_t step, double time, double temperature_change);

  // DamageActions, for the criteria during after_loads.
  const Model& model() const override { return model_; }
  void break_beam(std::size_t k) override;
  void remove_particle(std::uint32_t q, double stress) override;

  DamageCounts counts() const;
  const std::vector<RemovedParticle>& removals() const { return removals_; }
  /// Temperature change at the first event of each kind (empty: not happened).
  std::optional<double> first_removal_temperature() const { return first_removal_; }
  std::optional<double> first_matrix_failure_temperature() const { return first_matrix_failure_; }
  std::optional<double> first_spring_damage_temperature() const { return first_spring_damage_; }
  std::optional<double> full_debond_temperature() const { return full_debond_; }
  /// When the inclusions' main bodies stopped being bonded to the matrix's (phase_connectivity.hpp);
  /// checked once 99 % of the springs are broken, whenever the broken count grows.
  std::optional<double> separation_temperature() const { return separation_; }
  std::optional<std::int64_t> separation_step() const { return separation_step_; }
  std::optional<std::int64_t> full_debond_step() const { return full_debond_step_; }
  /// Temperature change when the broken fraction of the interface springs first reached
  /// debond_fractions[k].
  static constexpr std::array<double, 3> debond_fractions{0.5, 0.9, 0.99};
  const std::array<std::optional<double>, 3>& debond_temperatures() const { return debond_temperatures_; }
  /// Per interface spring: the temperature change at which it broke (NaN: intact).
  const std::vector<double>& spring_break_temperatures() const { return spring_break_temperature_; }

  /// The process's books for a checkpoint (the criteria keep nothing between steps); restore
  /// takes them back into a process made for the same model and settings.
  void save(ArchiveWriter& out) const;
  void restore(ArchiveReader& in);

 private:
  void remove_with_bonds(std::uint32_t q, std::int64_t step, double time, double temperature, double stress,
                         bool orphan);
  void track_springs(double temperature);
  void remove_orphans(std::vector<std::uint32_t>& candidates, std::int64_t step, double time, double temperature);
  bool has_intact_bond(std::uint32_t q) const;

  Model& model_;
  DamageSettings settings_;
  EnergyLedger& ledger_;
  std::vector<std::unique_ptr<DamageCriterion>> criteria_;
  // The call of after_loads in progress, for the actions: its step, time and the particles that
  // may have lost their last bond.
  std::int64_t step_ = 0;
  double time_ = 0;
  std::vector<std::uint32_t> candidates_;
  std::vector<RemovedParticle> removals_;
  double total_mass_ = 0, removed_mass_ = 0;
  std::size_t broken_bonds_ = 0, orphans_ = 0;
  double temperature_ = 0;  // at the last call
  std::optional<double> first_removal_, first_matrix_failure_, first_spring_damage_, full_debond_;
  std::optional<std::int64_t> full_debond_step_;
  std::array<std::optional<double>, 3> debond_temperatures_;
  std::vector<double> spring_break_temperature_;
  std::optional<double> separation_;
  std::optional<std::int64_t> separation_step_;
  std::size_t broken_at_last_separation_check_ = 0;
};

}  // namespace cobeam

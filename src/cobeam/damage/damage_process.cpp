#include "cobeam/damage/damage_process.hpp"

#include <algorithm>

#include "cobeam/core/log.hpp"
#include "cobeam/core/parallel.hpp"
#include "cobeam/damage/bond_failure.hpp"
#include "cobeam/damage/particle_removal.hpp"
#include "cobeam/damage/phase_connectivity.hpp"
#include "cobeam/physics/bond_energy.hpp"
#include "cobeam/physics/spring_kernel.hpp"

namespace cobeam {

DamageProcess::DamageProcess(Model& model, const DamageSettings& settings, StressVolume volume, EnergyLedger& ledger)
    : model_(model), settings_(settings), ledger_(ledger) {
  if (settings_.removal.enabled) packing_fraction_ = particle_packing_fraction(model_, volume);
  if (settings_.rankine.enabled) strength_ = rankine_strengths(model_, settings_.rankine);
  for (double m : model_.particles.mass) total_mass_ += m;
  spring_break_temperature_.assign(model_.springs.size(), std::numeric_limits<double>::quiet_NaN());
}

bool DamageProcess::has_intact_bond(std::uint32_t q) const {
  const Incidence& inc = model_.incidence;
  bool intact = false;
  inc.for_each(q, [&](std::uint32_t k, bool) { intact = intact || !model_.bonds.broken[k]; });
  return intact;
}

void DamageProcess::remove_particle(std::uint32_t q, std::int64_t step, double time, double temperature, double stress,
                                    bool orphan) {
  Particles& p = model_.particles;
  Bonds& b = model_.bonds;
  const Incidence& inc = model_.incidence;
  double released =
      0.5 * (p.mass[q] * p.velocity[q].squaredNorm() + p.inertia[q] * p.angular_velocity[q].squaredNorm());
  inc.for_each(q, [&](std::uint32_t k, bool) {
    if (b.broken[k]) return;
    released += bond_energy(p, b, model_.springs, k);
    if (b.law[k] == spring_law) spring_break_temperature_[model_.springs.index_of(k)] = temperature;
    b.broken[k] = 1;
    b.force_on_i[k].setZero();
    b.moment_on_i[k].setZero();
    b.moment_on_j[k].setZero();
  });
  ledger_.removal_energy += released;
  p.alive[q] = 0;
  p.velocity[q].setZero();
  p.angular_velocity[q].setZero();
  p.force[q].setZero();
  p.torque[q].setZero();
  removed_mass_ += p.mass[q];
  if (orphan) ++orphans_;
  removals_.push_back({q, step, time, temperature, p.position[q], p.phase[q], stress, orphan});
  if (!orphan) {
    if (!first_removal_) first_removal_ = temperature;
    if (p.phase[q] == 0 && !first_matrix_failure_) first_matrix_failure_ = temperature;
  }
}

void DamageProcess::remove_orphans(std::vector<std::uint32_t>& candidates, std::int64_t step, double time,
                                   double temperature) {
  const Particles& p = model_.particles;
  // Removing an orphan deletes no intact bond, so one pass over the candidates suffices; sorting
  // fixes the order of the log.
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  for (std::uint32_t q : candidates)
    if (p.alive[q] && !has_intact_bond(q)) remove_particle(q, step, time, temperature, 0.0, true);
  candidates.clear();
}

bool DamageProcess::after_loads(std::int64_t step, double time, double temperature) {
  temperature_ = temperature;
  Particles& p = model_.particles;
  Bonds& b = model_.bonds;
  const Incidence& inc = model_.incidence;
  std::vector<std::uint32_t> candidates;  // particles that may have lost their last bond
  bool changed = false;

  // DDZM springs: the spring kernel has already advanced them; look at what it broke.
  InterfaceSprings& springs = model_.springs;
  if (!springs.empty()) {
    for (std::size_t q = 0; q < springs.size(); ++q) {
      if (springs.step_broke.size() == springs.size() && springs.step_broke[q]) {
        spring_break_temperature_[q] = temperature;
        candidates.push_back(b.i[springs.bond[q]]);
        candidates.push_back(b.j[springs.bond[q]]);
      }
      if (!first_spring_damage_ && springs.state[q].damage > 0) first_spring_damage_ = temperature;
    }
  }

  if (settings_.rankine.enabled && step % settings_.rankine.check_every == 0) {
    const auto n = static_cast<std::ptrdiff_t>(b.size());
    failing_.assign(b.size(), 0);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
    for (std::ptrdiff_t k = 0; k < n; ++k)
      if (!b.broken[k] && strength_[k] < std::numeric_limits<double>::infinity())
        failing_[k] = peak_fibre_stress(p, b, static_cast<std::size_t>(k)) > strength_[k];
    for (std::size_t k = 0; k < b.size(); ++k) {
      if (!failing_[k]) continue;
      ledger_.breakage_energy += bond_energy(p, b, springs, k);
      if (settings_.removal.enabled) {  // RDEF below reads the stresses without this bond
        p.virial[b.i[k]] -= b.virial[k];
        p.virial[b.j[k]] -= b.virial[k];
      }
      b.broken[k] = 1;
      b.force_on_i[k].setZero();
      b.moment_on_i[k].setZero();
      b.moment_on_j[k].setZero();
      ++broken_bonds_;
      changed = true;
      candidates.push_back(b.i[k]);
      candidates.push_back(b.j[k]);
      if (!first_matrix_failure_ && p.phase[b.i[k]] == 0 && p.phase[b.j[k]] == 0) first_matrix_failure_ = temperature;
    }
  }

  if (settings_.removal.enabled && step % settings_.removal.check_every == 0) {
    particle_stress_measure(model_, packing_fraction_, settings_.removal.measure, measure_);
    std::vector<std::uint32_t> over;  // all removed together, from the same loads
    for (std::uint32_t q = 0; q < p.size(); ++q)
      if (p.alive[q] && measure_[q] > settings_.removal.limit) over.push_back(q);
    for (std::uint32_t q : over) {
      inc.for_each(q, [&](std::uint32_t k, bool is_i_end) { candidates.push_back(is_i_end ? b.j[k] : b.i[k]); });
      remove_particle(q, step, time, temperature, measure_[q], false);
    }
    changed = changed || !over.empty();
  }

  if (!candidates.empty()) {
    const std::size_t before = removals_.size();
    remove_orphans(candidates, step, time, temperature);
    changed = changed || removals_.size() > before;
  }
  if (!springs.empty() && (!separation_ || !full_debond_)) {
    const SpringCounts c = count_springs(b, springs);
    if (!separation_ && static_cast<double>(c.broken) >= 0.99 * static_cast<double>(c.total) &&
        c.broken > broken_at_last_separation_check_) {
      broken_at_last_separation_check_ = c.broken;
      if (phases_separated(model_)) {
        separation_ = temperature;
        separation_step_ = step;
        log::info("step {}: the inclusions are no longer bonded to the matrix (dT = {:.6g} K, {} of {} springs broken)",
                  step, temperature, c.broken, c.total);
      }
    }
    if (!full_debond_) {
      for (std::size_t f = 0; f < debond_fractions.size(); ++f)
        if (!debond_temperatures_[f] &&
            static_cast<double>(c.broken) >= debond_fractions[f] * static_cast<double>(c.total))
          debond_temperatures_[f] = temperature;
      if (c.broken == c.total) {
        full_debond_ = temperature;
        full_debond_step_ = step;
        log::info("step {}: every interface spring is broken (dT = {:.6g} K)", step, temperature);
      }
    }
  }
  return changed;
}

DamageCounts DamageProcess::counts() const {
  DamageCounts c;
  c.removed_particles = removals_.size();
  c.orphan_particles = orphans_;
  c.removed_mass_fraction = total_mass_ > 0 ? removed_mass_ / total_mass_ : 0.0;
  c.broken_bonds = broken_bonds_;
  const SpringCounts s = count_springs(model_.bonds, model_.springs);
  c.springs_total = s.total;
  c.springs_damaged = s.damaged;
  c.springs_broken = s.broken;
  return c;
}

}  // namespace cobeam

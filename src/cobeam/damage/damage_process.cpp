#include "cobeam/damage/damage_process.hpp"

#include <algorithm>

#include "cobeam/core/log.hpp"
#include "cobeam/damage/phase_connectivity.hpp"
#include "cobeam/physics/bond_law.hpp"
#include "cobeam/physics/spring_kernel.hpp"

namespace cobeam {

DamageProcess::DamageProcess(Model& model, const DamageSettings& settings, StressVolume volume, EnergyLedger& ledger)
    : model_(model), settings_(settings), ledger_(ledger), criteria_(make_damage_criteria(settings, model, volume)) {
  for (double m : model_.particles.mass) total_mass_ += m;
  spring_break_temperature_.assign(model_.springs.size(), std::numeric_limits<double>::quiet_NaN());
}

bool DamageProcess::has_intact_bond(std::uint32_t q) const {
  const Incidence& inc = model_.incidence;
  bool intact = false;
  inc.for_each(q, [&](std::uint32_t k, bool) { intact = intact || !model_.bonds.broken[k]; });
  return intact;
}

void DamageProcess::remove_with_bonds(std::uint32_t q, std::int64_t step, double time, double temperature,
                                      double stress, bool orphan) {
  Particles& p = model_.particles;
  Bonds& b = model_.bonds;
  const Incidence& inc = model_.incidence;
  double released =
      0.5 * (p.mass[q] * p.velocity[q].squaredNorm() + p.inertia[q] * p.angular_velocity[q].squaredNorm());
  inc.for_each(q, [&](std::uint32_t k, bool) {
    if (b.broken[k]) return;
    released += stored_bond_energy(model_, k);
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
    if (p.alive[q] && !has_intact_bond(q)) remove_with_bonds(q, step, time, temperature, 0.0, true);
  candidates.clear();
}

void DamageProcess::break_beam(std::size_t k) {
  Particles& p = model_.particles;
  Bonds& b = model_.bonds;
  ledger_.breakage_energy += stored_bond_energy(model_, k);
  if (settings_.removal.enabled) {  // RDEF, after this, reads the stresses without this bond
    p.virial[b.i[k]] -= b.virial[k];
    p.virial[b.j[k]] -= b.virial[k];
  }
  b.broken[k] = 1;
  b.force_on_i[k].setZero();
  b.moment_on_i[k].setZero();
  b.moment_on_j[k].setZero();
  ++broken_bonds_;
  candidates_.push_back(b.i[k]);
  candidates_.push_back(b.j[k]);
  if (!first_matrix_failure_ && p.phase[b.i[k]] == 0 && p.phase[b.j[k]] == 0) first_matrix_failure_ = temperature_;
}

void DamageProcess::remove_particle(std::uint32_t q, double stress) {
  const Bonds& b = model_.bonds;
  model_.incidence.for_each(q,
                            [&](std::uint32_t k, bool is_i_end) { candidates_.push_back(is_i_end ? b.j[k] : b.i[k]); });
  remove_with_bonds(q, step_, time_, temperature_, stress, false);
}

bool DamageProcess::after_loads(std::int64_t step, double time, double temperature) {
  temperature_ = temperature;
  step_ = step;
  time_ = time;
  candidates_.clear();
  Bonds& b = model_.bonds;
  bool changed = false;

  // DDZM springs: the spring kernel has already advanced them; look at what it broke.
  InterfaceSprings& springs = model_.springs;
  for (std::size_t q = 0; q < springs.size(); ++q) {
    if (springs.step_broke.size() == springs.size() && springs.step_broke[q]) {
      spring_break_temperature_[q] = temperature;
      candidates_.push_back(b.i[springs.bond[q]]);
      candidates_.push_back(b.j[springs.bond[q]]);
    }
    if (!first_spring_damage_ && springs.state[q].damage > 0) first_spring_damage_ = temperature;
  }

  for (const auto& criterion : criteria_) changed = criterion->apply(step, *this) || changed;

  if (!candidates_.empty()) {
    const std::size_t before = removals_.size();
    remove_orphans(candidates_, step, time, temperature);
    changed = changed || removals_.size() > before;
  }
  if (!springs.empty() && (!separation_ || !full_debond_)) track_springs(temperature);
  return changed;
}

// The interface's milestones: the broken fractions, every spring broken, the phases separated.
void DamageProcess::track_springs(double temperature) {
  const SpringCounts c = count_springs(model_.bonds, model_.springs);
  if (!separation_ && static_cast<double>(c.broken) >= 0.99 * static_cast<double>(c.total) &&
      c.broken > broken_at_last_separation_check_) {
    broken_at_last_separation_check_ = c.broken;
    if (phases_separated(model_)) {
      separation_ = temperature;
      separation_step_ = step_;
      log::info("step {}: the inclusions are no longer bonded to the matrix (dT = {:.6g} K, {} of {} springs broken)",
                step_, temperature, c.broken, c.total);
    }
  }
  if (!full_debond_) {
    for (std::size_t f = 0; f < debond_fractions.size(); ++f)
      if (!debond_temperatures_[f] &&
          static_cast<double>(c.broken) >= debond_fractions[f] * static_cast<double>(c.total))
        debond_temperatures_[f] = temperature;
    if (c.broken == c.total) {
      full_debond_ = temperature;
      full_debond_step_ = step_;
      log::info("step {}: every interface spring is broken (dT = {:.6g} K)", step_, temperature);
    }
  }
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

void DamageProcess::save(ArchiveWriter& out) const {
  out.put(step_), out.put(time_), out.put(temperature_);
  out.put<std::uint64_t>(removals_.size());
  for (const RemovedParticle& r : removals_) {  // field by field: the struct has padding
    out.put(r.id), out.put(r.step), out.put(r.time), out.put(r.temperature_change), out.put(r.position);
    out.put(r.phase), out.put(r.stress), out.put<std::uint8_t>(r.orphan);
  }
  out.put(total_mass_), out.put(removed_mass_);
  out.put<std::uint64_t>(broken_bonds_), out.put<std::uint64_t>(orphans_);
  for (const auto* t : {&first_removal_, &first_matrix_failure_, &first_spring_damage_, &full_debond_, &separation_})
    out.put<std::uint8_t>(t->has_value()), out.put(t->value_or(0.0));
  for (const auto* s : {&full_debond_step_, &separation_step_})
    out.put<std::uint8_t>(s->has_value()), out.put(s->value_or(0));
  for (const auto& t : debond_temperatures_) out.put<std::uint8_t>(t.has_value()), out.put(t.value_or(0.0));
  out.put(spring_break_temperature_);
  out.put<std::uint64_t>(broken_at_last_separation_check_);
}

namespace {
template <class T>
std::optional<T> get_optional(ArchiveReader& in, std::string_view what) {
  const bool has = in.get<std::uint8_t>(what) != 0;
  const T value = in.get<T>(what);
  return has ? std::optional<T>(value) : std::nullopt;
}
}  // namespace

void DamageProcess::restore(ArchiveReader& in) {
  step_ = in.get<std::int64_t>("damage step"), time_ = in.get<double>("damage time");
  temperature_ = in.get<double>("damage temperature");
  const auto removals = in.get<std::uint64_t>("removal count");
  if (removals > model_.particles.size()) in.fail("removal count", "more removals than particles");
  removals_.resize(removals);
  for (RemovedParticle& r : removals_) {
    r.id = in.get<std::uint32_t>("removal"), r.step = in.get<std::int64_t>("removal");
    r.time = in.get<double>("removal"), r.temperature_change = in.get<double>("removal");
    r.position = in.get<Vec3>("removal"), r.phase = in.get<std::uint8_t>("removal");
    r.stress = in.get<double>("removal"), r.orphan = in.get<std::uint8_t>("removal") != 0;
  }
  total_mass_ = in.get<double>("damage mass"), removed_mass_ = in.get<double>("damage mass");
  broken_bonds_ = in.get<std::uint64_t>("broken bonds"), orphans_ = in.get<std::uint64_t>("orphans");
  for (auto* t : {&first_removal_, &first_matrix_failure_, &first_spring_damage_, &full_debond_, &separation_})
    *t = get_optional<double>(in, "first events");
  for (auto* s : {&full_debond_step_, &separation_step_}) *s = get_optional<std::int64_t>(in, "event steps");
  for (auto& t : debond_temperatures_) t = get_optional<double>(in, "debond temperatures");
  in.get_into(spring_break_temperature_, "spring break temperatures");
  broken_at_last_separation_check_ = in.get<std::uint64_t>("separation check");
}

}  // namespace cobeam

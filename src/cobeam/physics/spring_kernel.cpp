#include "cobeam/physics/spring_kernel.hpp"

#include "cobeam/core/parallel.hpp"
#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/bond_observation.hpp"

namespace cobeam {

BondPassTotals compute_spring_loads(const Particles& p, Bonds& b, InterfaceSprings& s, const BondKernelOptions& o) {
  const bool with_energy = o.with_energy;
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  s.step_dissipated.assign(s.size(), 0.0);
  s.step_released.assign(s.size(), 0.0);
  s.step_broke.assign(s.size(), 0);
  if (with_energy && b.energy.size() != b.size()) b.energy.assign(b.size(), 0.0);
  if (o.observe) size_observations(b);
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t q = 0; q < n; ++q) {
    const std::uint32_t k = s.bond[q];
    if (b.broken[k]) {
      b.force_on_i[k].setZero();
      b.moment_on_i[k].setZero();
      b.moment_on_j[k].setZero();
      if (with_energy) b.energy[k] = 0;
      if (o.observe) observe_stored_bond(p, b, k, observed_growth(p, b, k, o.previous_temperature), o.dt);
      continue;
    }
    const SpringGeometry g = spring_geometry(p, b, k);
    const SpringResult r = interface_spring_update(g, s.parameters[q], s.shear, s.state[q]);
    s.dissipated[q] += r.dissipated;
    s.step_dissipated[q] = r.dissipated;
    if (r.broken) {
      b.broken[k] = 1;
      s.step_broke[q] = 1;
      s.step_released[q] = r.energy;
      b.force_on_i[k].setZero();
      b.moment_on_i[k].setZero();
      b.moment_on_j[k].setZero();
      if (with_energy) b.energy[k] = 0;
      if (o.observe) observe_stored_bond(p, b, k, observed_growth(p, b, k, o.previous_temperature), o.dt);
      continue;
    }
    b.force_on_i[k] = r.force_on_i;
    b.moment_on_i[k] = r.moment_on_i;
    b.moment_on_j[k] = r.moment_on_j;
    if (with_energy) b.energy[k] = r.energy;
    if (o.observe) observe_stored_bond(p, b, k, observed_growth(p, b, k, o.previous_temperature), o.dt);
  }
  BondPassTotals t;
  for (std::size_t q = 0; q < s.size(); ++q) {
    t.dissipated += s.step_dissipated[q];
    t.released += s.step_released[q];
    t.newly_broken += s.step_broke[q];
  }
  return t;
}

SpringCounts count_springs(const Bonds& b, const InterfaceSprings& s) {
  SpringCounts c;
  c.total = s.size();
  for (std::size_t q = 0; q < s.size(); ++q) {
    if (b.broken[s.bond[q]])
      ++c.broken;
    else if (s.state[q].damage > 0)
      ++c.damaged;
  }
  return c;
}

}  // namespace cobeam

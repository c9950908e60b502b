#pragma once
// A bonded pair built through the same path as a real case (packing -> build_model), so the tests
// exercise the kernel the simulation uses, not a copy of the formulas.
#include "cobeam/model/model.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/physics/bond_kernel.hpp"

namespace cobeam::test {

inline Material test_material() {
  Material m;
  m.name = "test";
  m.density = 2200;
  m.youngs_modulus_micro = 220e9;
  m.radius_ratio = 0.722;
  m.poisson_ratio_micro = 0.3;
  m.cte = 2.25e-5;
  return m;
}

/// Two spheres of radius r touching along `axis` (unit), bonded. Particle 0 at the origin.
inline Model two_particle_model(double r = 1e-3, Vec3 axis = Vec3::UnitX(), Material mat = test_material()) {
  Packing p;
  p.box.lo = Vec3::Constant(-10 * r);
  p.box.hi = Vec3::Constant(10 * r);
  p.centre = {Vec3::Zero(), 2 * r * axis.normalized()};
  p.radius = {r, r};
  ModelBuildOptions o;
  o.gap_tolerance = 1e-9 * r;
  return build_model(p, {mat}, {0, 0}, o);
}

/// Evaluates the bonds and gathers; returns nothing, fills particle force/torque and bond buffers
/// (the virials too, per bond and per particle; the thermal work is that of a zero temperature
/// step).
inline void evaluate(Model& m, double temperature_change = 0, bool energy = false) {
  m.particles.temperature.set_uniform(temperature_change);
  compute_bond_loads(m.particles, m.bonds, {energy, true});
  gather_bond_loads(m.bonds, m.incidence, m.particles, true);
}

}  // namespace cobeam::test

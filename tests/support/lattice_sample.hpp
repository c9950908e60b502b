#pragma once
// Small bonded samples for property and verification tests, built through the production path.
#include <cstdint>
#include <random>

#include "cobeam/packing/bonding.hpp"
#include "support/two_particles.hpp"

namespace cobeam::test {

/// A jittered-FCC cube of side `side` with `sites` lattice sites per edge, bonded with a gap
/// tolerance of `gap_fraction` x the mean diameter.
inline Model jittered_cube(double side, int sites, double jitter = 0.05, std::uint64_t seed = 3,
                           double gap_fraction = 0.1, Material mat = test_material()) {
  Box box;
  box.hi = Vec3::Constant(side);
  Packing p = make_jittered_packing(box, sites, jitter, seed);
  ModelBuildOptions o;
  o.gap_tolerance = gap_fraction * 2.0 * p.mean_radius();
  return build_model(p, {mat}, std::vector<std::uint8_t>(p.size(), 0), o);
}

/// Velocities with components uniform in [-speed, speed] m/s, from a fixed seed.
inline void give_velocities(Particles& p, double speed, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-speed, speed);
  for (Vec3& v : p.velocity) v = Vec3(u(rng), u(rng), u(rng));
}

}  // namespace cobeam::test

// A bonded pair, first turned by a large rotation, then spun rigidly about a principal axis: with the correct
// orientation update (q <- exp(dt w) q, w in the world frame) both end frames turn with the chord, so the beam stays
// unbent. A body-frame update (q <- q exp(dt w)) turns the ends about R^T w instead and bends the beam by ~ the spin
// angle (0.5 rad here). Centripetal loading is ~1e-12 of the bond's scale, so the bound of 1e-6 rad on the bending
// rotation separates the two by five decades.
#include <gtest/gtest.h>

#include <cmath>

#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

TEST(RigidSpin, PairTurnedThenSpunStaysUnbent) {
  Model m = test::two_particle_model(1e-3, Vec3(0.2, 0.9, -0.4));
  const Quat turn(Eigen::AngleAxisd(2.0, Vec3(1, -2, 0.5).normalized()));
  for (std::size_t k = 0; k < 2; ++k) {
    m.particles.position[k] = turn * m.particles.position[k];
    m.particles.initial_position[k] = m.particles.position[k];
    m.particles.orientation[k] = turn;
  }
  // About a principal axis of the pair (perpendicular to the chord): a free rigid rotation, with no
  // precession, so its exact motion is known.
  const Vec3 chord0 = turn * Vec3(0.2, 0.9, -0.4).normalized();
  const Vec3 omega = 100.0 * chord0.cross(Vec3(0.3, 0.4, -0.87)).normalized();  // rad/s
  const Vec3 centre = 0.5 * (m.particles.position[0] + m.particles.position[1]);
  for (std::size_t k = 0; k < 2; ++k) {
    m.particles.angular_velocity[k] = omega;
    m.particles.velocity[k] = omega.cross(m.particles.position[k] - centre);
  }
  const double dt = 0.3 * estimate_critical_time_step(m).critical;
  const std::array<FaceSettings, 6> free_faces{};
  const FaceLayers no_layers{};
  Constraints none(free_faces, no_layers, 2);
  VerletIntegrator integrator(m, none, {DampingKind::none, 0}, PiecewiseLinear::constant(0.0), dt);
  integrator.initialise();
  const auto steps = static_cast<int>(0.5 / (omega.norm() * dt));
  double worst_bend = 0;
  for (int s = 0; s < steps; ++s) {
    integrator.step();
    const Particles& p = m.particles;
    const Bonds& b = m.bonds;
    const BeamGeometry g = beam_geometry(p, b, 0);
    const BeamStrain strain = beam_strain(g);
    worst_bend = std::max({worst_bend, strain.bend_i.norm(), strain.bend_j.norm(), std::abs(strain.twist)});
  }
  // The pair did turn by the expected angle about omega.
  const Vec3 chord = (m.particles.position[1] - m.particles.position[0]).normalized();
  const Vec3 expected = Quat(Eigen::AngleAxisd(omega.norm() * integrator.time(), omega.normalized())) * chord0;
  EXPECT_LT((chord - expected).norm(), 1e-6);
  EXPECT_LT(worst_bend, 1e-6) << "end frames did not follow the chord";
}

}  // namespace
}  // namespace cobeam

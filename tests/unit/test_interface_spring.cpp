// The DDZM interface spring law (physics/interface_spring.hpp) against its closed forms: the
// monotonic curve K0 u exp(-(u - u_c)/u_d), its peak K0 u_c at u_c, the work to failure
// 0.5 K0 u_c^2 + K0 u_d (u_c + u_d) (= 2.5 K0 u_c^2 for u_d = u_c), irreversibility, breakage at
// 15 u_c, and the tangential part as an exact derivative of its energy.
#include <gtest/gtest.h>

#include <cmath>

#include "cobeam/physics/interface_spring.hpp"

namespace cobeam {
namespace {

const double k0 = 2.0e7, uc = 1.0e-6;
const SpringParameters normal_only{k0, 0.0, uc, uc, 15 * uc};

// A pair along x at opening u (no shear): the carried axes are the chord direction.
SpringGeometry opened(double u, double free_length = 1e-3) {
  return {Vec3(free_length + u, 0, 0), Vec3::UnitX(), Vec3::UnitX(), free_length};
}

double tension(const SpringResult& r) { return r.force_on_i.x(); }  // pulls i towards j

TEST(InterfaceSpring, LinearUpToTheCriticalOpeningThenTheClosedFormCurve) {
  for (double u : {0.1 * uc, 0.5 * uc, uc, 1.5 * uc, 3 * uc, 8 * uc}) {
    SpringState st;
    const SpringResult r = interface_spring_update(opened(u), normal_only, InterfaceShear::none, st);
    const double expected = u <= uc ? k0 * u : k0 * u * std::exp(-(u - uc) / uc);
    EXPECT_NEAR(tension(r), expected, 1e-12 * k0 * uc) << "u/u_c = " << u / uc;
  }
}

TEST(InterfaceSpring, ContinuousAtTheCriticalOpeningWhereItPeaks) {
  SpringState below, above;
  const double eps = 1e-9 * uc;
  const double f_below = tension(interface_spring_update(opened(uc - eps), normal_only, InterfaceShear::none, below));
  const double f_above = tension(interface_spring_update(opened(uc + eps), normal_only, InterfaceShear::none, above));
  EXPECT_NEAR(f_below, k0 * uc, 1e-6 * k0 * uc);
  EXPECT_NEAR(f_above, k0 * uc, 1e-6 * k0 * uc);
  // Monotonic loading on a fine grid: the largest force is K0 u_c, reached at u_c.
  SpringState st;
  double peak = 0, at = 0;
  for (int s = 1; s <= 15000; ++s) {
    const double u = s * 1e-3 * uc;
    const double f = tension(interface_spring_update(opened(u), normal_only, InterfaceShear::none, st));
    if (f > peak) peak = f, at = u;
  }
  EXPECT_NEAR(peak, k0 * uc, 1e-9 * k0 * uc);
  EXPECT_NEAR(at, uc, 1e-3 * uc);
}

// The work under the monotonic curve up to the break (trapezoid rule, 1.5e5 intervals: error
// ~1e-9 relative) equals the closed form less the tail beyond 15 u_c, 16 e^-14 K0 u_c^2 = 1.3e-5
// of it; and, step by step, the work done equals the stored energy plus the dissipation the
// update reports (trapezoid rule in the damage, second order in the opening increment 1e-4 u_c).
TEST(InterfaceSpring, WorkToFailureIsTwoAndAHalfK0UcSquared) {
  EXPECT_DOUBLE_EQ(spring_fracture_work(normal_only), 2.5 * k0 * uc * uc);
  SpringState st;
  double work = 0, previous_force = 0, previous_u = 0, dissipated = 0, stored = 0;
  const int n = 150000;
  for (int s = 1; s <= n; ++s) {
    const double u = 15.0 * uc * s / n;
    const SpringResult r = interface_spring_update(opened(u), normal_only, InterfaceShear::none, st);
    work += 0.5 * (tension(r) + previous_force) * (u - previous_u);
    dissipated += r.dissipated;
    stored = r.energy;
    previous_force = tension(r);
    previous_u = u;
  }
  const double tail = 16.0 * std::exp(-14.0) * k0 * uc * uc;
  EXPECT_NEAR(work, 2.5 * k0 * uc * uc - tail, 1e-8 * k0 * uc * uc);
  EXPECT_NEAR(stored + dissipated, work, 1e-7 * work);
  EXPECT_NEAR(stored, 0.5 * k0 * 15 * uc * 15 * uc * std::exp(-14.0), 1e-12 * k0 * uc * uc);
}

// Openings come from |chord| - L_free with L_free = 1e-3 m and u ~ 1e-6 m, so they carry a
// relative round-off of about 1e-16 x 1e-3 / 1e-6 = 1e-13: damage is compared to 1e-12.
TEST(InterfaceSpring, DamageIsIrreversibleOnUnloadingAndReloading) {
  SpringState st;
  interface_spring_update(opened(3 * uc), normal_only, InterfaceShear::none, st);
  const double d3 = 1 - std::exp(-2.0);
  EXPECT_NEAR(st.damage, d3, 1e-12);
  EXPECT_NEAR(st.max_opening, 3 * uc, 1e-12 * uc);
  // Unloading to u_c and reloading to 2 u_c follow the damaged secant (1 - D) K0 u, no dissipation.
  for (double u : {2 * uc, uc, 0.2 * uc, uc, 2 * uc, 3 * uc}) {
    const SpringResult r = interface_spring_update(opened(u), normal_only, InterfaceShear::none, st);
    EXPECT_NEAR(tension(r), (1 - d3) * k0 * u, 1e-12 * k0 * uc) << u / uc;
    EXPECT_EQ(r.dissipated, 0.0);
    EXPECT_NEAR(st.damage, d3, 1e-12);
  }
  // Compression is undamaged.
  const SpringResult c = interface_spring_update(opened(-0.5 * uc), normal_only, InterfaceShear::none, st);
  EXPECT_NEAR(tension(c), -0.5 * k0 * uc, 1e-12 * k0 * uc);
  EXPECT_NEAR(c.energy, 0.5 * k0 * 0.25 * uc * uc, 1e-12 * k0 * uc * uc);
  // Opening past the old maximum damages further.
  interface_spring_update(opened(4 * uc), normal_only, InterfaceShear::none, st);
  EXPECT_NEAR(st.damage, 1 - std::exp(-3.0), 1e-12);
}

TEST(InterfaceSpring, BreaksJustPastFifteenCriticalOpenings) {
  SpringState a, b;
  EXPECT_FALSE(interface_spring_update(opened(14.999 * uc), normal_only, InterfaceShear::none, a).broken);
  EXPECT_TRUE(interface_spring_update(opened(15.001 * uc), normal_only, InterfaceShear::none, b).broken);
}

// With shear, forces and torques are minus the derivatives of the stored energy (central
// differences of translations and of small rotations of the carried axes, at fixed damage),
// and the pair conserves linear and angular momentum to round-off.
TEST(InterfaceSpring, ShearActionsAreTheEnergyGradientAndConserveMomentum) {
  const SpringParameters p{k0, 0.4 * k0, uc, uc, 15 * uc};
  const double length = 1e-3;
  const Vec3 chord = Vec3(length + 0.5 * uc, 0.7 * uc, -0.4 * uc);
  const Vec3 ai = Vec3(1.0, 2e-4, -1e-4).normalized();
  const Vec3 aj = Vec3(1.0, -1e-4, 3e-4).normalized();
  for (InterfaceShear mode : {InterfaceShear::degraded, InterfaceShear::mixed}) {
    SpringState st;
    st.max_opening = 2 * uc;  // fixed, larger than any opening below: no damage growth
    st.damage = spring_damage(p, 2 * uc);
    auto energy = [&](const Vec3& d, const Vec3& a, const Vec3& b) {
      SpringState copy = st;
      return interface_spring_update({d, a, b, length}, p, mode, copy).energy;
    };
    SpringState copy = st;
    const SpringResult r = interface_spring_update({chord, ai, aj, length}, p, mode, copy);
    const double h = 1e-10;
    for (int a = 0; a < 3; ++a) {
      const Vec3 e = Vec3::Unit(a);
      // Moving j by +h e changes d by +h e; the force on j is -force_on_i.
      const double dE = (energy(chord + h * e, ai, aj) - energy(chord - h * e, ai, aj)) / (2 * h);
      EXPECT_NEAR(-r.force_on_i[a], -dE, 1e-6 * k0 * uc) << "force component " << a;
      const double phi = 1e-8;
      const Quat plus = quat_from_rotation_vector(phi * e), minus = quat_from_rotation_vector(-phi * e);
      const double dEi = (energy(chord, plus * ai, aj) - energy(chord, minus * ai, aj)) / (2 * phi);
      const double dEj = (energy(chord, ai, plus * aj) - energy(chord, ai, minus * aj)) / (2 * phi);
      EXPECT_NEAR(r.moment_on_i[a], -dEi, 1e-6 * k0 * uc * length) << "moment on i " << a;
      EXPECT_NEAR(r.moment_on_j[a], -dEj, 1e-6 * k0 * uc * length) << "moment on j " << a;
    }
    const Vec3 angular = r.moment_on_i + r.moment_on_j + chord.cross(-r.force_on_i);
    EXPECT_LT(angular.norm(), 1e-12 * k0 * uc * length);
  }
}

TEST(InterfaceSpring, MixedModeIsDrivenByTheEffectiveOpening) {
  const SpringParameters p{k0, 0.4 * k0, uc, uc, 15 * uc};
  // A pure shear opening of 2 u_c (chord perpendicular offset) with no normal opening.
  const double length = 1e-3;
  const Vec3 chord(length, 2 * uc, 0);
  const double opening = chord.norm() - length;  // tiny, second order
  SpringState degraded, mixed;
  interface_spring_update({chord, Vec3::UnitX(), Vec3::UnitX(), length}, p, InterfaceShear::degraded, degraded);
  interface_spring_update({chord, Vec3::UnitX(), Vec3::UnitX(), length}, p, InterfaceShear::mixed, mixed);
  EXPECT_EQ(degraded.damage, 0.0);  // the normal opening stays below u_c
  EXPECT_NEAR(mixed.max_opening, std::sqrt(opening * opening + 4 * uc * uc), 1e-15);
  EXPECT_NEAR(mixed.damage, 1 - std::exp(-(mixed.max_opening - uc) / uc), 1e-12);
}

}  // namespace
}  // namespace cobeam

// Free thermal expansion against the analytic answer of docs/theory/thermal_expansion.md (the constrained
// cases are in test_constrained_bar.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cobeam/measure/face_measure.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"
#include "support/lattice_sample.hpp"

namespace cobeam {
namespace {


std::array<FaceSettings, 6> symmetric_corner() {
  std::array<FaceSettings, 6> faces;
  for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
  return faces;
}

// Homogeneous lattice with symmetric faces x=0, y=0, z=0: the homothety x -> (1 + alpha dT) x about
// the symmetric corner is an exact equilibrium, so the measured CTE is alpha_mu in x, y and z. What
// remains is the dynamic transient, which local damping removes during the hold.
TEST(ThermalExpansion, FreeExpansionOfRandomPackingGivesBondCte) {
  const double side = 0.1;
  Model m = test::jittered_cube(side, 20);
  ASSERT_GT(m.particles.size(), 1000u);
  const double alpha = m.materials[0].cte;
  const TimeStepEstimate est = estimate_critical_time_step(m);
  const double dt = 0.5 * est.critical;
  const FaceLayers layers = find_face_layers(m.particles, m.box, 2 * m.particles.mean_radius());
  Constraints constraints(symmetric_corner(), layers, m.particles.size());
  const double transit = side / std::sqrt(71e9 / 2200.0);
  const double ramp = 10 * transit, hold = 20 * transit;
  VerletIntegrator integrator(m, constraints, {DampingKind::local, 0.5},
                              PiecewiseLinear({0, ramp}, {0, 10.0}), dt);
  integrator.initialise();
  const auto steps = static_cast<std::int64_t>((ramp + hold) / dt);
  for (std::int64_t s = 0; s < steps; ++s) integrator.step();
  const FaceMeasures fm = measure_faces(m.particles, layers);
  const Vec3 cte = macro_cte(fm, integrator.temperature_change());
  std::printf("steps %lld dt %g crit %g char %g N %zu B %zu cte %.6g %.6g %.6g  KE %g EE %g\n",
              static_cast<long long>(steps), dt, est.critical, est.characteristic, m.particles.size(), m.bonds.size(),
              cte.x() / alpha, cte.y() / alpha, cte.z() / alpha, integrator.kinetic_energy(), integrator.elastic_energy());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(cte[a], alpha, 0.005 * alpha) << "axis " << a;
}

}  // namespace
}  // namespace cobeam

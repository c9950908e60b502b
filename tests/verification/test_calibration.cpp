// Calibration of micro parameters (docs/theory/calibration.md) on a small jittered packing (~250 particles).
#include <gtest/gtest.h>

#include "cobeam/calibrate/inverse.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "support/two_particles.hpp"

namespace cobeam {
namespace {

struct Fixture {
  Packing packing;
  ModelBuildOptions build;
  Material material = test::test_material();
  TensileOptions tensile;
  Fixture() {
    Box box;
    box.hi = Vec3::Constant(0.02);
    packing = make_jittered_packing(box, 8, 0.05, 9);
    build.gap_tolerance = 0.1 * 2 * packing.mean_radius();
    log::set_level(log::Level::warn);
  }
  MacroMeasurement measure(double youngs, double ratio) {
    Material m = material;
    m.youngs_modulus_micro = youngs;
    m.radius_ratio = ratio;
    return measure_macro(packing, m, build, tensile);
  }
};

// Scaling E_mu by 3 scales every stiffness by 3: the static answer has E x3 and nu unchanged
// exactly. The two relaxations stop at slightly different points (the automatic dt and the
// convergence check do not scale exactly), each within the residual criterion of equilibrium;
// measured, they differ by ~3e-8. 1e-6 leaves margin; any real non-linearity would be O(1).
TEST(Calibration, YoungsModulusIsLinearInMicroModulusAndPoissonIndependentOfIt) {
  Fixture f;
  const MacroMeasurement a = f.measure(100e9, 0.6);
  const MacroMeasurement b = f.measure(300e9, 0.6);
  ASSERT_TRUE(a.converged && b.converged);
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_NEAR(b.youngs_modulus[axis] / a.youngs_modulus[axis], 3.0, 3e-6) << "axis " << axis;
    EXPECT_NEAR(b.poisson_ratio[axis], a.poisson_ratio[axis], 1e-6) << "axis " << axis;
  }
}

// Bending and shear stiffness grow as r^4, axial as r^2, so a larger r_mu resists lateral
// contraction more: nu falls monotonically. Steps of 0.3 in r_mu change nu by > 0.05 here.
TEST(Calibration, PoissonRatioDecreasesWithRadiusRatio) {
  Fixture f;
  double previous = 1;
  for (double r : {0.2, 0.5, 0.8, 1.1}) {
    const double nu = f.measure(100e9, r).mean_poisson_ratio();
    EXPECT_LT(nu, previous - 0.02) << "r_mu " << r;
    previous = nu;
  }
}

// Round trip: calibrate to a target, then measure again, independently, with a tighter
// equilibrium residual (1e-7 instead of 1e-5): E within 1 % and nu within the search tolerance.
TEST(Calibration, RoundTripHitsTheTarget) {
  Fixture f;
  CalibrationOptions options;
  options.tensile = f.tensile;
  const CalibrationResult r = calibrate_material(f.packing, f.material, 50e9, 0.2, f.build, options);
  EXPECT_NEAR(r.check.mean_youngs_modulus(), 50e9, 0.01 * 50e9);
  EXPECT_NEAR(r.check.mean_poisson_ratio(), 0.2, options.poisson_tolerance);
  TensileOptions tight = f.tensile;
  tight.residual_tolerance = 1e-7;
  const MacroMeasurement again = measure_macro(f.packing, r.micro, f.build, tight);
  EXPECT_NEAR(again.mean_youngs_modulus(), 50e9, 0.01 * 50e9);
  EXPECT_NEAR(again.mean_poisson_ratio(), 0.2, options.poisson_tolerance);
  EXPECT_LE(r.poisson_min, 0.2);
  EXPECT_GE(r.poisson_max, 0.2);
}

TEST(Calibration, UnreachablePoissonRatioIsAClearError) {
  Fixture f;
  CalibrationOptions options;
  options.tensile = f.tensile;
  try {
    calibrate_material(f.packing, f.material, 50e9, 0.45, f.build, options);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("not reachable"), std::string::npos) << what;
    EXPECT_NE(what.find("the largest is"), std::string::npos) << what;
    EXPECT_NE(what.find("radius_ratio = 0.05"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cobeam

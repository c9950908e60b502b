// quat_from_rotation_vector's small-angle series against Eigen's AngleAxis (libm sin/cos) on both
// sides of the switch (half angle 1e-2, i.e. |theta| = 2e-2) and at zero. Both are accurate to a
// few ulp, so they must agree to 4 eps per component; the series' truncation (< 3e-27) is invisible.
#include <gtest/gtest.h>

#include <limits>

#include "cobeam/core/vec.hpp"

namespace cobeam {
namespace {

TEST(QuatFromRotationVector, SeriesMatchesAngleAxisOnBothSidesOfTheSwitch) {
  const double eps = std::numeric_limits<double>::epsilon();
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  for (double angle : {1e-12, 1e-7, 1e-4, 1e-2, 0.0199999, 0.0200001, 0.3, 2.0}) {
    const Quat q = quat_from_rotation_vector(angle * axis);
    const Quat ref(Eigen::AngleAxisd(angle, axis));
    EXPECT_LT((q.coeffs() - ref.coeffs()).lpNorm<Eigen::Infinity>(), 4 * eps) << "angle " << angle;
    EXPECT_NEAR(q.norm(), 1.0, 4 * eps) << "angle " << angle;
  }
  EXPECT_EQ(quat_from_rotation_vector(Vec3::Zero()).coeffs(), Quat::Identity().coeffs());
}

// turned(q, theta), the drift's update, against Eigen's product and normalisation (sqrt and
// division): for unit q its first-order renormalisation agrees to 2 eps per component (its own
// error is below 4e-17) and keeps |q| = 1 to 2 eps; a q that is not unit takes the exact branch.
// Also 10^6 tiny turns: |q| must not drift (a renormalisation that lost the first-order term would
// let it random-walk by ~1e-13 here).
TEST(Turned, MatchesTheNormalisedProductAndKeepsTheQuaternionUnit) {
  const double eps = std::numeric_limits<double>::epsilon();
  const Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized()));
  for (double angle : {1e-9, 1e-6, 1e-3, 0.5}) {
    const Vec3 theta = angle * Vec3(-0.2, 0.9, 0.4).normalized();
    const Quat ref = (quat_from_rotation_vector(theta) * q).normalized();
    const Quat r = turned(q, theta);
    EXPECT_LT((r.coeffs() - ref.coeffs()).lpNorm<Eigen::Infinity>(), 2 * eps) << "angle " << angle;
    EXPECT_NEAR(r.norm(), 1.0, 2 * eps) << "angle " << angle;
  }
  Quat scaled = q;
  scaled.coeffs() *= 1.1;
  EXPECT_NEAR(turned(scaled, Vec3(1e-4, 0, 0)).norm(), 1.0, 2 * eps);
  Quat walk = q;
  for (int k = 0; k < 1000000; ++k) walk = turned(walk, Vec3(3e-7, -1e-7, 2e-7));
  EXPECT_NEAR(walk.norm(), 1.0, 4 * eps);
}

}  // namespace
}  // namespace cobeam

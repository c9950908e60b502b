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

}  // namespace
}  // namespace cobeam

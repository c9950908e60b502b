#pragma once
// Small fixed-size linear algebra used everywhere: Eigen aliases, nothing more.
// Keep conversions and helpers here so kernels read like the equations in docs/theory.
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace cobeam {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // unit quaternion, maps body frame to world frame

/// Rotation quaternion exp(theta/2): a rotation by |theta| about theta/|theta| (theta in radians).
/// Unit quaternion of the rotation by |theta| about theta. A time step turns a particle by a tiny
/// angle, so below a half angle h of 1e-2 the Taylor series of cos h and sin(h)/h replace the libm
/// sincos (a few % of a step otherwise); their first omitted terms, h^10/10! and h^10/11!, are
/// below 3e-27, far under round-off. The series multiply by the reciprocals (folded at compile
/// time) rather than divide: eight divisions were most of the drift's cost.
inline Quat quat_from_rotation_vector(const Vec3& theta) {
  const double h2 = 0.25 * theta.squaredNorm();
  if (h2 < 1e-4) {
    const double c = 1 - h2 * 0.5 * (1 - h2 * (1.0 / 12) * (1 - h2 * (1.0 / 30) * (1 - h2 * (1.0 / 56))));
    const double s_over_h = 1 - h2 * (1.0 / 6) * (1 - h2 * (1.0 / 20) * (1 - h2 * (1.0 / 42) * (1 - h2 * (1.0 / 72))));
    const Vec3 v = (0.5 * s_over_h) * theta;
    return Quat(c, v.x(), v.y(), v.z());
  }
  const double angle = theta.norm();
  return Quat(Eigen::AngleAxisd(angle, theta / angle));
}

/// q turned by the rotation vector theta (world frame), renormalised so that round-off cannot
/// accumulate in |q| over many steps. The product of two unit quaternions has |r|^2 = 1 + e with e
/// a few ulp, and then 1/|r| = 1 - e/2 to within 3e^2/8 (below 4e-17 for |e| < 1e-8): a multiply
/// instead of the square root and division, which were most of the drift's time. Further from 1
/// (a q that was not unit), the exact 1/|r|.
inline Quat turned(const Quat& q, const Vec3& theta) {
  Quat r = quat_from_rotation_vector(theta) * q;
  const double e = r.coeffs().squaredNorm() - 1.0;
  r.coeffs() *= std::abs(e) < 1e-8 ? 1.0 - 0.5 * e : 1.0 / std::sqrt(1.0 + e);
  return r;
}

inline Mat3 sym(const Mat3& a) { return 0.5 * (a + a.transpose()); }

}  // namespace cobeam

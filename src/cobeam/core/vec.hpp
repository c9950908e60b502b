#pragma once
// Small fixed-size linear algebra used everywhere: Eigen aliases, nothing more.
// Keep conversions and helpers here so kernels read like the equations in docs/theory.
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
/// below 3e-27, far under round-off.
inline Quat quat_from_rotation_vector(const Vec3& theta) {
  const double h2 = 0.25 * theta.squaredNorm();
  if (h2 < 1e-4) {
    const double c = 1 - h2 / 2 * (1 - h2 / 12 * (1 - h2 / 30 * (1 - h2 / 56)));
    const double s_over_h = 1 - h2 / 6 * (1 - h2 / 20 * (1 - h2 / 42 * (1 - h2 / 72)));
    const Vec3 v = (0.5 * s_over_h) * theta;
    return Quat(c, v.x(), v.y(), v.z());
  }
  const double angle = theta.norm();
  return Quat(Eigen::AngleAxisd(angle, theta / angle));
}

inline Mat3 sym(const Mat3& a) { return 0.5 * (a + a.transpose()); }

}  // namespace cobeam

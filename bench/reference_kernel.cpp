#include "reference_kernel.hpp"

#include <cmath>

#include "cobeam/physics/beam_bond.hpp"  // reference_tangent: the bond layout's rule, not the law

namespace cobeam::bench {
namespace {

// atan2 by its series where |s/c| < 1e-2 (relative error < 1.2e-17), as the beam law does it.
double small_angle_atan2(double s, double c) {
  if (c > 0 && std::abs(s) < 1e-2 * c) {
    const double x = s / c, x2 = x * x;
    return x * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0))));
  }
  return std::atan2(s, c);
}

// Rotation vector of the smallest rotation taking unit n onto unit e.
Vec3 bend_vector(const Vec3& n, const Vec3& e) {
  const Vec3 c = n.cross(e);
  const double s = c.norm();
  if (s < 1e-14) return Vec3::Zero();
  return (small_angle_atan2(s, n.dot(e)) / s) * c;
}

// v turned by the smallest rotation taking unit a onto unit b (Rodrigues, w = a x b, c = a.b).
Vec3 swing(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 w = a.cross(b);
  const double c = a.dot(b);
  return c * v + w.cross(v) + (w.dot(v) / (1.0 + c)) * w;
}

}  // namespace

void reference_bond_loads(const Particles& p, Bonds& b, double temperature_change) {
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.law[k] != beam_law) continue;
    if (b.broken[k]) {
      b.force_on_i[k].setZero();
      b.moment_on_i[k].setZero();
      b.moment_on_j[k].setZero();
      continue;
    }
    const std::uint32_t i = b.i[k], j = b.j[k];
    // Current chord and the bond axes and tangents carried by each end's rotation.
    const Vec3 chord = p.position[j] - p.position[i];
    const Vec3 tangent0 = reference_tangent(b.axis[k]);
    const Vec3 axis_i = p.orientation[i] * b.axis[k];
    const Vec3 tangent_i = p.orientation[i] * tangent0;
    const Vec3 axis_j = p.orientation[j] * b.axis[k];
    const Vec3 tangent_j = p.orientation[j] * tangent0;
    const double free_length = b.rest_length[k] * (1.0 + b.cte[k] * temperature_change);

    // Strain: elongation, bend of each end against the chord, twist about the chord.
    const double length = chord.norm();
    const Vec3 n = chord / length;
    const double elongation = length - free_length;
    const Vec3 bend_i = bend_vector(n, axis_i);
    const Vec3 bend_j = bend_vector(n, axis_j);
    const Vec3 ti = swing(axis_i, n, tangent_i);
    const Vec3 tj = swing(axis_j, n, tangent_j);
    const double twist = small_angle_atan2(tj.cross(ti).dot(n), tj.dot(ti));

    // Loads on the particles: end moments, torsion, shear from moment equilibrium, axial force.
    const double bending = b.bending_stiffness[k];
    const Vec3 torsion = (b.torsion_stiffness[k] * twist) * n;
    b.moment_on_i[k] = -bending * (2.0 * bend_i + bend_j) - torsion;
    b.moment_on_j[k] = -bending * (bend_i + 2.0 * bend_j) + torsion;
    const Vec3 shear = (3.0 * bending / length) * n.cross(bend_i + bend_j);
    b.force_on_i[k] = (b.axial_stiffness[k] * elongation) * n + shear;
  }
}

void reference_gather(const Bonds& b, const Incidence& incidence, Particles& p) {
  for (std::size_t q = 0; q < p.size(); ++q) {
    Vec3 f = Vec3::Zero();
    Vec3 m = Vec3::Zero();
    incidence.for_each(q, [&](std::uint32_t k, bool is_i_end) {
      if (is_i_end) {
        f += b.force_on_i[k];
        m += b.moment_on_i[k];
      } else {
        f -= b.force_on_i[k];
        m += b.moment_on_j[k];
      }
    });
    p.force[q] = f;
    p.torque[q] = m;
  }
}

}  // namespace cobeam::bench

#pragma once
// The cohesive Euler-Bernoulli beam law (paper eqs. 1-6, docs/theory/beam_bond.md) in corotational form:
// a pure function from the current end frames and chord to the actions on both particles. It does not
// allocate, log or look at particles, so the unit tests call exactly what the kernel calls.
//
// Conventions: d = x_j - x_i, n = d/|d|; actions are ON the particle (the paper's matrix gives the
// nodal force the bond end needs, i.e. minus this). Tension positive.
#include <cmath>

#include "cobeam/core/vec.hpp"

// The kernel calls these per bond; GCC otherwise keeps beam_strain out of line, which costs the
// bond loop about a third of its speed (bench/kernels: reference loop vs production kernel).
#define COBEAM_INLINE [[gnu::always_inline]] inline

namespace cobeam {

struct BeamStiffness {
  double axial;    // k_n = E A / L0, N/m
  double bending;  // 2 E I / L0, N m
  double torsion;  // S_n = 2 G I / L0, N m
};

/// Current state of one bond, all in the world frame.
struct BeamGeometry {
  Vec3 chord;      // d = x_j - x_i, m
  Vec3 axis_i;     // e_n^i: the bond axis carried by particle i's rotation
  Vec3 tangent_i;  // e_t^i
  Vec3 axis_j;
  Vec3 tangent_j;
  double free_length;  // L_free = L0 (1 + alpha dT), m
};

/// Deformation measures of the corotational beam.
struct BeamStrain {
  double elongation;  // delta = L - L_free, m
  Vec3 bend_i;        // theta_i: rotation of end i relative to the chord (perpendicular to n), rad
  Vec3 bend_j;
  double twist;       // phi = theta_n^i - theta_n^j, rad
};

struct BeamLoad {
  Vec3 force_on_i;  // N; force on j is -force_on_i
  Vec3 moment_on_i;  // N m
  Vec3 moment_on_j;
};

namespace beam_detail {

/// atan2(s, c) for the small angles a bonded lattice lives at, without the libm call (a quarter
/// of the kernel's time otherwise): for c > 0 and |s/c| < 1e-2 the series
/// x - x^3/3 + x^5/5 - x^7/7 has relative error below x^8/9 < 1.2e-17, i.e. round-off.
COBEAM_INLINE double angle_atan2(double s, double c) {
  if (c > 0 && std::abs(s) < 1e-2 * c) {
    const double x = s / c, x2 = x * x;
    return x * (1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0))));
  }
  return std::atan2(s, c);
}

/// Rotation vector of the minimal rotation taking unit n onto unit e (zero when they coincide).
COBEAM_INLINE Vec3 bend_vector(const Vec3& n, const Vec3& e) {
  const Vec3 c = n.cross(e);
  const double s = c.norm();
  if (s < 1e-14) return Vec3::Zero();
  return (angle_atan2(s, n.dot(e)) / s) * c;
}

/// Applies the minimal rotation taking unit a onto unit b to v (Rodrigues with w = a x b, c = a.b).
COBEAM_INLINE Vec3 swing(const Vec3& a, const Vec3& b, const Vec3& v) {
  const Vec3 w = a.cross(b);
  const double c = a.dot(b);
  return c * v + w.cross(v) + (w.dot(v) / (1.0 + c)) * w;
}

}  // namespace beam_detail

/// The reference tangent t0 a bond's two ends carry: n0 x e_k, normalised, with e_k the coordinate
/// axis along which |n0| is smallest (the first such axis on a tie). The twist compares the two
/// ends' tangents by a ratio, so the vector loop of the kernel uses the same product unnormalised.
inline Vec3 reference_tangent(const Vec3& n0) {
  const Vec3 a = n0.cwiseAbs();
  const Vec3 e = a.x() <= a.y() && a.x() <= a.z() ? Vec3::UnitX() : a.y() <= a.z() ? Vec3::UnitY() : Vec3::UnitZ();
  return n0.cross(e).normalized();
}

COBEAM_INLINE BeamStrain beam_strain(const BeamGeometry& g) {
  const double length = g.chord.norm();
  const Vec3 n = g.chord / length;
  BeamStrain s;
  s.elongation = length - g.free_length;
  s.bend_i = beam_detail::bend_vector(n, g.axis_i);
  s.bend_j = beam_detail::bend_vector(n, g.axis_j);
  // Twist: bring each end's tangent onto the plane normal to the chord, then compare them about n.
  const Vec3 ti = beam_detail::swing(g.axis_i, n, g.tangent_i);
  const Vec3 tj = beam_detail::swing(g.axis_j, n, g.tangent_j);
  s.twist = beam_detail::angle_atan2(tj.cross(ti).dot(n), tj.dot(ti));
  return s;
}

/// Actions of the beam on its two particles (docs/theory/beam_bond.md). The shear force follows from moment
/// equilibrium with the current length, so F_i + F_j = 0 and M_i + M_j + d x F_j = 0 hold exactly.
COBEAM_INLINE BeamLoad beam_load(const BeamGeometry& g, const BeamStiffness& k, const BeamStrain& s) {
  const double length = g.chord.norm();
  const Vec3 n = g.chord / length;
  const Vec3 torsion = (k.torsion * s.twist) * n;
  BeamLoad out;
  out.moment_on_i = -k.bending * (2.0 * s.bend_i + s.bend_j) - torsion;
  out.moment_on_j = -k.bending * (s.bend_i + 2.0 * s.bend_j) + torsion;
  // 6EI/L0 = 3 * bending; F_sh = (6EI/(L0 L)) n x (theta_i + theta_j).
  const Vec3 shear = (3.0 * k.bending / length) * n.cross(s.bend_i + s.bend_j);
  out.force_on_i = (k.axial * s.elongation) * n + shear;
  return out;
}

inline BeamLoad beam_load(const BeamGeometry& g, const BeamStiffness& k) {
  return beam_load(g, k, beam_strain(g));
}

/// Elastic energy whose derivatives are the moments above: 0.5 k_n delta^2
/// + (2EI/L0)(|theta_i|^2 + theta_i.theta_j + |theta_j|^2) + 0.5 S_n phi^2.
COBEAM_INLINE double beam_energy(const BeamStiffness& k, const BeamStrain& s) {
  return 0.5 * k.axial * s.elongation * s.elongation +
         k.bending * (s.bend_i.squaredNorm() + s.bend_i.dot(s.bend_j) + s.bend_j.squaredNorm()) +
         0.5 * k.torsion * s.twist * s.twist;
}

/// Beam stiffnesses from the micro parameters (paper eqs. 1-6): a = r_mu (R_i + R_j)/2,
/// A = pi a^2, I = pi a^4 / 4, J = 2 I.
inline BeamStiffness beam_stiffness(double youngs_modulus, double shear_modulus, double section_radius,
                                    double rest_length) {
  const double pi = 3.14159265358979323846;
  const double area = pi * section_radius * section_radius;
  const double second_moment = 0.25 * pi * std::pow(section_radius, 4);
  return {youngs_modulus * area / rest_length, 2.0 * youngs_modulus * second_moment / rest_length,
          2.0 * shear_modulus * second_moment / rest_length};
}

}  // namespace cobeam

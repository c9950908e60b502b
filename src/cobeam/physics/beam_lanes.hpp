#pragma once
// The beam law of beam_bond.hpp written on plain doubles, for the bond kernel's vector loop: one call
// is one bond in one SIMD lane. Same formulas, three rewrites that keep a lane free of branches and
// library calls:
//  - bend vector: (atan2(s, c) / s) (n x e) with the small-angle series divided through by s, so
//    only s^2 = |n x e|^2 is needed (no square root, no s = 0 case):
//    factor = (1/c)(1 - x^2 (1/3 - x^2 (1/5 - x^2/7))), x^2 = s^2/c^2;
//  - twist: the same series on x = s/c;
//  - quaternion rotation as in Eigen: v' = v + w t + q_v x t with t = 2 q_v x v.
// Both series need c > 0 and |s| < 1e-2 c (relative error below 1.2e-17 there, see angle_atan2).
// A lane outside that range sets `exact` and the caller redoes that bond with beam_strain/beam_load.
#include "cobeam/physics/beam_bond.hpp"

namespace cobeam::lanes {

struct V3 {
  double x, y, z;
};

COBEAM_INLINE V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
COBEAM_INLINE V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
COBEAM_INLINE V3 operator*(double s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
COBEAM_INLINE double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
COBEAM_INLINE V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

/// q v q^-1 for a unit quaternion with vector part qv and scalar part w.
COBEAM_INLINE V3 rotate(V3 qv, double w, V3 v) {
  const V3 t = 2.0 * cross(qv, v);
  return v + w * t + cross(qv, t);
}

/// Series part of atan(x)/x: 1 - x^2/3 + x^4/5 - x^6/7.
COBEAM_INLINE double atan_over_x(double x2) { return 1.0 - x2 * (1.0 / 3.0 - x2 * (1.0 / 5.0 - x2 * (1.0 / 7.0))); }

struct LaneIn {
  V3 chord;                        // x_j - x_i
  V3 qv_i, qv_j;                   // vector parts of the orientations
  double qw_i, qw_j;               // scalar parts
  V3 axis;                         // n0, the bond axis in both body frames (Bonds::axis)
  double free_length;
  double axial, bending, torsion;  // BeamStiffness
};

struct LaneOut {
  V3 force_on_i, moment_on_i, moment_on_j;
  double energy;
  double exact;  // nonzero: outside the series' range, redo with beam_strain / beam_load
};

/// reference_tangent without the normalisation (the twist is a ratio; beam_bond.hpp).
COBEAM_INLINE V3 reference_tangent(V3 n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  const bool use_x = (ax <= ay) & (ax <= az), use_y = ay <= az;
  return {use_x ? 0.0 : use_y ? -n.z : n.y, use_x ? n.z : use_y ? 0.0 : -n.x, use_x ? -n.y : use_y ? n.x : 0.0};
}

COBEAM_INLINE LaneOut beam_lane(const LaneIn& in) {
  const V3 t0 = reference_tangent(in.axis);
  const V3 ai = rotate(in.qv_i, in.qw_i, in.axis);
  const V3 ti = rotate(in.qv_i, in.qw_i, t0);
  const V3 aj = rotate(in.qv_j, in.qw_j, in.axis);
  const V3 tj = rotate(in.qv_j, in.qw_j, t0);

  const double length = std::sqrt(dot(in.chord, in.chord));
  const double inv_length = 1.0 / length;
  const V3 n = inv_length * in.chord;
  const double elongation = length - in.free_length;

  // bend_i = rotation vector taking n onto a_i
  const V3 ci = cross(n, ai);
  const double cos_i = dot(n, ai), sin2_i = dot(ci, ci);
  const double inv_cos_i = 1.0 / cos_i;
  const V3 bend_i = (inv_cos_i * atan_over_x(sin2_i * inv_cos_i * inv_cos_i)) * ci;
  const V3 cj = cross(n, aj);
  const double cos_j = dot(n, aj), sin2_j = dot(cj, cj);
  const double inv_cos_j = 1.0 / cos_j;
  const V3 bend_j = (inv_cos_j * atan_over_x(sin2_j * inv_cos_j * inv_cos_j)) * cj;

  // twist: swing each tangent onto the plane normal to n, compare them about n
  const V3 wi = cross(ai, n);
  const V3 ti_n = cos_i * ti + cross(wi, ti) + (dot(wi, ti) / (1.0 + cos_i)) * wi;
  const V3 wj = cross(aj, n);
  const V3 tj_n = cos_j * tj + cross(wj, tj) + (dot(wj, tj) / (1.0 + cos_j)) * wj;
  const double sin_t = dot(cross(tj_n, ti_n), n), cos_t = dot(tj_n, ti_n);
  const double x_t = sin_t / cos_t;
  const double twist = x_t * atan_over_x(x_t * x_t);

  LaneOut out;
  const V3 torsion = (in.torsion * twist) * n;
  out.moment_on_i = (-in.bending) * (2.0 * bend_i + bend_j) - torsion;
  out.moment_on_j = (-in.bending) * (bend_i + 2.0 * bend_j) + torsion;
  const V3 shear = (3.0 * in.bending * inv_length) * cross(n, bend_i + bend_j);
  out.force_on_i = (in.axial * elongation) * n + shear;
  out.energy = 0.5 * in.axial * elongation * elongation +
               in.bending * (dot(bend_i, bend_i) + dot(bend_i, bend_j) + dot(bend_j, bend_j)) +
               0.5 * in.torsion * twist * twist;
  // A count of the range tests failed, as selects the vectoriser turns into blends (a bool would
  // need a branch or a bit-precision conversion).
  out.exact = (cos_i > 0.0 ? 0.0 : 1.0) + (sin2_i < 1e-4 * cos_i * cos_i ? 0.0 : 1.0) + (cos_j > 0.0 ? 0.0 : 1.0) +
              (sin2_j < 1e-4 * cos_j * cos_j ? 0.0 : 1.0) + (cos_t > 0.0 ? 0.0 : 1.0) +
              (std::abs(sin_t) < 1e-2 * cos_t ? 0.0 : 1.0);
  return out;
}

}  // namespace cobeam::lanes

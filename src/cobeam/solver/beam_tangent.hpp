#pragma once
// The linearised beam law: the 12x12 stiffness of one bond for small increments of the end
// translations u and rotations theta (world frame; a rotation increment acts as q <- exp(theta) q,
// as in the integrator), about a state with chord direction n and length L. It is the Hessian of
// the beam energy of physics/beam_bond.hpp with the strains linearised:
//   delta   = n.(u_j - u_i)
//   b_i     = P theta_i - n x (u_j - u_i) / L,   b_j = P theta_j - n x (u_j - u_i) / L,   P = I - n n^T
//   phi     = n.(theta_i - theta_j)
//   E       = k_n delta^2 / 2 + k_b (b_i.b_i + b_i.b_j + b_j.b_j) + S_n phi^2 / 2,   k_b = 2EI/L0
// so it is symmetric positive semi-definite, and its null space holds the six rigid motions of the
// bond at this state. With X = [n x] (X v = n x v) and the rotations scaled by l (unknowns u and
// l theta, loads F and M / l; s = 1 / l) the blocks are
//   K_ii = [ k_n nn^T + 6 k_b P / L^2     -3 k_b s X / L              ]
//          [ 3 k_b s X / L                (2 k_b P + S_n nn^T) s^2    ]
//   K_ij = [ -k_n nn^T - 6 k_b P / L^2    -3 k_b s X / L              ]
//          [ -3 k_b s X / L               (k_b P - S_n nn^T) s^2      ]
//   K_jj = [ k_n nn^T + 6 k_b P / L^2     3 k_b s X / L               ]
//          [ -3 k_b s X / L               (2 k_b P + S_n nn^T) s^2    ],   K_ji = K_ij^T.
// It leaves out the geometric stiffness of the bond forces already present (relative size ~ the
// strain, 1e-4): the static solver corrects for it by Newton iterations on the true residual.
#include <Eigen/Core>

#include "cobeam/core/vec.hpp"
#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/solver/vector_ops.hpp"

namespace cobeam {

inline Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

/// The blocks of one bond's tangent (unknown order u, l theta per end).
struct BeamTangent {
  Mat6 ii, ij, jj;
};

/// `rotation_scale` = l; l = 1 gives the plain K. Scaling gives both halves of the unknowns the
/// units of a length and comparable sizes.
inline BeamTangent beam_tangent(const Vec3& n, double length, const BeamStiffness& k, double rotation_scale = 1.0) {
  const double s = 1.0 / rotation_scale;
  const Mat3 nn = n * n.transpose();
  const Mat3 p = Mat3::Identity() - nn;
  const Mat3 coupling = (3.0 * k.bending * s / length) * cross_matrix(n);
  const Mat3 translation = k.axial * nn + (6.0 * k.bending / (length * length)) * p;
  const Mat3 rotation = (2.0 * k.bending * s * s) * p + (k.torsion * s * s) * nn;
  const Mat3 carry_over = (k.bending * s * s) * p - (k.torsion * s * s) * nn;
  BeamTangent t;
  t.ii << translation, -coupling, coupling, rotation;
  t.ij << -translation, -coupling, -coupling, carry_over;
  t.jj << translation, coupling, -coupling, rotation;
  return t;
}

}  // namespace cobeam

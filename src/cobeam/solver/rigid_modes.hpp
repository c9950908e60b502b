#pragma once
// The rigid motions of the lattice that the constraints leave free (all six for a free body, none
// when three symmetric faces meet at a corner). They are the null space of the restricted
// stiffness, so the static solver keeps its iterates orthogonal to them and then fixes them by a
// stated gauge: the increment's mean translation and mean rotation, over the bonded particles, are
// zero. Both operations are serial-order reductions, identical for any thread count.
#include <cstdint>
#include <vector>

#include "cobeam/model/particles.hpp"
#include "cobeam/solver/lattice_stiffness.hpp"

namespace cobeam {

class RigidModes {
 public:
  /// `bonded[k]` = 1 if particle k has an intact bond (others neither move nor block a motion).
  /// The motions are those about the particles' positions now (kept: later moves do not change them).
  RigidModes(const Particles& particles, const FreeMask& free, const std::vector<std::uint8_t>& bonded,
             double rotation_scale);

  int count() const { return static_cast<int>(modes_.cols()); }
  const Vec3& centre() const { return centre_; }
  /// Coefficients (translation, rotation about the centre) of each free mode, 6 x count().
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& modes() const { return modes_; }
  /// The six rigid motions of one particle: rows (u, l theta), columns (translation, rotation).
  Mat6 particle_block(const Vec3& position) const;

  /// Euclidean projection of a (free-masked) vector onto the complement of the free modes.
  void project(Vector& v) const;
  /// Subtracts the free rigid motion that makes the mean translation and mean rotation zero.
  void remove_mean_motion(Vector& v) const;

 private:
  void subtract(const Vec6& coefficients, Vector& v) const;

  std::vector<Vec3> position_;
  const FreeMask& free_;
  const std::vector<std::uint8_t>& bonded_;
  double scale_;
  Vec3 centre_ = Vec3::Zero();
  Eigen::Matrix<double, 6, Eigen::Dynamic> modes_;
  Mat6 projector_ = Mat6::Zero();  // Z (Z^T G Z)^-1 Z^T
  Mat6 gauge_ = Mat6::Zero();      // Z (Z^T Gamma Z)^-1 Z^T
};

}  // namespace cobeam

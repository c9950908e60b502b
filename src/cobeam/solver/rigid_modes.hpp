#pragma once
// The rigid motions of the lattice that the constraints leave free. They are the null space of the
// restricted stiffness, so the static solver keeps its iterates orthogonal to them and fixes them
// by a stated gauge: the increment's mean translation and mean rotation are zero. This is done per
// body, a body being a connected component of the bond graph: a free sample has the six motions of
// its one body, a sample with three symmetric faces none, a periodic cell its translations (and a
// cell periodic along one axis only the rotation about it), and a cluster of particles bonded to each
// other but to nothing else (a packing defect) has its own. All sums are fixed-order reductions,
// identical for any thread count.
#include <cstdint>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/solver/lattice_tangent.hpp"

namespace cobeam {

class RigidModes {
 public:
  /// The motions about the particles' positions now (kept: later moves do not change them).
  /// Particles without an intact bond belong to no body.
  RigidModes(const Model& model, const FreeMask& free, double rotation_scale);

  int count() const { return count_; }                   // over all bodies
  std::size_t bodies() const { return bodies_; }         // connected components
  std::size_t largest_body() const { return largest_; }  // its particle count
  const Vec3& centre() const { return centre_; }         // of all bonded particles
  /// The free motions of the whole lattice moving as one (6 x m coefficients: translation,
  /// rotation about centre()): what the multigrid's coarsest level must regularise.
  const Eigen::Matrix<double, 6, Eigen::Dynamic>& modes() const { return lattice_modes_; }
  /// The six rigid motions of a particle at `position` about `centre`: rows (u, l theta),
  /// columns (translation, rotation).
  Mat6 particle_block(const Vec3& position, const Vec3& centre) const;
  Mat6 particle_block(const Vec3& position) const { return particle_block(position, centre_); }

  /// Euclidean projection of a (free-masked) vector onto the complement of every body's free modes.
  void project(Vector& v) const;
  /// Subtracts from each body the free rigid motion that makes its mean translation and mean
  /// rotation zero.
  void remove_mean_motion(Vector& v) const;

 private:
  struct Body {
    std::vector<std::uint32_t> particles;
    Vec3 centre = Vec3::Zero();
    Mat6 projector = Mat6::Zero();  // Z (Z^T G Z)^-1 Z^T: coefficients of the Euclidean projection
    Mat6 gauge = Mat6::Zero();      // Z (Z^T Gamma Z)^-1 Z^T: coefficients of the mean motion
  };
  struct Modes {
    Eigen::Matrix<double, 6, Eigen::Dynamic> z;
    Mat6 projector = Mat6::Zero(), gauge = Mat6::Zero();
  };
  Modes free_modes(const std::vector<std::uint32_t>& particles, const Vec3& centre) const;
  void subtract(const Body& body, const Vec6& coefficients, Vector& v) const;

  std::vector<Vec3> position_;
  const FreeMask& free_;
  double scale_;
  PeriodicAxes periodic_;
  Vec3 cell_;
  Vec3 centre_ = Vec3::Zero();
  int count_ = 0;
  std::size_t bodies_ = 0, largest_ = 0;
  Eigen::Matrix<double, 6, Eigen::Dynamic> lattice_modes_;
  std::vector<Body> singular_;  // the bodies with at least one free mode
};

}  // namespace cobeam

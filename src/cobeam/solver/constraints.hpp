#pragma once
// Boundary conditions on the six faces of a box sample. A face acts on its layer of particles
// (centres within the layer thickness of the face plane): symmetric (normal translation blocked,
// optionally the two in-plane rotations too, as mirror symmetry requires), fixed (all six DOFs),
// prescribed normal displacement u(t), or free. Reactions are the support forces on the sample.
#include <array>
#include <cstdint>
#include <vector>

#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/geometry/face_layers.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/solver/face_condition.hpp"

namespace cobeam {

// The built-in face conditions as plain data, a shorthand for code that builds constraints itself
// (tests, the tensile test): make_face_condition turns it into the condition. A case file chooses
// from solver/face_conditions.hpp's table instead.
enum class FaceKind { free, symmetric, fixed, prescribed_displacement };

struct FaceSettings {
  FaceKind kind = FaceKind::free;
  bool block_in_plane_rotations = true;                           // symmetric faces only
  PiecewiseLinear displacement = PiecewiseLinear::constant(0.0);  // prescribed only: u(t) along +axis, m
};

FaceConditionPtr make_face_condition(const FaceSettings& face);

class Constraints {
 public:
  /// One condition per face, in face_names order. Throws UserError when two constrained faces of
  /// one axis share a particle (sample too thin for the layer thickness).
  Constraints(const std::array<FaceConditionPtr, 6>& faces, const FaceLayers& layers, std::size_t n_particles);
  Constraints(const std::array<FaceSettings, 6>& faces, const FaceLayers& layers, std::size_t n_particles);

  bool any() const;
  const FaceCondition& face(int f) const { return *faces_[static_cast<std::size_t>(f)]; }

  /// Sets constrained velocity components: zero where blocked, u'(t) where prescribed.
  void enforce_velocities(Particles& particles, double time) const;
  /// Sets prescribed positions to x0 + u(t) exactly (no accumulated drift).
  void enforce_positions(Particles& particles, double time) const;
  /// Support force on the sample from each face: minus the sum of the blocked components of the
  /// particles' current loads (call with the bond loads, before damping). Zero for free faces.
  void record_reactions(const Particles& particles);
  /// Zeroes the force and torque components the constraints block on particle k (called per
  /// particle from the integrator's damping-and-kick pass; a free particle costs two byte loads).
  void zero_blocked(std::size_t k, Vec3& force, Vec3& torque) const {
    const std::uint8_t t = translation_mask_[k], r = rotation_mask_[k];
    if ((t | r) == 0) return;
    for (int a = 0; a < 3; ++a) {
      if (t & (1u << a)) force[a] = 0;
      if (r & (1u << a)) torque[a] = 0;
    }
  }
  const std::array<Vec3, 6>& reactions() const { return reactions_; }
  /// Bit a set: translation (rotation) of particle k along (about) axis a is blocked or prescribed.
  std::uint8_t translation_mask(std::size_t k) const { return translation_mask_[k]; }
  std::uint8_t rotation_mask(std::size_t k) const { return rotation_mask_[k]; }

 private:
  std::array<FaceConditionPtr, 6> faces_;
  std::array<std::vector<std::uint32_t>, 6> members_;
  std::vector<std::uint32_t> constrained_;                      // every particle with at least one blocked DOF
  std::vector<std::uint8_t> translation_mask_, rotation_mask_;  // bit a = axis a blocked/prescribed
  std::array<Vec3, 6> reactions_;                               // zero until the first record_reactions
};

}  // namespace cobeam

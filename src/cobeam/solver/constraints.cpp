#include "cobeam/solver/constraints.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {
namespace {

std::array<FaceConditionPtr, 6> conditions_of(const std::array<FaceSettings, 6>& faces) {
  std::array<FaceConditionPtr, 6> c;
  for (std::size_t f = 0; f < 6; ++f) c[f] = make_face_condition(faces[f]);
  return c;
}

}  // namespace

FaceConditionPtr make_face_condition(const FaceSettings& s) {
  switch (s.kind) {
    case FaceKind::free:
      return free_face();
    case FaceKind::symmetric:
      return symmetric_face(s.block_in_plane_rotations);
    case FaceKind::fixed:
      return fixed_face();
    case FaceKind::prescribed_displacement:
      return displacement_face(s.displacement);
  }
  throw InternalError("unknown face kind");
}

Constraints::Constraints(const std::array<FaceSettings, 6>& faces, const FaceLayers& layers, std::size_t n)
    : Constraints(conditions_of(faces), layers, n) {}

Constraints::Constraints(const std::array<FaceConditionPtr, 6>& faces, const FaceLayers& layers, std::size_t n)
    : faces_(faces), members_(layers.members), translation_mask_(n, 0), rotation_mask_(n, 0) {
  reactions_.fill(Vec3::Zero());  // Eigen leaves a default-constructed Vec3 uninitialised
  for (int axis = 0; axis < 3; ++axis) {
    const auto lo = static_cast<std::size_t>(2 * axis), hi = lo + 1;
    if (!faces_[lo]->constrains(axis) || !faces_[hi]->constrains(axis)) continue;
    std::vector<std::uint32_t> shared;
    std::set_intersection(members_[lo].begin(), members_[lo].end(), members_[hi].begin(), members_[hi].end(),
                          std::back_inserter(shared));
    if (!shared.empty())
      throw UserError(
          fmt::format("boundary: faces {} and {} are both constrained and share {} particles; "
                      "the layer thickness {:g} m is too large for this sample",
                      face_names[lo], face_names[hi], shared.size(), layers.thickness));
  }
  for (int f = 0; f < 6; ++f) {
    const FaceCondition& c = *faces_[static_cast<std::size_t>(f)];
    const std::uint8_t t = c.blocked_translations(face_axis(f)), r = c.blocked_rotations(face_axis(f));
    for (std::uint32_t k : members_[static_cast<std::size_t>(f)]) {
      translation_mask_[k] |= t;
      rotation_mask_[k] |= r;
    }
  }
  for (std::size_t k = 0; k < n; ++k)
    if (translation_mask_[k] || rotation_mask_[k]) constrained_.push_back(static_cast<std::uint32_t>(k));
}

bool Constraints::any() const { return !constrained_.empty(); }

void Constraints::enforce_velocities(Particles& p, double time) const {
  for (std::uint32_t k : constrained_) {
    for (int a = 0; a < 3; ++a) {
      if (translation_mask_[k] & (1u << a)) p.velocity[k][a] = 0;
      if (rotation_mask_[k] & (1u << a)) p.angular_velocity[k][a] = 0;
    }
  }
  for (int f = 0; f < 6; ++f)
    faces_[static_cast<std::size_t>(f)]->enforce_velocities(members_[static_cast<std::size_t>(f)], face_axis(f), time,
                                                            p);
}

void Constraints::enforce_positions(Particles& p, double time) const {
  // In face order; where two faces' layers share a particle they set different coordinates, or
  // (a fixed face) the same initial ones.
  for (int f = 0; f < 6; ++f)
    faces_[static_cast<std::size_t>(f)]->enforce_positions(members_[static_cast<std::size_t>(f)], face_axis(f), time,
                                                           p);
}

void Constraints::record_reactions(const Particles& p) {
  for (int f = 0; f < 6; ++f) {
    Vec3 r = Vec3::Zero();
    const std::uint8_t bits = faces_[static_cast<std::size_t>(f)]->blocked_translations(face_axis(f));
    if (bits != 0)  // a free face's members block nothing (the layers list them for the measures)
      for (std::uint32_t k : members_[static_cast<std::size_t>(f)])
        for (int a = 0; a < 3; ++a)
          if (bits & (1u << a)) r[a] -= p.force[k][a];
    reactions_[static_cast<std::size_t>(f)] = r;
  }
}

}  // namespace cobeam

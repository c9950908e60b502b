#include "cobeam/solver/constraints.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {
namespace {

// Which translation and rotation axes a face blocks (bit a = axis a).
std::uint8_t translation_bits(const FaceSettings& s, int axis) {
  switch (s.kind) {
    case FaceKind::free:
      return 0;
    case FaceKind::symmetric:
    case FaceKind::prescribed_displacement:
      return static_cast<std::uint8_t>(1u << axis);
    case FaceKind::fixed:
      return 7;
  }
  return 0;
}
std::uint8_t rotation_bits(const FaceSettings& s, int axis) {
  switch (s.kind) {
    case FaceKind::free:
    case FaceKind::prescribed_displacement:
      return 0;
    case FaceKind::symmetric:
      return s.block_in_plane_rotations ? static_cast<std::uint8_t>(7u & ~(1u << axis)) : 0;
    case FaceKind::fixed:
      return 7;
  }
  return 0;
}

}  // namespace

Constraints::Constraints(const std::array<FaceSettings, 6>& faces, const FaceLayers& layers, std::size_t n)
    : faces_(faces), members_(layers.members), translation_mask_(n, 0), rotation_mask_(n, 0) {
  reactions_.fill(Vec3::Zero());  // Eigen leaves a default-constructed Vec3 uninitialised
  for (int axis = 0; axis < 3; ++axis) {
    const auto lo = static_cast<std::size_t>(2 * axis), hi = lo + 1;
    if (faces_[lo].kind == FaceKind::free || faces_[hi].kind == FaceKind::free) continue;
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
    const auto& s = faces_[static_cast<std::size_t>(f)];
    for (std::uint32_t k : members_[static_cast<std::size_t>(f)]) {
      translation_mask_[k] |= translation_bits(s, face_axis(f));
      rotation_mask_[k] |= rotation_bits(s, face_axis(f));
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
  for (int f = 0; f < 6; ++f) {
    const auto& s = faces_[static_cast<std::size_t>(f)];
    if (s.kind != FaceKind::prescribed_displacement) continue;
    const double rate = s.displacement.slope(time);
    for (std::uint32_t k : members_[static_cast<std::size_t>(f)]) p.velocity[k][face_axis(f)] = rate;
  }
}

void Constraints::enforce_positions(Particles& p, double time) const {
  for (int f = 0; f < 6; ++f) {
    const auto& s = faces_[static_cast<std::size_t>(f)];
    if (s.kind == FaceKind::free || s.kind == FaceKind::symmetric) continue;
    const int a = face_axis(f);
    const double u = s.kind == FaceKind::prescribed_displacement ? s.displacement.value(time) : 0.0;
    for (std::uint32_t k : members_[static_cast<std::size_t>(f)]) {
      if (s.kind == FaceKind::fixed) {
        p.position[k] = p.initial_position[k];
      } else {
        p.position[k][a] = p.initial_position[k][a] + u;
      }
    }
  }
  // Symmetric faces: the normal velocity is zero, so positions stay put; pin them anyway so that
  // round-off can never move a blocked coordinate.
  for (int f = 0; f < 6; ++f) {
    if (faces_[static_cast<std::size_t>(f)].kind != FaceKind::symmetric) continue;
    const int a = face_axis(f);
    for (std::uint32_t k : members_[static_cast<std::size_t>(f)]) p.position[k][a] = p.initial_position[k][a];
  }
}

void Constraints::record_reactions(const Particles& p) {
  for (int f = 0; f < 6; ++f) {
    const auto& s = faces_[static_cast<std::size_t>(f)];
    Vec3 r = Vec3::Zero();
    const std::uint8_t bits = translation_bits(s, face_axis(f));
    if (bits != 0)  // a free face's members block nothing (the layers list them for the measures)
      for (std::uint32_t k : members_[static_cast<std::size_t>(f)])
        for (int a = 0; a < 3; ++a)
          if (bits & (1u << a)) r[a] -= p.force[k][a];
    reactions_[static_cast<std::size_t>(f)] = r;
  }
}

}  // namespace cobeam

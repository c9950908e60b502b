#pragma once
// Phases from geometry (paper section 4.1): every particle belongs to the default phase unless its
// centre lies inside an inclusion shape: an infinite cylinder (a point on the axis, the axis
// direction, a radius), a sphere, or an axis-aligned box. Inclusions must not overlap: a particle
// inside two of them is an input error, never a silent choice.
#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

enum class ShapeKind { cylinder, sphere, box };

struct Shape {
  ShapeKind kind = ShapeKind::sphere;
  Vec3 centre = Vec3::Zero();     // cylinder: a point on the axis; sphere: the centre, m
  Vec3 axis = Vec3::UnitX();      // cylinder: unit axis direction
  double radius = 0;              // cylinder and sphere, m
  Box box;                        // box: lo, hi, m

  bool contains(const Vec3& x) const;
  /// Distance from x to the shape's surface, negative inside (m).
  double signed_distance(const Vec3& x) const;
  /// The interval [t_in, t_out] of the line a + t (b - a) inside the shape (closed, convex: one
  /// interval), not clipped to [0, 1]; empty when the line misses it. b != a.
  std::optional<std::pair<double, double>> chord(const Vec3& a, const Vec3& b) const;
  /// Index 0-2 of the box axis the cylinder's axis is parallel to (within 1e-12), or -1.
  int aligned_axis() const;
};

struct Inclusion {
  std::string name;          // the case's name for it ([phases.inclusions.NAME])
  std::uint8_t phase = 1;    // material index of its particles
  Shape shape;
};

/// Phase of each packing particle: `default_phase`, or the phase of the inclusion containing its
/// centre. Throws UserError when a centre lies in two inclusions (they overlap).
std::vector<std::uint8_t> assign_phases(const Packing& packing, const std::vector<Inclusion>& inclusions,
                                        std::uint8_t default_phase = 0);

/// Phase of each packing particle such that each inclusion's particles hold the inclusion's
/// geometric share of the particle volume: the particles nearest the inside of its surface (by the
/// signed distance of their centres, ties by index) until their volume reaches that share of the
/// particles' volume in the box. Only particles at the surface differ from assign_phases. UserError
/// when the inclusions overlap.
std::vector<std::uint8_t> assign_phases_by_volume(const Packing& packing, const std::vector<Inclusion>& inclusions,
                                                  std::uint8_t default_phase = 0);

/// Volume of shape ∩ box over the box volume: exact for a box, for a sphere inside the box and for
/// a box-aligned cylinder whose cross-section lies inside the box; otherwise a midpoint-rule
/// estimate on a 256^3 grid (`exact` says which).
struct GeometricFraction {
  double value = 0;
  bool exact = false;
};
GeometricFraction geometric_volume_fraction(const Shape& shape, const Box& box);

}  // namespace cobeam

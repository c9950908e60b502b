#pragma once
// What a boundary condition does to the particles of one face layer: which of their translations
// and rotations it blocks or prescribes, and how it sets the prescribed ones. Constraints
// (solver/constraints.hpp) turns the blocked ones into per-particle masks once, zeroes those
// components of the velocities and loads, and calls the condition for the prescribed values.
// The implementations and their case keys: solver/face_conditions.cpp.
#include <cstdint>
#include <memory>
#include <span>

#include "cobeam/model/particles.hpp"

namespace cobeam {

class FaceCondition {
 public:
  virtual ~FaceCondition() = default;
  /// Bit a set: translation along (rotation about) axis a is blocked or prescribed on a face whose
  /// normal is axis `normal`.
  virtual std::uint8_t blocked_translations(int normal) const = 0;
  virtual std::uint8_t blocked_rotations(int normal) const = 0;
  /// Sets the members' prescribed coordinates at `time` (after each drift; the blocked ones are
  /// pinned to where they started, so round-off cannot move them).
  virtual void enforce_positions(std::span<const std::uint32_t> members, int normal, double time,
                                 Particles& particles) const = 0;
  /// Sets the members' prescribed velocity components at `time` (the blocked ones are already 0).
  virtual void enforce_velocities(std::span<const std::uint32_t>, int, double, Particles&) const {}
  /// The time from which what it prescribes no longer changes (a static run's default load time).
  virtual double settled_time() const { return 0.0; }
  bool constrains(int normal) const { return (blocked_translations(normal) | blocked_rotations(normal)) != 0; }
};

using FaceConditionPtr = std::shared_ptr<const FaceCondition>;

}  // namespace cobeam

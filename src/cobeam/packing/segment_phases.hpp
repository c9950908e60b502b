#pragma once
// How a bond's segment, centre to centre, divides among the phases by geometry: the length inside
// each inclusion (the exact chord of the cylinder, sphere or box), the rest in the default phase.
// The geometric mixing rules (phases.mixing.* = "geometric", docs/theory/composite.md) weight the
// bond's CTE and stiffness by these shares.
#include <cstdint>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace cobeam {

struct SegmentPhases {
  std::vector<double> whole;  // per phase: its share of the segment's length (they sum to 1)
  std::vector<double> end_i;  // per phase: its share of the length between x_i and the split point
};

/// The shares of x_i -> x_j per phase (`phases` of them), with end i's part the first `split` of
/// the length (R_i / (R_i + R_j): centre to contact point). Inclusions do not overlap (checked by
/// assign_phases), so their chords do not either.
SegmentPhases segment_phases(const std::vector<Inclusion>& inclusions, std::size_t phases, const Vec3& xi,
                             const Vec3& xj, double split, std::uint8_t default_phase = 0);

}  // namespace cobeam

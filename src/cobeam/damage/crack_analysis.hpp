#pragma once
// Crack analysis of the RDEF damage mode (a particle is removed when its stress exceeds a limit) for a
// composite with a cylindrical inclusion: where the removed particles lie relative to the inclusion's
// axis and interface, which of them form radial cracks (branches) in the matrix, where the first
// criterion removal happened, and how far the damaged zone has grown with the temperature change.
// Definitions and defaults: docs/damage_crack_analysis.md.
//
// Polar angles are measured about the axis in the basis (e1, e2): e1 is the unit box axis least aligned
// with the cylinder direction d, made perpendicular to d (Gram-Schmidt), and e2 = d x e1. Ties between
// equally least-aligned box axes go to the cyclic successor of d's dominant axis, so a cylinder along
// x gives e1 = y, e2 = z; along y, e1 = z, e2 = x; along z, e1 = x, e2 = y (the in-plane axes u, v
// of a slice, measure/slice.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/core/vec.hpp"

namespace cobeam {

// One particle removed by the RDEF criterion.
struct RemovedParticle {
  std::uint32_t id;
  std::int64_t step;
  double time;                // s
  double temperature_change;  // K at removal
  Vec3 position;              // m, at removal
  std::uint8_t phase;
  double stress;  // Pa, the criterion's measure at removal (0 for a particle removed because it lost all bonds)
  bool orphan;    // removed because its last bond went, not by the criterion
};

// The inclusion's axis: a point on it, unit direction, radius (m).
struct CylinderAxis {
  Vec3 point;
  Vec3 direction;
  double radius;
};

struct CrackBranch {
  double polar_angle;   // rad, mean direction (circular mean) of the branch's particles
  double inner_radius;  // m from the axis, smallest and largest of its particles
  double outer_radius;
  std::size_t particles;
};

struct CrackAnalysisOptions {
  double mean_diameter;  // m
  double link_diameters =
      1.5;  // two removed particles belong to one cluster if their centres are closer than this x mean_diameter
  double interface_zone_diameters = 2.0;     // particles closer than this to the interface (|r - R|) are the interface
                                             // zone, left out of branch clustering
  double min_branch_extent_diameters = 2.0;  // a cluster is a radial branch if outer - inner >= this x mean_diameter
  std::uint8_t matrix_phase = 0;
};

struct CrackAnalysis {
  std::vector<double> radial_distance;     // per record, m from the axis
  std::vector<double> interface_distance;  // per record, (r - R) / mean_diameter (signed: > 0 in the matrix outside)
  std::vector<double> polar_angle;         // per record, rad in (-pi, pi], about the axis (basis above)
  std::vector<int> branch;                 // per record: index into `branches`, or -1
  std::vector<CrackBranch> branches;       // ordered by polar angle
  // In mean diameters: the smallest |r - R| / d among the criterion (non-orphan) records of the
  // earliest step with a criterion removal, of any phase; NaN if none.
  double first_removal_interface_distance = std::numeric_limits<double>::quiet_NaN();
  std::size_t criterion_removals = 0, orphan_removals = 0;
  // Median radial distance (m) of the matrix removals (criterion and orphan) made up to each
  // temperature change, sampled at up to `samples` evenly spaced points between the first and last
  // matrix removal's temperature change (first and last by step). "Made up to T" is every matrix
  // removal whose temperature change has not gone past T, in the direction from the first to the last.
  std::vector<std::pair<double, double>> median_radius_vs_temperature;  // (K, m)
  // The axis as used: unit direction and the polar basis, for crack_analysis_json.
  CylinderAxis axis{Vec3::Zero(), Vec3::UnitX(), 0.0};
  Vec3 e1 = Vec3::UnitY(), e2 = Vec3::UnitZ();
};

/// Throws UserError for a mean diameter that is not > 0, a zero (or non-finite) direction, a
/// negative radius, negative option distances, a link distance that is not > 0, or samples < 0.
CrackAnalysis analyse_cracks(const std::vector<RemovedParticle>& removed, const CylinderAxis& axis,
                             const CrackAnalysisOptions& options, int samples = 20);

/// Counts, the branches, the first removal's interface distance (null if NaN), the median curve,
/// the axis (interface_radius, point, direction, e1, e2) and the options used; SI units.
nlohmann::json crack_analysis_json(const CrackAnalysis& a, const CrackAnalysisOptions& options);

/// damage/removals.csv: one row per record, in input order, with the analysis' per-record columns
/// (branch -1 when none). Written atomically; the header only when `removed` is empty.
void write_removals_csv(const std::filesystem::path& path, const std::vector<RemovedParticle>& removed,
                        const CrackAnalysis& a);

}  // namespace cobeam

#pragma once
// Force-biased packing generator (Jodrey & Tory 1985; Mościński, Bargieł et al. 1989; Bezrukov,
// Bargieł & Stoyan 2002), a faster alternative to Lubachevsky-Stillinger (the reference method) for
// very large N. Radii are R_i = a_i s with the size factors a_i of RadiusDistribution; two scales
// are tracked:
//  * the outer scale s_out: the radii the spheres are pushed to; it starts well above the target
//    and shrinks every iteration;
//  * the inner scale s_in = min over pairs of d_ij / (a_i + a_j) (and over walls of the distance
//    / a_i): the largest scale at which the packing has no overlap.
// Each iteration every pair overlapping at s_out is pushed apart along its centre line by its
// overlap (shared in inverse proportion to a^3, relaxed by one half because a sphere takes the sum
// over its pairs), centres are clamped so the outer spheres stay inside the walls, and s_out shrinks
// (Jodrey-Tory schedule with a floor just above the target and momentum on the moves, see the .cpp).
// The run stops when the inner packing fraction reaches the
// target (the radii are then set to the target scale: the fraction is the target exactly and there
// is no overlap) or when the two scales meet below the target (stalled: radii at the inner scale).
// Serial and deterministic: the same settings and seed give the same packing bit for bit (on one
// build). Compared with LS the packings are denser in the bulk for the work done but not jammed by
// collisions: contacts are fewer and the structure is not the LS random-jammed one (docs/theory).
#include <cstdint>
#include <functional>
#include <string>

#include "cobeam/model/box.hpp"
#include "cobeam/packing/packing.hpp"
#include "cobeam/packing/size_factors.hpp"

namespace cobeam {

struct FbProgress {
  double fraction = 0;              // packing fraction at the inner scale (no overlap)
  double outer_fraction = 0;        // packing fraction at the outer scale
  std::int64_t iterations = 0;
  double iterations_per_second = 0;
  double seconds = 0;               // wall-clock seconds since the start
};

struct FbSettings {
  Box box;                          // walled box: the spheres stay inside its six faces
  std::size_t particles = 0;
  RadiusDistribution distribution = RadiusDistribution::uniform;
  double spread = 0.2;              // as LsSettings::spread
  double target_fraction = 0.6;     // stop when the inner packing fraction reaches this (0 < target < 1)
  double initial_outer_fraction = 0.8;  // packing fraction of the outer scale at the start (> target;
                                        // 1 in Bezrukov et al.; 0.8 saves iterations at 0.6, tuned)
  double contraction = 2000;        // tau of the schedule: the outer fraction shrinks by 0.5^j / tau per
                                    // iteration (larger: slower, denser, more iterations; a walled box of
                                    // a few thousand spheres at 0.60 needs ~6000)
  std::int64_t max_iterations = 0;  // 0 = no limit; otherwise stop with Stop::iteration_limit
  std::uint64_t seed = 1;
  std::function<void(const FbProgress&)> progress;  // called every 100 iterations; may be empty
};

struct FbResult {
  Packing packing;                  // radii a_i * radius_scale, centres in the box
  double fraction = 0;              // packing fraction of `packing`
  // target_fraction: the inner fraction reached the target; stalled: the outer and inner fractions
  // met below the target (jammed: radii at the inner scale); iteration_limit: max_iterations.
  enum class Stop { target_fraction, stalled, iteration_limit } stop = Stop::target_fraction;
  std::string stop_reason;          // which criterion stopped the run, with the values
  std::int64_t iterations = 0;
  double seconds = 0;               // wall-clock time of the run
  double max_overlap = 0;           // as LsResult::max_overlap (<= 0: none; above 1e-9 InternalError)
  double max_wall_overlap = 0;      // as LsResult::max_wall_overlap
  double radius_scale = 0;          // s at the end in box units
};

/// Runs the generator. Throws UserError for invalid settings (counts, box, fractions, spreads).
FbResult generate_force_biased_packing(const FbSettings& settings);

}  // namespace cobeam

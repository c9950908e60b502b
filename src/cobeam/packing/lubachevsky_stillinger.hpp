#pragma once
// Lubachevsky-Stillinger packing generator (docs/theory/packings.md): event-driven molecular dynamics of
// hard spheres whose radii grow in time, R_i(t) = a_i (s0 + gamma t), in a box with six flat
// reflecting walls (or a periodic box). Single-threaded and deterministic: the same settings and
// seed give the same packing bit for bit (on one build).
//
// Units and conventions (internal, dimensionless; the output is in the box's units, metres):
//  * all particles have the same mass m = 1 (the packing is a geometric product; equal masses keep
//    the collision rule symmetric, docs/theory/packings.md), and kT = 1, so each velocity component has
//    variance 1: the "thermal speed" v_T = sqrt(kT/m) = 1;
//  * a_i is the particle's size factor (1 for the unit-size particle, see RadiusDistribution);
//  * growth_rate = dR/dt of the unit-size particle divided by v_T (the time to grow from R0 to R1
//    is (R1 - R0) / (growth_rate v_T)). With 20 % polydispersity from 0.2 to 0.6, 1e-3 is a slow,
//    near-equilibrium compression (~2300 collisions per particle; the fluid pressure then follows
//    Carnahan-Starling within ~1 %), 1e-2 is ten times faster (~270 collisions per particle) and
//    jams a little lower (about 0.645 in a periodic box).
//
// Collision rule (pair i, j, unit normal n from i to j, at contact |x_j - x_i| = R_i + R_j):
// the gap h = |x_j - x_i| - (R_i + R_j) changes at dh/dt = u_n - G with u_n = (v_j - v_i).n and
// G = dR_i/dt + dR_j/dt. An elastic collision in the frame of the growing surfaces reverses dh/dt:
// u_n' - G = -(u_n - G), i.e. u_n' = -u_n + 2 G. With equal masses and momentum conserved the
// change is shared equally: v_i -= w n, v_j += w n with w = G - u_n (> 0 for an approaching pair).
// A wall is a surface of zero growth: at the low wall (contact x - R = lo) v' = 2 dR/dt - v, at the
// high wall (x + R = hi) v' = -v - 2 dR/dt. The outgoing separation speed is floored at 1e-10 v_T
// so a grazing contact cannot be re-detected through round-off (the energy this adds is removed by
// the thermostat).
//
// Neighbour search: every particle owns a fixed spherical region a margin larger than itself and a
// list of the particles whose regions overlap it (built from a cell grid whose cells are at least
// one final maximum diameter plus one mean radius wide); leaving the region is an event that
// rebuilds it. See the .cpp for the event scheme.
//
// Thermostat: growing spheres gain kinetic energy at every collision (w G per pair collision). The
// velocities are rescaled to kT = 1 whenever the kinetic energy has grown by 10 % (or after 20 N
// events), at which point all particles are brought to the same time and the event queue rebuilt.
//
// Reduced pressure: p = P V / (N kT) = 1 + sum(w sigma_ij) / (3 N kT dt) over the pair collisions of
// one thermostat interval dt (the collisional virial; wall impulses are not included, so in a walled
// box this is the bulk pressure estimate). It diverges at jamming.
#include <cstdint>
#include <functional>
#include <string>

#include "cobeam/model/box.hpp"
#include "cobeam/packing/packing.hpp"
#include "cobeam/packing/size_factors.hpp"  // RadiusDistribution

namespace cobeam {

struct LsProgress {
  double fraction = 0;            // current packing fraction
  std::int64_t events = 0;        // events so far (pair collisions, wall hits, neighbour-region rebuilds)
  double events_per_second = 0;   // events / wall-clock seconds since the start
  double reduced_pressure = 0;    // p = PV/(NkT) of the last thermostat interval (0 before the first)
  double seconds = 0;             // wall-clock seconds since the start
};

struct LsSettings {
  Box box;                        // walled box: six flat reflecting walls (or periodic, below)
  std::size_t particles = 0;
  RadiusDistribution distribution = RadiusDistribution::uniform;
  double spread = 0.2;            // uniform: a in [1-spread, 1+spread] (0 <= spread < 1); lognormal:
                                  // sigma of ln a (0 <= spread <= 1); ignored when monodisperse
  double target_fraction = 0.62;  // stop when the packing fraction reaches this (0 < target < 1)
  double growth_rate = 1e-3;      // dR/dt of a unit-size particle over the thermal speed sqrt(kT/m)
  double jamming_pressure = 1e9;  // stop when the reduced pressure exceeds this (jammed)
  std::uint64_t seed = 1;
  PeriodicAxes periodic{};        // per axis: periodic instead of two walls (needs >= 3 neighbour cells
                                  // on that axis, e.g. >= 150 particles in a cube at 0.6 with 20 % spread)
  std::int64_t max_events = 0;    // 0 = no limit; otherwise stop with Stop::event_limit
  double initial_fraction = 0.2;  // packing fraction of the random sequential addition start
                                  // (lowered to target/2 when the target is below 0.4)
  std::function<void(const LsProgress&)> progress;  // called every 1e5 events; may be empty
};

struct LsResult {
  Packing packing;                // final radii a_i s(t_end); centres at t_end (periodic: wrapped)
  double fraction = 0;            // packing fraction of `packing`
  // target_fraction: s reached its target value exactly; jammed: the reduced pressure of a thermostat
  // interval exceeded jamming_pressure; event_limit: max_events; stalled: a thermostat interval
  // advanced the growth factor by less than 64 ulp, or 10 N + 1000 consecutive events happened at
  // one time. For the last three the packing is the state at the stop (fraction below the target).
  enum class Stop { target_fraction, jammed, event_limit, stalled } stop = Stop::target_fraction;
  std::string stop_reason;        // which criterion stopped the run, with the values
  std::int64_t events = 0;        // pair collisions + wall hits + neighbour-region rebuilds
  std::int64_t collisions = 0;    // pair collisions
  std::int64_t wall_collisions = 0;
  double seconds = 0;             // wall-clock time of the run
  double max_overlap = 0;         // max over pairs of (R_i + R_j - d_ij) / (R_i + R_j) from a final cell
                                  // check: <= 0 without overlaps, ~1e-16 at worst in practice, clamped
                                  // below at -1; above 1e-9 the run throws InternalError (a bug)
  double max_wall_overlap = 0;    // max over particles and walls of (R_i - distance to wall) / R_i
                                  // (over the walled axes; 0 when all are periodic), same clamp and check
  double reduced_pressure = 0;    // p = PV/(NkT) at the end (see the header comment)
  double radius_scale = 0;        // s(t_end) in box units: radius_i = a_i * radius_scale
};

/// Runs the generator. Throws UserError for invalid settings (counts, box, fractions, spreads) and
/// when the initial random sequential addition cannot place every particle.
LsResult generate_ls_packing(const LsSettings& settings);

namespace ls_detail {
// The kinematics of the generator, exposed for unit tests.

/// Time tau >= 0 until two growing spheres touch: the smallest root of
/// |dr + du tau|^2 = (sigma + g tau)^2, with dr = x_j - x_i, du = v_j - v_i, sigma = R_i + R_j and
/// g = dR_i/dt + dR_j/dt. Returns 0 for a pair that touches or overlaps and approaches in the frame
/// of the growing surfaces, +infinity for a pair that never touches.
double pair_contact_time(const Vec3& dr, const Vec3& du, double sigma, double g);

/// The velocity change of the collision rule above: returns w, with v_i -= w n and v_j += w n, where
/// n is the unit normal from i to j and u_n = (v_j - v_i).n. w = max(g - u_n, 1e-10).
double pair_collision_impulse(double normal_velocity, double g);

}  // namespace ls_detail
}  // namespace cobeam

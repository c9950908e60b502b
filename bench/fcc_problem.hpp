#pragma once
// The bonded FCC benchmark problem, the same for cobeam and the peers (bench/peers/,
// bench/fcc_lattice.sh): an FCC cube of M^3/2 touching spheres (R = 1 mm, nearest-neighbour
// distance 2R), every touching pair bonded, random velocities (+-0.01 m/s per component) and spins
// (+-10 rad/s), no damping, no gravity, dt = 1e-7 s, rho = 2500 kg/m^3, bond E = 1e9 Pa.
// The lattice comes from bench/peers/fcc_lattice.py's files or is built here the same way; the model goes
// through the production path (Packing -> build_model), checked against the generator's bonds.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam::bench {

inline constexpr double fcc_radius = 1e-3;              // m
inline constexpr double fcc_density = 2500;             // kg/m^3, of a particle (no packing-fraction correction)
inline constexpr double fcc_youngs_modulus = 1e9;       // Pa, E_mu of the bonds
inline constexpr double fcc_dt = 1e-7;                  // s, fixed
inline constexpr double fcc_velocity_amplitude = 1e-2;  // m/s per component
inline constexpr double fcc_spin_amplitude = 10;        // rad/s per component
// Both peers give a bond the normal stiffness k_n = E R (YADE: E 2 R1 R2 / (R1 + R2); ESyS: the
// explicit 1e6 N/m). cobeam's k_n = E pi a^2 / L0 with L0 = 2R and a = r_mu R gives the same for
// r_mu = sqrt(2/pi). (Shear, bending and twist cannot all match: the peers set them independently.)
inline constexpr double fcc_radius_ratio = 0.79788456080286536;  // sqrt(2/pi)
// Far below 1e-9 m, far above the ~1e-17 m round-off of the contact distances; the next-nearest
// neighbours are 0.83 mm apart, so exactly the touching pairs are bonded.
inline constexpr double fcc_gap_tolerance = 1e-12;  // m

struct FccLattice {
  int M = 0;        // lattice points per edge
  Packing packing;  // box: the spheres' bounding box
  std::vector<Vec3> velocity, angular_velocity;
  std::vector<std::array<std::uint32_t, 2>> pairs;  // the generator's bonds (i < j, sorted); may be empty
  std::size_t expected_bonds = 0;                   // the generator's bond count
  std::string source;                               // file or "in-process"
};

/// Reads PREFIX.spheres (bench/peers/fcc_lattice.py: "id x y z r vx vy vz wx wy wz"), PREFIX.info ("M", "N",
/// "bonds") and, when present, PREFIX.bonds ("i j"). Throws std::runtime_error naming the file.
FccLattice read_fcc_lattice(const std::string& spheres_path);

/// The lattice bench/peers/fcc_lattice.py builds, in-process: the same positions (same arithmetic), ids and
/// bonds; the velocities and spins are uniform with the same amplitudes but from std::mt19937_64,
/// not numpy's stream, so they differ from the peers' values (a kernel timing does not care).
FccLattice make_fcc_lattice(int M, std::uint64_t seed = 12345);

/// One material (E_mu = 1e9 Pa, density 2500 as the particle density, nu_mu = 0.3, no CTE),
/// build_model with fcc_gap_tolerance, every sphere kept; velocities and spins from the lattice.
/// Throws std::runtime_error when the bonds differ from the generator's (count or pairs).
Model build_fcc_model(const FccLattice& lattice, double radius_ratio = fcc_radius_ratio);

/// Lets the bonds deform: `steps` undamped Verlet steps from the lattice's velocities, so that a
/// kernel benchmark sees bent and twisted bonds (the undeformed state takes the kernel's
/// zero-angle shortcut) at the amplitudes of the end-to-end run.
void deform_fcc_model(Model& model, int steps);

}  // namespace cobeam::bench

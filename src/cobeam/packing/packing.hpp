#pragma once
// A packing: sphere centres and radii in a box. Sources (files, lattice and random generators, and
// later Lubachevsky-Stillinger) all produce this one type; bonding turns it into a Model.
#include <cstdint>
#include <string>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/periodic_cell.hpp"

namespace cobeam {

struct Packing {
  Box box;
  std::vector<Vec3> centre;   // m
  std::vector<double> radius; // m
  // Axes along which the box repeats (packing.periodic): bonding then joins spheres across those
  // faces, to each other's nearest image. Not stored in packing files: the case says it.
  PeriodicAxes periodic{};
  std::size_t size() const { return centre.size(); }
  double solid_volume() const;
  double packing_fraction() const { return solid_volume() / box.volume(); }
  double mean_radius() const;
  double max_radius() const;
};

/// UserError: particles i and j (counted from 0 in the packing's order) share a centre, which no
/// packing may have (their bond would have no direction).
[[noreturn]] void throw_coincident_centres(const Packing& packing, std::size_t i, std::size_t j);

/// Reads the text format (docs/packing-format.md): '#' lines are comments or header, the header must
/// carry "# box xmin ymin zmin xmax ymax zmax", then one "x y z r" line per particle (metres).
/// Errors name the file and line. Particles outside the box or with r <= 0 are errors.
Packing read_packing_text(const std::string& path);
void write_packing_text(const std::string& path, const Packing& packing, const std::string& comment = "");

enum class LatticeKind { fcc, simple_cubic };

/// Touching spheres of one radius on a lattice with `sites_x` sites along x. The radius is chosen so
/// the outer layers touch the x walls; the box is shrunk on y and z to the lattice's extent (so
/// every outer layer touches its wall). Nearest-neighbour distance: exactly 2 R.
Packing make_lattice_packing(const Box& box, LatticeKind kind, int sites_x);

/// A disordered packing: the FCC sites of make_lattice_packing jittered by up to `jitter` x (2 R) per
/// axis (seeded, jitter <= 0.25), each radius then set to half the distance to the nearest neighbour
/// or the distance to the nearest wall, whichever is smaller. No sphere overlaps another or a wall;
/// spheres near the walls touch them.
Packing make_jittered_packing(const Box& box, int sites_x, double jitter, std::uint64_t seed);

}  // namespace cobeam

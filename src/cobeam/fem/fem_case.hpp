#pragma once
// The continuum twin of a composite case, for `cobeam fem` (docs/fem.md): the same box,
// inclusions, macroscopic materials (E, nu, alpha), symmetric faces and final uniform dT, written
// as a gmsh geometry (OpenCASCADE: the box fragmented by the inclusions, one physical volume per
// phase) and a CalculiX deck (linear elastic, thermal load, quadratic tetrahedra).
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/io/run_settings.hpp"

namespace cobeam::fem {

struct Phase {
  std::string name;
  double youngs_modulus = 0, poisson_ratio = 0, cte = 0;  // Pa, -, 1/K
};

struct Case {
  Box box;
  std::vector<Phase> phases;           // index = the DEM phase
  std::vector<Inclusion> inclusions;   // cylinders along a box axis and spanning it, spheres, boxes
  std::array<bool, 6> symmetric{};     // per face (face_names order): normal displacement blocked
  // Per face: the face stays plane, every node with the same normal displacement, and carries no
  // net force (a periodic cell's far face, read through its mirror planes).
  std::array<bool, 6> plane{};
  double temperature_change = 0;       // K, uniform, the case's final value
};

/// The case's continuum twin; throws UserError naming the key for what it cannot represent (a
/// material without youngs_modulus and poisson_ratio, a face condition other than free and
/// symmetric, an axis with no symmetric face, a temperature that is not a uniform history). A
/// periodic cell (packing.periodic) is solved through its mirror planes: on a periodic axis the
/// near face is symmetric and the far one plane, exact for inclusions mirror-symmetric about the
/// cell's middle plane on that axis (checked: each must be).
Case make_case(const RunSettings& settings, const nlohmann::json& resolved_case);

/// The gmsh .geo text: volumes PHASE0, PHASE1, ..., `mesh_size` (m) between nodes everywhere,
/// elements of `order` (1: C3D4, 2: C3D10).
std::string gmsh_geometry(const Case& c, double mesh_size, int order);

/// The CalculiX deck reading `mesh_file` (gmsh's INP): materials, sections, the symmetric faces
/// (node sets of the nodes on them), dT on every node, and the displacements, stresses and element
/// volumes printed to the .dat file.
std::string calculix_deck(const Case& c, const std::string& mesh_file,
                          const std::array<std::vector<long>, 6>& face_nodes, const std::vector<long>& all_nodes);

}  // namespace cobeam::fem

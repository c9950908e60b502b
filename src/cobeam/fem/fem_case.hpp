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
  // Axes along which the cell repeats (packing.periodic): a periodic mesh there, and each node on
  // a far face tied to its image on the near face (periodic_equations).
  PeriodicAxes periodic{};
  bool periodic_any() const { return any_periodic(periodic); }
  // Per face: plane, every node with the first's normal displacement, and free of net force. A
  // periodic axis along which every inclusion is invariant (a cylinder along it, a box across it)
  // takes this on its far face and a symmetric near face instead of a periodic mesh: the periodic
  // solution there is that generalised plane strain, exactly.
  std::array<bool, 6> plane{};
  double temperature_change = 0;       // K, uniform, the case's final value
};

/// The case's continuum twin; throws UserError naming the key for what it cannot represent (a
/// material without youngs_modulus and poisson_ratio, a face condition other than free and
/// symmetric, an axis with no symmetric face, a temperature that is not a uniform history). On a
/// periodic axis there is no face condition, and inclusions may cross the faces (their images
/// complete them, as phases.fibres writes them).
Case make_case(const RunSettings& settings, const nlohmann::json& resolved_case);

/// The gmsh .geo text: volumes PHASE0, PHASE1, ..., `mesh_size` (m) between nodes everywhere,
/// elements of `order` (1: C3D4, 2: C3D10).
std::string gmsh_geometry(const Case& c, double mesh_size, int order);

/// CalculiX's *EQUATION and *BOUNDARY lines that make a periodic cell of the mesh: on a periodic
/// axis a, each node on the far face moves as its image on the near face plus the cell's stretch
/// along a, u_a(R) - u_a(R'), read from one reference pair (R on the far face, R' its image), and
/// as its image across the face otherwise (the cell stays a box: no shear, as the DEM's). Nothing
/// loads the reference pair, so the cell's mean stress along a is zero. One corner node is held
/// along the periodic axes (the translations). UserError when a node has no image (not a
/// periodic mesh).
std::string periodic_equations(const Case& c, const std::vector<long>& node_id, const std::vector<Vec3>& position);

/// The CalculiX deck reading `mesh_file` (gmsh's INP): materials, sections, the symmetric faces
/// (node sets of the nodes on them), dT on every node, and the displacements, stresses and element
/// volumes printed to the .dat file.
/// `periodic`: periodic_equations' lines (empty for a walled case).
std::string calculix_deck(const Case& c, const std::string& mesh_file,
                          const std::array<std::vector<long>, 6>& face_nodes, const std::vector<long>& all_nodes,
                          const std::string& periodic = {});

}  // namespace cobeam::fem

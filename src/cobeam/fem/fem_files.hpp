#pragma once
// Reading what gmsh and CalculiX write for `cobeam fem`: the mesh (gmsh's Abaqus INP: nodes,
// tetrahedra, the PHASEk element sets) and the results (the .dat file's node displacements,
// integration-point stresses and element volumes).
#include <array>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include "cobeam/core/vec.hpp"

namespace cobeam::fem {

struct Mesh {
  std::vector<long> node_id;
  std::vector<Vec3> node_position;             // m, as node_id
  std::unordered_map<long, std::size_t> node_index;
  struct Element {
    long id = 0;
    std::array<long, 10> nodes{};  // node ids: the 4 vertices, then (C3D10) the mid-edge nodes of
                                   // edges 01, 12, 20, 03, 13, 23
    int node_count = 4;
    int phase = -1;
  };
  std::vector<Element> elements;
  const Vec3& position(long node) const { return node_position[node_index.at(node)]; }
};

/// Throws UserError naming the file and line on what it cannot read.
Mesh read_mesh(const std::filesystem::path& inp);

struct Results {
  std::unordered_map<long, Vec3> displacement;  // m, per node id
  std::unordered_map<long, Mat3> stress;        // Pa, per element id: the mean over its integration points
  std::unordered_map<long, double> volume;      // m^3, per element id
};

Results read_results(const std::filesystem::path& dat);

}  // namespace cobeam::fem

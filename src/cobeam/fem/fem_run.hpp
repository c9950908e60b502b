#pragma once
// `cobeam fem CASE --out DIR`: the case's continuum twin meshed by gmsh and solved by CalculiX
// (docs/fem.md), reported with the keys of a DEM run's summary.json (CTE per axis, axial and
// transverse CTE, face displacements, probes).
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "cobeam/core/vec.hpp"
#include "cobeam/io/run_settings.hpp"

namespace cobeam::fem {

struct Options {
  double mesh_size = 0;        // m between nodes at most; 0: a twentieth of the box's shortest edge
  int order = 2;               // 1: linear tetrahedra, 2: quadratic
  double probe_diameter = 0;   // m: the mean particle diameter the probes' radii are counted in; 0: estimated
  // Mesh refinement: up to this many levels, each 1.25 times finer, stopping once the CTEs and
  // the probes' traces have changed by less than refine_tolerance twice in a row (1: one mesh).
  int refine_levels = 1;
  double refine_tolerance = 0.005;
  // A DEM run's gauge lengths (m per axis, between its face layers' mean centre planes): with them
  // the CTE is also measured as the DEM measures it, from the mean displacement on those planes.
  std::optional<Vec3> gauge_length;
};

/// Writes DIR/model.geo, mesh.inp, job.inp, CalculiX's files and summary.json; returns the summary.
nlohmann::json run(const RunSettings& settings, const nlohmann::json& resolved_case, const Options& options,
                   const std::filesystem::path& out);

}  // namespace cobeam::fem

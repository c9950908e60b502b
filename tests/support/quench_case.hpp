#pragma once
// A small conducting case for the end-to-end tests: alumina on a jittered lattice (a low specific
// heat, so that the heat moves within a short run), quenched by convection on x = 0 into a fluid
// 300 K colder. Tests append their own tables (more faces, damage, output).
#include <string>

namespace cobeam::test {

inline std::string quench_case() {
  return R"(title = "A quench by convection"
[packing]
source = "jittered"
box = [0.0, 0.0, 0.0, 0.02, 0.02, 0.02]
sites_per_edge = 10
[materials.alumina]
density = 3900.0
youngs_modulus_micro = 3.2e12
radius_ratio = 0.5
cte = 7.5e-6
conductivity_micro = 2000.0
specific_heat = 2.0
[phases]
default = "alumina"
[dynamics]
steps = 1500
[dynamics.damping]
kind = "local"
coefficient = 0.3
[temperature]
source = "conduction"
[temperature.faces.x_min]
type = "convection"
h = 1e6
ambient = -300.0
)";
}

/// RDEF removal at tr(sigma) > 100 MPa: the quench's surface cracks.
inline const char* quench_removals() { return "[damage.removal]\nmeasure = \"trace\"\nlimit = 100e6\n"; }

}  // namespace cobeam::test

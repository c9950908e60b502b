#pragma once
// The steady state of the thermal network between two held layers, and the effective conductivity
// it gives: the heat conduction analogue of a tensile test (docs/theory/heat_conduction.md), what a
// calibration of lambda_mu measures and what a composite's conductivity is checked with.
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/thermal/thermal_network.hpp"

namespace cobeam {

struct SteadySlab {
  double conductivity = 0;  // W/(m K): Q L / (A dT) along the axis
  double heat_flow = 0;     // W, into the cold layer
  double length = 0;        // m, between the mean centre planes of the two held layers
  double area = 0;          // m^2, the box's section normal to the axis
  int iterations = 0;       // of the conjugate gradients
  std::vector<double> temperature;  // K per particle: 0 at the low face's layer, 1 at the high one's
};

/// The layers of the box faces normal to `axis` (0, 1, 2; particles whose centre lies within
/// `layer_thickness` of the face) held at 0 and 1 K, every other face insulated; the steady field
/// by preconditioned conjugate gradients to a residual of `tolerance` of the held layers' heat.
/// Throws UserError when a layer is empty or the solve does not converge.
SteadySlab steady_slab(const Model& model, const ThermalNetwork& network, int axis, double layer_thickness,
                       double tolerance = 1e-10);

}  // namespace cobeam

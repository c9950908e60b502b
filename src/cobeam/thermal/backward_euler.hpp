#pragma once
// One backward-Euler step of a thermal network (docs/theory/heat_conduction.md): implicit, stable
// at any step length, for fields that change slowly against the explicit stable step (a static
// run's increments, long diffusion times).
#include <span>
#include <vector>

#include "cobeam/model/model.hpp"
#include "cobeam/thermal/thermal_network.hpp"

namespace cobeam {

/// The faces' linear exchange with each particle at the new time: heat in = gain - loss T (W),
/// gain (W) and loss (W/K) per particle (convection: h A T_f and h A; a flux: q A and 0).
struct SurfaceExchange {
  std::vector<double> gain, loss;
};

struct BackwardEulerStats {
  int iterations = 0;     // conjugate-gradient iterations
  double residual = 0;    // their final relative residual
};

/// Advances `temperature` (K per particle) by one step of length h: for each free particle
/// (alive and not `held`), C_i (T'_i - T_i) / h = sum_j G_ij (T'_j - T'_i) + gain_i - loss_i T'_i.
/// Held particles keep the values `temperature` has on entry (the caller sets them to the new
/// time's); removed particles are left as they are. Solved by conjugate gradients with a diagonal
/// preconditioner to `tolerance` of the right-hand side, from the old field. Throws UserError when
/// the solve does not converge.
BackwardEulerStats backward_euler_step(const Model& model, ThermalNetwork& network, std::span<const std::uint8_t> held,
                                       const SurfaceExchange& exchange, double h, std::span<double> temperature,
                                       double tolerance = 1e-13);

}  // namespace cobeam

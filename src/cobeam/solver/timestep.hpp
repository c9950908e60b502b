#pragma once
// Critical time step of the undamped bonded lattice, dt_crit = 2 / omega_max (docs/theory/time_integration.md).
// omega_max is found by power iteration on M^-1 K, where K v is the directional derivative of the
// bond loads (finite differences through the same kernel the time loop uses), so rotational and
// bending modes are included whatever r_mu is. Constraints only lower omega_max, so ignoring them
// is on the safe side.
#include <cstdint>

#include "cobeam/model/model.hpp"

namespace cobeam {

struct TimeStepEstimate {
  double critical = 0;        // 2 / omega_max, s
  double omega_max = 0;       // rad/s
  double characteristic = 0;  // min over particles of sqrt(m_i / max k_n of its bonds), s (for reference)
  int iterations = 0;
  double last_relative_change = 0;  // of the Rayleigh quotient between the last two iterations
};

/// Overwrites the model's per-bond buffers (they are recomputed by the first force evaluation).
TimeStepEstimate estimate_critical_time_step(Model& model, int iterations = 40, std::uint64_t seed = 1);

}  // namespace cobeam

#pragma once
// The books of a conducting run's heat (docs/theory/heat_conduction.md): what entered through each
// face, what the present particles store, what left with removed particles. The bonds exchange
// heat between particles and add none, so the face heat equals stored + removed, to round-off.
#include <array>
#include <numeric>

namespace cobeam {

struct HeatLedger {
  std::array<double, 6> face_heat{};  // J into the body through each face (face_names order), so far
  double stored = 0;                  // J: Σ C_i (T_i − T_initial) over the present particles
  double removed = 0;                 // J: the same of each removed particle, when it went

  double balance_error() const {
    return std::accumulate(face_heat.begin(), face_heat.end(), 0.0) - stored - removed;
  }
};

}  // namespace cobeam

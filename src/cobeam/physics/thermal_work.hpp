#pragma once
// Work done on the bonds by a change of the uniform temperature at fixed particle positions: the
// free length of bond b grows by dL_b = L0_b alpha_b (dT_new - dT_old), and its stored energy by
// -(T_b + k_b dL_b / 2) dL_b, T_b being its tension at the new free length (exact for a linear
// axial law; springs use their undamaged K0 in the second-order term). This is the energy input
// of a thermal load in the energy balance.
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

/// Call after the bond (and spring) kernels have filled the buffers at dT_new. Deterministic for
/// any thread count.
double thermal_work(const Particles& particles, const Bonds& bonds, double temperature_change_new,
                    double temperature_change_old);

}  // namespace cobeam

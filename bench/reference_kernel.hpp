#pragma once
// The yardstick of the kernel benchmarks: the bond pass and the gather written as plain, serial
// per-bond (per-particle) loops, transcribed from physics/beam_bond.hpp (beam_strain, beam_load) and
// physics/bond_kernel.cpp as they stood when the benchmark was written. They are copies on
// purpose: when the production kernel is optimised these stay, so bench/kernels reports the
// speed-up over the same loop every time. Same inputs and outputs (the Bonds buffers) as production.
#include "cobeam/model/bonds.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam::bench {

/// Fills Bonds::force_on_i, moment_on_i, moment_on_j for every beam bond (uniform dT in K).
void reference_bond_loads(const Particles& particles, Bonds& bonds, double temperature_change = 0);

/// Overwrites Particles::force and torque with the sums of the incident bonds' buffers.
void reference_gather(const Bonds& bonds, const Incidence& incidence, Particles& particles);

}  // namespace cobeam::bench

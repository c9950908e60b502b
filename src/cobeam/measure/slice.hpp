#pragma once
// A cutting-plane slab (docs/theory/composite.md, the paper's Fig. 7): the particles whose initial centre
// lies within half a thickness of the plane X_axis = position, written as CSV with their in-plane
// coordinates, phase, alive flag and Zhou stress, for tools/plot_slice.py. Removed particles are
// kept (alive = 0) so the plot can draw them black.
#include <cstdint>
#include <filesystem>
#include <string>

#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/particles.hpp"

namespace cobeam {

struct SliceSettings {
  bool enabled = false;
  int axis = 0;            // normal of the plane: 0 x, 1 y, 2 z
  double position = 0;     // m
  double thickness = 0;    // m (> 0)
};

struct SliceState {
  std::int64_t step = 0;
  double time = 0;                // s
  double temperature_change = 0;  // K
};

/// Writes the slab as CSV (atomically); returns the number of particles in it.
std::size_t write_slice_csv(const std::filesystem::path& path, const SliceSettings& slice, const Particles& particles,
                            const ParticleStress& stress, const SliceState& state);

}  // namespace cobeam

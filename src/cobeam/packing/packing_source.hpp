#pragma once
// Where a case's particles come from: a packing file or one of the built-in generators
// (Lubachevsky-Stillinger, the reference; force-biased, faster for very large N), behind one
// settings struct.
#include <cstdint>
#include <string>

#include "cobeam/model/box.hpp"
#include "cobeam/packing/force_biased.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

enum class PackingSource { file, lattice, jittered, lubachevsky_stillinger, force_biased };

struct PackingSettings {
  PackingSource source = PackingSource::jittered;
  std::string file;               // source == file
  Box box;                        // generated packings
  int sites_per_edge = 20;        // generated packings: lattice sites along x
  bool simple_cubic = false;      // lattice: simple cubic instead of FCC
  double jitter = 0.05;           // jittered: per-axis amplitude in units of the lattice diameter
  std::uint64_t seed = 1;
  LsSettings ls;                  // lubachevsky_stillinger (box and seed copied from above)
  FbSettings fb;                  // force_biased (box and seed copied from above)
};

/// Builds the packing. For Lubachevsky-Stillinger, `report` (if given) receives the generator's
/// result without the packing (stop reason, events, fraction, overlaps). The force-biased generator
/// logs its stop reason instead.
Packing make_packing(const PackingSettings& settings, LsResult* report = nullptr);

/// FNV-1a 64-bit hash of the packing's box, centres and radii (their bytes), as 16 hex digits:
/// identifies the packing a calibration was made on.
std::string packing_hash(const Packing& packing);

}  // namespace cobeam

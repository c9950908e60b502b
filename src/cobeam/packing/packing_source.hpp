#pragma once
// Where a case's particles come from: a packing file or a generator (a lattice, a jittered
// lattice, Lubachevsky-Stillinger, the reference; force-biased, faster for very large N). One
// interface; each implementation, with its case keys, in its own file; the table in
// packing/packing_sources.cpp. A case chooses one with packing.source.
#include <memory>
#include <string>

#include "cobeam/core/case_schema.hpp"
#include "cobeam/core/component_table.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

class PackingSource {
 public:
  virtual ~PackingSource() = default;
  /// Makes the packing; `provenance` (if given) receives a line on how it was made, or nothing.
  virtual Packing make(std::string* provenance) const = 0;
  /// About how many particles make() gives, known before it runs (0: not known): what the memory
  /// check before it counts with.
  virtual std::size_t particle_estimate() const = 0;
};

/// Lattice sites a box holds with `sites_x` along x (FCC holds more than simple cubic; an upper
/// estimate for both).
std::size_t lattice_site_estimate(const Box& box, int sites_x);
using PackingSourcePtr = std::shared_ptr<const PackingSource>;

/// The keys every generator shares: the box and the seed (and the lattice's sites per edge).
struct PackingCommon {
  Box box;
  std::uint64_t seed = 1;
  int sites_per_edge = 20;
  PeriodicAxes periodic{};  // packing.periodic
  bool progress = true;  // output.progress, where the case has it: the generators' progress lines
};

struct PackingSettings {
  std::string source_name;  // packing.source
  PackingCommon common;
  PackingSourcePtr source;
};

const ComponentTable<PackingSourcePtr>& packing_sources();

/// packing.source and the shared keys, then every source's own keys.
void declare_packing_keys(config::Schema& schema);
/// The [packing] table of a validated case.
PackingSettings read_packing_settings(const config::Config& c, config::Problems& problems);
/// The shared keys alone (each source reads them through this).
PackingCommon read_packing_common(const config::Config& c);

Packing make_packing(const PackingSettings& settings, std::string* provenance = nullptr);

/// FNV-1a 64-bit hash of the packing's box, centres and radii (their bytes), as 16 hex digits:
/// identifies the packing a calibration was made on.
std::string packing_hash(const Packing& packing);

}  // namespace cobeam

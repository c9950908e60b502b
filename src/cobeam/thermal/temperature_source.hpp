#pragma once
// What sets the particles' temperature field during a run: one interface for every way of
// heating, called by the solvers before each force evaluation. A source writes only the
// field (Particles::temperature); the bonds' free lengths follow from it in the kernels.
#include <memory>
#include <string>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/model/particles.hpp"
#include "cobeam/thermal/heat_ledger.hpp"

namespace cobeam {

class TemperatureSource {
 public:
  virtual ~TemperatureSource() = default;
  /// Sets particles.temperature to the field at `time` (s). Solvers call it with the time of each
  /// force evaluation, in non-decreasing order.
  virtual void apply(double time, Particles& particles) = 0;
  /// The time (s) from which the field no longer changes: where a static run takes its loads by
  /// default. Infinity for a field that never settles.
  virtual double settled_time() const = 0;
  /// One line for the log: what the source does.
  virtual std::string describe() const = 0;
  /// A source with a state of its own (a field it integrates) keeps it in the run's checkpoint.
  virtual void save(ArchiveWriter&) const {}
  virtual void restore(ArchiveReader&) {}
  /// The heat's books, for a source that conducts (null otherwise).
  virtual const HeatLedger* heat_ledger() const { return nullptr; }
};

}  // namespace cobeam

#pragma once
// An output writer: a file or folder of the run folder that fills while the run goes. Each writer
// declares its own case keys next to its code, and the table (io/output_writers.cpp) lists them.
// The solve stages show every writer the states it is due at (sim/run_outputs.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cobeam/core/binary_archive.hpp"
#include "cobeam/core/case_schema.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/energy_ledger.hpp"
#include "cobeam/thermal/heat_ledger.hpp"

namespace cobeam {

struct RunSettings;
struct RunResults;

/// The writers' keys as read from the case ([output]).
struct OutputSettings {
  std::int64_t series_every = 100;  // steps between observed states (series.csv rows), and the last step
  std::int64_t vtu_every = 0;       // steps between VTU frames; 0: first and last only
  bool vtu_compress = true;         // zlib-compressed VTU arrays
  bool bonds = false;               // the bonds as line cells in the VTU frames
  bool lammps_dump = false;         // the particles as LAMMPS-style dumps at every frame
  struct SliceRequest {
    bool enabled = false;
    int axis = 0;                     // plane normal
    std::optional<double> position;   // m; empty: the box centre
    std::optional<double> thickness;  // m; empty: one mean diameter
  } slice;
};

/// Whether the run observes `step` of `last` (0: the start): every series_every steps and the
/// last. Static runs observe every increment.
inline bool observation_due(const OutputSettings& s, std::int64_t step, std::int64_t last) {
  return step % s.series_every == 0 || step == last;
}

/// Whether a frame is due at `step` of `last`: the first, the last, and every `every` steps (0:
/// none between). The VTU frames and the slices share it, so slice N belongs to frame N.
inline bool frame_due(std::int64_t every, std::int64_t step, std::int64_t last) {
  return step == 0 || step == last || (every > 0 && step % every == 0);
}

/// What the run measured at a state it observes; the solve stages' outcome is made of it too.
struct Observation {
  FaceMeasures faces;
  double kinetic = 0, elastic = 0;       // J
  const EnergyLedger* ledger = nullptr;  // with the energy columns
  double initial_energy = 0;             // J, for the balance column
  std::optional<DamageCounts> damage;    // with the damage columns
  const HeatLedger* heat = nullptr;      // with the heat columns
};

/// The state a writer is shown. The particles hold the bond loads of this state, the reactions
/// recorded. The particle stresses are computed at the first writer that asks, once per state.
class WriterState {
 public:
  WriterState(const Model& m, const Constraints& c, std::int64_t n, double t, double dT, const Observation* o,
              StressVolume volume)
      : model(m), constraints(c), step(n), time(t), temperature_change(dT), observation(o), volume_(volume) {}
  const Model& model;
  const Constraints& constraints;
  const std::int64_t step;
  const double time;                // s
  const double temperature_change;  // K, mean of the field
  const Observation* const observation;  // null at a step the run does not observe
  const ParticleStress& stress() const {
    if (!stress_) stress_ = zhou_particle_stress(model, volume_);
    return *stress_;
  }

 private:
  StressVolume volume_;
  mutable std::optional<ParticleStress> stress_;
};

class OutputWriter {
 public:
  virtual ~OutputWriter() = default;
  /// Whether it writes at `step` (0: the start) of a run of `last` steps. A writer that reads the
  /// observation is due only where observation_due is.
  virtual bool due(std::int64_t step, std::int64_t last) const = 0;
  virtual void write(const WriterState& state) = 0;
  /// What summary.json says about what it wrote (nothing by default).
  virtual void record(RunResults&) const {}
  /// Where it stands, for a checkpoint; a writer made with OutputContext::resuming opens its
  /// files at restore, as the checkpoint left them (nothing to keep by default).
  virtual void save(ArchiveWriter&) const {}
  virtual void restore(ArchiveReader&) {}
};

/// What a writer's maker may read.
struct OutputContext {
  const RunSettings& settings;
  const Model& model;
  std::filesystem::path out;  // the run folder
  bool energy_ledger = false;  // explicit runs that keep the ledger (always with damage)
  bool damage = false;         // explicit runs with a damage criterion
  bool heat = false;           // explicit runs that conduct heat (the heat ledger)
  bool resuming = false;       // from a checkpoint: restore() opens the files, nothing is cleared
};

/// One writer as a case file knows it: its keys, how they are read into OutputSettings, and its
/// maker (null when the case does not ask for it).
struct OutputWriterEntry {
  std::string name;
  std::function<void(config::Schema&)> declare_keys;
  std::function<void(const config::Config&, OutputSettings&, config::Problems&)> read;
  std::function<std::unique_ptr<OutputWriter>(const OutputContext&)> make;
};

/// Every writer, in the order they write at a state.
const std::vector<OutputWriterEntry>& output_writers();

}  // namespace cobeam

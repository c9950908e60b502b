#pragma once
// The run's outputs while it goes: series.csv (a row at chosen steps: face measurements, CTE,
// energies, and the ledger and damage counts when the run keeps them) and the VTU frames with
// their ParaView collection and the optional cutting-plane slices.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <vector>

#include "cobeam/damage/damage_process.hpp"
#include "cobeam/io/csv_writer.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/io/vtu_writer.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/measure/slice.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/solver/energy_ledger.hpp"

namespace cobeam {

/// One row of series.csv, apart from what is measured on the faces.
struct SeriesPoint {
  std::int64_t step = 0;
  double time = 0;                       // s
  double temperature_change = 0;         // K, mean of the field
  double kinetic = 0, elastic = 0;       // J
  const EnergyLedger* ledger = nullptr;  // with the energy columns
  double initial_energy = 0;             // J, for the balance column
  std::optional<DamageCounts> damage;    // with the damage columns
};

class SeriesWriter {
 public:
  SeriesWriter(const std::filesystem::path& file, bool energy_ledger, bool damage);
  /// Measures the face layers (the particles must hold the bond loads of this state, the
  /// reactions recorded), writes the row and returns the measurements.
  FaceMeasures write(const SeriesPoint& point, const Particles& particles, const FaceLayers& layers,
                     const Constraints& constraints);

 private:
  io::CsvWriter csv_;
  bool energy_ledger_, damage_;
};

class FrameWriter {
 public:
  FrameWriter(const std::filesystem::path& out, std::optional<SliceSettings> slice, StressVolume volume);
  void write(const Model& m, std::int64_t step, double time, double temperature_change);
  std::int64_t last_step() const { return last_step_; }

 private:
  std::filesystem::path dir_, slice_dir_;
  io::PvdSeries series_;
  std::optional<SliceSettings> slice_;
  StressVolume volume_;
  std::vector<Vec3> displacement_;
  std::vector<double> interface_damage_, temperature_;
  int frames_ = 0;
  std::int64_t last_step_ = -1;
};

/// The slice of the case's [output.slice] on this model (position and thickness defaulted), if any.
std::optional<SliceSettings> resolve_slice(const RunSettings& settings, const Model& model);

}  // namespace cobeam

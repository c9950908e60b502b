#pragma once
// Everything a run needs, as plain validated data. io/case_reader fills it from a case file (and
// reports every input problem there); the simulation only reads it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cobeam/calibrate/inverse.hpp"
#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/io/output_writer.hpp"
#include "cobeam/measure/probes.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/material.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/packing/fibre_array.hpp"
#include "cobeam/packing/phase_geometry.hpp"
#include "cobeam/solver/constraints.hpp"
#include "cobeam/solver/damping.hpp"
#include "cobeam/solver/face_condition.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/thermal/temperature_sources.hpp"

namespace cobeam {

struct RunSettings {
  PackingSettings packing;
  BondingSettings bonding;
  // Materials in phase order: [0] is phases.default (the matrix), then those of the inclusions.
  std::vector<Material> materials;
  std::vector<Inclusion> inclusions;
  std::optional<FibreArray> fibre_array;  // phases.fibres: the generated array (its cylinders are in `inclusions`)
  bool phase_by_volume = false;  // phases.assignment = "volume": each inclusion holds its geometric volume
  MixingRules mixing;
  // materials.NAME.calibration = "auto": the micro parameters of these materials (indices into
  // `materials`, each with its macro targets) come from `file` when it matches this packing and
  // these targets, or from a calibration run first (which writes it).
  struct AutoCalibration {
    std::vector<std::size_t> materials;
    std::string file;  // calibration.json
    CalibrationOptions options;
    bool enabled() const { return !materials.empty(); }
  } auto_calibration;
  bool correct_density_for_packing_fraction = true;
  double density_scale = 1;

  SolverKind solver = SolverKind::explicit_dynamics;
  struct StaticSettings {
    StaticOptions options;
    int increments = 1;               // equilibria at evenly spaced load times
    std::optional<double> load_time;  // s; empty: when every load table has reached its final value
  } static_solver;

  std::optional<double> dt;  // s; empty: safety_factor x critical estimate
  double safety_factor = 0.5;
  bool allow_unstable_dt = false;
  int power_iterations = 40;
  std::int64_t steps = 0;  // exactly one of steps / duration is set by the reader
  double duration = 0;     // s
  Damping damping;

  // Makes the run's temperature source (thermal/temperature_sources.hpp) once the explicit
  // solver knows its time step; the default: dT = 0 throughout.
  TemperatureSourceMaker temperature = uniform_temperature_maker(PiecewiseLinear::constant(0.0));
  bool heat_conduction = false;  // the source conducts: series.csv has the heat's books

  DamageSettings damage;

  std::array<FaceConditionPtr, 6> faces;  // in face_names order (solver/face_conditions.hpp)
  std::optional<double> layer_thickness;  // m; empty: one mean diameter

  StressVolume stress_volume = StressVolume::layered;  // Omega_i of the Zhou stress
  std::vector<ProbeSettings> probes;
  OutputSettings output;       // the output writers' keys (io/output_writer.hpp)
  struct CheckpointSettings {
    std::int64_t every_steps = 0;  // 0: not by step count
    double every_minutes = 30;     // wall clock between checkpoints; 0: not by the clock
  } checkpoint;
  bool energy_balance = false;  // explicit runs: keep the energy ledger (always on with damage)
  bool progress = true;
  std::int64_t max_steps = 0;  // > 0: stop after this many steps (CLI --max-steps; recorded as truncated)
  std::int64_t stop_at_step = 0;  // > 0: checkpoint after this step and stop, as on Ctrl-C (CLI --stop-at-step)
};

}  // namespace cobeam

#pragma once
// What one `cobeam run` found, as typed values: the stages of sim/ fill it, io/summary_json turns it
// into summary.json (the users' interface: its keys are documented in docs/theory/measurements.md),
// and the command line prints from it. Plain data; no behaviour.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cobeam/damage/crack_analysis.hpp"
#include "cobeam/damage/damage_process.hpp"
#include "cobeam/damage/interface_setup.hpp"
#include "cobeam/measure/probes.hpp"
#include "cobeam/measure/slice.hpp"
#include "cobeam/measure/stress_zhou.hpp"
#include "cobeam/model/box.hpp"
#include "cobeam/model/material.hpp"
#include "cobeam/model/memory_footprint.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/fibre_array.hpp"
#include "cobeam/solver/energy_ledger.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/solver/timestep.hpp"

namespace cobeam {

struct PhaseResult {
  std::string name;  // the material's
  std::size_t particles = 0;
  double volume_fraction = 0;            // by particle volume, of the bonded model
  double geometric_volume_fraction = 0;  // of the inclusion shapes in the box (matrix: the rest)
  bool geometric_fraction_exact = true;
};

/// Closed-form references of a two-phase composite with parallel cylinders (analytic/).
struct AnalyticReferences {
  double contrast = 0, matrix_cte = 0, inclusion_fraction = 0;
  double cca_axial = 0, cca_transverse = 0;
  double ud_axial_lower = 0, ud_axial_upper = 0, ud_transverse_lower = 0, ud_transverse_upper = 0;
  double hs_lower = 0, hs_upper = 0;
  double schapery_axial = 0, schapery_transverse = 0;
};

/// Axial and transverse CTE when every cylinder inclusion lies along one box axis.
struct FibreCte {
  int axis = 0;                                        // 0 x, 1 y, 2 z
  double axial = 0, transverse = 0;                    // 1/K
  double axial_relative = 0, transverse_relative = 0;  // over the matrix CTE
  std::optional<AnalyticReferences> analytic;
};

struct EnergyResult {
  double initial = 0, elastic = 0, kinetic = 0;  // J
  EnergyLedger ledger;
  double balance_error = 0, balance_error_relative = 0;
};

struct ProbeResult {
  std::string name;
  Vec3 position = Vec3::Zero();  // m
  double radius_diameters = 0;
  ProbeValue value;                                      // at radius_diameters
  std::vector<std::pair<double, ProbeValue>> at_radius;  // (mean diameters, value) at 2, 3, 5
};

struct DamageResult {
  DamageCounts counts;
  std::optional<double> full_debond_delta_t, full_debond_step, separation_delta_t, separation_step;
  std::optional<double> first_removal_delta_t, first_matrix_failure_delta_t, first_spring_damage_delta_t;
  std::vector<std::pair<double, std::optional<double>>> debond_delta_t;  // (fraction, dT); runs with springs
  CrackAnalysis cracks;
  CrackAnalysisOptions crack_options{0};
  bool axis_from_inclusion = false;
  std::optional<InterfaceSetupReport> interface;
  std::vector<std::string> files;  // relative to the run folder
};

struct StaticIncrement {
  double time = 0;                // s
  double temperature_change = 0;  // K (mean of the field)
  StaticResult solve;             // a periodic cell's: its last particle equilibrium
  // Periodic cells: the particle equilibria this increment took, all their Newton and CG
  // iterations, and the mean stress left (a fraction of the load's stress scale).
  int cell_solves = 0, cell_newton_iterations = 0, cell_linear_iterations = 0;
  double cell_stress_residual = 0;
};

/// A periodic cell's run (solver/periodic_cell_solver.hpp): its stretch under zero mean stress.
struct CellResult {
  PeriodicAxes periodic{};
  Vec3 strain = Vec3::Zero();       // normal strain of the cell at the end
  Vec3 mean_stress = Vec3::Zero();  // Pa, at the end (zero but round-off on periodic axes)
  Mat3 stiffness = Mat3::Identity();  // d sigma_a / d strain_b, Pa, over the periodic axes
  int setup_solves = 0;
};

struct StaticRun {
  std::vector<StaticIncrement> increments;
  double residual_tolerance = 0;
};

struct ExplicitRun {
  double dt = 0;  // s
  TimeStepEstimate estimate;
  std::int64_t planned_steps = 0;
  bool truncated = false;                                          // --max-steps stopped it early
  double step_seconds = 0, series_seconds = 0, frame_seconds = 0;  // where the loop's time went
};

/// The state after the last step or increment.
struct FinalState {
  double temperature_change = 0;                  // K (mean of the field)
  double kinetic_energy = 0, elastic_energy = 0;  // J
  std::array<double, 6> face_displacement{};      // mean normal displacement of each face layer, m
  std::array<double, 6> reaction{};               // normal support force of each face, N
};

struct ModelCounts {
  std::size_t particles = 0, bonds = 0, packing_particles = 0, dropped_unbonded = 0;
  std::array<std::size_t, 6> face_layers{};
  double coordination = 0, packing_fraction = 0;
  std::string packing_hash;
  Box box;
  double mean_radius = 0;           // m, of the packing
  double gap_tolerance = 0;         // m
  double face_layer_thickness = 0;  // m
  LayeredPackingFraction packing_fraction_layers;
};

struct RunResults {
  Vec3 cte = Vec3::Zero();  // macro CTE per axis, 1/K
  double matrix_cte = 0;    // alpha_mu of phases.default
  std::optional<FibreCte> fibre;
  std::vector<PhaseResult> phases;
  std::optional<EnergyResult> energy;  // explicit runs with the ledger
  std::optional<DamageResult> damage;  // explicit runs with damage
  std::vector<ProbeResult> probes;
  std::optional<SliceSettings> slice;
  StressVolume stress_volume = StressVolume::layered;
  ModelCounts model;
  Vec3 gauge_length = Vec3::Zero();  // m
  std::optional<StaticRun> static_run;
  std::optional<ExplicitRun> explicit_run;
  std::optional<CellResult> cell;  // periodic cells
  std::optional<FibreArray> fibre_array;  // phases.fibres
  std::int64_t steps = 0;     // explicit steps or static increments
  double simulated_time = 0;  // s
  int threads = 1;
  double wall_seconds = 0, loop_seconds = 0;
  MemoryFootprint memory;
  std::size_t rss_before_loop_bytes = 0, peak_rss_bytes = 0;
  FinalState final_state;
  std::vector<Material> materials;  // phase order
  MixingRules mixing;
  nlohmann::json calibration;    // the record of an automatic calibration, or null
  nlohmann::json resolved_case;  // the input with every default applied
};

}  // namespace cobeam

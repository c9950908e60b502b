#pragma once
// Calibration of the micro parameters (E_mu, r_mu) of one material to macroscopic targets (E, nu)
// on a given packing (docs/theory/calibration.md): nu depends on r_mu only, so a safeguarded secant search
// on r_mu meets the nu target; E is linear in E_mu, so one rescale meets the E target exactly.
#include <array>
#include <string>
#include <vector>

#include "cobeam/calibrate/tensile_test.hpp"
#include "cobeam/model/material.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

struct CalibrationOptions {
  double poisson_tolerance = 0.005;  // |nu - nu_target| to stop the search
  double radius_ratio_min = 0.05;    // search interval for r_mu
  double radius_ratio_max = 1.5;
  int max_iterations = 20;
  TensileOptions tensile;
};

struct MacroMeasurement {  // one tensile test per axis, and their means
  double radius_ratio = 0;
  double youngs_modulus_micro = 0;
  Vec3 youngs_modulus = Vec3::Zero();  // along x, y, z, Pa
  Vec3 poisson_ratio = Vec3::Zero();
  // strain[a]: the gauge strains along x, y, z of the test loaded along a (the directional Poisson
  // ratios nu_ab = -strain[a][b] / strain[a][a] of an anisotropic sample).
  std::array<Vec3, 3> strain{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  double mean_youngs_modulus() const { return youngs_modulus.mean(); }
  double mean_poisson_ratio() const { return poisson_ratio.mean(); }
  bool converged = true;
};

struct CalibrationResult {
  Material micro;                         // the target material with E_mu and r_mu filled in
  std::vector<MacroMeasurement> search;   // every evaluation of the search, in order
  MacroMeasurement check;                 // fresh tensile tests with the calibrated parameters
  double poisson_min = 0, poisson_max = 0;  // nu at r_mu max and min: the reachable range
};

/// Measures E and nu along x, y and z for `material` on `packing`.
MacroMeasurement measure_macro(const Packing& packing, const Material& material, const ModelBuildOptions& build,
                               const TensileOptions& options);

/// Throws UserError when nu_target is outside the reachable range, naming the closest reachable
/// value, the r_mu that gives it, and what to change.
CalibrationResult calibrate_material(const Packing& packing, const Material& material, double youngs_target,
                                     double poisson_target, const ModelBuildOptions& build,
                                     const CalibrationOptions& options = {});

}  // namespace cobeam

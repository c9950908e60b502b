#pragma once
// Calibration of a material's micro conductivity lambda_mu to a macroscopic conductivity target on
// a given packing (docs/theory/heat_conduction.md): a steady slab along x, y and z measures the
// effective conductivity, which is linear in lambda_mu (every bond's conductance is), so one
// measurement at lambda_mu = 1 W/(m K) and one rescale meet the target; a fresh measurement checks it.
#include "cobeam/model/material.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing.hpp"

namespace cobeam {

struct ConductivityMeasurement {
  double conductivity_micro = 0;      // lambda_mu used, W/(m K)
  Vec3 conductivity = Vec3::Zero();   // effective lambda along x, y, z, W/(m K)
  double mean() const { return conductivity.mean(); }
  double anisotropy() const { return (conductivity.maxCoeff() - conductivity.minCoeff()) / mean(); }
};

struct ConductivityCalibration {
  double conductivity_micro = 0;  // lambda_mu found, W/(m K)
  ConductivityMeasurement unit;   // at lambda_mu = 1 W/(m K)
  ConductivityMeasurement check;  // at the lambda_mu found
};

/// The steady-slab conductivity along each axis of the packing made of `material` (its radius_ratio
/// sets the bonds' sections), with held face layers two mean radii thick, as the tensile tests use.
ConductivityMeasurement measure_conductivity(const Packing& packing, Material material, const ModelBuildOptions& build);

ConductivityCalibration calibrate_conductivity(const Packing& packing, const Material& material, double target,
                                               const ModelBuildOptions& build);

}  // namespace cobeam

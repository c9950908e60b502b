#pragma once
// A material as the user states it (macro properties for reference, micro beam parameters used by
// the bonds). Values are SI. Calibration (calibrate/) fills the micro parameters from the macro ones.
#include <optional>
#include <string>

namespace cobeam {

struct Material {
  std::string name;
  double density = 0;              // kg/m^3, of the continuum (not of a particle)
  double youngs_modulus_micro = 0; // E_mu, Pa
  double radius_ratio = 0;         // r_mu, dimensionless: beam radius / mean particle radius
  double poisson_ratio_micro = 0.3;  // nu_mu, sets G_mu = E_mu / (2 (1 + nu_mu))
  double cte = 0;                  // alpha_mu, 1/K
  // Macroscopic targets, when the case states them (calibration; analytic references).
  std::optional<double> youngs_modulus;  // E, Pa
  std::optional<double> poisson_ratio;   // nu
  // Heat conduction (temperature.source = "conduction"; docs/theory/heat_conduction.md).
  std::optional<double> conductivity_micro;  // lambda_mu, W/(m K), of the bonds
  std::optional<double> specific_heat;       // c_p, J/(kg K)
  std::optional<double> conductivity;        // lambda, W/(m K): the calibration target of lambda_mu

  double shear_modulus_micro() const { return youngs_modulus_micro / (2.0 * (1.0 + poisson_ratio_micro)); }
};

}  // namespace cobeam

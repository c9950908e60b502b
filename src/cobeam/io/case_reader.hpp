#pragma once
// cobeam's case file: the declaration of every key (the schema that also generates docs/input.md)
// and the translation of a validated Config into RunSettings, with the cross-field checks.
#include <string>
#include <vector>

#include "cobeam/calibrate/inverse.hpp"
#include "cobeam/core/case_schema.hpp"
#include "cobeam/io/run_settings.hpp"

namespace cobeam::io {

const config::Schema& run_case_schema();

struct RunCase {
  config::Config config;  // validated, every default applied (config.resolved() for summary.json)
  RunSettings settings;
};

/// Reads, validates and translates a run case. Every problem (syntax, keys, types, ranges, and the
/// cross-field checks) is reported at once in one UserError.
RunCase read_run_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from text (tests).
RunCase read_run_case_string(std::string_view text, std::string_view display_name,
                             const std::vector<std::string>& overrides = {});

/// What `cobeam calibrate` needs: the packing, and every material that states macro targets.
struct CalibrationSettings {
  PackingSettings packing;
  BondingSettings bonding;
  bool correct_density_for_packing_fraction = true;
  struct Target {
    Material material;
    double youngs_modulus = 0, poisson_ratio = 0;  // 0: no mechanical target (the micro values given)
    bool mechanical() const { return youngs_modulus > 0; }
    std::optional<double> conductivity;  // W/(m K): calibrate lambda_mu too (after r_mu, which sets the sections)
  };
  std::vector<Target> targets;
  CalibrationOptions options;
};

struct CalibrationCase {
  config::Config config;
  CalibrationSettings settings;
};

/// Reads a case for `cobeam calibrate` (the same file format as a run case; the keys a
/// calibration does not use are validated but ignored).
CalibrationCase read_calibration_case(const std::string& path, const std::vector<std::string>& overrides = {});

/// What `cobeam tensile` needs: the packing and the default phase's material with its micro parameters.
struct TensileSettings {
  PackingSettings packing;
  BondingSettings bonding;
  bool correct_density_for_packing_fraction = true;
  Material material;
  TensileOptions options;
};

struct TensileCase {
  config::Config config;
  TensileSettings settings;
};

/// What `cobeam pack` needs: the [packing] section, and the gap tolerance to report coordination.
struct PackingCase {
  config::Config config;
  PackingSettings packing;
  BondingSettings bonding;
};
PackingCase read_packing_case(const std::string& path, const std::vector<std::string>& overrides = {});

TensileCase read_tensile_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace cobeam::io

#include "cobeam/sim/calibration_run.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "cobeam/calibrate/conductivity.hpp"
#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_source.hpp"

namespace cobeam {
namespace fs = std::filesystem;
namespace {

nlohmann::json axes_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json measurement_json(const MacroMeasurement& m) {
  const double e = m.mean_youngs_modulus();
  return {{"radius_ratio", m.radius_ratio},
          {"youngs_modulus_micro", m.youngs_modulus_micro},
          {"youngs_modulus", e},
          {"poisson_ratio", m.mean_poisson_ratio()},
          {"youngs_modulus_xyz", axes_json(m.youngs_modulus)},
          {"poisson_ratio_xyz", axes_json(m.poisson_ratio)},
          {"youngs_modulus_anisotropy", (m.youngs_modulus.maxCoeff() - m.youngs_modulus.minCoeff()) / e},
          {"poisson_ratio_spread", m.poisson_ratio.maxCoeff() - m.poisson_ratio.minCoeff()},
          {"converged", m.converged}};
}

nlohmann::json conductivity_json(const ConductivityMeasurement& m) {
  return {{"conductivity_micro", m.conductivity_micro},
          {"conductivity", m.mean()},
          {"conductivity_xyz", axes_json(m.conductivity)},
          {"conductivity_anisotropy", m.anisotropy()}};
}

// One material's record: its mechanical calibration (E, nu) when it has those targets, then its
// conductivity's, on the r_mu found (or given), which sets the bonds' sections.
nlohmann::json material_json(const Packing& packing, const io::CalibrationSettings::Target& target,
                             const ModelBuildOptions& build, const io::CalibrationSettings& s) {
  nlohmann::json m;
  Material mat = target.material;
  if (target.mechanical()) {
    log::info("calibrating {}: target E = {:g} Pa, nu = {:g}", mat.name, target.youngs_modulus, target.poisson_ratio);
    const CalibrationResult r =
        calibrate_material(packing, mat, target.youngs_modulus, target.poisson_ratio, build, s.options);
    mat = r.micro;
    m["target"] = {{"youngs_modulus", target.youngs_modulus}, {"poisson_ratio", target.poisson_ratio}};
    m["micro"] = {{"youngs_modulus", r.micro.youngs_modulus_micro},
                  {"radius_ratio", r.micro.radius_ratio},
                  {"poisson_ratio", r.micro.poisson_ratio_micro}};
    m["check"] = measurement_json(r.check);
    m["error"] = {{"youngs_modulus_relative", r.check.mean_youngs_modulus() / target.youngs_modulus - 1.0},
                  {"poisson_ratio", r.check.mean_poisson_ratio() - target.poisson_ratio}};
    m["reachable_poisson_ratio"] = {r.poisson_min, r.poisson_max};
    m["iterations"] = r.search.size();
    for (const auto& step : r.search) m["search"].push_back(measurement_json(step));
  }
  if (target.conductivity) {
    log::info("calibrating {}: target lambda = {:g} W/(m K) with r_mu = {:.5f}", mat.name, *target.conductivity,
              mat.radius_ratio);
    const ConductivityCalibration c = calibrate_conductivity(packing, mat, *target.conductivity, build);
    m["target"]["conductivity"] = *target.conductivity;
    m["micro"]["conductivity"] = c.conductivity_micro;
    if (!target.mechanical()) m["micro"]["radius_ratio"] = mat.radius_ratio;
    m["conductivity_unit"] = conductivity_json(c.unit);
    m["conductivity_check"] = conductivity_json(c.check);
    m["error"]["conductivity_relative"] = c.check.mean() / *target.conductivity - 1.0;
  }
  return m;
}

nlohmann::json calibration_json(const io::CalibrationSettings& s, const nlohmann::json& resolved_case) {
  const auto start = std::chrono::steady_clock::now();
  const Packing packing = make_packing(s.packing);
  const ModelBuildOptions build = model_build_options(packing, s.bonding, s.correct_density_for_packing_fraction);

  nlohmann::json j;
  j["version"] = COBEAM_VERSION;
  j["git_commit"] = COBEAM_GIT_COMMIT;
  j["packing"] = packing_record(packing, s.targets.front().material, build);
  for (const auto& target : s.targets) j["materials"][target.material.name] = material_json(packing, target, build, s);
  j["options"] = {{"poisson_tolerance", s.options.poisson_tolerance},
                  {"radius_ratio_range", {s.options.radius_ratio_min, s.options.radius_ratio_max}},
                  {"strain", s.options.tensile.strain},
                  {"residual_tolerance", s.options.tensile.residual_tolerance}};
  j["wall_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  j["case"] = resolved_case;
  return j;
}

}  // namespace

nlohmann::json packing_record(const Packing& packing, Material material, const ModelBuildOptions& build) {
  material.youngs_modulus_micro = 1, material.radius_ratio = 0.5;  // statistics only
  const Model model = build_model(packing, {material}, std::vector<std::uint8_t>(packing.size(), 0), build);
  const BondingStats stats = bonding_stats(model);
  log::info("packing: {} particles ({} used), {} bonds, coordination {:.3f}, packing fraction {:.4f}", packing.size(),
            model.particles.size(), stats.bonds, stats.coordination, model.packing_fraction);
  return {{"hash", packing_hash(packing)},
          {"particles", packing.size()},
          {"particles_bonded", model.particles.size()},
          {"bonds", stats.bonds},
          {"coordination", stats.coordination},
          {"packing_fraction", model.packing_fraction},
          {"mean_radius", packing.mean_radius()},
          {"gap_tolerance", build.gap_tolerance}};
}

nlohmann::json run_calibration(const io::CalibrationSettings& s, const std::string& out_dir,
                               const nlohmann::json& resolved_case) {
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UserError(fmt::format("cannot create output folder '{}': {}", out_dir, ec.message()));
  fs::remove(out / "calibration.json");
  const nlohmann::json j = calibration_json(s, resolved_case);
  write_json_atomically(out / "calibration.json", j);
  return j;
}

std::vector<Material> resolve_auto_calibration(const RunSettings& run, const nlohmann::json& resolved_case,
                                               nlohmann::json& record) {
  const auto& a = run.auto_calibration;
  COBEAM_VERIFY(a.enabled(), "no auto calibration requested");
  const Packing packing = make_packing(run.packing);
  const ModelBuildOptions build = model_build_options(packing, run.bonding, run.correct_density_for_packing_fraction);
  const std::string hash = packing_hash(packing);
  record = {{"file", a.file}, {"packing_hash", hash}};

  // Reuse the file when it was made on this packing, with these targets and this nu_mu, for every
  // material that asks for it.
  std::string mismatch;
  nlohmann::json file;
  if (!fs::exists(a.file)) {
    mismatch = "it does not exist";
  } else {
    std::ifstream in(a.file);
    try {
      file = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw UserError(fmt::format("{}: not a calibration file ({})", a.file, e.what()));
    }
    if (file.value("/packing/hash"_json_pointer, std::string()) != hash)
      mismatch = "it was made on another packing";
    else if (file.value("/packing/gap_tolerance"_json_pointer, 0.0) != build.gap_tolerance)
      mismatch = "its bonding gap tolerance differs";
    for (std::size_t k = 0; k < a.materials.size() && mismatch.empty(); ++k) {
      const Material& mat = run.materials[a.materials[k]];
      const auto m = file.value("/materials"_json_pointer / mat.name, nlohmann::json{});
      if (m.is_null())
        mismatch = fmt::format("it has no material '{}'", mat.name);
      else if (m.value("/target/youngs_modulus"_json_pointer, 0.0) != mat.youngs_modulus.value_or(0) ||
               m.value("/target/poisson_ratio"_json_pointer, 0.0) != mat.poisson_ratio.value_or(0))
        mismatch = fmt::format("the targets of '{}' differ", mat.name);
      else if (m.value("/micro/poisson_ratio"_json_pointer, 0.0) != mat.poisson_ratio_micro)
        mismatch = fmt::format("the poisson_ratio_micro of '{}' differs", mat.name);
      else if (m.value("/target/conductivity"_json_pointer, 0.0) != mat.conductivity.value_or(0))
        mismatch = fmt::format("the conductivity target of '{}' differs", mat.name);
    }
  }
  if (!mismatch.empty()) {
    if (fs::exists(a.file)) {
      log::info("calibration file {} not reused: {}; calibrating", a.file, mismatch);
      record["not_reused_because"] = mismatch;
    }
    io::CalibrationSettings cs;
    cs.packing = run.packing;
    cs.bonding = run.bonding;
    cs.correct_density_for_packing_fraction = run.correct_density_for_packing_fraction;
    for (std::size_t index : a.materials) {
      const Material& mat = run.materials[index];
      cs.targets.push_back({mat, *mat.youngs_modulus, *mat.poisson_ratio, mat.conductivity});
    }
    cs.options = a.options;
    file = calibration_json(cs, resolved_case);
    const fs::path path(a.file);
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    write_json_atomically(path, file);
  }
  record["source"] = mismatch.empty() ? "reused" : "computed";
  std::vector<Material> out = run.materials;
  for (std::size_t index : a.materials) {
    Material& mat = out[index];
    const auto& m = file["materials"][mat.name];
    mat.youngs_modulus_micro = m["micro"]["youngs_modulus"].get<double>();
    mat.radius_ratio = m["micro"]["radius_ratio"].get<double>();
    if (mat.conductivity) mat.conductivity_micro = m["micro"]["conductivity"].get<double>();
    record["materials"][mat.name] = {{"micro", m["micro"]}, {"check", m["check"]}};
    if (mat.conductivity) record["materials"][mat.name]["conductivity_check"] = m["conductivity_check"];
    if (mismatch.empty())
      log::info("calibration of {} reused from {}: E_mu = {:.6g} Pa, r_mu = {:.5f}", mat.name, a.file,
                mat.youngs_modulus_micro, mat.radius_ratio);
  }
  return out;
}

}  // namespace cobeam

// cobeam command line. User mistakes (cobeam::UserError) are printed without a stack trace and give
// exit code 2; internal errors give exit code 3; a run stopped by a signal after its checkpoint
// gives exit code 4.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/io/case_reader.hpp"
#include "cobeam/io/summary_json.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_binary.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/packing/packing_stats.hpp"
#include "cobeam/fem/fem_run.hpp"
#include "cobeam/sim/calibration_run.hpp"
#include "cobeam/sim/case_run.hpp"
#include "cobeam/sim/simulation.hpp"
#include "cobeam/sim/sweep.hpp"

namespace {

struct RunArgs {
  std::string case_file;
  std::string out = "out";
  int threads = 0;
  std::vector<std::string> overrides;
  bool quiet = false;
  long long max_steps = 0;
  long long stop_at_step = 0;
};

// --threads and --quiet, shared by every subcommand.
void apply_common_options(const RunArgs& a) {
#ifdef _OPENMP
  if (a.threads > 0) omp_set_num_threads(a.threads);
#else
  if (a.threads > 1) cobeam::log::warn("built without OpenMP: --threads {} ignored, running on 1 thread", a.threads);
#endif
  if (a.quiet) cobeam::log::set_level(cobeam::log::Level::warn);
}

// One run of the case with these overrides into out_dir, as `run` does it. resumable: it records
// its origin and writes checkpoints.
cobeam::RunResults simulate_case(const RunArgs& a, const std::vector<std::string>& overrides,
                                 const std::string& out_dir, bool resumable = false) {
  cobeam::CaseRunOptions options;
  options.max_steps = a.max_steps, options.stop_at_step = a.stop_at_step;
  options.resumable = resumable;
  return cobeam::run_case_file(a.case_file, overrides, out_dir, options);
}

// Exit code 4 with how to go on, for a run stopped after its checkpoint.
int report_interrupted(const cobeam::RunInterrupted& e, const std::string& out) {
  std::fprintf(stderr, "stopped: %s\nresume with: cobeam resume %s\n", e.what(), out.c_str());
  return 4;
}

// The run's results on stdout: size and time, the CTEs, the composite's ratios and the probes.
void print_results(const cobeam::RunResults& r, const std::string& out) {
  const bool composite = r.materials.size() > 1;
  const std::string& matrix = r.materials.front().name;
  const std::string loading = r.static_run ? fmt::format("{} static increment{}", r.steps, r.steps == 1 ? "" : "s")
                                           : fmt::format("{} steps of {:.4g} s", r.steps, r.explicit_run->dt);
  fmt::print("cobeam {}: {} particles, {} bonds, coordination {:.3f}, {} in {:.2f} s\n", COBEAM_VERSION,
             r.model.particles, r.model.bonds, r.model.coordination, loading, r.wall_seconds);
  fmt::print("macro CTE (1/K): x = {:.6g}, y = {:.6g}, z = {:.6g}   (bond CTE {:.6g}{})\n", r.cte.x(), r.cte.y(),
             r.cte.z(), r.matrix_cte, composite ? " of the matrix, " + matrix : std::string());
  if (r.fibre)
    fmt::print("composite CTE / matrix CTE: axial {:.4f}, transverse {:.4f}\n", r.fibre->axial_relative,
               r.fibre->transverse_relative);
  for (const cobeam::ProbeResult& p : r.probes) {
    const cobeam::ProbeValue& v = p.value;
    fmt::print(
        "probe {}: tr(sigma) = {:.4g} MPa, tr(sigma)/3 = {:.4g} MPa ({} particles within {:.3g} m, std of tr {:.3g} "
        "MPa)\n",
        p.name, v.first_invariant * 1e-6, v.mean * 1e-6, v.particles, v.radius, v.first_invariant_std * 1e-6);
  }
  fmt::print("results in {}/ (summary.json, series.csv, particles.pvd)\n", out);
}

// A resumable run (or its resumption) with its run.log: the results, or exit 4 when it was stopped.
template <class Work>
int run_logged(Work&& work, const std::string& out) {
  try {
    print_results(cobeam::run_with_log(work), out);
  } catch (const cobeam::RunInterrupted& e) {
    return report_interrupted(e, out);
  }
  return 0;
}

int run_command(const RunArgs& a) {
  apply_common_options(a);
  return run_logged([&] { return simulate_case(a, a.overrides, a.out, true); }, a.out);
}

// Continues the run in `a.out` from its checkpoint, with the case and options it was started with.
int resume_command(const RunArgs& a) {
  apply_common_options(a);
  cobeam::CaseRunOptions options;
  options.stop_at_step = a.stop_at_step;
  return run_logged([&] { return cobeam::resume_case_run(a.out, options); }, a.out);
}

int sweep_command(const RunArgs& a, const std::string& param, const std::string& values) {
  apply_common_options(a);
  const cobeam::config::Entry* key = cobeam::io::run_case_schema().find(param);
  const cobeam::SweepSettings settings{a.case_file, param,     cobeam::split_sweep_values(values),
                                       a.overrides, a.out, key != nullptr ? key->unit : ""};
  cobeam::SweepHooks hooks;
  hooks.validate = [&](const std::vector<std::string>& overrides) {
    (void)cobeam::io::read_run_case(a.case_file, overrides);
  };
  hooks.run = [&](const std::vector<std::string>& overrides, const std::filesystem::path& dir) {
    return cobeam::io::summary_json(simulate_case(a, overrides, dir.string()));
  };
  const nlohmann::json record = cobeam::run_sweep(settings, hooks);
  auto cell = [](const nlohmann::json& v) { return v.is_number() ? fmt::format("{:.6g}", v.get<double>()) : "-"; };
  for (const auto& r : record["runs"]) {
    const auto& x = r["results"];
    std::string line =
        fmt::format("run {}/{}: {} = {}: CTE (1/K) x = {}, y = {}, z = {}", r["index"].get<std::size_t>(),
                    record["total"].get<std::size_t>(), param, r["value"].get<std::string>(), cell(x["cte_x_per_K"]),
                    cell(x["cte_y_per_K"]), cell(x["cte_z_per_K"]));
    if (x["cte_axial_relative"].is_number())
      line += fmt::format("; / matrix CTE: axial {}, transverse {}", cell(x["cte_axial_relative"]),
                          cell(x["cte_transverse_relative"]));
    fmt::print("{}\n", line);
  }
  fmt::print("sweep results in {}/ (sweep.csv, sweep.json, run_*/); plot: tools/plot_sweep.py {}\n", a.out, a.out);
  return 0;
}

int calibrate_command(const RunArgs& a) {
  apply_common_options(a);
  cobeam::io::CalibrationCase cc = cobeam::io::read_calibration_case(a.case_file, a.overrides);
  const auto j = cobeam::run_calibration(cc.settings, a.out, cc.config.resolved());
  for (const auto& [name, m] : j["materials"].items()) {
    if (m.contains("check"))
      fmt::print(
          "{}: E_mu = {:.6g} Pa, r_mu = {:.5f} (nu_mu {:g})  ->  E = {:.5g} Pa ({:+.3f} %), nu = {:.4f} ({:+.4f}); "
          "reachable nu [{:.3f}, {:.3f}], {} tensile evaluations\n",
          name, m["micro"]["youngs_modulus"].get<double>(), m["micro"]["radius_ratio"].get<double>(),
          m["micro"]["poisson_ratio"].get<double>(), m["check"]["youngs_modulus"].get<double>(),
          100 * m["error"]["youngs_modulus_relative"].get<double>(), m["check"]["poisson_ratio"].get<double>(),
          m["error"]["poisson_ratio"].get<double>(), m["reachable_poisson_ratio"][0].get<double>(),
          m["reachable_poisson_ratio"][1].get<double>(), m["iterations"].get<int>());
    if (m.contains("conductivity_check")) {
      const auto& k = m["conductivity_check"];
      fmt::print("{}: lambda_mu = {:.6g} W/(m K)  ->  lambda = {:.5g} W/(m K) ({:+.2e} %), x {:.5g}, y {:.5g}, z {:.5g}\n",
                 name, m["micro"]["conductivity"].get<double>(), k["conductivity"].get<double>(),
                 100 * m["error"]["conductivity_relative"].get<double>(), k["conductivity_xyz"][0].get<double>(),
                 k["conductivity_xyz"][1].get<double>(), k["conductivity_xyz"][2].get<double>());
    }
  }
  fmt::print("calibration written to {}/calibration.json\n", a.out);
  return 0;
}

// `cobeam fem`: the case's continuum twin through gmsh and CalculiX; with --compare, the DEM run's
// values beside it (the probes then averaged over the DEM run's own radii).
int fem_command(const RunArgs& a, cobeam::fem::Options o, const std::string& compare) {
  apply_common_options(a);
  const cobeam::io::RunCase rc = cobeam::io::read_run_case(a.case_file, a.overrides);
  nlohmann::json dem;
  if (!compare.empty()) {
    std::ifstream in(std::filesystem::path(compare) / "summary.json");
    if (!in) throw cobeam::UserError(fmt::format("--compare {}: no summary.json there (a finished run folder)", compare));
    dem = nlohmann::json::parse(in);
    if (o.probe_diameter == 0) o.probe_diameter = 2 * dem["mean_radius"].get<double>();
    if (dem.contains("gauge_length"))
      o.gauge_length = cobeam::Vec3(dem["gauge_length"]["x"].get<double>(), dem["gauge_length"]["y"].get<double>(),
                                    dem["gauge_length"]["z"].get<double>());
  }
  nlohmann::json j = cobeam::fem::run(rc.settings, rc.config.resolved(), o, a.out);
  fmt::print("fem: {} elements; CTE (1/K) x = {:.6g}, y = {:.6g}, z = {:.6g}\n", j["mesh"]["elements"].get<long>(),
             j["cte"]["x"].get<double>(), j["cte"]["y"].get<double>(), j["cte"]["z"].get<double>());
  if (!dem.is_null()) {
    // One row: the FE value at `fe_at` beside the DEM's at `dem_at` (the same key unless given).
    auto row = [&](const std::string& label, const nlohmann::json::json_pointer& fe_at,
                   std::optional<nlohmann::json::json_pointer> dem_at = std::nullopt) {
      const nlohmann::json::json_pointer at_dem = dem_at.value_or(fe_at);
      if (!j.contains(fe_at) || !dem.contains(at_dem) || j[fe_at].is_null() || dem[at_dem].is_null()) return;
      const double f = j[fe_at].get<double>(), d = dem[at_dem].get<double>();
      fmt::print("  {:<32} DEM {:>12.6g}   FEM {:>12.6g}   DEM/FEM - 1 = {:+.2f} %\n", label, d, f, 100 * (d / f - 1));
      j["compare"][label] = {{"dem", d}, {"fem", f}, {"relative", d / f - 1}};
    };
    for (const char* axis : {"x", "y", "z"}) row(fmt::format("cte_{}", axis), nlohmann::json::json_pointer(fmt::format("/cte/{}", axis)));
    row("cte_axial_relative", "/cte_axial_relative"_json_pointer);
    row("cte_transverse_relative", "/cte_transverse_relative"_json_pointer);
    // The same two against the FE field read as the DEM reads its own, on its face layers' planes.
    row("cte_axial_relative (gauge)", "/at_gauge/cte_axial_relative"_json_pointer, "/cte_axial_relative"_json_pointer);
    row("cte_transverse_relative (gauge)", "/at_gauge/cte_transverse_relative"_json_pointer,
        "/cte_transverse_relative"_json_pointer);
    std::vector<std::string> probes;
    if (j.contains("probes"))
      for (auto it = j["probes"].begin(); it != j["probes"].end(); ++it) probes.push_back(it.key());
    for (const std::string& name : probes)
      row("probe " + name + " trace", nlohmann::json::json_pointer("/probes/" + name + "/trace"));
    j["compare_run"] = compare;
    cobeam::write_json_atomically(std::filesystem::path(a.out) / "summary.json", j);
  }
  fmt::print("results in {}/ (summary.json; the mesh, deck and CalculiX files)\n", a.out);
  return 0;
}

// The report of `pack` and `info`: size, fractions, radii, coordination (bulk and surface), the
// coordination histogram, the largest overlap and the fabric anisotropy.
void print_packing_stats(const cobeam::Packing& packing, double gap_tolerance) {
  const cobeam::PackingStats st = cobeam::packing_stats(packing, gap_tolerance);
  fmt::print("{} particles in [{:g}, {:g}] x [{:g}, {:g}] x [{:g}, {:g}] m\n", st.particles, packing.box.lo.x(),
             packing.box.hi.x(), packing.box.lo.y(), packing.box.hi.y(), packing.box.lo.z(), packing.box.hi.z());
  if (std::isfinite(st.bulk_packing_fraction))
    fmt::print("packing fraction {:.4f} overall, {:.4f} in the bulk ({} centres deeper than {:.3g} m)\n",
               st.packing_fraction, st.bulk_packing_fraction, st.bulk_particles, st.surface_depth);
  else
    fmt::print("packing fraction {:.4f} overall; the bulk's is not measured: {} centres lie deeper than {:.3g} m, "
               "fewer than the {} it needs\n",
               st.packing_fraction, st.bulk_particles, st.surface_depth, cobeam::PackingStats::min_bulk_particles);
  fmt::print("radius mean {:.4g} m, min {:.4g}, max {:.4g}, std/mean {:.3f}\n", st.radius_mean, st.radius_min,
             st.radius_max, st.radius_std / st.radius_mean);
  fmt::print(
      "at gap tolerance {:.4g} m ({:.4g} mean diameters): coordination {:.3f} (bulk {:.3f}, surface layer {:.3f})\n",
      gap_tolerance, gap_tolerance / (2 * st.radius_mean), st.coordination, st.bulk_coordination,
      st.surface_coordination);
  std::string hist;
  for (std::size_t k = 0; k < st.coordination_histogram.size(); ++k)
    if (st.coordination_histogram[k]) hist += fmt::format(" {}:{}", k, st.coordination_histogram[k]);
  fmt::print("coordination histogram (bonds:particles):{}\n", hist);
  fmt::print("largest overlap {:.3g} (of R_i + R_j); fabric eigenvalues {:.4f} {:.4f} {:.4f} (isotropic: 1/3 each)\n",
             st.largest_overlap, st.fabric_eigenvalues[0], st.fabric_eigenvalues[1], st.fabric_eigenvalues[2]);
}

int pack_command(const RunArgs& a, const std::string& file) {
  apply_common_options(a);
  const cobeam::io::PackingCase pc = cobeam::io::read_packing_case(a.case_file, a.overrides);
  std::string provenance;
  const cobeam::Packing packing = cobeam::make_packing(pc.packing, &provenance);
  std::string comment =
      fmt::format("made by cobeam {} pack from {} (source {})", COBEAM_VERSION, a.case_file, pc.packing.source_name);
  if (!provenance.empty()) comment += "; " + provenance;
  cobeam::write_packing(file, packing, comment);
  print_packing_stats(packing, cobeam::model_build_options(packing, pc.bonding, true).gap_tolerance);
  fmt::print("written to {}\n", file);
  return 0;
}

int info_command(const std::string& file, const cobeam::BondingSettings& bonding) {
  const cobeam::Packing packing = cobeam::read_packing(file);
  print_packing_stats(packing, cobeam::model_build_options(packing, bonding, true).gap_tolerance);
  return 0;
}

int tensile_command(const RunArgs& a) {
  apply_common_options(a);
  cobeam::io::TensileCase tc = cobeam::io::read_tensile_case(a.case_file, a.overrides);
  const auto& s = tc.settings;
  const auto start = std::chrono::steady_clock::now();
  const cobeam::Packing packing = cobeam::make_packing(s.packing);
  const cobeam::ModelBuildOptions build =
      cobeam::model_build_options(packing, s.bonding, s.correct_density_for_packing_fraction);
  const cobeam::MacroMeasurement m = cobeam::measure_macro(packing, s.material, build, s.options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j;
  j["version"] = COBEAM_VERSION;
  j["packing"] = cobeam::packing_record(packing, s.material, build);
  j["micro"] = {{"youngs_modulus", s.material.youngs_modulus_micro},
                {"radius_ratio", s.material.radius_ratio},
                {"poisson_ratio", s.material.poisson_ratio_micro}};
  j["youngs_modulus"] = m.mean_youngs_modulus();
  j["poisson_ratio"] = m.mean_poisson_ratio();
  j["youngs_modulus_xyz"] = {m.youngs_modulus.x(), m.youngs_modulus.y(), m.youngs_modulus.z()};
  j["poisson_ratio_xyz"] = {m.poisson_ratio.x(), m.poisson_ratio.y(), m.poisson_ratio.z()};
  for (const cobeam::Vec3& e : m.strain) j["strain_xyz"].push_back({e.x(), e.y(), e.z()});
  j["converged"] = m.converged;
  j["wall_seconds"] = seconds;
  j["case"] = tc.config.resolved();
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) throw cobeam::UserError(fmt::format("cannot create output folder '{}': {}", a.out, ec.message()));
  cobeam::write_json_atomically(std::filesystem::path(a.out) / "tensile.json", j);
  fmt::print(
      "{} particles: E = {:.5g} Pa (x {:.5g}, y {:.5g}, z {:.5g}), nu = {:.4f} (x {:.4f}, y {:.4f}, z {:.4f}) "
      "in {:.1f} s\n",
      packing.size(), m.mean_youngs_modulus(), m.youngs_modulus.x(), m.youngs_modulus.y(), m.youngs_modulus.z(),
      m.mean_poisson_ratio(), m.poisson_ratio.x(), m.poisson_ratio.y(), m.poisson_ratio.z(), seconds);
  return 0;
}

// A number option that must be finite and above `min` (or at least `min` when `inclusive`).
CLI::Validator finite_number(double min, bool inclusive) {
  const std::string bound = fmt::format("{} {:g}", inclusive ? ">=" : ">", min);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(v) || (inclusive ? v < min : v <= min))
          return fmt::format("must be a finite number {}, not {}", bound, text);
        return {};
      },
      "NUMBER " + bound);
}

}  // namespace

// The options every case-reading subcommand takes.
static void add_case_options(CLI::App* cmd, RunArgs& args, const std::string& out_help) {
  cmd->add_option("case", args.case_file, "Case file (TOML)")->required();
  cmd->add_option("--out", args.out, out_help)->capture_default_str();
  cmd->add_option("--threads", args.threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--set", args.overrides, "Override a case key: --set dynamics.duration=1e-3 (repeatable)");
  cmd->add_flag("--quiet", args.quiet, "Only warnings and errors on the terminal");
}

int main(int argc, char** argv) {
  CLI::App app{"cobeam: DEM of bonded spheres (cohesive beams) for thermo-mechanics and thermal damage"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(COBEAM_VERSION));

  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run a case: cobeam run CASE.toml [--out DIR]");
  add_case_options(run_cmd, run, "Output folder (created)");
  run_cmd
      ->add_option("--max-steps", run.max_steps,
                   "Stop after N steps (trial or timing runs; summary.json says truncated)")
      ->check(CLI::PositiveNumber);
  run_cmd
      ->add_option("--stop-at-step", run.stop_at_step,
                   "Write a checkpoint after step N and stop, as Ctrl-C would (exit code 4; then cobeam resume DIR)")
      ->check(CLI::PositiveNumber);

  RunArgs resume;
  CLI::App* resume_cmd =
      app.add_subcommand("resume", "Continue a stopped run from its checkpoint: cobeam resume DIR [--threads N]");
  resume_cmd->add_option("dir", resume.out, "The run folder")->required();
  resume_cmd->add_option("--threads", resume.threads, "OpenMP threads (default: all cores)")
      ->check(CLI::NonNegativeNumber);
  resume_cmd->add_option("--stop-at-step", resume.stop_at_step, "Checkpoint after step N and stop again")
      ->check(CLI::PositiveNumber);
  resume_cmd->add_flag("--quiet", resume.quiet, "Only warnings and errors on the terminal");

  RunArgs sweep;
  std::string sweep_param, sweep_values;
  CLI::App* sweep_cmd = app.add_subcommand(
      "sweep", "Run a case once per value of one key: cobeam sweep CASE.toml --param KEY --values v1,v2,...");
  add_case_options(sweep_cmd, sweep,
                   "Output folder (created): sweep.csv, sweep.json and one run_<index>_<value>/ per value");
  sweep_cmd->add_option("--param", sweep_param, "The case key to sweep, e.g. materials.inclusion.cte")->required();
  sweep_cmd
      ->add_option("--values", sweep_values, "Comma-separated values (TOML), e.g. 1e-6,1e-5; all are validated first")
      ->required();
  sweep_cmd->add_option("--max-steps", sweep.max_steps, "Stop each run after N steps (trial or timing runs)")
      ->check(CLI::PositiveNumber);

  RunArgs cal;
  CLI::App* cal_cmd = app.add_subcommand("calibrate", "Find E_mu and r_mu for the macro E and nu of each material, and lambda_mu for its conductivity");
  add_case_options(cal_cmd, cal, "Output folder (created): calibration.json");

  RunArgs ten;
  CLI::App* ten_cmd =
      app.add_subcommand("tensile", "Measure E and nu of the case's material (micro parameters given) along x, y, z");
  add_case_options(ten_cmd, ten, "Output folder (created): tensile.json");

  RunArgs fem;
  cobeam::fem::Options fem_options;
  std::string fem_compare;
  CLI::App* fem_cmd = app.add_subcommand(
      "fem", "Solve the case's continuum twin (macro E, nu, alpha; free and symmetric faces) with gmsh and CalculiX");
  add_case_options(fem_cmd, fem, "Output folder (created): summary.json, model.geo, mesh.inp, job.inp, job.dat");
  fem_cmd->add_option("--mesh-size", fem_options.mesh_size, "Largest node spacing, m (default: shortest box edge / 20)")
      ->check(finite_number(0.0, false));
  fem_cmd->add_option("--order", fem_options.order, "Element order: 1 (C3D4) or 2 (C3D10)")
      ->capture_default_str()
      ->check(CLI::IsMember({1, 2}));
  fem_cmd->add_option("--probe-diameter", fem_options.probe_diameter,
                      "Mean particle diameter the probes' radii count in, m (default: the compared run's, or "
                      "estimated from the packing keys)")
      ->check(finite_number(0.0, false));
  fem_cmd->add_option("--compare", fem_compare, "A DEM run folder of the same case: its values beside the FE ones");
  fem_cmd
      ->add_option("--refine", fem_options.refine_levels,
                   "Up to N mesh levels, each 1.25 times finer, until the CTEs and probes change by less than "
                   "--refine-tolerance")
      ->capture_default_str()
      ->check(CLI::Range(1, 10));
  fem_cmd->add_option("--refine-tolerance", fem_options.refine_tolerance, "Relative change that ends the refinement")
      ->capture_default_str()
      ->check(finite_number(0.0, false));

  RunArgs pack;
  std::string pack_file;
  CLI::App* pack_cmd = app.add_subcommand("pack", "Make the case's packing and write it as a packing file");
  pack_cmd->add_option("case", pack.case_file, "Case file (TOML)")->required();
  pack_cmd
      ->add_option("--out", pack_file,
                   "Packing file to write: text, or binary when the name ends in .cbp (docs/packing-format.md)")
      ->required();
  pack_cmd->add_option("--set", pack.overrides, "Override a case key (repeatable)");
  pack_cmd->add_flag("--quiet", pack.quiet, "Only warnings and errors on the terminal");

  std::string info_file;
  cobeam::BondingSettings info_bonding;
  double info_coordination = 0;
  CLI::App* info_cmd = app.add_subcommand("info", "Statistics of a packing file");
  info_cmd->add_option("packing", info_file, "Packing file")->required();
  info_cmd->add_option("--gap-tolerance", info_bonding.gap_tolerance, "Gap tolerance in mean diameters")
      ->capture_default_str()
      ->check(finite_number(0.0, true));
  info_cmd->add_option("--coordination", info_coordination, "Target coordination (sets the gap tolerance)")
      ->check(finite_number(0.0, false));

  CLI::App* schema_cmd = app.add_subcommand(
      "schema", "Print every case key (type, unit, default, range) as the Markdown of docs/input.md");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return run_command(run);
    if (*resume_cmd) return resume_command(resume);
    if (*sweep_cmd) return sweep_command(sweep, sweep_param, sweep_values);
    if (*cal_cmd) return calibrate_command(cal);
    if (*ten_cmd) return tensile_command(ten);
    if (*pack_cmd) return pack_command(pack, pack_file);
    if (*fem_cmd) return fem_command(fem, fem_options, fem_compare);
    if (*info_cmd) {
      if (info_coordination > 0) info_bonding.coordination = info_coordination;
      return info_command(info_file, info_bonding);
    }
    if (*schema_cmd) {
      std::fputs(cobeam::io::run_case_schema().markdown_reference().c_str(), stdout);
      return 0;
    }
  } catch (const cobeam::UserError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 3;
  }
  return 0;
}

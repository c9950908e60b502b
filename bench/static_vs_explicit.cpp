// Wall time and memory to equilibrium: the static solver against damped explicit relaxation to the
// same residual, for three problems on a 0.1 m cube:
//   cte        silica (examples/01_silica_cte): symmetric x/y/z_min faces, uniform dT = 10 K
//   composite  alumina with a metal fibre along x (examples/04_composite_stress), same loading
//   tensile    silica, the calibration's tensile test along x (strain 1e-4)
// One problem and one solver per process, so that the peak memory is that solver's. Prints one
// JSON line. bench/static_vs_explicit.sh runs the sizes, repeats and the table of medians.
//
// Usage: static_vs_explicit --case cte|composite|tensile --solver explicit|static
//                           (--sites N | --packing file) [--tolerance 1e-5] [--max-steps S]
// --max-steps stops an explicit relaxation early (not converged): its seconds / steps is then the
// cost of a step, for sizes where relaxing to the end takes hours.
// The packing is the jittered FCC lattice of `--sites` sites per edge (about N^3 / 2 particles),
// or a packing file (text or .cbp, e.g. a Lubachevsky-Stillinger one from `cobeam pack`).
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/calibrate/tensile_test.hpp"
#include "cobeam/measure/face_measure.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_binary.hpp"
#include "cobeam/solver/static_solver.hpp"
#include "cobeam/solver/timestep.hpp"
#include "cobeam/solver/verlet.hpp"

#include "bench_clock.hpp"

using namespace cobeam;

namespace {

using bench::now;
using bench::peak_rss_mib;

Material silica() {
  Material m;
  m.name = "silica";
  m.density = 2200;
  m.youngs_modulus_micro = 220e9;
  m.radius_ratio = 0.722;
  m.poisson_ratio_micro = 0.3;
  m.cte = 2.25e-5;
  return m;
}

Material alumina() {
  Material m;
  m.name = "alumina";
  m.density = 3900;
  m.youngs_modulus_micro = 2.7904e12;
  m.radius_ratio = 0.50396;
  m.cte = 7.5e-6;
  return m;
}

Material metal() {
  Material m;
  m.name = "metal";
  m.density = 2700;
  m.youngs_modulus_micro = 2.1155e12;
  m.radius_ratio = 0.30156;
  m.cte = 2.25e-5;
  return m;
}

/// Max |F| over free translations / mean bond force: the tensile test's measure.
double residual_measure(const Model& m) {
  double max_force = 0, bond_force = 0;
  for (const Vec3& f : m.particles.force) max_force = std::max(max_force, f.norm());
  for (const Vec3& f : m.bonds.force_on_i) bond_force += f.norm();
  bond_force /= static_cast<double>(m.bonds.size());
  return bond_force > 0 ? max_force / bond_force : 0.0;
}

struct Run {
  double seconds = 0, setup_seconds = 0, residual = 0;
  long long steps = 0;
  int newton = 0, linear = 0, levels = 0;
  double matrix_mib = 0, preconditioner_mib = 0;  // the static solver's own figures
  std::string multigrid;                          // nodes / blocks per level
  bool converged = false;
};

// Damped explicit relaxation as the tensile test does it: dt = 0.5 x critical estimate, local
// damping 0.7, the load ramped over 5 wave transits of the sample, then held until the residual
// measure (checked every 50 steps) is below the tolerance.
Run explicit_thermal(Model& m, Constraints& c, double dT, double tolerance, long long max_steps) {
  Run r;
  const double t0 = now();
  const double dt = 0.5 * estimate_critical_time_step(m).critical;
  const double transit_steps = m.box.size().maxCoeff() / (2.0 * m.particles.mean_radius()) / 0.5;
  const double ramp = 5 * transit_steps * dt;
  VerletIntegrator integrator(m, c, {DampingKind::local, 0.7}, PiecewiseLinear({0, ramp}, {0, dT}), dt);
  integrator.initialise();
  const auto ramp_steps = static_cast<long long>(std::ceil(ramp / dt));
  for (long long step = 1; step <= max_steps; ++step) {
    integrator.step();
    r.steps = step;
    if (step > ramp_steps && step % 50 == 0) {
      r.residual = residual_measure(m);
      if (r.residual < tolerance) {
        r.converged = true;
        break;
      }
    }
  }
  r.seconds = now() - t0;
  return r;
}

Run static_thermal(Model& m, const Constraints& c, double dT, double tolerance) {
  StaticOptions o;
  o.residual_tolerance = tolerance;
  const double t0 = now();
  m.particles.temperature.set_uniform(dT);
  const StaticResult s = solve_static(m, c, 0.0, o);
  Run r;
  r.seconds = now() - t0;
  r.setup_seconds = s.setup_seconds;
  r.residual = s.residual;
  r.newton = s.newton_iterations;
  r.linear = s.linear_iterations;
  r.levels = static_cast<int>(s.multigrid.nodes.size());
  r.matrix_mib = static_cast<double>(s.matrix_bytes) / (1 << 20);
  r.preconditioner_mib = static_cast<double>(s.preconditioner_bytes) / (1 << 20);
  r.converged = s.converged;
  for (std::size_t l = 0; l < s.multigrid.nodes.size(); ++l)
    r.multigrid += (l ? ", " : "") + std::to_string(s.multigrid.nodes[l]) + "/" + std::to_string(s.multigrid.blocks[l]);
  return r;
}

int usage() {
  std::fprintf(stderr,
               "usage: static_vs_explicit --case cte|composite|tensile --solver explicit|static "
               "(--sites N | --packing file) [--tolerance 1e-5] [--max-steps S]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string problem, solver, packing_file;
  int sites = 0;
  double tolerance = 1e-5;
  long long max_steps = 2000000;
  for (int a = 1; a + 1 < argc; a += 2) {
    const std::string key = argv[a], value = argv[a + 1];
    if (key == "--case")
      problem = value;
    else if (key == "--solver")
      solver = value;
    else if (key == "--sites")
      sites = std::stoi(value);
    else if (key == "--packing")
      packing_file = value;
    else if (key == "--tolerance")
      tolerance = std::stod(value);
    else if (key == "--max-steps")
      max_steps = std::stoll(value);
    else
      return usage();
  }
  if ((problem != "cte" && problem != "composite" && problem != "tensile") ||
      (solver != "explicit" && solver != "static") || (sites <= 0 && packing_file.empty()))
    return usage();

  Box box;
  box.hi = Vec3::Constant(0.1);
  const Packing packing =
      packing_file.empty() ? make_jittered_packing(box, sites, 0.05, 1) : read_packing(packing_file);
  std::vector<Material> materials{problem == "composite" ? alumina() : silica()};
  std::vector<std::uint8_t> phase(packing.size(), 0);
  if (problem == "composite") {
    materials.push_back(metal());
    const Vec3 c = packing.box.lo + 0.5 * packing.box.size();
    for (std::size_t k = 0; k < packing.size(); ++k) {
      const Vec3 d = packing.centre[k] - c;
      if (std::hypot(d.y(), d.z()) < 0.25 * packing.box.size().y()) phase[k] = 1;
    }
  }
  ModelBuildOptions build;
  build.gap_tolerance = 0.1 * 2.0 * packing.mean_radius();
  Model m = build_model(packing, materials, phase, build);
  const double model_mib = peak_rss_mib();

  Run r;
  double youngs = 0, poisson = 0;
  Vec3 cte = Vec3::Zero();
  if (problem == "tensile") {
    TensileOptions o;
    o.residual_tolerance = tolerance;
    o.max_steps = max_steps;
    if (solver == "static") o.solver = SolverKind::static_equilibrium;
    const double t0 = now();
    const TensileResult t = tensile_test(m, 0, o);
    r.seconds = now() - t0;
    r.residual = t.residual;
    r.steps = t.steps;
    r.newton = t.newton_iterations;
    r.linear = t.linear_iterations;
    r.converged = t.converged;
    youngs = t.youngs_modulus;
    poisson = t.poisson_ratio;
  } else {
    const double dT = 10;
    const FaceLayers layers = find_face_layers(m.particles, m.box, 2.0 * m.particles.mean_radius());
    std::array<FaceSettings, 6> faces;
    for (int f : {0, 2, 4}) faces[static_cast<std::size_t>(f)].kind = FaceKind::symmetric;
    Constraints c(faces, layers, m.particles.size());
    r = solver == "static" ? static_thermal(m, c, dT, tolerance) : explicit_thermal(m, c, dT, tolerance, max_steps);
    cte = macro_cte(measure_faces(m.particles, layers), dT);
  }
  int threads = 1;
#ifdef _OPENMP
  threads = omp_get_max_threads();
#endif
  std::printf(
      "{\"case\": \"%s\", \"solver\": \"%s\", \"particles\": %zu, \"bonds\": %zu, \"threads\": %d, "
      "\"tolerance\": %g, \"converged\": %s, \"residual\": %.3e, \"seconds\": %.3f, \"setup_seconds\": %.3f, "
      "\"steps\": %lld, \"newton\": %d, \"cg\": %d, \"levels\": %d, \"youngs_modulus\": %.8e, \"poisson_ratio\": %.8f, "
      "\"cte\": [%.8e, %.8e, %.8e], \"model_peak_mib\": %.1f, \"peak_mib\": %.1f, "
      "\"matrix_mib\": %.1f, \"preconditioner_mib\": %.1f, \"multigrid\": \"%s\"}\n",
      problem.c_str(), solver.c_str(), m.particles.size(), m.bonds.size(), threads, tolerance,
      r.converged ? "true" : "false", r.residual, r.seconds, r.setup_seconds, r.steps, r.newton, r.linear, r.levels,
      youngs, poisson, cte.x(), cte.y(), cte.z(), model_mib, peak_rss_mib(), r.matrix_mib, r.preconditioner_mib,
      r.multigrid.c_str());
  return r.converged ? 0 : 1;
}

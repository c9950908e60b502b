// The end-to-end FCC lattice benchmark (the problem is in fcc_problem.hpp):
// cobeam's explicit time loop on bench/peers/fcc_lattice.py's lattice, as the peers run it. Reads
// PREFIX.spheres (+ .info, .bonds), builds the model through Packing -> build_model (failing when
// the bonds are not exactly the generator's), sets the velocities and spins from the file, then
// runs warm-up steps and N timed VerletIntegrator::step() calls: no damping, no constraints, dt
// fixed at 1e-7 s. Prints one JSON line; bench/fcc_lattice.sh runs the sizes, threads and repeats.
//
// Usage: fcc_lattice --spheres PREFIX.spheres [--M m] [--steps N] [--warmup W] [--threads T]
//                    [--radius-ratio r]
// --M is checked against PREFIX.info; --threads sets the OpenMP team (default: OpenMP's);
// --radius-ratio defaults to sqrt(2/pi), the section giving the peers' normal stiffness E R.
#include <sys/resource.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/solver/verlet.hpp"
#include "fcc_problem.hpp"

#include "bench_clock.hpp"

using namespace cobeam;

namespace {

using bench::now;
using bench::peak_rss_mib;

int usage() {
  std::fprintf(stderr,
               "usage: fcc_lattice --spheres PREFIX.spheres [--M m] [--steps N] [--warmup W] [--threads T] "
               "[--radius-ratio r]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string spheres;
  int M = 0, threads = 0;
  long long steps = 100, warmup = 5;
  double radius_ratio = bench::fcc_radius_ratio;
  try {
    for (int a = 1; a < argc; a += 2) {
      const std::string key = argv[a];
      if (a + 1 >= argc) return usage();
      const std::string value = argv[a + 1];
      if (key == "--spheres")
        spheres = value;
      else if (key == "--M")
        M = std::stoi(value);
      else if (key == "--steps")
        steps = std::stoll(value);
      else if (key == "--warmup")
        warmup = std::stoll(value);
      else if (key == "--threads")
        threads = std::stoi(value);
      else if (key == "--radius-ratio")
        radius_ratio = std::stod(value);
      else
        return usage();
    }
  } catch (const std::exception&) {
    return usage();
  }
  if (spheres.empty() || steps <= 0 || warmup < 0 || threads < 0 || radius_ratio <= 0) return usage();

#ifdef _OPENMP
  if (threads > 0) {
    omp_set_dynamic(0);
    omp_set_num_threads(threads);
  }
  threads = omp_get_max_threads();
#else
  threads = 1;
#endif

  try {
    const double t0 = now();
    const bench::FccLattice lattice = bench::read_fcc_lattice(spheres);
    if (M > 0 && M != lattice.M) {
      std::fprintf(stderr, "fcc_lattice: --M %d but %s is M = %d\n", M, spheres.c_str(), lattice.M);
      return 1;
    }
    Model model = bench::build_fcc_model(lattice, radius_ratio);
    const std::array<FaceSettings, 6> free_faces{};
    Constraints none(free_faces, FaceLayers{}, model.particles.size());
    VerletIntegrator integrator(model, none, {DampingKind::none, 0.0}, PiecewiseLinear::constant(0.0), bench::fcc_dt);
    integrator.initialise();
    const double setup_seconds = now() - t0;

    // Energy before and after, outside the timed loop: with no damping it must stay put (a
    // sanity check that the problem is stable at this dt, not a measurement).
    const double energy0 = integrator.kinetic_energy() + integrator.elastic_energy();
    for (long long s = 0; s < warmup; ++s) integrator.step();
    const double t1 = now();
    for (long long s = 0; s < steps; ++s) integrator.step();
    const double seconds = now() - t1;
    const double energy1 = integrator.kinetic_energy() + integrator.elastic_energy();

    const double per_step = seconds / static_cast<double>(steps);
    const std::size_t bonds = model.bonds.size();
    std::printf(
        "{\"code\": \"cobeam\", \"M\": %d, \"particles\": %zu, \"bonds\": %zu, \"threads\": %d, \"steps\": %lld, "
        "\"seconds_per_step\": %.6e, \"bond_steps_per_s\": %.4e, \"peak_rss_mb\": %.1f, \"warmup_steps\": %lld, "
        "\"setup_seconds\": %.3f, \"radius_ratio\": %.6f, \"axial_stiffness\": %.6e, \"energy_change\": %.3e}\n",
        lattice.M, model.particles.size(), bonds, threads, steps, per_step, static_cast<double>(bonds) / per_step,
        peak_rss_mib(), warmup, setup_seconds, radius_ratio, model.bonds.axial_stiffness.front(),
        (energy1 - energy0) / energy0);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fcc_lattice: %s\n", e.what());
    return 1;
  }
}

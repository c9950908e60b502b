// Pass-by-pass timing of the explicit step on a large packing: the silica model
// of examples/01_silica_cte built from a packing file (Z = 6.2, Morton order, as `cobeam run` does),
// then, in interleaved rounds so that the machine's drift hits every variant alike, the median
// seconds of:
//   step            VerletIntegrator::step() (local damping 0.5, free faces, dT ramp)
//   10 steps / 10   ten step()s, per step
//   ahead 10 / 10   ten steps of which the first nine are step(false), per step
//   bond pass       compute_bond_loads
//   gather          gather_bond_loads
//   kick | drift    the first half kick and the drift as two loops (what step() does)
//   kick, drift     each alone
//   kick+drift      the same arithmetic in one loop (an earlier form of step())
//   gather | kick   gather_bond_loads, then the second half kick as its own loop
//   gather+kick     the same in one loop
//   gather+damp     the gather with local damping (0.5) in the same loop (an earlier form)
//   damp, damp | kick, damp+kick   the damping alone, then kick separate or in its loop (step())
//   gather again    the gather a second time in each round, a check on the first figure
// The loops here are copies of the integrator's, so that separate and fused can be timed in one
// process; the "step" line is the production code.
// Usage: step_passes PACKING [--rounds 7] [--coordination 6.2] [--only PASS,PASS...]
//   (--only: time just those passes; with one pass, also a workload for a sampling profiler:
//   perf record -e cpu-clock)
//   e.g. a 2 M packing: cobeam pack examples/01_silica_cte/case.toml --out fb2m.cbp
//        --set 'packing.source="force_biased"' --set packing.fb.particles=2000000
#include <algorithm>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "bench_clock.hpp"
#include "cobeam/core/parallel.hpp"
#include "cobeam/packing/bonding.hpp"
#include "cobeam/packing/packing_binary.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/verlet.hpp"

using namespace cobeam;

namespace {

void kick(Particles& p, double half) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.velocity[k] += (half / p.mass[k]) * p.force[k];
    p.angular_velocity[k] += (half / p.inertia[k]) * p.torque[k];
  }
}

void drift(Particles& p, double dt) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.position[k] += dt * p.velocity[k];
    p.orientation[k] = turned(p.orientation[k], dt * p.angular_velocity[k]);
  }
}

void kick_drift(Particles& p, double dt) {
  const double half = 0.5 * dt;
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    p.velocity[k] += (half / p.mass[k]) * p.force[k];
    p.angular_velocity[k] += (half / p.inertia[k]) * p.torque[k];
    p.position[k] += dt * p.velocity[k];
    p.orientation[k] = turned(p.orientation[k], dt * p.angular_velocity[k]);
  }
}

void gather_kick(const Model& m, Particles& p, double half) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    gather_particle(m.bonds, m.incidence, static_cast<std::size_t>(k), p.force[k], p.torque[k]);
    p.velocity[k] += (half / p.mass[k]) * p.force[k];
    p.angular_velocity[k] += (half / p.inertia[k]) * p.torque[k];
  }
}

void gather_damp(const Model& m, Particles& p, const Damping& damping) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    gather_particle(m.bonds, m.incidence, static_cast<std::size_t>(k), p.force[k], p.torque[k]);
    damp_particle(damping, p, static_cast<std::size_t>(k));
  }
}

void damp_kick(Particles& p, const Damping& damping, double half) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    damp_particle(damping, p, static_cast<std::size_t>(k));
    p.velocity[k] += (half / p.mass[k]) * p.force[k];
    p.angular_velocity[k] += (half / p.inertia[k]) * p.torque[k];
  }
}

void damp(Particles& p, const Damping& damping) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t k = 0; k < n; ++k) damp_particle(damping, p, static_cast<std::size_t>(k));
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: step_passes PACKING [--rounds R] [--coordination Z] [--only PASS,...]\n");
    return 2;
  }
  const std::string path = argv[1];
  int rounds = 7;
  double coordination = 6.2;
  std::string only;  // time only these passes (comma-separated names)
  for (int a = 2; a + 1 < argc; a += 2) {
    const std::string key = argv[a];
    if (key == "--rounds")
      rounds = std::stoi(argv[a + 1]);
    else if (key == "--coordination")
      coordination = std::stod(argv[a + 1]);
    else if (key == "--only")
      only = argv[a + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", key.c_str());
      return 2;
    }
  }
  const Packing packing = read_packing(path);
  BondingSettings bonding;
  bonding.coordination = coordination;
  bonding.locality_order = true;
  Material silica;  // examples/01_silica_cte
  silica.name = "silica";
  silica.density = 2200;
  silica.youngs_modulus_micro = 220e9;
  silica.radius_ratio = 0.722;
  silica.cte = 2.25e-5;
  Model m = build_model(packing, {silica}, std::vector<std::uint8_t>(packing.size(), 0),
                        model_build_options(packing, bonding, true, 1.0));
  Particles& p = m.particles;
  const double dt = 2.6e-8;  // about example 01's at this packing (0.5 x critical)
  const std::array<FaceSettings, 6> free_faces{};
  Constraints none(free_faces, FaceLayers{}, p.size());
  VerletIntegrator integrator(m, none, {DampingKind::local, 0.5}, PiecewiseLinear({0.0, 1e-5}, {0.0, 10.0}), dt);
  integrator.initialise();
  for (int s = 0; s < 20; ++s) integrator.step();  // warm, and bonds off their rest state
  std::printf("%zu particles, %zu bonds, %d rounds; median seconds per call\n", p.size(), m.bonds.size(), rounds);

  struct Pass {
    const char* name;
    std::function<void()> run;
    std::vector<double> seconds;
    int calls = 1;  // steps per run: the figures are per step
  };
  const double half = 0.5 * dt;
  std::vector<Pass> passes = {
      {"step", [&] { integrator.step(); }, {}},
      {"10 steps / 10",
       [&] {
         for (int k = 0; k < 10; ++k) integrator.step();
       },
       {},
       10},
      {"ahead 10 / 10",
       [&] {  // 9 steps with the next first kick joined to the last pass
         for (int k = 0; k < 10; ++k) integrator.step(k == 9);
       },
       {},
       10},
      {"step's passes",
       [&] {
         kick(p, half), drift(p, dt);
         compute_bond_loads(p, m.bonds, {});
         gather_bond_loads(m.bonds, m.incidence, p);
         damp_kick(p, {DampingKind::local, 0.5}, half);
       },
       {}},
      {"bond pass", [&] { compute_bond_loads(p, m.bonds, {}); }, {}},
      {"gather", [&] { gather_bond_loads(m.bonds, m.incidence, p); }, {}},
      {"kick | drift", [&] { kick(p, half), drift(p, dt); }, {}},
      {"kick", [&] { kick(p, half); }, {}},
      {"drift", [&] { drift(p, dt); }, {}},
      {"kick+drift", [&] { kick_drift(p, dt); }, {}},
      {"gather | kick", [&] { gather_bond_loads(m.bonds, m.incidence, p), kick(p, half); }, {}},
      {"gather+kick", [&] { gather_kick(m, p, half); }, {}},
      {"gather+damp",
       [&] {
         gather_damp(m, p, {DampingKind::local, 0.5});
       },
       {}},
      {"damp",
       [&] {
         damp(p, {DampingKind::local, 0.5});
       },
       {}},
      {"damp | kick",
       [&] {
         damp(p, {DampingKind::local, 0.5}), kick(p, half);
       },
       {}},
      {"damp+kick",
       [&] {
         damp_kick(p, {DampingKind::local, 0.5}, half);
       },
       {}},
      {"gather again", [&] { gather_bond_loads(m.bonds, m.incidence, p); }, {}},
  };
  // Every pass starts from the same state (the particles and the bond buffers after the warm-up
  // steps), so that data-dependent costs (signs of velocities, angles) are those of a real step.
  // Each round starts one pass later, so that no pass always follows the same one.
  if (!only.empty()) {  // keep the passes named in the comma-separated list
    std::vector<std::string> names;
    for (std::size_t at = 0; at <= only.size();) {
      const std::size_t comma = std::min(only.find(',', at), only.size());
      names.push_back(only.substr(at, comma - at));
      at = comma + 1;
    }
    std::erase_if(passes,
                  [&](const Pass& pass) { return std::find(names.begin(), names.end(), pass.name) == names.end(); });
    if (passes.empty()) {
      std::fprintf(stderr, "--only %s: no such pass\n", only.c_str());
      return 2;
    }
  }
  const Particles particles0 = p;
  const Bonds bonds0 = m.bonds;
  for (int r = 0; r < rounds; ++r)
    for (std::size_t q = 0; q < passes.size(); ++q) {
      Pass& pass = passes[(q + static_cast<std::size_t>(r)) % passes.size()];
      p = particles0;
      m.bonds.force_on_i = bonds0.force_on_i;
      m.bonds.moment_on_i = bonds0.moment_on_i;
      m.bonds.moment_on_j = bonds0.moment_on_j;
      const double t0 = bench::now();
      pass.run();
      pass.seconds.push_back((bench::now() - t0) / pass.calls);
    }
  for (const Pass& pass : passes)
    std::printf("%-14s %9.4f s   %6.2f ns/bond\n", pass.name, median(pass.seconds),
                median(pass.seconds) / static_cast<double>(m.bonds.size()) * 1e9);
  return 0;
}

// Google Benchmark of the force evaluation's two passes on the FCC benchmark lattice (M = 40:
// 32 000 spheres, 182 520 bonds; fcc_problem.hpp), with 1 and 2 OpenMP threads, and the serial
// reference loops of reference_kernel.hpp in the same binary, so the speed-up comes out of one
// run: the table at the end divides each reference time by the production time. Also one whole
// VerletIntegrator::step() (no damping, no constraints), and the same step with heat conduction
// (temperature.source = "conduction", every face insulated: the conduction pass, its update and
// the bond kernel reading a per-particle field), whose ratio to the plain step is the pass's cost.
//
// Counters: items = bonds (items_per_second = bonds/s; time_per_bond, in s in the JSON output),
// bytes = the byte model below (bytes_per_second, in 2^30 B/s on the console).
// The lattice: built in-process (fcc_problem.cpp; COBEAM_FCC_M=m for another size) or read from
// bench/peers/fcc_lattice.py's files with COBEAM_FCC_SPHERES=PREFIX.spheres. Before timing, 20 undamped steps
// bend and twist the bonds (the undeformed state would take the kernel's zero-angle shortcut).
//
// Byte model (compulsory traffic: every array element the pass touches counted once per call, as
// if the particle data each bond reads again were always cached; Vec3 24 B, Quat 32 B):
//   bond pass, per bond   reads  law 1 + broken 1 + i, j 8 + rest_length, cte 16
//                                + axial, bending, torsion stiffness 24 + axis 24     =  74 B
//                         writes force_on_i, moment_on_i, moment_on_j                 =  72 B
//              per particle reads position 24 + orientation 32                        =  56 B
//   gather,    per bond   reads force_on_i, moment_on_i, moment_on_j (once, though force_on_i
//                         is used by both ends) 72 + the j end's incidence entry 4       =  76 B
//                         (a particle's i-end bonds are a contiguous range, not listed)
//              per particle reads i_begin, j_offsets 8, writes force 24 + torque 24   =  56 B
// Not counted: write-allocate reads of the written lines, re-reads of particles that fell out of
// cache (both real DRAM traffic, so GB/s here is a lower bound of the bus's). The step reports
// items only. The reference loops touch the same arrays, so they use the same model.
//
// Usage: kernels [Google Benchmark flags], e.g. --benchmark_filter=bond --benchmark_repetitions=3
//        --benchmark_out=kernels.json --benchmark_out_format=json
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "cobeam/core/parallel.hpp"
#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/solver/verlet.hpp"
#include "cobeam/thermal/conduction.hpp"
#include "cobeam/thermal/conduction_source.hpp"
#include "cobeam/thermal/thermal_network.hpp"
#include "fcc_problem.hpp"
#include "reference_kernel.hpp"

using namespace cobeam;

namespace {

constexpr double bond_pass_bytes_per_bond = 74 + 72;
constexpr double bond_pass_bytes_per_particle = 56;
constexpr double gather_bytes_per_bond = 76;
constexpr double gather_bytes_per_particle = 56;

std::optional<Model> fixture;  // the deformed lattice, built once in main

// The requested team for every parallel loop: the threshold is 1 so that "2 threads" means two
// threads in every loop whatever the lattice size (at M = 40 every loop exceeds the default 4096).
void use_threads(int n) {
#ifdef _OPENMP
  omp_set_dynamic(0);
  omp_set_num_threads(n);
#else
  (void)n;
#endif
  set_parallel_min_items(1);
}

void set_counters(benchmark::State& state, double bytes_per_call) {
  const double bonds = static_cast<double>(fixture->bonds.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(fixture->bonds.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes_per_call));
  state.counters["time_per_bond"] =
      benchmark::Counter(bonds, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

double bond_pass_bytes(const Model& m) {
  return bond_pass_bytes_per_bond * static_cast<double>(m.bonds.size()) +
         bond_pass_bytes_per_particle * static_cast<double>(m.particles.size());
}
double gather_bytes(const Model& m) {
  return gather_bytes_per_bond * static_cast<double>(m.bonds.size()) +
         gather_bytes_per_particle * static_cast<double>(m.particles.size());
}

void BM_bond_kernel(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  Model& m = *fixture;
  for (auto _ : state) {
    compute_bond_loads(m.particles, m.bonds, {});
    benchmark::ClobberMemory();
  }
  set_counters(state, bond_pass_bytes(m));
}

void BM_bond_kernel_reference(benchmark::State& state) {
  Model& m = *fixture;
  for (auto _ : state) {
    bench::reference_bond_loads(m.particles, m.bonds);
    benchmark::ClobberMemory();
  }
  set_counters(state, bond_pass_bytes(m));
}

void BM_gather(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  Model& m = *fixture;
  for (auto _ : state) {
    gather_bond_loads(m.bonds, m.incidence, m.particles);
    benchmark::ClobberMemory();
  }
  set_counters(state, gather_bytes(m));
}

void BM_gather_reference(benchmark::State& state) {
  Model& m = *fixture;
  for (auto _ : state) {
    bench::reference_gather(m.bonds, m.incidence, m.particles);
    benchmark::ClobberMemory();
  }
  set_counters(state, gather_bytes(m));
}

void BM_verlet_step(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  Model m = *fixture;  // the step moves the particles: leave the shared lattice as it is
  const std::array<FaceSettings, 6> free_faces{};
  Constraints none(free_faces, FaceLayers{}, m.particles.size());
  VerletIntegrator integrator(m, none, {DampingKind::none, 0.0}, PiecewiseLinear::constant(0.0), bench::fcc_dt);
  integrator.initialise();
  for (auto _ : state) {
    integrator.step();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.bonds.size()));
  state.counters["time_per_bond"] = benchmark::Counter(
      static_cast<double>(m.bonds.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The conduction pass alone: every particle's heat from its bonds, at a non-uniform field.
void BM_bond_heat_flow(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  const Model& m = *fixture;
  ThermalNetwork network = build_thermal_network(m, std::vector<ThermalMaterial>(m.materials.size(), {30.0, 880.0}));
  std::vector<double> temperature(m.particles.size()), heat(m.particles.size());
  for (std::size_t k = 0; k < temperature.size(); ++k) temperature[k] = 1e-3 * static_cast<double>(k % 1000);
  for (auto _ : state) {
    bond_heat_flow(m, network, temperature, heat);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.bonds.size()));
}

// A fixed non-uniform field, set at every evaluation as the conduction source sets its own: the
// step's cost of a per-particle temperature without the conduction pass.
class FixedField final : public TemperatureSource {
 public:
  explicit FixedField(std::size_t n) : values_(n) {
    for (std::size_t k = 0; k < n; ++k) values_[k] = 1e-3 * static_cast<double>(k % 1000);
  }
  void apply(double, Particles& particles) override { particles.temperature.assign_per_particle(values_); }
  double settled_time() const override { return 0; }
  std::string describe() const override { return "fixed field"; }

 private:
  std::vector<double> values_;
};

// Steps of the fixture's copy `m` with this temperature source: free faces, no damping.
void time_steps(benchmark::State& state, Model& m, std::shared_ptr<TemperatureSource> temperature) {
  const std::array<FaceSettings, 6> free_faces{};
  Constraints none(free_faces, FaceLayers{}, m.particles.size());
  VerletIntegrator integrator(m, none, {DampingKind::none, 0.0}, std::move(temperature), bench::fcc_dt);
  integrator.initialise();
  for (auto _ : state) {
    integrator.step();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.bonds.size()));
}

void BM_verlet_step_field(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  Model m = *fixture;
  time_steps(state, m, std::make_shared<FixedField>(m.particles.size()));
}

void BM_verlet_step_conduction(benchmark::State& state) {
  use_threads(static_cast<int>(state.range(0)));
  Model m = *fixture;
  for (Material& material : m.materials) material.conductivity_micro = 30.0, material.specific_heat = 880.0;
  const FaceLayers no_layers{};
  time_steps(state, m, make_conduction_source(m, no_layers, {}));
}

// Wall time: with OpenMP the main thread's CPU time says nothing about the team's.
BENCHMARK(BM_bond_kernel_reference)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_bond_kernel)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_gather_reference)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_gather)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_verlet_step)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_bond_heat_flow)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_verlet_step_field)->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_verlet_step_conduction)
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The console table, then reference time / production time for each pass and thread count
/// (medians over repetitions when --benchmark_repetitions > 1).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : benchmark::ConsoleReporter(OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    benchmark::ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred || r.run_type != Run::RT_Iteration) continue;
      seconds_[r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args)].push_back(
          r.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(r.time_unit));
    }
  }

  void Finalize() override {
    benchmark::ConsoleReporter::Finalize();
    const double bonds = static_cast<double>(fixture->bonds.size());
    std::printf("\n%-16s %8s %14s %14s %22s\n", "pass", "threads", "ns/bond", "reference", "reference/production");
    for (const char* pass : {"BM_bond_kernel", "BM_gather"}) {
      const auto ref = median(std::string(pass) + "_reference");
      for (int t : {1, 2}) {
        const auto fast = median(std::string(pass) + "/threads:" + std::to_string(t));
        if (!fast) continue;
        std::printf("%-16s %8d %14.2f %14s %22s\n", pass + 3, t, *fast / bonds * 1e9,
                    ref ? format(*ref / bonds * 1e9).c_str() : "-", ref ? format(*ref / *fast).c_str() : "-");
      }
    }
    for (int t : {1, 2})
      if (const auto step = median("BM_verlet_step/threads:" + std::to_string(t)))
        std::printf("%-16s %8d %14.2f %14s %22s   (%.3g bond-steps/s)\n", "verlet_step", t, *step / bonds * 1e9, "-",
                    "-", bonds / *step);
    for (int t : {1, 2}) {
      const auto step = median("BM_verlet_step/threads:" + std::to_string(t));
      const auto heat = median("BM_verlet_step_conduction/threads:" + std::to_string(t));
      const auto field = median("BM_verlet_step_field/threads:" + std::to_string(t));
      if (step && heat && field)
        std::printf("%-16s %8d %14.2f %14s %22s   (conduction step / step = %.3f; / step at a fixed field = %.3f)\n",
                    "conduction_step", t, *heat / bonds * 1e9, "-", "-", *heat / *step, *heat / *field);
    }
    std::fflush(stdout);
  }

 private:
  std::optional<double> median(const std::string& name) const {
    const auto it = seconds_.find(name);
    if (it == seconds_.end() || it->second.empty()) return std::nullopt;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  static std::string format(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", x);
    return buf;
  }
  std::map<std::string, std::vector<double>> seconds_;
};

/// Largest |reference - production| of the bond buffers over the largest |production|: the two
/// loops must compute the same law, so this is round-off. The production kernel orders and fuses
/// (FMA) the operations differently, and the elongation L - L0 is a difference of lengths that
/// agree to about 1e-5 on this lattice, so round-off is about eps / 1e-5 = 2e-11; the check allows
/// 1e-9, far below what a wrong term would give (order 1).
double reference_mismatch(Model& m) {
  compute_bond_loads(m.particles, m.bonds, {});
  const Bonds production = m.bonds;
  bench::reference_bond_loads(m.particles, m.bonds);
  double diff = 0, scale = 0;
  auto compare = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    double d = 0, s = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      d = std::max(d, (a[k] - b[k]).norm());
      s = std::max(s, a[k].norm());
    }
    diff = std::max(diff, s > 0 ? d / s : d);
    scale = std::max(scale, s);
  };
  compare(production.force_on_i, m.bonds.force_on_i);
  compare(production.moment_on_i, m.bonds.moment_on_i);
  compare(production.moment_on_j, m.bonds.moment_on_j);
  return scale > 0 ? diff : 1.0;  // all-zero loads would mean the lattice is not deformed
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  try {
    const char* file = std::getenv("COBEAM_FCC_SPHERES");
    const char* size = std::getenv("COBEAM_FCC_M");
    const bench::FccLattice lattice =
        file && *file ? bench::read_fcc_lattice(file) : bench::make_fcc_lattice(size && *size ? std::atoi(size) : 40);
    fixture = bench::build_fcc_model(lattice);
    bench::deform_fcc_model(*fixture, 20);
    const double mismatch = reference_mismatch(*fixture);
    std::printf("FCC lattice M = %d (%s): %zu particles, %zu bonds; reference vs production: %.1e\n", lattice.M,
                lattice.source.c_str(), fixture->particles.size(), fixture->bonds.size(), mismatch);
    if (mismatch > 1e-9) {
      std::fprintf(stderr, "kernels: the reference and production bond loads differ (%.3e relative)\n", mismatch);
      return 1;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kernels: %s\n", e.what());
    return 1;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

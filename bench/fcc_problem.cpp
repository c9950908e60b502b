#include "fcc_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>

#include "cobeam/packing/bonding.hpp"
#include "cobeam/solver/verlet.hpp"

namespace cobeam::bench {
namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error(what); }

// The spheres' bounding box: the generator's cube [0, (M-1) h + 2R]^3, up to round-off.
Box bounding_box(const Packing& p) {
  Box box;
  box.lo = Vec3::Constant(std::numeric_limits<double>::max());
  box.hi = Vec3::Constant(-std::numeric_limits<double>::max());
  for (std::size_t k = 0; k < p.size(); ++k) {
    box.lo = box.lo.cwiseMin(p.centre[k] - Vec3::Constant(p.radius[k]));
    box.hi = box.hi.cwiseMax(p.centre[k] + Vec3::Constant(p.radius[k]));
  }
  return box;
}

std::map<std::string, std::string> read_info(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail("cannot open " + path + " (written by bench/peers/fcc_lattice.py next to the .spheres file)");
  std::map<std::string, std::string> info;
  std::string key, value;
  while (in >> key >> value) info[key] = value;
  for (const char* k : {"M", "N", "bonds"})
    if (!info.count(k)) fail(path + ": no \"" + k + "\" line");
  return info;
}

}  // namespace

FccLattice read_fcc_lattice(const std::string& spheres_path) {
  const std::string suffix = ".spheres";
  if (spheres_path.size() <= suffix.size() ||
      spheres_path.compare(spheres_path.size() - suffix.size(), suffix.size(), suffix) != 0)
    fail("expected PREFIX.spheres, got " + spheres_path);
  const std::string prefix = spheres_path.substr(0, spheres_path.size() - suffix.size());
  const auto info = read_info(prefix + ".info");

  FccLattice lattice;
  lattice.source = spheres_path;
  lattice.M = std::stoi(info.at("M"));
  lattice.expected_bonds = std::stoull(info.at("bonds"));
  const std::size_t n = std::stoull(info.at("N"));

  std::FILE* f = std::fopen(spheres_path.c_str(), "r");
  if (!f) fail("cannot open " + spheres_path);
  lattice.packing.centre.reserve(n);
  lattice.packing.radius.reserve(n);
  long long id = 0;
  double x, y, z, r, vx, vy, vz, wx, wy, wz;
  while (std::fscanf(f, "%lld %lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &id, &x, &y, &z, &r, &vx, &vy, &vz, &wx, &wy,
                     &wz) == 11) {
    // Particle k of the model is line k of the file: the ids must be 0, 1, 2, ...
    if (id != static_cast<long long>(lattice.packing.size())) {
      std::fclose(f);
      fail(spheres_path + ": sphere id " + std::to_string(id) + " on line " +
           std::to_string(lattice.packing.size() + 1) + " (ids must be 0, 1, 2, ...)");
    }
    lattice.packing.centre.emplace_back(x, y, z);
    lattice.packing.radius.push_back(r);
    lattice.velocity.emplace_back(vx, vy, vz);
    lattice.angular_velocity.emplace_back(wx, wy, wz);
  }
  const bool at_end = std::feof(f) != 0;
  std::fclose(f);
  if (!at_end) fail(spheres_path + ": unreadable line " + std::to_string(lattice.packing.size() + 1));
  if (lattice.packing.size() != n)
    fail(spheres_path + ": " + std::to_string(lattice.packing.size()) + " spheres, " + prefix + ".info says " +
         std::to_string(n));
  lattice.packing.box = bounding_box(lattice.packing);

  // The bond list is optional (the count in .info is not): a pair-by-pair check when it is there.
  if (std::FILE* b = std::fopen((prefix + ".bonds").c_str(), "r")) {
    lattice.pairs.reserve(lattice.expected_bonds);
    unsigned i = 0, j = 0;
    while (std::fscanf(b, "%u %u", &i, &j) == 2) lattice.pairs.push_back({i, j});
    std::fclose(b);
    if (lattice.pairs.size() != lattice.expected_bonds)
      fail(prefix + ".bonds has " + std::to_string(lattice.pairs.size()) + " bonds, " + prefix + ".info says " +
           std::to_string(lattice.expected_bonds));
  }
  return lattice;
}

FccLattice make_fcc_lattice(int M, std::uint64_t seed) {
  if (M < 2) fail("make_fcc_lattice: M = " + std::to_string(M) + " (need M >= 2)");
  FccLattice lattice;
  lattice.M = M;
  lattice.source = "in-process";
  const double R = fcc_radius;
  const double h = std::sqrt(2.0) * R;  // bench/peers/fcc_lattice.py: points (i, j, k), i + j + k even, spacing h
  const auto m = static_cast<std::size_t>(M);
  std::vector<std::int64_t> id(m * m * m, -1);
  auto at = [m](int i, int j, int k) {
    return (static_cast<std::size_t>(i) * m + static_cast<std::size_t>(j)) * m + static_cast<std::size_t>(k);
  };
  for (int i = 0; i < M; ++i)  // numpy's meshgrid(indexing="ij").ravel() order: k fastest
    for (int j = 0; j < M; ++j)
      for (int k = 0; k < M; ++k) {
        if ((i + j + k) % 2 != 0) continue;
        id[at(i, j, k)] = static_cast<std::int64_t>(lattice.packing.size());
        lattice.packing.centre.emplace_back(i * h + R, j * h + R, k * h + R);
        lattice.packing.radius.push_back(R);
      }
  lattice.packing.box = bounding_box(lattice.packing);

  // Bonds: the 12 offsets (+-1, +-1, 0) and permutations, each pair once (i < j), sorted.
  for (int i = 0; i < M; ++i)
    for (int j = 0; j < M; ++j)
      for (int k = 0; k < M; ++k) {
        const std::int64_t src = id[at(i, j, k)];
        if (src < 0) continue;
        for (int a : {-1, 1})
          for (int b : {-1, 1})
            for (const std::array<int, 3>& d : {std::array<int, 3>{a, b, 0}, {a, 0, b}, {0, a, b}}) {
              const int i2 = i + d[0], j2 = j + d[1], k2 = k + d[2];
              if (i2 < 0 || i2 >= M || j2 < 0 || j2 >= M || k2 < 0 || k2 >= M) continue;
              const std::int64_t dst = id[at(i2, j2, k2)];
              if (src < dst)
                lattice.pairs.push_back({static_cast<std::uint32_t>(src), static_cast<std::uint32_t>(dst)});
            }
      }
  std::sort(lattice.pairs.begin(), lattice.pairs.end());
  lattice.expected_bonds = lattice.pairs.size();

  // Same amplitudes and draw order as the generator (all velocities, then all spins).
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> v(-fcc_velocity_amplitude, fcc_velocity_amplitude);
  std::uniform_real_distribution<double> w(-fcc_spin_amplitude, fcc_spin_amplitude);
  const std::size_t n = lattice.packing.size();
  lattice.velocity.resize(n);
  lattice.angular_velocity.resize(n);
  for (Vec3& x : lattice.velocity) x = Vec3(v(rng), v(rng), v(rng));
  for (Vec3& x : lattice.angular_velocity) x = Vec3(w(rng), w(rng), w(rng));
  return lattice;
}

Model build_fcc_model(const FccLattice& lattice, double radius_ratio) {
  Material material;
  material.name = "fcc_benchmark";
  material.density = fcc_density;
  material.youngs_modulus_micro = fcc_youngs_modulus;
  material.radius_ratio = radius_ratio;
  ModelBuildOptions options;
  options.gap_tolerance = fcc_gap_tolerance;
  options.correct_density_for_packing_fraction = false;  // particle density = 2500, as the peers'
  options.drop_unbonded = false;                         // particle k stays sphere k of the file
  Model model = build_model(lattice.packing, {material}, std::vector<std::uint8_t>(lattice.packing.size(), 0), options);

  const Bonds& b = model.bonds;
  if (b.size() != lattice.expected_bonds)
    fail("build_model made " + std::to_string(b.size()) + " bonds, the generator " +
         std::to_string(lattice.expected_bonds) + " (" + lattice.source + ")");
  for (std::size_t k = 0; k < lattice.pairs.size(); ++k)
    if (b.i[k] != lattice.pairs[k][0] || b.j[k] != lattice.pairs[k][1])
      fail("bond " + std::to_string(k) + " is (" + std::to_string(b.i[k]) + ", " + std::to_string(b.j[k]) +
           "), the generator's (" + std::to_string(lattice.pairs[k][0]) + ", " + std::to_string(lattice.pairs[k][1]) +
           ")");
  if (model.particles.size() != lattice.packing.size()) fail("build_model dropped particles");

  model.particles.velocity = lattice.velocity;
  model.particles.angular_velocity = lattice.angular_velocity;
  return model;
}

void deform_fcc_model(Model& model, int steps) {
  const std::array<FaceSettings, 6> free_faces{};
  Constraints none(free_faces, FaceLayers{}, model.particles.size());
  VerletIntegrator integrator(model, none, {DampingKind::none, 0.0}, PiecewiseLinear::constant(0.0), fcc_dt);
  integrator.initialise();
  for (int s = 0; s < steps; ++s) integrator.step();
}

}  // namespace cobeam::bench

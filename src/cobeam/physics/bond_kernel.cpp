#include "cobeam/physics/bond_kernel.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/core/parallel.hpp"

#include <algorithm>
#include <vector>

#include "cobeam/physics/beam_bond.hpp"
#include "cobeam/physics/beam_lanes.hpp"
#include "cobeam/physics/bond_geometry.hpp"
#include "cobeam/physics/bond_observation.hpp"

namespace cobeam {
namespace {

// The beam pass runs over blocks of `block` consecutive bonds. Each block is one vector loop over
// its lanes (beam_lanes.hpp), with the results staged in local arrays and then stored; bonds that
// are broken, follow another law or fall outside the lane law's angle range are settled in the
// store loop. Every bond takes the same path whatever the thread count, so the bits do not depend
// on it. A last, partial block is computed as the final full block of the array and stores only
// its own lanes; fewer bonds than one block go through beam_strain/beam_load. So do the bonds that
// cross a periodic cell's face (their chord has a shift, which the lanes leave out): a few per cent
// of a cell's bonds.
constexpr int block = 8;
constexpr std::size_t prefetch_ahead = 64;  // bonds

struct BlockOut {
  alignas(64) double f[3][block];
  alignas(64) double mi[3][block];
  alignas(64) double mj[3][block];
  alignas(64) double energy[block];
  alignas(64) double exact[block];
  alignas(64) double virial[block];
  alignas(64) double thermal_work[block];
};

// The temperatures the lanes read: a uniform field's dT and step, or per-particle arrays (now and,
// when observed, at the previous evaluation).
struct LaneTemperatures {
  double change = 0, step = 0;     // K, uniform fields
  const double* now = nullptr;     // K per particle; null: uniform
  const double* before = nullptr;  // K per particle, with `now` and an observation
};

void exact_bond(const Particles& p, Bonds& b, std::size_t k, const BondKernelOptions& o) {
  const BeamGeometry g = beam_geometry(p, b, k);
  const BeamStiffness stiffness = beam_stiffness_of(b, k);
  const BeamStrain strain = beam_strain(g);
  const BeamLoad load = beam_load(g, stiffness, strain);
  b.force_on_i[k] = load.force_on_i;
  b.moment_on_i[k] = load.moment_on_i;
  b.moment_on_j[k] = load.moment_on_j;
  if (o.with_energy) b.energy[k] = beam_energy(stiffness, strain);
  if (o.observe) observe_stored_bond(p, b, k, observed_growth(p, b, k, o.previous_temperature), o.dt);
}

/// Lanes of bonds k0 ... k0 + block - 1 (all must exist). When `store` is set and the block is
/// clean (eight intact beams inside the series range), also stores their loads and returns true;
/// otherwise the caller settles the block from `out`. The store is here, not in the caller, so that
/// it is compiled for the target's instruction set: on x86-64-v4 its 3 x 8 -> 8 x 3 transposes
/// become 18 permutes and 9 vector stores per block instead of 72 scalar loads and 72 scalar stores
/// (0.88-0.94 of the 2 M pass, five in-process runs, 2026-12-14).
///
/// WideIndices: the lane loop reads 64-bit copies of the particle indices. With the 32-bit ones
/// in the loop, GCC sizes its vectors by them (8 int32 lanes per 256 bits) and carries every double
/// in two 256-bit registers; with 64-bit ones, on x86-64-v4, it carries a double in one 512-bit
/// register: the lane code halves in length, spills a fifth as often, and takes 0.86-0.90 of the
/// time at 2 M. On x86-64-v3 (16 registers) the same change made the lanes 6 % slower, so v3 and
/// the baseline keep the 32-bit indices (both measured on this Zen 4, 2026-12-14).
///
/// Observe: the lanes also read the particles' velocities and fill the bond observations.
/// PerParticle: the lanes read the two ends' dT (LaneTemperatures::now) instead of one uniform dT.
template <bool WideIndices, bool Observe, bool PerParticle>
COBEAM_INLINE bool block_lanes_for(const Particles& p, Bonds& b, std::size_t k0, const BondKernelOptions& o,
                                   const LaneTemperatures& t, bool store, BlockOut& out) {
  const double temperature_change = t.change, temperature_step = t.step, dt = o.dt;
  const double* t_now = t.now;
  const double* t_before = t.before;
  const double* cte_end_i = b.cte_end_i.data();
  const double* pos = p.position.data()->data();
  const double* vel = p.velocity.data()->data();
  const double* quat = p.orientation.data()->coeffs().data();  // x, y, z, w
  const double* axis = b.axis.data()->data();
  const std::uint32_t* bond_i = b.i.data();
  const std::uint32_t* bond_j = b.j.data();
  const double* rest_length = b.rest_length.data();
  const double* cte = b.cte.data();
  const double* axial = b.axial_stiffness.data();
  const double* bending = b.bending_stiffness.data();
  const double* torsion = b.torsion_stiffness.data();
  std::uint64_t wide_i[block], wide_j[block];
  if constexpr (WideIndices)
    for (int l = 0; l < block; ++l) wide_i[l] = bond_i[k0 + l], wide_j[l] = bond_j[k0 + l];
#pragma omp simd
  for (int l = 0; l < block; ++l) {
    const std::size_t k = k0 + static_cast<std::size_t>(l);
    std::size_t i, j;
    if constexpr (WideIndices)
      i = wide_i[l], j = wide_j[l];
    else
      i = bond_i[k], j = bond_j[k];
    // The chord in plain doubles: read from `in` after beam_lane, it kept `in` in memory (an
    // OpenMP simd array), and the lane loop was no longer vectorised.
    const double cx = pos[3 * j] - pos[3 * i], cy = pos[3 * j + 1] - pos[3 * i + 1],
                 cz = pos[3 * j + 2] - pos[3 * i + 2];
    lanes::LaneIn in;
    in.chord = {cx, cy, cz};
    in.qv_i = {quat[4 * i], quat[4 * i + 1], quat[4 * i + 2]};
    in.qw_i = quat[4 * i + 3];
    in.qv_j = {quat[4 * j], quat[4 * j + 1], quat[4 * j + 2]};
    in.qw_j = quat[4 * j + 3];
    in.axis = {axis[3 * k], axis[3 * k + 1], axis[3 * k + 2]};
    // A local, not read back from `in` after beam_lane (see the chord).
    double free;
    if constexpr (PerParticle)
      free = free_length(rest_length[k], cte[k], cte_end_i[k], t_now[i], t_now[j]);
    else
      free = free_length(rest_length[k], cte[k], temperature_change);
    in.free_length = free;
    in.axial = axial[k];
    in.bending = bending[k];
    in.torsion = torsion[k];
    const lanes::LaneOut r = lanes::beam_lane(in);
    out.f[0][l] = r.force_on_i.x, out.f[1][l] = r.force_on_i.y, out.f[2][l] = r.force_on_i.z;
    out.mi[0][l] = r.moment_on_i.x, out.mi[1][l] = r.moment_on_i.y, out.mi[2][l] = r.moment_on_i.z;
    out.mj[0][l] = r.moment_on_j.x, out.mj[1][l] = r.moment_on_j.y, out.mj[2][l] = r.moment_on_j.z;
    out.energy[l] = r.energy;
    out.exact[l] = r.exact;
    if constexpr (Observe) {
      double growth;
      if constexpr (PerParticle)
        growth = free_length_growth(rest_length[k], cte[k], cte_end_i[k], t_now[i], t_now[j], t_before[i], t_before[j]);
      else
        growth = rest_length[k] * cte[k] * temperature_step;
      const BondObservation ob =
          observe_bond(cx, cy, cz, r.force_on_i.x, r.force_on_i.y, r.force_on_i.z, vel[3 * j] - vel[3 * i],
                       vel[3 * j + 1] - vel[3 * i + 1], vel[3 * j + 2] - vel[3 * i + 2], growth, axial[k], dt);
      out.virial[l] = ob.virial;
      out.thermal_work[l] = ob.thermal_work;
    }
  }
  if (!store) return false;
  bool clean = true;
  for (int l = 0; l < block; ++l)
    clean &= (b.law[k0 + l] == beam_law) & (b.broken[k0 + l] == 0) & (out.exact[l] == 0.0);
  if (!b.image.empty())  // a periodic cell: its crossing bonds' lanes read the chord without the shift
    for (int l = 0; l < block; ++l) clean &= !crosses_cell(b, k0 + static_cast<std::size_t>(l));
  if (!clean) return false;
  double* f = b.force_on_i[k0].data();
  double* mi = b.moment_on_i[k0].data();
  double* mj = b.moment_on_j[k0].data();
  for (int l = 0; l < block; ++l)
    for (int c = 0; c < 3; ++c) {
      f[3 * l + c] = out.f[c][l];
      mi[3 * l + c] = out.mi[c][l];
      mj[3 * l + c] = out.mj[c][l];
    }
  if (o.with_energy)
    for (int l = 0; l < block; ++l) b.energy[k0 + l] = out.energy[l];
  if constexpr (Observe)
    for (int l = 0; l < block; ++l) b.virial[k0 + l] = out.virial[l], b.thermal_work[k0 + l] = out.thermal_work[l];
  return true;
}

// Built for AVX-512 (x86-64-v4), AVX2+FMA (v3) and the baseline x86-64 (GCC's function
// multiversioning: the loader picks the one the CPU runs). The versions' bits may differ from each
// other (FMA contraction), never between thread counts: every thread runs the same version.
// The four lane variants (observed or not, uniform or per-particle dT) of one index width.
template <bool WideIndices>
COBEAM_INLINE bool block_lanes_variant(const Particles& p, Bonds& b, std::size_t k0, const BondKernelOptions& o,
                                       const LaneTemperatures& t, bool store, BlockOut& out) {
  if (t.now)
    return o.observe ? block_lanes_for<WideIndices, true, true>(p, b, k0, o, t, store, out)
                     : block_lanes_for<WideIndices, false, true>(p, b, k0, o, t, store, out);
  return o.observe ? block_lanes_for<WideIndices, true, false>(p, b, k0, o, t, store, out)
                   : block_lanes_for<WideIndices, false, false>(p, b, k0, o, t, store, out);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
[[gnu::target("arch=x86-64-v4")]] bool block_lanes(const Particles& p, Bonds& b, std::size_t k0,
                                                   const BondKernelOptions& o, const LaneTemperatures& t, bool store,
                                                   BlockOut& out) {
  return block_lanes_variant<true>(p, b, k0, o, t, store, out);
}
[[gnu::target("arch=x86-64-v3")]] bool block_lanes(const Particles& p, Bonds& b, std::size_t k0,
                                                   const BondKernelOptions& o, const LaneTemperatures& t, bool store,
                                                   BlockOut& out) {
  return block_lanes_variant<false>(p, b, k0, o, t, store, out);
}
[[gnu::target("default")]]
#endif
bool block_lanes(const Particles& p, Bonds& b, std::size_t k0, const BondKernelOptions& o, const LaneTemperatures& t,
                 bool store, BlockOut& out) {
  return block_lanes_variant<false>(p, b, k0, o, t, store, out);
}

void settle_bond(const Particles& p, Bonds& b, std::size_t k, const BondKernelOptions& o, const BlockOut* out,
                 int lane) {
  if (b.law[k] != beam_law) return;  // another law's pass writes these slots
  if (b.broken[k]) {
    b.force_on_i[k].setZero();
    b.moment_on_i[k].setZero();
    b.moment_on_j[k].setZero();
    if (o.with_energy) b.energy[k] = 0;
    if (o.observe) b.virial[k] = 0, b.thermal_work[k] = 0;
  } else if (out == nullptr || out->exact[lane] != 0.0 || crosses_cell(b, k)) {
    exact_bond(p, b, k, o);
  } else {
    b.force_on_i[k] = {out->f[0][lane], out->f[1][lane], out->f[2][lane]};
    b.moment_on_i[k] = {out->mi[0][lane], out->mi[1][lane], out->mi[2][lane]};
    b.moment_on_j[k] = {out->mj[0][lane], out->mj[1][lane], out->mj[2][lane]};
    if (o.with_energy) b.energy[k] = out->energy[lane];
    if (o.observe) b.virial[k] = out->virial[lane], b.thermal_work[k] = out->thermal_work[lane];
  }
}

void bond_loop(const Particles& p, Bonds& b, const BondKernelOptions& o, const LaneTemperatures& t) {
  const std::size_t n_bonds = b.size();
  if (n_bonds < block) {
    for (std::size_t k = 0; k < n_bonds; ++k) settle_bond(p, b, k, o, nullptr, 0);
    return;
  }
  const auto n_blocks = static_cast<std::ptrdiff_t>((n_bonds + block - 1) / block);
#pragma omp parallel for schedule(static) if (static_cast<std::ptrdiff_t>(n_bonds) >= parallel_min_items())
  for (std::ptrdiff_t blk = 0; blk < n_blocks; ++blk) {
    const std::size_t k0 = static_cast<std::size_t>(blk) * block;
    const std::size_t start = std::min(k0, n_bonds - block);  // the partial last block: shifted back
    // The j ends' particle data, 64 bonds ahead. Bonds run in i order, so the i ends are read
    // in sequence (the hardware prefetcher follows them) and the j ends are not: 15 % of them lie
    // 512 or more particles away on a 2 M Morton packing. In-process, 2 threads: 0.76-0.80 of the
    // pass's time at 2 M and at 200k (4 runs of 21-31 rounds, 2026-12-14); 128 bonds ahead is
    // no better.
    if (k0 + prefetch_ahead + block <= n_bonds)
      for (int l = 0; l < block; ++l) {
        const std::size_t j = b.j[k0 + prefetch_ahead + static_cast<std::size_t>(l)];
        __builtin_prefetch(p.position[j].data());
        __builtin_prefetch(p.orientation[j].coeffs().data());
        if (o.observe) __builtin_prefetch(p.velocity[j].data());
        if (t.now) __builtin_prefetch(t.now + j);
      }
    BlockOut out;
    // The common block, eight intact beams inside the series range, is stored by block_lanes.
    if (block_lanes(p, b, start, o, t, start == k0, out)) continue;
    for (std::size_t k = k0; k < std::min(k0 + block, n_bonds); ++k)
      settle_bond(p, b, k, o, &out, static_cast<int>(k - start));
  }
}

// A field's values per particle: its own array, or `scratch` filled with its uniform value.
const double* per_particle_values(const TemperatureField& f, std::size_t n, std::vector<double>& scratch) {
  if (f.uniform()) {
    scratch.assign(n, f.uniform_value());
    return scratch.data();
  }
  COBEAM_VERIFY(f.per_particle().size() == n,
                "temperature field of " << f.per_particle().size() << " values for " << n << " particles");
  return f.per_particle().data();
}

}  // namespace

void compute_bond_loads(const Particles& particles, Bonds& bonds, const BondKernelOptions& options) {
  const std::size_t n = bonds.size();
  if (bonds.force_on_i.size() != n) {
    bonds.force_on_i.assign(n, Vec3::Zero());
    bonds.moment_on_i.assign(n, Vec3::Zero());
    bonds.moment_on_j.assign(n, Vec3::Zero());
  }
  if (options.with_energy && bonds.energy.size() != n) bonds.energy.assign(n, 0.0);
  if (options.observe) size_observations(bonds);
  if (bonds.size() == 0) return;
  const TemperatureField& now = particles.temperature;
  const TemperatureField* before = options.observe ? options.previous_temperature : nullptr;
  LaneTemperatures t;
  std::vector<double> now_scratch, before_scratch;
  if (now.uniform() && (!before || before->uniform())) {
    t.change = now.uniform_value();
    t.step = before ? t.change - before->uniform_value() : 0.0;
  } else {
    t.now = per_particle_values(now, particles.size(), now_scratch);
    t.before = before ? per_particle_values(*before, particles.size(), before_scratch) : t.now;  // no step
  }
  bond_loop(particles, bonds, options, t);
}

namespace {
template <bool WithVirial>
void gather_all(const Bonds& bonds, const Incidence& incidence, Particles& particles) {
  const auto n = static_cast<std::ptrdiff_t>(particles.size());
  double* virial = WithVirial ? particles.virial.data() : nullptr;
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t p = 0; p < n; ++p) {
    const auto k = static_cast<std::size_t>(p);
    gather_particle<WithVirial>(bonds, incidence, k, particles.force[k], particles.torque[k],
                                WithVirial ? virial + k : nullptr);
  }
}
}  // namespace

void gather_bond_loads(const Bonds& bonds, const Incidence& incidence, Particles& particles, bool with_virial) {
  if (!with_virial) return gather_all<false>(bonds, incidence, particles);
  COBEAM_VERIFY(bonds.virial.size() == bonds.size(), "the bonds were not observed by the kernels");
  particles.virial.resize(particles.size());
  gather_all<true>(bonds, incidence, particles);
}

double total_bond_energy(const Bonds& bonds) {
  double e = 0;
  for (std::size_t k = 0; k < bonds.size(); ++k)
    if (!bonds.broken[k]) e += bonds.energy[k];
  return e;
}

}  // namespace cobeam

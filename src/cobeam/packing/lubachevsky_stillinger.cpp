// Lubachevsky-Stillinger generator: see the header for the physics, units and collision rule.
//
// Event scheme (the structure of Donev, Torquato & Stillinger 2005, written from the papers'
// description; the code is this project's own):
//  * every particle stores its position at its own time t_i (positions are advanced lazily) and a
//    trajectory counter, bumped whenever its velocity changes;
//  * every particle i owns a neighbour region: a fixed sphere of radius rho_i = R_i(t_b) + margin
//    centred where i was at the time t_b it was built. The growing sphere i stays inside it (an
//    "exit" event rebuilds the region before it would leave), so two spheres can only touch if
//    their regions overlap: the neighbour list of i is the set of j whose regions overlap i's,
//    kept symmetric, and found on a rebuild from a cell grid of region centres (cells at least
//    2 max rho wide, more than one final maximum diameter). The margin is half a mean final radius
//    plus the growth still to come, mean_a (1 - s), which keeps rho below the grid's bound;
//  * every particle holds one predicted contact (a pair collision or a wall hit) and its exit time;
//    the earlier of the two is its key in an indexed binary heap (one entry per particle);
//  * a pair prediction stores the partner's counter: it is stale when the partner's trajectory has
//    changed since, and is then recomputed when it reaches the top of the heap;
//  * every collision is found by at least one of its two particles: a particle rescans its whole
//    neighbour list whenever its trajectory changes or its region is rebuilt;
//  * periodic box: positions are wrapped into the box when the region is rebuilt, so they never
//    stray more than rho from it; a neighbour entry stores the image shift of the partner (-1, 0,
//    1 box lengths per axis), fixed while both regions stand.
#include "cobeam/packing/cell_list.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/packing/ls_event_heap.hpp"
#include "cobeam/packing/size_factors.hpp"

namespace cobeam {
namespace {

using ls_detail::EventHeap;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinSeparationSpeed = 1e-10;  // floor of the outgoing normal speed, in v_T
constexpr double kThermostatGain = 1.1;        // rescale when the kinetic energy grew by 10 %
constexpr std::int64_t kEpochEventsPerParticle = 20;
constexpr std::int64_t kProgressInterval = 100000;
constexpr double kOverlapBug = 1e-9;       // a final relative overlap above this is a bug
constexpr double kRegionMargin = 0.5;      // region margin, in mean final radii (tuned)
constexpr double kRegionTolerance = 1e-9;  // slack of the region overlap test (internal units)

// ---------------------------------------------------------------------------------------------
// Kinematics

// See ls_detail::pair_contact_time. f(tau) = a tau^2 + 2 b tau + c with a = du^2 - g^2,
// b = dr.du - sigma g (the gap rate times sigma at contact), c = dr^2 - sigma^2 (> 0: apart).
// `hit` is computed without branches (most pairs miss); the root only for the few that hit.
inline double contact_time(double rx, double ry, double rz, double ux, double uy, double uz, double sigma, double g) {
  const double b = rx * ux + ry * uy + rz * uz - sigma * g;
  const double a = ux * ux + uy * uy + uz * uz - g * g;
  const double c = rx * rx + ry * ry + rz * rz - sigma * sigma;
  const double d = b * b - a * c;
  // approaching (b < 0): collide now if touching (c <= 0), else if the discriminant is positive;
  // separating (b >= 0): only if the surfaces grow faster than the pair separates (a < 0).
  const bool approaching = b < 0;
  const bool hit = (approaching & ((c <= 0) | (d > 0))) | (!approaching & (a < 0));
  if (!hit) return kInf;
  if (approaching) return c <= 0 ? 0.0 : c / (-b + std::sqrt(d));  // smaller root, no cancellation
  return std::max((b + std::sqrt(std::max(d, 0.0))) / (-a), 0.0);  // growth catches up: larger root
}

inline double collision_impulse(double normal_velocity, double g) {
  return std::max(g - normal_velocity, kMinSeparationSpeed);
}

// Time until a growing sphere (radius R + g tau, centre p + v tau relative to its region's centre)
// touches the inside of its region (radius rho), with h = rho - R > 0 the room left: the first
// root of |p + v tau| = h - g tau, i.e. of A tau^2 + 2 B tau + C with A = v^2 - g^2, B = p.v + h g,
// C = p^2 - h^2 < 0. For B >= 0 the root is -C / (B + sqrt(d)) whatever the sign of A; B < 0
// implies A > 0 (the sphere must leave by tau = h / g).
inline double exit_time(const double p[3], const double v[3], double h, double g) {
  const double p2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const double v2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
  const double c = p2 - h * h;
  if (!(c < 0) || h <= 0) return 0.0;  // at the boundary already (round-off): rebuild now
  const double b = p[0] * v[0] + p[1] * v[1] + p[2] * v[2] + h * g;
  const double a = v2 - g * g;
  const double d = std::max(b * b - a * c, 0.0);
  if (b >= 0) return -c / (b + std::sqrt(d));
  if (a > 0) return (-b + std::sqrt(d)) / a;
  return std::max(h - std::sqrt(p2), 0.0) / (std::sqrt(v2) + g);  // (round-off only) a safe bound
}

// ---------------------------------------------------------------------------------------------
// Deterministic random numbers, shared with the force-biased generator (size_factors.hpp).
using Rng = PackingRng;

// ---------------------------------------------------------------------------------------------
// The engine. Internal units: lengths in ell (chosen so that s = 1 at the target fraction, i.e. the
// final radius of particle i is a_i), m = 1, kT = 1 (v_T = 1).

struct alignas(64) Body {  // one cache line
  double x[3];             // position at time t
  double v[3];             // velocity
  double t;                // time of x
  double a;                // size factor: R = a s(t)
};

struct Region {
  double c[3];  // centre (periodic: inside the box)
  double rho;   // radius
};

// A neighbour-list entry in 4 bytes: the index j (26 bits) and the periodic image of j seen from
// the list's owner, x_j + shift * L with shift in {-1, 0, 1} per axis (2 bits each).
constexpr std::uint32_t kIndexBits = 26;
constexpr std::uint32_t kIndexMask = (1u << kIndexBits) - 1;
struct Neighbour {
  std::uint32_t bits;
  static Neighbour make(std::uint32_t j, const int shift[3]) {
    std::uint32_t b = j;
    for (int k = 0; k < 3; ++k) b |= static_cast<std::uint32_t>(shift[k] + 1) << (kIndexBits + 2 * k);
    return {b};
  }
  std::uint32_t j() const { return bits & kIndexMask; }
  int shift(int k) const { return static_cast<int>((bits >> (kIndexBits + 2 * k)) & 3u) - 1; }
};

// All neighbour lists in one flat table (one cache miss to reach a list): block i starts with a
// header entry whose j is the list's length, then up to capacity - 1 entries. The capacity doubles
// when a list would overflow.
class NeighbourTable {
 public:
  void reset(std::size_t n, std::uint32_t capacity) {
    n_ = n;
    capacity_ = capacity;
    allocate(data_, base_);
  }
  std::uint32_t size(std::uint32_t i) const { return base_[index(i)].bits; }
  const Neighbour* begin(std::uint32_t i) const { return base_ + index(i) + 1; }
  const Neighbour* end(std::uint32_t i) const { return begin(i) + size(i); }
  void prefetch(std::uint32_t i) const { __builtin_prefetch(base_ + index(i)); }
  void clear(std::uint32_t i) { base_[index(i)].bits = 0; }
  void push(std::uint32_t i, const Neighbour& e) {
    if (size(i) + 1 >= capacity_) grow();
    Neighbour& header = base_[index(i)];
    base_[index(i) + 1 + header.bits] = e;
    ++header.bits;
  }
  /// Removes `who` from list i; false if it is not there.
  bool remove(std::uint32_t i, std::uint32_t who) {
    Neighbour& header = base_[index(i)];
    Neighbour* first = base_ + index(i) + 1;
    for (std::uint32_t k = 0; k < header.bits; ++k) {
      if (first[k].j() != who) continue;
      first[k] = first[header.bits - 1];
      --header.bits;
      return true;
    }
    return false;
  }

 private:
  std::size_t index(std::uint32_t i) const { return static_cast<std::size_t>(i) * capacity_; }
  // Blocks start on 64-byte boundaries (capacity is a multiple of 16 entries), so a short list is
  // one cache line.
  void allocate(std::vector<Neighbour>& data, Neighbour*& base) const {
    data.assign(n_ * capacity_ + 16, Neighbour{0});
    const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(data.data());
    base = data.data() + (64 - address % 64) % 64 / sizeof(Neighbour);
  }
  void grow() {
    const std::uint32_t old = capacity_;
    capacity_ = 2 * old;
    std::vector<Neighbour> bigger;
    Neighbour* bigger_base = nullptr;
    allocate(bigger, bigger_base);
    for (std::size_t i = 0; i < n_; ++i) std::copy(base_ + i * old, base_ + (i + 1) * old, bigger_base + i * capacity_);
    data_.swap(bigger);
    base_ = bigger_base;
  }
  std::size_t n_ = 0;
  std::uint32_t capacity_ = 0;
  std::vector<Neighbour> data_;
  Neighbour* base_ = nullptr;
};

// A region in the grid of region centres, stored in the cell so a rebuild reads cells contiguously.
struct GridEntry {
  double c[3];
  double rho;
  std::uint32_t id;
};

// The grid of regions in one flat table, a fixed capacity per cell (doubling on overflow), so the
// three cells of a row along x are contiguous in memory.
class GridTable {
 public:
  void reset(std::size_t cells, std::uint32_t capacity) {
    capacity_ = capacity;
    count_.assign(cells, 0);
    data_.assign(cells * capacity_, GridEntry{});
  }
  std::uint32_t count(std::size_t cell) const { return count_[cell]; }
  const GridEntry* begin(std::size_t cell) const { return data_.data() + cell * capacity_; }
  void prefetch(std::size_t cell) const {
    const char* const first = reinterpret_cast<const char*>(begin(cell));
    const char* const last = reinterpret_cast<const char*>(begin(cell) + count_[cell]);
    for (const char* line = first; line < last; line += 64) __builtin_prefetch(line);
  }
  /// Appends e to the cell and returns its slot.
  std::uint32_t insert(std::size_t cell, const GridEntry& e) {
    if (count_[cell] == capacity_) grow();
    data_[cell * capacity_ + count_[cell]] = e;
    return count_[cell]++;
  }
  /// Removes the entry in `slot`, moving the cell's last entry there; returns that entry's id
  /// (which now lives in `slot`), or `none` when the removed entry was the last.
  std::uint32_t erase(std::size_t cell, std::uint32_t slot) {
    const std::uint32_t last = --count_[cell];
    if (slot == last) return none;
    data_[cell * capacity_ + slot] = data_[cell * capacity_ + last];
    return data_[cell * capacity_ + slot].id;
  }
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

 private:
  void grow() {
    const std::size_t cells = count_.size();
    std::vector<GridEntry> bigger(cells * 2 * capacity_);
    for (std::size_t c = 0; c < cells; ++c)
      std::copy(begin(c), begin(c) + count_[c], bigger.begin() + static_cast<std::ptrdiff_t>(c * 2 * capacity_));
    data_.swap(bigger);
    capacity_ *= 2;
  }
  std::uint32_t capacity_ = 0;
  std::vector<std::uint32_t> count_;
  std::vector<GridEntry> data_;
};

enum class ContactKind : std::uint8_t { none, pair, wall };

struct Contact {
  double time = kInf;
  std::uint32_t partner = 0;        // pair: the other particle
  std::uint32_t partner_count = 0;  // pair: its trajectory counter at prediction time
  ContactKind kind = ContactKind::none;
  std::uint8_t wall = 0;  // wall: 2 * axis + (1 for the high wall)
};

class Engine {
 public:
  explicit Engine(const LsSettings& settings) : set_(settings) {}
  LsResult run();
  // run()'s two parts: the sizes, the random start (RSA placement, velocities) and the grid; then
  // the events until a stop criterion.
  void set_up();
  LsResult event_loop();

 private:
  // set-up
  void validate() const;
  std::vector<double> draw_size_factors(Rng& rng) const;
  void set_up_grid(double max_rho);
  void place_rsa(Rng& rng, const std::vector<double>& a_by_output, double s_initial,
                 std::vector<std::array<double, 3>>& x_by_output) const;
  std::uint32_t grid_cell_of(const double* c) const {
    int q[3];
    for (int k = 0; k < 3; ++k) q[k] = std::clamp(static_cast<int>(std::floor(c[k] / width_[k])), 0, dims_[k] - 1);
    return static_cast<std::uint32_t>((q[2] * dims_[1] + q[1]) * dims_[0] + q[0]);
  }

  // neighbour regions
  void grid_insert(std::uint32_t i);
  void grid_remove(std::uint32_t i);
  void link_neighbours(std::uint32_t i, bool only_higher);
  void unlink(std::uint32_t from, std::uint32_t who);
  void rebuild_region(std::uint32_t i, double t);

  // dynamics
  double s_at(double t) const { return s0_ + gamma_ * t; }
  // Region margin: the base margin plus the room the particles have not grown into yet, so that
  // rho <= a s + margin0 + mean_a (1 - s) <= max_a + margin0 (the grid's bound) for s <= 1.
  double margin_at(double s) const { return margin_ + mean_a_ * std::max(1.0 - s, 0.0); }
  void advance(std::uint32_t i, double t) {
    Body& b = body_[i];
    const double dt = t - b.t;
    for (int k = 0; k < 3; ++k) b.x[k] += b.v[k] * dt;
    b.t = t;
  }
  Contact wall_contact(std::uint32_t i, double t) const;
  void scan(std::uint32_t i, double t, Contact& best) const;
  double exit_of(std::uint32_t i, double t) const;
  void predict(std::uint32_t i, double t) {
    contact_[i] = wall_contact(i, t);
    scan(i, t, contact_[i]);
    exit_[i] = exit_of(i, t);
  }
  void full_update(std::uint32_t i, double t) {
    predict(i, t);
    heap_.update(i, std::min(contact_[i].time, exit_[i]));
  }
  void process_wall(std::uint32_t i, double t);
  bool process_pair(std::uint32_t i, double t);
  void synchronise(double t) {
    for (std::uint32_t i = 0; i < n_; ++i) advance(i, t);
  }
  void rescale_and_rebuild();
  double kinetic_sum() const {
    double sum = 0;
    for (const Body& b : body_) sum += b.v[0] * b.v[0] + b.v[1] * b.v[1] + b.v[2] * b.v[2];
    return sum;
  }
  LsResult finish(double t_final, double s_final, LsResult::Stop stop, std::string reason);

  const LsSettings& set_;
  std::uint32_t n_ = 0;
  PeriodicAxes periodic_{};  // per axis: periodic, or two reflecting walls
  bool any_periodic_ = false;
  double ell_ = 1;             // internal length unit, in box units
  double fraction_at_s1_ = 0;  // packing fraction at s = 1 (the target)
  double margin_ = 0;          // base region margin (internal units)
  double mean_a_ = 1;          // mean size factor
  double length_[3] = {0, 0, 0};
  int dims_[3] = {1, 1, 1};  // grid of region centres
  double width_[3] = {1, 1, 1};

  std::vector<std::uint32_t> out_;  // output index of each internal particle
  std::vector<Body> body_;
  std::vector<std::uint32_t> count_;  // trajectory counters
  std::vector<Region> region_;
  NeighbourTable neighbours_;
  GridTable grid_;  // regions by the cell of their centre
  std::vector<std::uint32_t> grid_cell_, grid_slot_;
  std::vector<Contact> contact_;
  std::vector<double> exit_;
  EventHeap heap_;

  double s0_ = 0;     // growth factor at t = 0 of the current thermostat interval
  double gamma_ = 0;  // ds/dt
  double t_now_ = 0;  // time of the last processed event
  double sumv2_ = 0;  // sum of |v|^2, kept up to date event by event

  std::int64_t events_ = 0, collisions_ = 0, wall_hits_ = 0, rebuilds_ = 0, stale_ = 0;
  std::int64_t epoch_events_ = 0, epoch_collisions_ = 0;  // current thermostat interval
  double epoch_virial_ = 0;
  double pressure_ = 0;
  std::chrono::steady_clock::time_point start_;
};

void Engine::validate() const {
  const LsSettings& s = set_;
  if (s.particles == 0) throw UserError("LS packing: the particle count must be positive");
  if (s.particles > kIndexMask) throw UserError(fmt::format("LS packing: {} particles is too many", s.particles));
  const Vec3 size = s.box.size();
  if (!(size.minCoeff() > 0) || !std::isfinite(size.maxCoeff()))
    throw UserError("LS packing: the box must have a positive, finite size on every axis");
  if (!(s.target_fraction > 0 && s.target_fraction < 1))
    throw UserError(fmt::format("LS packing: the target fraction {} must lie in (0, 1)", s.target_fraction));
  if (!(s.initial_fraction > 0 && s.initial_fraction <= 0.35))
    throw UserError(fmt::format("LS packing: the initial fraction {} must lie in (0, 0.35]", s.initial_fraction));
  if (!(s.growth_rate > 0 && std::isfinite(s.growth_rate)))
    throw UserError(fmt::format("LS packing: the growth rate {} must be positive", s.growth_rate));
  if (!(s.jamming_pressure > 1))
    throw UserError(fmt::format("LS packing: the jamming pressure {} must exceed 1", s.jamming_pressure));
  if (s.max_events < 0) throw UserError("LS packing: max_events must be >= 0 (0 = no limit)");
  check_spread("LS packing", s.distribution, s.spread);
}

std::vector<double> Engine::draw_size_factors(Rng& rng) const {
  return cobeam::draw_size_factors(set_.distribution, set_.spread, n_, rng);
}

void Engine::set_up_grid(double max_rho) {
  // Cells at least 2 max rho wide: overlapping regions have their centres in adjacent cells.
  const double min_width = (2.0 * max_rho + kRegionTolerance) * (1.0 + 1e-9);
  std::size_t total = 1;
  for (int k = 0; k < 3; ++k) {
    const double cells = std::floor(length_[k] / min_width);
    if (periodic_[static_cast<std::size_t>(k)] && cells < 3)
      throw UserError(
          fmt::format("LS packing: a periodic box needs room for 3 neighbour cells (each one "
                      "largest final diameter plus one mean radius) per axis; axis {} has room "
                      "for {:.3g}: use more particles or a more cubic box",
                      "xyz"[k], length_[k] / min_width));
  }
  const Eigen::Vector3i cells = grid_dims(Vec3(length_[0], length_[1], length_[2]), min_width, n_, any_periodic_ ? 3 : 1);
  for (int k = 0; k < 3; ++k) {
    dims_[k] = cells[k];
    width_[k] = length_[k] / dims_[k];
    total *= static_cast<std::size_t>(dims_[k]);
  }
  grid_.reset(total, 8);
}

void Engine::place_rsa(Rng& rng, const std::vector<double>& a_by_output, double s_initial,
                       std::vector<std::array<double, 3>>& x_by_output) const {
  // Random sequential addition at s_initial, largest particles first, with a linked-list grid.
  const double max_a = *std::max_element(a_by_output.begin(), a_by_output.end());
  const double min_width = 2.0 * max_a * s_initial;
  int dims[3];
  double width[3];
  const Eigen::Vector3i cells = grid_dims(Vec3(length_[0], length_[1], length_[2]), min_width, n_);
  for (int k = 0; k < 3; ++k) {
    dims[k] = cells[k];
    width[k] = length_[k] / dims[k];
  }
  const std::size_t n_cells =
      static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> head(n_cells, none), next(n_, none);
  std::vector<std::uint32_t> order(n_);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t p, std::uint32_t q) {
    return a_by_output[p] > a_by_output[q] || (a_by_output[p] == a_by_output[q] && p < q);
  });
  x_by_output.assign(n_, {0.0, 0.0, 0.0});
  const std::int64_t max_attempts = 1000000;
  for (std::size_t placed = 0; placed < n_; ++placed) {
    const std::uint32_t p = order[placed];
    const double r = a_by_output[p] * s_initial;
    std::array<double, 3> x{};
    int c[3] = {0, 0, 0};
    bool ok = false;
    for (std::int64_t attempt = 0; attempt < max_attempts && !ok; ++attempt) {
      for (int k = 0; k < 3; ++k) {
        x[k] = periodic_[static_cast<std::size_t>(k)] ? length_[k] * rng.uniform()
                                                      : r + (length_[k] - 2.0 * r) * rng.uniform();
        c[k] = std::clamp(static_cast<int>(std::floor(x[k] / width[k])), 0, dims[k] - 1);
      }
      ok = true;
      for (int oz = -1; oz <= 1 && ok; ++oz)
        for (int oy = -1; oy <= 1 && ok; ++oy)
          for (int ox = -1; ox <= 1 && ok; ++ox) {
            int q[3] = {c[0] + ox, c[1] + oy, c[2] + oz};
            bool inside = true;
            for (int k = 0; k < 3; ++k) {
              if (q[k] >= 0 && q[k] < dims[k]) continue;
              if (!periodic_[static_cast<std::size_t>(k)] || dims[k] < 3) inside = false;
              q[k] = (q[k] + dims[k]) % dims[k];
            }
            if (!inside) continue;
            const std::size_t cell =
                (static_cast<std::size_t>(q[2]) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(q[1])) *
                    static_cast<std::size_t>(dims[0]) +
                static_cast<std::size_t>(q[0]);
            for (std::uint32_t o = head[cell]; o != none; o = next[o]) {
              double d2 = 0;
              for (int k = 0; k < 3; ++k) {
                double d = x_by_output[o][k] - x[k];
                if (periodic_[static_cast<std::size_t>(k)]) d -= length_[k] * std::round(d / length_[k]);
                d2 += d * d;
              }
              const double sigma = r + a_by_output[o] * s_initial;
              if (d2 <= sigma * sigma) {
                ok = false;
                break;
              }
            }
          }
    }
    if (!ok)
      throw UserError(
          fmt::format("LS packing: random sequential addition could not place particle {} of {} "
                      "at the initial fraction; lower initial_fraction or enlarge the box",
                      placed + 1, n_));
    x_by_output[p] = x;
    const std::size_t cell =
        (static_cast<std::size_t>(c[2]) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(c[1])) *
            static_cast<std::size_t>(dims[0]) +
        static_cast<std::size_t>(c[0]);
    next[p] = head[cell];
    head[cell] = p;
  }
}

void Engine::grid_insert(std::uint32_t i) {
  const std::uint32_t cell = grid_cell_of(region_[i].c);
  grid_cell_[i] = cell;
  const Region& r = region_[i];
  grid_slot_[i] = grid_.insert(cell, {{r.c[0], r.c[1], r.c[2]}, r.rho, i});
}

void Engine::grid_remove(std::uint32_t i) {
  const std::uint32_t moved = grid_.erase(grid_cell_[i], grid_slot_[i]);
  if (moved != GridTable::none) grid_slot_[moved] = grid_slot_[i];
}

void Engine::link_neighbours(std::uint32_t i, bool only_higher) {
  // Every j whose region overlaps i's, from the 27 grid cells around i's centre (a periodic box
  // has >= 3 cells per axis, so no cell is visited twice).
  const Region& ri = region_[i];
  const int cx = static_cast<int>(grid_cell_[i] % static_cast<std::uint32_t>(dims_[0]));
  const int cy =
      static_cast<int>(grid_cell_[i] / static_cast<std::uint32_t>(dims_[0]) % static_cast<std::uint32_t>(dims_[1]));
  const int cz = static_cast<int>(grid_cell_[i] / static_cast<std::uint32_t>(dims_[0] * dims_[1]));
  std::size_t cells[27];
  int n_cells = 0;
  for (int oz = -1; oz <= 1; ++oz)
    for (int oy = -1; oy <= 1; ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        int q[3] = {cx + ox, cy + oy, cz + oz};
        bool inside = true;
        for (int k = 0; k < 3; ++k) {
          if (q[k] >= 0 && q[k] < dims_[k]) continue;
          if (!periodic_[static_cast<std::size_t>(k)]) inside = false;
          q[k] = (q[k] + dims_[k]) % dims_[k];
        }
        if (!inside) continue;
        cells[n_cells++] = static_cast<std::size_t>((q[2] * dims_[1] + q[1]) * dims_[0] + q[0]);
      }
  for (int c = 0; c < n_cells; ++c) grid_.prefetch(cells[c]);  // overlap the misses (large N)
  const std::uint32_t first_new = neighbours_.size(i);
  for (int c = 0; c < n_cells; ++c) {
    const GridEntry* const begin = grid_.begin(cells[c]);
    const GridEntry* const end = begin + grid_.count(cells[c]);
    for (const GridEntry* rj = begin; rj != end; ++rj) {
      const std::uint32_t j = rj->id;
      if (j == i || (only_higher && j < i)) continue;
      int shift[3] = {0, 0, 0};
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double d = rj->c[k] - ri.c[k];
        if (periodic_[static_cast<std::size_t>(k)]) {  // centres are inside the box: one image correction at most
          if (d > 0.5 * length_[k]) {
            d -= length_[k];
            shift[k] = -1;
          } else if (d < -0.5 * length_[k]) {
            d += length_[k];
            shift[k] = 1;
          }
        }
        d2 += d * d;
      }
      const double reach = ri.rho + rj->rho + kRegionTolerance;
      if (d2 <= reach * reach) neighbours_.push(i, Neighbour::make(j, shift));
    }
  }
  // The reverse entries (lists stay symmetric), after asking for the lists' cache lines.
  const std::uint32_t last_new = neighbours_.size(i);
  for (std::uint32_t k = first_new; k < last_new; ++k) neighbours_.prefetch(neighbours_.begin(i)[k].j());
  for (std::uint32_t k = first_new; k < last_new; ++k) {
    const Neighbour e = neighbours_.begin(i)[k];
    const int back[3] = {-e.shift(0), -e.shift(1), -e.shift(2)};
    neighbours_.push(e.j(), Neighbour::make(i, back));
  }
}

void Engine::unlink(std::uint32_t from, std::uint32_t who) {
  COBEAM_VERIFY(neighbours_.remove(from, who),
                "neighbour lists are not symmetric: " << who << " missing from " << from);
}

void Engine::rebuild_region(std::uint32_t i, double t) {
  ++rebuilds_;
  advance(i, t);
  for (const Neighbour* e = neighbours_.begin(i); e != neighbours_.end(i); ++e) neighbours_.prefetch(e->j());
  for (const Neighbour* e = neighbours_.begin(i); e != neighbours_.end(i); ++e) unlink(e->j(), i);
  neighbours_.clear(i);
  grid_remove(i);
  Body& b = body_[i];
  for (int k = 0; k < 3; ++k) {
    if (!periodic_[static_cast<std::size_t>(k)]) continue;
    while (b.x[k] < 0) b.x[k] += length_[k];
    while (b.x[k] >= length_[k]) b.x[k] -= length_[k];
  }
  Region& r = region_[i];
  for (int k = 0; k < 3; ++k) r.c[k] = b.x[k];
  r.rho = b.a * s_at(t) + margin_at(s_at(t));
  grid_insert(i);
  link_neighbours(i, false);
  full_update(i, t);
}

Contact Engine::wall_contact(std::uint32_t i, double t) const {
  Contact best;
  if (periodic_[0] && periodic_[1] && periodic_[2]) return best;
  const Body& b = body_[i];
  const double dt = t - b.t;
  const double r = body_[i].a * s_at(t);
  const double g = body_[i].a * gamma_;
  for (int k = 0; k < 3; ++k) {
    const double x = b.x[k] + b.v[k] * dt;
    const double v = b.v[k];
    if (periodic_[static_cast<std::size_t>(k)]) continue;
    // low wall: gap x - R closes at rate g - v; high wall: gap L - x - R closes at rate v + g.
    if (v < g) {
      const double tau = std::max(x - r, 0.0) / (g - v);
      if (t + tau < best.time) best = {t + tau, 0, 0, ContactKind::wall, static_cast<std::uint8_t>(2 * k)};
    }
    if (v + g > 0) {
      const double tau = std::max(length_[k] - x - r, 0.0) / (v + g);
      if (t + tau < best.time) best = {t + tau, 0, 0, ContactKind::wall, static_cast<std::uint8_t>(2 * k + 1)};
    }
  }
  return best;
}

void Engine::scan(std::uint32_t i, double t, Contact& best) const {
  const Body& bi = body_[i];
  const double dti = t - bi.t;
  const double xi0 = bi.x[0] + bi.v[0] * dti, xi1 = bi.x[1] + bi.v[1] * dti, xi2 = bi.x[2] + bi.v[2] * dti;
  const double s = s_at(t);
  const double l0 = length_[0], l1 = length_[1], l2 = length_[2];
  double best_tau = best.time - t;
  std::uint32_t best_j = n_;
  const Neighbour* const first = neighbours_.begin(i);
  const Neighbour* const last = neighbours_.end(i);
  // Ask for all the partners' cache lines first: with large N these are misses, and issuing them
  // together overlaps their latencies.
  for (const Neighbour* it = first; it != last; ++it) __builtin_prefetch(&body_[it->j()]);
  for (const Neighbour* it = first; it != last; ++it) {
    const std::uint32_t j = it->j();
    const Body& bj = body_[j];
    const double dtj = t - bj.t;
    const double rx = bj.x[0] + bj.v[0] * dtj + it->shift(0) * l0 - xi0;
    const double ry = bj.x[1] + bj.v[1] * dtj + it->shift(1) * l1 - xi1;
    const double rz = bj.x[2] + bj.v[2] * dtj + it->shift(2) * l2 - xi2;
    const double sum_a = bi.a + bj.a;
    const double tau =
        contact_time(rx, ry, rz, bj.v[0] - bi.v[0], bj.v[1] - bi.v[1], bj.v[2] - bi.v[2], sum_a * s, sum_a * gamma_);
    if (tau < best_tau) {
      best_tau = tau;
      best_j = j;
    }
  }
  if (best_j < n_ && t + best_tau < best.time) best = {t + best_tau, best_j, count_[best_j], ContactKind::pair, 0};
}

double Engine::exit_of(std::uint32_t i, double t) const {
  const Body& b = body_[i];
  const Region& r = region_[i];
  const double dt = t - b.t;
  const double p[3] = {b.x[0] + b.v[0] * dt - r.c[0], b.x[1] + b.v[1] * dt - r.c[1], b.x[2] + b.v[2] * dt - r.c[2]};
  return t + exit_time(p, b.v, r.rho - b.a * s_at(t), b.a * gamma_);
}

void Engine::process_wall(std::uint32_t i, double t) {
  ++wall_hits_;
  advance(i, t);
  Body& b = body_[i];
  const int axis = contact_[i].wall / 2;
  const bool high = contact_[i].wall % 2 == 1;
  const double g = b.a * gamma_;
  const double v = b.v[axis];
  // Reverse the gap rate in the frame of the growing surface, with a floor on the outgoing speed.
  const double v_new = high ? -g - std::max(v + g, kMinSeparationSpeed) : g + std::max(g - v, kMinSeparationSpeed);
  sumv2_ += v_new * v_new - v * v;
  b.v[axis] = v_new;
  ++count_[i];
  full_update(i, t);
}

bool Engine::process_pair(std::uint32_t i, double t) {
  const std::uint32_t j = contact_[i].partner;
  if (count_[j] != contact_[i].partner_count) {  // stale: the partner has moved on
    ++stale_;
    full_update(i, t);
    return false;
  }
  ++collisions_;
  ++epoch_collisions_;
  advance(i, t);
  advance(j, t);
  Body& bi = body_[i];
  Body& bj = body_[j];
  double dr[3];
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    dr[k] = bj.x[k] - bi.x[k];
    if (periodic_[static_cast<std::size_t>(k)]) {  // positions stay within rho of the box: one image correction at most
      if (dr[k] > 0.5 * length_[k])
        dr[k] -= length_[k];
      else if (dr[k] < -0.5 * length_[k])
        dr[k] += length_[k];
    }
    d2 += dr[k] * dr[k];
  }
  const double dist = std::sqrt(d2);
  COBEAM_VERIFY(dist > 0, "particles " << out_[i] << " and " << out_[j] << " coincide");
  double un = 0;
  for (int k = 0; k < 3; ++k) un += (bj.v[k] - bi.v[k]) * dr[k];
  un /= dist;
  const double sum_a = bi.a + bj.a;
  const double w = collision_impulse(un, sum_a * gamma_);
  double before = 0, after = 0;
  for (int k = 0; k < 3; ++k) {
    const double nk = dr[k] / dist;
    before += bi.v[k] * bi.v[k] + bj.v[k] * bj.v[k];
    bi.v[k] -= w * nk;
    bj.v[k] += w * nk;
    after += bi.v[k] * bi.v[k] + bj.v[k] * bj.v[k];
  }
  sumv2_ += after - before;
  epoch_virial_ += w * sum_a * s_at(t);
  ++count_[i];
  ++count_[j];
  full_update(i, t);
  full_update(j, t);
  return true;
}

void Engine::rescale_and_rebuild() {
  // All particles are at t_now_: move the time origin there, rescale to kT = 1, predict afresh.
  s0_ = s_at(t_now_);
  for (Body& b : body_) b.t = 0;
  t_now_ = 0;
  const double sum = kinetic_sum();
  if (sum > 0) {
    const double scale = std::sqrt(3.0 * static_cast<double>(n_) / sum);
    for (Body& b : body_)
      for (double& v : b.v) v *= scale;
  }
  sumv2_ = kinetic_sum();
  for (std::uint32_t& c : count_) ++c;
  std::vector<double> keys(n_);
  for (std::uint32_t i = 0; i < n_; ++i) {
    predict(i, 0.0);
    keys[i] = std::min(contact_[i].time, exit_[i]);
  }
  heap_.build(keys);
  epoch_events_ = epoch_collisions_ = 0;
  epoch_virial_ = 0;
}

// ---------------------------------------------------------------------------------------------
// Final checks, on the output packing (box units).

struct OverlapCheck {
  double pair = -1.0, wall = -1.0;  // -1: no pair within twice its contact distance (e.g. N = 1)
};

OverlapCheck check_overlaps(const Packing& p, const PeriodicAxes& periodic) {
  const bool any = any_periodic(periodic);
  OverlapCheck out;
  const std::size_t n = p.size();
  if (n == 0) return out;
  const Vec3 size = p.box.size();
  const double reach = 2.0 * p.max_radius();
  int dims[3];
  double width[3];
  const Eigen::Vector3i grid = grid_dims(size, reach, n, any ? 3 : 1);
  for (int k = 0; k < 3; ++k) {
    dims[k] = grid[k];
    if (periodic[static_cast<std::size_t>(k)] && dims[k] < 3) dims[k] = 1;  // (cannot happen: the engine needs 3 cells) brute force
    width[k] = size[k] / dims[k];
  }
  const std::size_t n_cells =
      static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]) * static_cast<std::size_t>(dims[2]);
  auto coord = [&](const Vec3& x, int k) {
    return std::clamp(static_cast<int>(std::floor((x[k] - p.box.lo[k]) / width[k])), 0, dims[k] - 1);
  };
  auto linear = [&](int cx, int cy, int cz) {
    return (static_cast<std::size_t>(cz) * static_cast<std::size_t>(dims[1]) + static_cast<std::size_t>(cy)) *
               static_cast<std::size_t>(dims[0]) +
           static_cast<std::size_t>(cx);
  };
  std::vector<std::vector<std::uint32_t>> cells(n_cells);
  for (std::size_t i = 0; i < n; ++i)
    cells[linear(coord(p.centre[i], 0), coord(p.centre[i], 1), coord(p.centre[i], 2))].push_back(
        static_cast<std::uint32_t>(i));
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& xi = p.centre[i];
    const double ri = p.radius[i];
    for (int k = 0; k < 3; ++k) {
      if (!periodic[static_cast<std::size_t>(k)]) {
        out.wall = std::max(out.wall, (ri - (xi[k] - p.box.lo[k])) / ri);
        out.wall = std::max(out.wall, (ri - (p.box.hi[k] - xi[k])) / ri);
      }
    }
    const int c[3] = {coord(xi, 0), coord(xi, 1), coord(xi, 2)};
    const int span[3] = {dims[0] == 1 ? 0 : 1, dims[1] == 1 ? 0 : 1, dims[2] == 1 ? 0 : 1};
    for (int oz = -span[2]; oz <= span[2]; ++oz)
      for (int oy = -span[1]; oy <= span[1]; ++oy)
        for (int ox = -span[0]; ox <= span[0]; ++ox) {
          int q[3] = {c[0] + ox, c[1] + oy, c[2] + oz};
          bool inside = true;
          for (int k = 0; k < 3; ++k) {
            if (q[k] >= 0 && q[k] < dims[k]) continue;
            if (!periodic[static_cast<std::size_t>(k)]) inside = false;
            q[k] = (q[k] + dims[k]) % dims[k];
          }
          if (!inside) continue;
          for (const std::uint32_t j : cells[linear(q[0], q[1], q[2])]) {
            if (j <= i) continue;
            Vec3 d = p.centre[j] - xi;
            for (int k = 0; k < 3; ++k)
              if (periodic[static_cast<std::size_t>(k)]) d[k] -= size[k] * std::round(d[k] / size[k]);
            const double sigma = ri + p.radius[j];
            out.pair = std::max(out.pair, (sigma - d.norm()) / sigma);
          }
        }
  }
  return out;
}

LsResult Engine::finish(double t_final, double s_final, LsResult::Stop stop, std::string reason) {
  synchronise(t_final);
  LsResult r;
  r.stop = stop;
  r.stop_reason = std::move(reason);
  r.events = events_;
  r.collisions = collisions_;
  r.wall_collisions = wall_hits_;
  r.reduced_pressure = pressure_;
  r.radius_scale = s_final * ell_;
  Packing& p = r.packing;
  p.box = set_.box;
  p.periodic = periodic_;
  p.centre.assign(n_, Vec3::Zero());
  p.radius.assign(n_, 0.0);
  const Vec3 size = set_.box.size();
  for (std::uint32_t i = 0; i < n_; ++i) {
    const Body& b = body_[i];
    Vec3 c;
    for (int k = 0; k < 3; ++k) {
      double x = b.x[k] * ell_;
      if (periodic_[static_cast<std::size_t>(k)]) {
        while (x < 0) x += size[k];
        while (x >= size[k]) x -= size[k];
      }
      c[k] = set_.box.lo[k] + x;
    }
    p.centre[out_[i]] = c;
    p.radius[out_[i]] = b.a * r.radius_scale;
  }
  r.fraction = p.packing_fraction();
  const OverlapCheck check = check_overlaps(p, periodic_);
  r.max_overlap = check.pair;
  r.max_wall_overlap = check.wall;  // over the walled axes
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  COBEAM_VERIFY(r.max_overlap <= kOverlapBug && r.max_wall_overlap <= kOverlapBug,
                "LS packing ends with an overlap: pairs " << r.max_overlap << ", walls " << r.max_wall_overlap);
  log::debug(
      "LS packing: {} ({} events: {} collisions, {} wall hits, {} region rebuilds; {} stale predictions; "
      "{:.3g} s)",
      r.stop_reason, events_, collisions_, wall_hits_, rebuilds_, stale_, r.seconds);
  return r;
}

LsResult Engine::run() {
  set_up();
  return event_loop();
}

void Engine::set_up() {
  start_ = std::chrono::steady_clock::now();
  validate();
  n_ = static_cast<std::uint32_t>(set_.particles);
  periodic_ = set_.periodic;
  any_periodic_ = any_periodic(periodic_);
  Rng rng(set_.seed);
  const std::vector<double> a_out = draw_size_factors(rng);
  double sum_a = 0, sum_a3 = 0;
  for (const double v : a_out) {
    sum_a += v;
    sum_a3 += v * v * v;
  }
  const double max_a = *std::max_element(a_out.begin(), a_out.end());

  // Length unit: s = 1 at the target fraction.
  const Vec3 size = set_.box.size();
  fraction_at_s1_ = set_.target_fraction;
  ell_ = std::cbrt(set_.target_fraction * set_.box.volume() / (4.0 / 3.0 * kPi * sum_a3));
  for (int k = 0; k < 3; ++k) {
    length_[k] = size[k] / ell_;
    if (!periodic_[static_cast<std::size_t>(k)] && length_[k] <= 2.0 * max_a)
      throw UserError(
          fmt::format("LS packing: the box is only {:.3g} largest final diameters wide on axis {}; "
                      "lower the target fraction or use more, smaller particles",
                      length_[k] / (2.0 * max_a), "xyz"[k]));
  }
  mean_a_ = sum_a / n_;
  margin_ = kRegionMargin * mean_a_;
  set_up_grid(max_a + margin_);

  const double initial_fraction = std::min(set_.initial_fraction, 0.5 * set_.target_fraction);
  const double s_initial = std::cbrt(initial_fraction / set_.target_fraction);
  std::vector<std::array<double, 3>> x_out;
  place_rsa(rng, a_out, s_initial, x_out);

  // Internal order: by grid cell, so that neighbours tend to be close in memory.
  std::vector<std::uint32_t> cell_out(n_);
  for (std::uint32_t p = 0; p < n_; ++p) cell_out[p] = grid_cell_of(x_out[p].data());
  out_.resize(n_);
  std::iota(out_.begin(), out_.end(), 0u);
  std::sort(out_.begin(), out_.end(), [&](std::uint32_t p, std::uint32_t q) {
    return cell_out[p] < cell_out[q] || (cell_out[p] == cell_out[q] && p < q);
  });
  std::vector<std::array<double, 3>> v_out(n_);
  for (auto& v : v_out)
    for (double& c : v) c = rng.normal();
  if (any_periodic_ && n_ > 1) {  // zero total momentum along the periodic axes (conserved there)
    double mean[3] = {0, 0, 0};
    for (const auto& v : v_out)
      for (int k = 0; k < 3; ++k) mean[k] += v[k];
    for (auto& v : v_out)
      for (int k = 0; k < 3; ++k)
        if (periodic_[static_cast<std::size_t>(k)]) v[k] -= mean[k] / n_;
  }
  body_.resize(n_);
  count_.assign(n_, 0);
  region_.resize(n_);
  neighbours_.reset(n_, 32);
  grid_cell_.resize(n_);
  grid_slot_.resize(n_);
  contact_.assign(n_, Contact{});
  exit_.assign(n_, kInf);
  s0_ = s_initial;
  gamma_ = set_.growth_rate;
  t_now_ = 0;
  for (std::uint32_t i = 0; i < n_; ++i) {
    const std::uint32_t p = out_[i];
    Body& b = body_[i];
    for (int k = 0; k < 3; ++k) {
      b.x[k] = x_out[p][k];
      b.v[k] = v_out[p][k];
      region_[i].c[k] = b.x[k];
    }
    b.t = 0;
    b.a = a_out[p];
    region_[i].rho = b.a * s0_ + margin_at(s0_);
    grid_insert(i);
  }
  for (std::uint32_t i = 0; i < n_; ++i) link_neighbours(i, true);
  rescale_and_rebuild();
}

LsResult Engine::event_loop() {
  const double nd = static_cast<double>(n_);
  const std::int64_t epoch_cap = kEpochEventsPerParticle * static_cast<std::int64_t>(n_) + 1000;
  const std::int64_t zero_run_cap = 10 * static_cast<std::int64_t>(n_) + 1000;
  std::int64_t zero_run = 0;
  std::int64_t next_progress = kProgressInterval;
  auto interval_pressure = [&](double dt) {
    const double kt = (sumv2_ + 3.0 * nd) / (6.0 * nd);  // mean of the start (1) and the end kT
    return 1.0 + epoch_virial_ / (3.0 * nd * kt * dt);
  };
  auto fraction_now = [&] {
    const double s = s_at(t_now_);
    return fraction_at_s1_ * s * s * s;
  };
  for (;;) {
    const EventHeap::Node top = heap_.top();
    const double t_target = (1.0 - s0_) / gamma_;
    if (top.time >= t_target) {
      // The pressure of the running interval, unless it is too short to be meaningful.
      if (t_target > 0 && epoch_collisions_ > 0 &&
          (epoch_collisions_ >= static_cast<std::int64_t>(n_) || pressure_ == 0))
        pressure_ = interval_pressure(t_target);
      return finish(
          t_target, 1.0, LsResult::Stop::target_fraction,
          fmt::format("target packing fraction {} reached (reduced pressure {:.4g})", set_.target_fraction, pressure_));
    }
    if (sumv2_ > kThermostatGain * 3.0 * nd || epoch_events_ >= epoch_cap) {
      // End of a thermostat interval: pressure, jamming and stall checks, then rescale.
      synchronise(t_now_);
      const double dt = t_now_;
      const double s_old = s0_, s_new = s_at(t_now_);
      if (dt > 0 && epoch_collisions_ > 0) pressure_ = interval_pressure(dt);
      if (pressure_ > set_.jamming_pressure)
        return finish(t_now_, s_new, LsResult::Stop::jammed,
                      fmt::format("jammed: reduced pressure {:.4g} exceeds the threshold {:.4g} at packing "
                                  "fraction {:.6f}",
                                  pressure_, set_.jamming_pressure, fraction_now()));
      if (s_new - s_old <= 64.0 * std::numeric_limits<double>::epsilon() * s_old)
        return finish(t_now_, s_new, LsResult::Stop::stalled,
                      fmt::format("stalled: {} events advanced the growth factor by {:.3g} (relative), below "
                                  "round-off, at packing fraction {:.6f} (reduced pressure {:.4g})",
                                  epoch_events_, (s_new - s_old) / s_old, fraction_now(), pressure_));
      rescale_and_rebuild();
      continue;
    }
    if (set_.max_events > 0 && events_ >= set_.max_events)
      return finish(t_now_, s_at(t_now_), LsResult::Stop::event_limit,
                    fmt::format("event limit {} reached at packing fraction {:.6f} (reduced pressure {:.4g})",
                                set_.max_events, fraction_now(), pressure_));

    const std::uint32_t i = top.id;
    const double t = top.time;
    COBEAM_VERIFY(t >= t_now_, "event at " << t << " before the current time " << t_now_);
    const bool advanced = t > t_now_;
    t_now_ = t;
    if (exit_[i] <= contact_[i].time) {
      rebuild_region(i, t);
    } else if (contact_[i].kind == ContactKind::wall) {
      process_wall(i, t);
    } else if (!process_pair(i, t)) {
      continue;  // a stale prediction, recomputed: not an event
    }
    ++events_;
    ++epoch_events_;
    zero_run = advanced ? 0 : zero_run + 1;
    if (zero_run > zero_run_cap)
      return finish(t_now_, s_at(t_now_), LsResult::Stop::stalled,
                    fmt::format("stalled: {} consecutive events without the time advancing, at packing "
                                "fraction {:.6f} (reduced pressure {:.4g})",
                                zero_run, fraction_now(), pressure_));
    if (events_ >= next_progress) {
      next_progress += kProgressInterval;
      if (set_.progress) {
        LsProgress pr;
        pr.fraction = fraction_now();
        pr.events = events_;
        pr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        pr.events_per_second = pr.seconds > 0 ? static_cast<double>(events_) / pr.seconds : 0.0;
        pr.reduced_pressure = pressure_;
        set_.progress(pr);
      }
    }
  }
}

}  // namespace

LsResult generate_ls_packing(const LsSettings& settings) {
  Engine engine(settings);
  return engine.run();
}

namespace ls_detail {

double pair_contact_time(const Vec3& dr, const Vec3& du, double sigma, double g) {
  return contact_time(dr.x(), dr.y(), dr.z(), du.x(), du.y(), du.z(), sigma, g);
}

double pair_collision_impulse(double normal_velocity, double g) { return collision_impulse(normal_velocity, g); }

}  // namespace ls_detail
}  // namespace cobeam

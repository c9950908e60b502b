#include "cobeam/packing/fibre_array.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/size_factors.hpp"

namespace cobeam {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Section {
  double lu, lv;  // the cell's edges across the fibres
  double wrap_u(double d) const { return d - lu * std::round(d / lu); }
  double wrap_v(double d) const { return d - lv * std::round(d / lv); }
  double distance(const double* a, const double* b) const { return std::hypot(wrap_u(a[0] - b[0]), wrap_v(a[1] - b[1])); }
};

// The smallest centre distance from fibre k (at x) to any other, nearest images.
double nearest(const std::vector<std::array<double, 2>>& c, std::size_t k, const double* x, const Section& s) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t m = 0; m < c.size(); ++m)
    if (m != k) d = std::min(d, s.distance(x, c[m].data()));
  return d;
}

// A square arrangement of at least N sites over the section, N of them taken in a random order.
std::vector<std::array<double, 2>> start_sites(const FibreArraySettings& set, const Section& s, double reach,
                                               PackingRng& rng) {
  const int nu = static_cast<int>(std::ceil(std::sqrt(set.count * s.lu / s.lv)));
  const int nv = (set.count + nu - 1) / nu;
  const double du = s.lu / nu, dv = s.lv / nv;
  if (std::min(du, dv) < reach)
    throw UserError(fmt::format("phases.fibres: {} fibres at fraction {:g} with min_gap {:g} m do not fit a square "
                                "start arrangement of the section ({} x {} sites {:.3g} x {:.3g} m apart, centres need "
                                "{:.3g} m): lower phases.fibres.fraction or min_gap",
                                set.count, set.fraction, set.min_gap, nu, nv, du, dv, reach));
  std::vector<std::array<double, 2>> sites;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) sites.push_back({(i + 0.5) * du, (j + 0.5) * dv});
  for (std::size_t k = sites.size() - 1; k > 0; --k)  // Fisher-Yates with the project's generator
    std::swap(sites[k], sites[static_cast<std::size_t>(rng.uniform() * static_cast<double>(k + 1))]);
  sites.resize(static_cast<std::size_t>(set.count));
  return sites;
}

}  // namespace

FibreArray random_fibre_array(const Box& box, const FibreArraySettings& set) {
  COBEAM_VERIFY(set.count > 0 && set.fraction > 0 && set.fraction < 1, "fibre array " << set.count << ", " << set.fraction);
  const int u = (set.axis + 1) % 3, v = (set.axis + 2) % 3;
  const Section s{box.size()[u], box.size()[v]};
  FibreArray out;
  out.axis = set.axis;
  out.radius = std::sqrt(set.fraction * s.lu * s.lv / (kPi * set.count));
  const double reach = 2.0 * out.radius + set.min_gap;  // the least centre distance
  PackingRng rng(set.seed);
  std::vector<std::array<double, 2>> c = start_sites(set, s, reach, rng);
  double step = 0.5 * std::min(s.lu, s.lv) / std::sqrt(static_cast<double>(set.count));
  std::size_t kept = 0, tried = 0;
  for (int sweep = 0; sweep < set.sweeps; ++sweep) {
    std::size_t kept_now = 0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      double x[2] = {c[k][0] + step * (2.0 * rng.uniform() - 1.0), c[k][1] + step * (2.0 * rng.uniform() - 1.0)};
      x[0] -= s.lu * std::floor(x[0] / s.lu), x[1] -= s.lv * std::floor(x[1] / s.lv);
      if (nearest(c, k, x, s) >= reach) c[k] = {x[0], x[1]}, ++kept_now;
    }
    kept += kept_now, tried += c.size();
    const double rate = static_cast<double>(kept_now) / static_cast<double>(c.size());
    step = std::min(step * (rate > 1.0 / 3.0 ? 1.1 : 0.9), 0.5 * std::min(s.lu, s.lv));
  }
  out.acceptance = tried ? static_cast<double>(kept) / static_cast<double>(tried) : 0.0;
  out.smallest_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < c.size(); ++k) {
    out.smallest_gap = std::min(out.smallest_gap, nearest(c, k, c[k].data(), s) - 2.0 * out.radius);
    Vec3 centre = 0.5 * (box.lo + box.hi);
    centre[u] = box.lo[u] + c[k][0];
    centre[v] = box.lo[v] + c[k][1];
    out.centre.push_back(centre);
  }
  if (c.size() == 1) out.smallest_gap = std::min(s.lu, s.lv) - 2.0 * out.radius;
  return out;
}

std::vector<Inclusion> fibre_inclusions(const FibreArray& a, const Box& box, std::uint8_t phase, const std::string& name) {
  const int u = (a.axis + 1) % 3, v = (a.axis + 2) % 3;
  const Vec3 size = box.size();
  std::vector<Inclusion> out;
  for (std::size_t k = 0; k < a.centre.size(); ++k)
    for (int du = -1; du <= 1; ++du)
      for (int dv = -1; dv <= 1; ++dv) {
        Vec3 c = a.centre[k];
        c[u] += du * size[u];
        c[v] += dv * size[v];
        // The disc reaches into the section when its centre is within r of the rectangle.
        const double gu = std::max({box.lo[u] - c[u], 0.0, c[u] - box.hi[u]});
        const double gv = std::max({box.lo[v] - c[v], 0.0, c[v] - box.hi[v]});
        if (std::hypot(gu, gv) >= a.radius) continue;
        Inclusion inc;
        inc.name = fmt::format("{}_{}{}", name, k, du == 0 && dv == 0 ? "" : "_image");
        inc.phase = phase;
        inc.shape.kind = ShapeKind::cylinder;
        inc.shape.centre = c;
        inc.shape.axis = Vec3::Unit(a.axis);
        inc.shape.radius = a.radius;
        out.push_back(inc);
      }
  return out;
}

}  // namespace cobeam

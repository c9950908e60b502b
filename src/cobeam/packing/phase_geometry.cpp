#include "cobeam/packing/phase_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"

namespace cobeam {

namespace {
constexpr double pi = 3.14159265358979323846;
}

bool Shape::contains(const Vec3& x) const {
  switch (kind) {
    case ShapeKind::sphere:
      return (x - centre).squaredNorm() <= radius * radius;
    case ShapeKind::cylinder: {
      const Vec3 d = x - centre;
      return (d - d.dot(axis) * axis).squaredNorm() <= radius * radius;
    }
    case ShapeKind::box:
      return (x.array() >= box.lo.array()).all() && (x.array() <= box.hi.array()).all();
  }
  return false;
}

double Shape::signed_distance(const Vec3& x) const {
  switch (kind) {
    case ShapeKind::sphere:
      return (x - centre).norm() - radius;
    case ShapeKind::cylinder: {
      const Vec3 d = x - centre;
      return (d - d.dot(axis) * axis).norm() - radius;
    }
    case ShapeKind::box: {
      const Vec3 q = ((x - box.lo).cwiseMin(box.hi - x)).eval();  // >= 0 inside, per axis
      if ((q.array() >= 0).all()) return -q.minCoeff();
      return (-q.cwiseMin(0.0)).norm();
    }
  }
  return 0;
}

namespace {

// Where |w + t d|^2 <= r^2 along the line (w the start relative to the centre, both reduced to
// what the shape measures): the roots of a quadratic; a line with d = 0 is all in or all out.
std::optional<std::pair<double, double>> quadratic_chord(const Vec3& w, const Vec3& d, double r) {
  const double a = d.squaredNorm(), b = w.dot(d), c = w.squaredNorm() - r * r;
  const double inf = std::numeric_limits<double>::infinity();
  if (a == 0) return c <= 0 ? std::optional(std::pair(-inf, inf)) : std::nullopt;
  const double disc = b * b - a * c;
  if (disc < 0) return std::nullopt;
  const double root = std::sqrt(disc);
  return std::pair((-b - root) / a, (-b + root) / a);
}

}  // namespace

std::optional<std::pair<double, double>> Shape::chord(const Vec3& a, const Vec3& b) const {
  const Vec3 d = b - a;
  switch (kind) {
    case ShapeKind::sphere:
      return quadratic_chord(a - centre, d, radius);
    case ShapeKind::cylinder: {
      const Vec3 w = a - centre;
      return quadratic_chord(w - w.dot(axis) * axis, d - d.dot(axis) * axis, radius);
    }
    case ShapeKind::box: {
      double in = -std::numeric_limits<double>::infinity(), out = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        if (d[k] == 0) {
          if (a[k] < box.lo[k] || a[k] > box.hi[k]) return std::nullopt;
          continue;
        }
        const double t1 = (box.lo[k] - a[k]) / d[k], t2 = (box.hi[k] - a[k]) / d[k];
        in = std::max(in, std::min(t1, t2));
        out = std::min(out, std::max(t1, t2));
      }
      if (in > out) return std::nullopt;
      return std::pair(in, out);
    }
  }
  return std::nullopt;
}

int Shape::aligned_axis() const {
  if (kind != ShapeKind::cylinder) return -1;
  for (int a = 0; a < 3; ++a)
    if (std::abs(std::abs(axis[a]) - 1.0) < 1e-12) return a;
  return -1;
}

std::vector<std::uint8_t> assign_phases(const Packing& packing, const std::vector<Inclusion>& inclusions,
                                        std::uint8_t default_phase) {
  std::vector<std::uint8_t> phase(packing.size(), default_phase);
  std::vector<int> owner(packing.size(), -1);
  for (std::size_t k = 0; k < inclusions.size(); ++k) {
    const Inclusion& inc = inclusions[k];
    for (std::size_t p = 0; p < packing.size(); ++p) {
      if (!inc.shape.contains(packing.centre[p])) continue;
      if (owner[p] >= 0) {
        const Vec3& x = packing.centre[p];
        throw UserError(fmt::format(
            "phases.inclusions.{} and phases.inclusions.{} overlap: particle {} at ({:g}, {:g}, {:g}) m lies in both "
            "(inclusions must be disjoint)",
            inclusions[static_cast<std::size_t>(owner[p])].name, inc.name, p, x.x(), x.y(), x.z()));
      }
      owner[p] = static_cast<int>(k);
      phase[p] = inc.phase;
    }
  }
  return phase;
}

std::vector<std::uint8_t> assign_phases_by_volume(const Packing& packing, const std::vector<Inclusion>& inclusions,
                                                  std::uint8_t default_phase) {
  std::vector<std::uint8_t> phase = assign_phases(packing, inclusions, default_phase);  // checks the overlaps
  std::fill(phase.begin(), phase.end(), default_phase);
  const double solid = packing.solid_volume();
  for (const Inclusion& inc : inclusions) {
    const double target = geometric_volume_fraction(inc.shape, packing.box).value * solid;
    std::vector<std::pair<double, std::size_t>> order;
    for (std::size_t p = 0; p < packing.size(); ++p)
      order.emplace_back(inc.shape.signed_distance(packing.centre[p]), p);
    std::sort(order.begin(), order.end());
    double held = 0;
    for (const auto& [distance, p] : order) {
      const double v = 4.0 / 3.0 * pi * std::pow(packing.radius[p], 3);
      if (held + 0.5 * v > target) break;  // the particle that straddles the target: the nearer side
      if (phase[p] != default_phase)
        throw UserError(fmt::format("phases.assignment = \"volume\": inclusion {} reaches particle {}, which another "
                                    "inclusion holds (inclusions too close for their volume to be met)",
                                    inc.name, p));
      phase[p] = inc.phase;
      held += v;
    }
  }
  return phase;
}

GeometricFraction geometric_volume_fraction(const Shape& shape, const Box& box) {
  const Vec3 size = box.hi - box.lo;
  const double volume = size.prod();
  switch (shape.kind) {
    case ShapeKind::box: {
      double v = 1;
      for (int a = 0; a < 3; ++a)
        v *= std::max(0.0, std::min(shape.box.hi[a], box.hi[a]) - std::max(shape.box.lo[a], box.lo[a]));
      return {v / volume, true};
    }
    case ShapeKind::sphere:
      if (((shape.centre.array() - shape.radius) >= box.lo.array()).all() &&
          ((shape.centre.array() + shape.radius) <= box.hi.array()).all())
        return {4.0 / 3.0 * pi * std::pow(shape.radius, 3) / volume, true};
      break;
    case ShapeKind::cylinder: {
      const int a = shape.aligned_axis();
      if (a < 0) break;
      bool inside = true;
      for (int b = 0; b < 3; ++b)
        if (b != a)
          inside = inside && shape.centre[b] - shape.radius >= box.lo[b] && shape.centre[b] + shape.radius <= box.hi[b];
      if (inside) return {pi * shape.radius * shape.radius * size[a] / volume, true};
      break;
    }
  }
  // Midpoint rule: error of order (surface cells / all cells), about 1e-3 at 256^3.
  const int n = 256;
  std::size_t in = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 x = box.lo + Vec3((i + 0.5) / n * size.x(), (j + 0.5) / n * size.y(), (k + 0.5) / n * size.z());
        in += shape.contains(x) ? 1 : 0;
      }
  return {static_cast<double>(in) / (static_cast<double>(n) * n * n), false};
}

}  // namespace cobeam

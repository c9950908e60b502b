#include "cobeam/packing/packing.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/cell_list.hpp"

namespace cobeam {

double Packing::solid_volume() const {
  double v = 0;
  for (double r : radius) v += r * r * r;
  return v * 4.0 / 3.0 * 3.14159265358979323846;
}

double Packing::mean_radius() const {
  if (radius.empty()) return 0;
  return std::accumulate(radius.begin(), radius.end(), 0.0) / static_cast<double>(radius.size());
}

double Packing::max_radius() const { return radius.empty() ? 0 : *std::max_element(radius.begin(), radius.end()); }

Packing read_packing_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UserError(fmt::format("cannot open packing file '{}'", path));
  Packing p;
  bool have_box = false;
  long long declared_count = -1;  // from an optional "# particles N" header line
  std::string line;
  int line_no = 0;
  auto fail = [&](const std::string& what) { throw UserError(fmt::format("{}:{}: {}", path, line_no, what)); };
  while (std::getline(in, line)) {
    ++line_no;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    if (line[first] == '#') {
      std::istringstream hs(line.substr(first + 1));
      std::string word;
      hs >> word;
      if (word == "box") {
        double v[6];
        for (double& x : v)
          if (!(hs >> x)) fail("header '# box' needs six numbers: xmin ymin zmin xmax ymax zmax");
        p.box.lo = Vec3(v[0], v[1], v[2]);
        p.box.hi = Vec3(v[3], v[4], v[5]);
        if (!(p.box.hi.array() > p.box.lo.array()).all()) fail("box max must exceed box min on every axis");
        have_box = true;
      } else if (word == "particles") {
        if (!(hs >> declared_count) || declared_count < 0) fail("header '# particles' needs a count");
      }
      continue;
    }
    if (!have_box) fail("particle line before the '# box xmin ymin zmin xmax ymax zmax' header");
    std::istringstream ls(line);
    double x, y, z, r;
    if (!(ls >> x >> y >> z >> r)) fail(fmt::format("expected 'x y z r' (four numbers), found '{}'", line));
    std::string extra;
    if (ls >> extra) fail(fmt::format("expected four numbers 'x y z r', found extra text '{}'", extra));
    if (!(r > 0) || !std::isfinite(r)) fail(fmt::format("radius must be positive, found {}", r));
    const Vec3 c(x, y, z);
    if (!c.allFinite() || (c.array() < p.box.lo.array()).any() || (c.array() > p.box.hi.array()).any())
      fail(fmt::format("centre ({}, {}, {}) lies outside the box", x, y, z));
    p.centre.push_back(c);
    p.radius.push_back(r);
  }
  if (!have_box) throw UserError(fmt::format("{}: missing header '# box xmin ymin zmin xmax ymax zmax'", path));
  if (declared_count >= 0 && static_cast<std::size_t>(declared_count) != p.size())
    throw UserError(fmt::format("{}: the header says {} particles, the file has {}", path, declared_count, p.size()));
  if (p.size() < 2) throw UserError(fmt::format("{}: a packing needs at least two particles", path));
  return p;
}

void throw_coincident_centres(const Packing& p, std::size_t i, std::size_t j) {
  throw UserError(fmt::format("particles {} and {} of the packing (counted from 0) have the same centre ({:.9g}, "
                              "{:.9g}, {:.9g}) m: a sphere given twice?",
                              i, j, p.centre[i].x(), p.centre[i].y(), p.centre[i].z()));
}

void write_packing_text(const std::string& path, const Packing& p, const std::string& comment) {
  std::ofstream out(path);
  if (!out) throw UserError(fmt::format("cannot write packing file '{}'", path));
  out << "# cobeam packing v1\n";
  if (!comment.empty()) out << "# " << comment << "\n";
  out << fmt::format("# box {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", p.box.lo.x(), p.box.lo.y(),
                     p.box.lo.z(), p.box.hi.x(), p.box.hi.y(), p.box.hi.z());
  out << "# particles " << p.size() << "\n# x y z r (m)\n";
  for (std::size_t k = 0; k < p.size(); ++k)
    out << fmt::format("{:.17g} {:.17g} {:.17g} {:.17g}\n", p.centre[k].x(), p.centre[k].y(), p.centre[k].z(),
                       p.radius[k]);
  out.close();  // the last bytes reach the file here: a full disk shows now
  if (!out) throw UserError(fmt::format("error while writing packing file '{}' (disk full?)", path));
}

namespace {

// Sites of an FCC (layer spacing h = sqrt2 R) or simple cubic (h = 2 R) lattice with `sites_x` sites
// along x. R is chosen so the outer layers touch the x walls exactly; the other axes get as many
// layers as fit, and the box is shrunk to the lattice's extent so every outer layer touches its wall.
struct Lattice {
  std::vector<Vec3> sites;
  double radius;
  Box box;
};
Lattice lattice_sites(const Box& box, LatticeKind kind, int sites_x) {
  COBEAM_VERIFY(sites_x >= 2, "sites along x: " << sites_x);
  const double spacing_over_r = kind == LatticeKind::fcc ? std::sqrt(2.0) : 2.0;
  const Vec3 size = box.size();
  Lattice lat;
  lat.radius = size.x() / (2.0 + (sites_x - 1) * spacing_over_r);
  const double h = spacing_over_r * lat.radius;
  Eigen::Vector3i n;
  for (int a = 0; a < 3; ++a) {
    if (size[a] < 2 * lat.radius * (1 - 1e-12))
      throw UserError(
          fmt::format("packing.box: the box is {:g} m along axis {}, thinner than one particle "
                      "(diameter {:g} m from {} sites along x)",
                      size[a], "xyz"[a], 2 * lat.radius, sites_x));
    n[a] = static_cast<int>(std::floor((size[a] - 2 * lat.radius) / h * (1 + 1e-12))) + 1;
  }
  n.x() = sites_x;
  lat.box.lo = box.lo;
  lat.box.hi = box.lo + (2 * lat.radius + h * (n.cast<double>().array() - 1)).matrix();
  lat.box.hi.x() = box.hi.x();  // exact by construction; avoid round-off
  for (int ix = 0; ix < n.x(); ++ix)
    for (int iy = 0; iy < n.y(); ++iy)
      for (int iz = 0; iz < n.z(); ++iz)
        if (kind == LatticeKind::simple_cubic || (ix + iy + iz) % 2 == 0)
          lat.sites.push_back(box.lo + Vec3::Constant(lat.radius) + h * Vec3(ix, iy, iz));
  return lat;
}

}  // namespace

Packing make_lattice_packing(const Box& box, LatticeKind kind, int sites_x) {
  Lattice lat = lattice_sites(box, kind, sites_x);
  Packing p;
  p.box = lat.box;
  p.centre = std::move(lat.sites);
  p.radius.assign(p.centre.size(), lat.radius);
  return p;
}

Packing make_jittered_packing(const Box& box, int sites_x, double jitter, std::uint64_t seed) {
  COBEAM_VERIFY(jitter >= 0 && jitter <= 0.25, "jitter " << jitter);
  Lattice lat = lattice_sites(box, LatticeKind::fcc, sites_x);
  Packing p;
  p.box = lat.box;
  p.centre = std::move(lat.sites);
  const double radius = lat.radius;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // |shift| per axis <= 0.25 * 2R = R/2, so no centre leaves the box.
  const double amplitude = jitter * 2.0 * radius;
  for (Vec3& c : p.centre) c += amplitude * Vec3(u(rng), u(rng), u(rng));
  // Radius: half the nearest-neighbour distance, capped by the distance to the nearest wall.
  const double reach = 2.0 * radius * (1.0 + 2.0 * jitter);
  const CellList cells(p.centre, p.box, reach);
  p.radius.resize(p.centre.size());
  for (std::size_t k = 0; k < p.centre.size(); ++k) {
    double nearest = reach;
    cells.for_each_near(p.centre[k], [&](std::size_t other) {
      if (other != k) nearest = std::min(nearest, (p.centre[other] - p.centre[k]).norm());
    });
    const Vec3 wall = (p.centre[k] - p.box.lo).cwiseMin(p.box.hi - p.centre[k]);
    p.radius[k] = std::min(0.5 * nearest, wall.minCoeff());
    COBEAM_VERIFY(p.radius[k] > 0, "particle " << k << " has no room");
  }
  return p;
}

}  // namespace cobeam

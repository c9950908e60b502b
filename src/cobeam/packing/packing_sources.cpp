#include "cobeam/packing/packing_source.hpp"

#include <cmath>

#include "cobeam/core/hash.hpp"
#include "cobeam/model/memory_footprint.hpp"

#include <fmt/format.h>

namespace cobeam {

// One line per packing source; each is defined, with its keys, in its own file.
Component<PackingSourcePtr> jittered_source_component();
Component<PackingSourcePtr> lattice_source_component();
Component<PackingSourcePtr> file_source_component();
Component<PackingSourcePtr> lubachevsky_stillinger_source_component();
Component<PackingSourcePtr> force_biased_source_component();

const ComponentTable<PackingSourcePtr>& packing_sources() {
  static const ComponentTable<PackingSourcePtr> table(
      "packing source", "source",
      {jittered_source_component(), lattice_source_component(), file_source_component(),
       lubachevsky_stillinger_source_component(), force_biased_source_component()},
      // A case packed by a generator is run on its packing file with --set packing.source="file".
      ComponentTable<PackingSourcePtr>::OtherKeys::warn);
  return table;
}

namespace {
// The sizes cobeam models: from a tenth of a micrometre to ten kilometres.
constexpr double kMinLength = 1e-7, kMaxLength = 1e4;  // m
}  // namespace

void declare_packing_keys(config::Schema& s) {
  using namespace config;
  packing_sources().declare(s, "packing", "Where the particles come from", "jittered");
  s.add(real_array("packing.box", "m", "Generated packings: box xmin ymin zmin xmax ymax zmax")
            .length(6)
            .default_value({0.0, 0.0, 0.0, 0.1, 0.1, 0.1}));
  s.add(integer("packing.sites_per_edge", "", "Lattice and jittered packings: lattice sites along x (sets the radius)")
            .default_value(20)
            .range(2, 400));
  s.add(choice("packing.periodic", {"none", "x", "y", "z", "xy", "xz", "yz", "xyz"},
               "Axes along which the box repeats (a periodic cell, docs/theory/periodic_cell.md): bonds join spheres across "
               "those faces, and the static solver finds the cell's stretch under zero mean stress there")
            .default_value("none"));
  s.add(integer("packing.seed", "", "Jittered, Lubachevsky-Stillinger and force-biased packings: random seed")
            .default_value(1)
            .min(0));
}

PackingCommon read_packing_common(const config::Config& c) {
  PackingCommon out;
  const auto box = c.reals("packing.box");
  out.box.lo = Vec3(box[0], box[1], box[2]);
  out.box.hi = Vec3(box[3], box[4], box[5]);
  out.seed = static_cast<std::uint64_t>(c.integer("packing.seed"));
  out.sites_per_edge = static_cast<int>(c.integer("packing.sites_per_edge"));
  const std::string periodic = c.string("packing.periodic");
  for (int a = 0; a < 3; ++a) out.periodic[static_cast<std::size_t>(a)] = periodic.find(char('x' + a)) != std::string::npos;
  // A calibration or pack case has no [output] table: it always reports.
  out.progress = c.schema().find("output.progress") == nullptr || c.boolean("output.progress");
  return out;
}

PackingSettings read_packing_settings(const config::Config& c, config::Problems& problems) {
  PackingSettings s;
  s.source_name = c.string("packing.source");
  s.common = read_packing_common(c);
  if (!(s.common.box.hi.array() > s.common.box.lo.array()).all())
    problems.add(c.where("packing.box"), "packing.box", "each max must exceed its min (xmin ymin zmin xmax ymax zmax)");
  else if (!(s.common.box.size().array() >= kMinLength).all() || !(s.common.box.size().array() <= kMaxLength).all())
    problems.add(c.where("packing.box"), "packing.box",
                 fmt::format("each edge must be between {:g} and {:g} m", kMinLength, kMaxLength));
  // Unlike the generators' keys (a warning, from the table), a file given with a generator is an
  // error: the case then almost surely lacks packing.source = "file".
  if (s.source_name != "file" && c.has("packing.file"))
    problems.add(c.where("packing.file"), "packing.file",
                 fmt::format("packing.file is only read when packing.source = \"file\" (it is \"{}\")", s.source_name));
  if (any_periodic(s.common.periodic) && s.source_name != "file" && s.source_name != "lubachevsky_stillinger")
    problems.add(c.where("packing.periodic"), "packing.periodic",
                 fmt::format("a periodic cell is made by packing.source = \"lubachevsky_stillinger\" or read from "
                             "packing.source = \"file\"; \"{}\" with packing.source = \"{}\" is not available",
                             c.string("packing.periodic"), s.source_name));
  s.source = packing_sources().read(c, "packing", problems);
  return s;
}

std::size_t lattice_site_estimate(const Box& box, int sites_x) {
  // Spacing at least the FCC layer spacing, sqrt2 R with 2R = L_x / sites_x, on every axis.
  const Vec3 size = box.size();
  const double spacing = size.x() / static_cast<double>(sites_x) / std::sqrt(2.0);
  double sites = 1;
  for (int a = 0; a < 3; ++a) sites *= std::floor(size[a] / spacing) + 1;
  return static_cast<std::size_t>(std::min(sites, 1e18));
}

namespace {
// What a run holds per particle at its peak, about: the model (about 0.75 kB with its bonds at
// coordination 6), the packing and the set-up's temporaries.
constexpr double kRunBytesPerParticle = 1500;

// UserError, before anything is allocated, when the packing's run would not fit the machine.
void check_memory(const PackingSource& source) {
  const double particles = static_cast<double>(source.particle_estimate());
  const double need = particles * kRunBytesPerParticle, have = static_cast<double>(physical_memory_bytes());
  if (have > 0 && need > 0.9 * have)
    throw UserError(fmt::format("the packing would have about {:.3g} particles; a run of that size needs about "
                                "{:.3g} GiB (about {:.1f} kB a particle) and this machine has {:.3g} GiB",
                                particles, need / 1073741824.0, kRunBytesPerParticle / 1000.0, have / 1073741824.0));
}
}  // namespace

Packing make_packing(const PackingSettings& settings, std::string* provenance) {
  COBEAM_VERIFY(settings.source != nullptr, "no packing source");
  check_memory(*settings.source);
  Packing p = settings.source->make(provenance);
  p.periodic = settings.common.periodic;
  const double r = p.mean_radius();
  if (!(r >= 0.5 * kMinLength && r <= 0.5 * kMaxLength))
    throw UserError(fmt::format("the packing's mean radius is {:g} m: cobeam models spheres between {:g} and {:g} m",
                                r, 0.5 * kMinLength, 0.5 * kMaxLength));
  return p;
}

std::string packing_hash(const Packing& p) {
  std::uint64_t h = fnv1a(p.box.lo.data(), 3 * sizeof(double));
  h = fnv1a(p.box.hi.data(), 3 * sizeof(double), h);
  for (const Vec3& c : p.centre) h = fnv1a(c.data(), 3 * sizeof(double), h);
  h = fnv1a(p.radius.data(), p.radius.size() * sizeof(double), h);
  return fmt::format("{:016x}", h);
}

}  // namespace cobeam

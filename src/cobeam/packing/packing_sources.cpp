#include "cobeam/packing/packing_source.hpp"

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

void declare_packing_keys(config::Schema& s) {
  using namespace config;
  packing_sources().declare(s, "packing", "Where the particles come from", "jittered");
  s.add(real_array("packing.box", "m", "Generated packings: box xmin ymin zmin xmax ymax zmax")
            .length(6)
            .default_value({0.0, 0.0, 0.0, 0.1, 0.1, 0.1}));
  s.add(integer("packing.sites_per_edge", "", "Lattice and jittered packings: lattice sites along x (sets the radius)")
            .default_value(20)
            .range(2, 400));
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
  return out;
}

PackingSettings read_packing_settings(const config::Config& c, config::Problems& problems) {
  PackingSettings s;
  s.source_name = c.string("packing.source");
  s.common = read_packing_common(c);
  if (!(s.common.box.hi.array() > s.common.box.lo.array()).all())
    problems.add(c.where("packing.box"), "packing.box", "each max must exceed its min (xmin ymin zmin xmax ymax zmax)");
  // Unlike the generators' keys (a warning, from the table), a file given with a generator is an
  // error: the case then almost surely lacks packing.source = "file".
  if (s.source_name != "file" && c.has("packing.file"))
    problems.add(c.where("packing.file"), "packing.file",
                 fmt::format("packing.file is only read when packing.source = \"file\" (it is \"{}\")", s.source_name));
  s.source = packing_sources().read(c, "packing", problems);
  return s;
}

Packing make_packing(const PackingSettings& settings, std::string* provenance) {
  COBEAM_VERIFY(settings.source != nullptr, "no packing source");
  return settings.source->make(provenance);
}

namespace {
void fnv1a(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < bytes; ++k) {
    h ^= p[k];
    h *= 1099511628211ull;
  }
}
}  // namespace

std::string packing_hash(const Packing& p) {
  std::uint64_t h = 14695981039346656037ull;
  fnv1a(h, p.box.lo.data(), 3 * sizeof(double));
  fnv1a(h, p.box.hi.data(), 3 * sizeof(double));
  for (const Vec3& c : p.centre) fnv1a(h, c.data(), 3 * sizeof(double));
  fnv1a(h, p.radius.data(), p.radius.size() * sizeof(double));
  return fmt::format("{:016x}", h);
}

}  // namespace cobeam

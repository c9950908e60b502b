// A regular lattice of touching spheres, FCC or simple cubic (packing/packing.hpp).
#include "cobeam/core/case_values.hpp"
#include "cobeam/packing/packing_source.hpp"

namespace cobeam {
namespace {

class LatticeSource final : public PackingSource {
 public:
  LatticeSource(PackingCommon common, LatticeKind kind) : common_(common), kind_(kind) {}
  Packing make(std::string*) const override { return make_lattice_packing(common_.box, kind_, common_.sites_per_edge); }
  std::size_t particle_estimate() const override { return lattice_site_estimate(common_.box, common_.sites_per_edge); }

 private:
  PackingCommon common_;
  LatticeKind kind_;
};

}  // namespace

Component<PackingSourcePtr> lattice_source_component() {
  return {"lattice", "a regular lattice",
          [](config::Schema& s, const std::string& table) {
            s.add(config::choice(table + ".lattice", {"fcc", "simple_cubic"}, "Lattice of packing.source = \"lattice\"")
                      .default_value("fcc"));
          },
          [](const config::Config& c, const std::string& table, config::Problems&) -> PackingSourcePtr {
            const LatticeKind kind = choose<LatticeKind>(
                c, table + ".lattice", {{"fcc", LatticeKind::fcc}, {"simple_cubic", LatticeKind::simple_cubic}});
            return std::make_shared<LatticeSource>(read_packing_common(c), kind);
          }};
}

}  // namespace cobeam

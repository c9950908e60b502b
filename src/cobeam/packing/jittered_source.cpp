// A jittered FCC lattice: every site shifted at random along each axis (packing/packing.hpp).
#include "cobeam/packing/packing_source.hpp"

namespace cobeam {
namespace {

class JitteredSource final : public PackingSource {
 public:
  JitteredSource(PackingCommon common, double jitter) : common_(common), jitter_(jitter) {}
  std::size_t particle_estimate() const override {
    return lattice_site_estimate(common_.box, common_.sites_per_edge);
  }
  Packing make(std::string*) const override {
    return make_jittered_packing(common_.box, common_.sites_per_edge, jitter_, common_.seed);
  }

 private:
  PackingCommon common_;
  double jitter_;
};

}  // namespace

Component<PackingSourcePtr> jittered_source_component() {
  return {"jittered", "an FCC lattice with random shifts",
          [](config::Schema& s, const std::string& table) {
            s.add(config::real(table + ".jitter", "",
                               "Jittered packing: per-axis random shift, as a fraction of the lattice diameter")
                      .default_value(0.05)
                      .range(0.0, 0.25));
          },
          [](const config::Config& c, const std::string& table, config::Problems&) -> PackingSourcePtr {
            return std::make_shared<JitteredSource>(read_packing_common(c), c.real(table + ".jitter"));
          }};
}

}  // namespace cobeam

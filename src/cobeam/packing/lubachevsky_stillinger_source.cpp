// The Lubachevsky-Stillinger generator (packing/lubachevsky_stillinger.hpp), in a walled or a periodic box, with
// its progress in the log.
#include <algorithm>

#include <fmt/format.h>

#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/packing/lubachevsky_stillinger.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/packing/radius_keys.hpp"

namespace cobeam {
namespace {

class LubachevskyStillingerSource final : public PackingSource {
 public:
  LubachevskyStillingerSource(LsSettings settings, bool progress)
      : settings_(std::move(settings)), progress_(progress) {}
  std::size_t particle_estimate() const override { return settings_.particles; }
  Packing make(std::string* provenance) const override {
    LsSettings ls = settings_;
    if (progress_) ls.progress = [target = ls.target_fraction, last = LsProgress{}, throttle = ProgressThrottle()](
                      const LsProgress& pr) mutable {
      if (!throttle.due(pr.seconds)) return;  // a line every 2 s, not every 1e5 events
      // ETA from the fraction's growth since the last line: the rate only falls as the pressure
      // rises, so this is a lower bound, and it says so.
      const double rate = pr.seconds > last.seconds ? (pr.fraction - last.fraction) / (pr.seconds - last.seconds) : 0;
      const std::string eta =
          rate > 0 ? fmt::format(", ETA >= {:.0f} s", std::max(0.0, target - pr.fraction) / rate) : std::string();
      log::info(
          "packing: fraction {:.4f} of {:.4f}, {:.3g} events ({:.3g} events/s), reduced pressure {:.3g}, {:.0f} s{}",
          pr.fraction, target, static_cast<double>(pr.events), pr.events_per_second, pr.reduced_pressure, pr.seconds,
          eta);
      last = pr;
    };
    LsResult r = generate_ls_packing(ls);
    log::info("packing: Lubachevsky-Stillinger stopped ({}): fraction {:.4f}, {} events in {:.1f} s", r.stop_reason,
              r.fraction, r.events, r.seconds);
    if (provenance) *provenance = fmt::format("Lubachevsky-Stillinger seed {}: {}", ls.seed, r.stop_reason);
    return std::move(r.packing);
  }

 private:
  LsSettings settings_;
  bool progress_;
};

}  // namespace

Component<PackingSourcePtr> lubachevsky_stillinger_source_component() {
  return {"lubachevsky_stillinger", "the Lubachevsky-Stillinger generator, the reference",
          [](config::Schema& s, const std::string& table) {
            using namespace config;
            declare_radius_keys(s, table + ".ls", "Lubachevsky-Stillinger", "uniform in [1-spread, 1+spread] R");
            s.add(real(table + ".ls.growth_rate", "",
                       "Lubachevsky-Stillinger: dR/dt of a unit sphere over the thermal speed")
                      .default_value(1e-2)
                      .positive());
            s.add(real(table + ".ls.jamming_pressure", "",
                       "Lubachevsky-Stillinger: stop (jammed) above this reduced pressure")
                      .default_value(1e9)
                      .positive());
          },
          [](const config::Config& c, const std::string& table, config::Problems&) -> PackingSourcePtr {
            const PackingCommon common = read_packing_common(c);
            LsSettings ls;
            read_radius_keys(c, table + ".ls", ls);
            ls.growth_rate = c.real(table + ".ls.growth_rate");
            ls.jamming_pressure = c.real(table + ".ls.jamming_pressure");
            // Walled where the case has faces (the boundary conditions need flat ones), periodic
            // along the axes of packing.periodic.
            ls.periodic = common.periodic;
            ls.box = common.box;
            ls.seed = common.seed;
            return std::make_shared<LubachevskyStillingerSource>(ls, common.progress);
          }};
}

}  // namespace cobeam

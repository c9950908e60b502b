// The force-biased generator (packing/force_biased.hpp): faster than Lubachevsky-Stillinger for
// very large N, with its progress in the log.
#include <fmt/format.h>

#include "cobeam/core/log.hpp"
#include "cobeam/core/progress.hpp"
#include "cobeam/packing/force_biased.hpp"
#include "cobeam/packing/packing_source.hpp"
#include "cobeam/packing/radius_keys.hpp"

namespace cobeam {
namespace {

class ForceBiasedSource final : public PackingSource {
 public:
  ForceBiasedSource(FbSettings settings, bool progress) : settings_(std::move(settings)), progress_(progress) {}
  std::size_t particle_estimate() const override { return settings_.particles; }
  Packing make(std::string*) const override {
    FbSettings fb = settings_;
    if (progress_) fb.progress = [target = fb.target_fraction, throttle = ProgressThrottle()](const FbProgress& pr) mutable {
      if (!throttle.due(pr.seconds)) return;
      log::info(
          "packing: force-biased fraction {:.4f} of {:.4f} (outer {:.4f}), {} iterations ({:.3g} "
          "iterations/s), {:.0f} s",
          pr.fraction, target, pr.outer_fraction, pr.iterations, pr.iterations_per_second, pr.seconds);
    };
    FbResult r = generate_force_biased_packing(fb);
    log::info("packing: force-biased stopped ({}): fraction {:.4f}, {} iterations in {:.1f} s", r.stop_reason,
              r.fraction, r.iterations, r.seconds);
    return std::move(r.packing);
  }

 private:
  FbSettings settings_;
  bool progress_;
};

}  // namespace

Component<PackingSourcePtr> force_biased_source_component() {
  return {
      "force_biased", "the force-biased generator, faster for very large N",
      [](config::Schema& s, const std::string& table) {
        using namespace config;
        declare_radius_keys(s, table + ".fb", "Force-biased",
                            "as packing.ls.distribution; the same radii for the same seed");
        s.add(real(table + ".fb.initial_outer_fraction", "",
                   "Force-biased: packing fraction of the outer (pushing) radii at the start; above the target")
                  .default_value(0.8)
                  .range(0.0, 2.0));
        s.add(real(table + ".fb.contraction", "",
                   "Force-biased: tau of the outer-radius schedule (larger: slower and denser; ~6000 for a few "
                   "thousand spheres in a walled box at 0.6)")
                  .default_value(2000.0)
                  .min(1.0));
        s.add(integer(table + ".fb.max_iterations", "", "Force-biased: stop after this many iterations (0: no limit)")
                  .default_value(0)
                  .min(0));
      },
      [](const config::Config& c, const std::string& table, config::Problems& problems) -> PackingSourcePtr {
        const PackingCommon common = read_packing_common(c);
        FbSettings fb;
        read_radius_keys(c, table + ".fb", fb);
        fb.initial_outer_fraction = c.real(table + ".fb.initial_outer_fraction");
        fb.contraction = c.real(table + ".fb.contraction");
        fb.max_iterations = c.integer(table + ".fb.max_iterations");
        if (!(fb.initial_outer_fraction > fb.target_fraction))
          problems.add(c.where(table + ".fb.initial_outer_fraction"), table + ".fb.initial_outer_fraction",
                       fmt::format("must exceed packing.fb.target_fraction ({})", fb.target_fraction));
        fb.box = common.box;
        fb.seed = common.seed;
        return std::make_shared<ForceBiasedSource>(fb, common.progress);
      }};
}

}  // namespace cobeam

#include "cobeam/packing/packing_source.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/packing/packing_binary.hpp"

namespace cobeam {

Packing make_packing(const PackingSettings& s, LsResult* report) {
  switch (s.source) {
    case PackingSource::lubachevsky_stillinger: {
      LsSettings ls = s.ls;
      ls.box = s.box;
      ls.seed = s.seed;
      if (!ls.progress)
        ls.progress = [target = ls.target_fraction, last = LsProgress{}](const LsProgress& pr) mutable {
          // ETA from the fraction's growth over the last report interval: the rate only falls as the
          // pressure rises, so this is a lower bound, and it says so.
          const double rate = pr.seconds > last.seconds ? (pr.fraction - last.fraction) / (pr.seconds - last.seconds) : 0;
          const std::string eta =
              rate > 0 ? fmt::format(", ETA >= {:.0f} s", std::max(0.0, target - pr.fraction) / rate) : std::string();
          log::info("packing: fraction {:.4f} of {:.4f}, {:.3g} events ({:.3g} events/s), reduced pressure {:.3g}, {:.0f} s{}",
                    pr.fraction, target, static_cast<double>(pr.events), pr.events_per_second, pr.reduced_pressure,
                    pr.seconds, eta);
          last = pr;
        };
      LsResult r = generate_ls_packing(ls);
      log::info("packing: Lubachevsky-Stillinger stopped ({}): fraction {:.4f}, {} events in {:.1f} s", r.stop_reason,
                r.fraction, r.events, r.seconds);
      Packing p = std::move(r.packing);
      if (report) {
        *report = std::move(r);
        report->packing = Packing{};
      }
      return p;
    }
    case PackingSource::force_biased: {
      FbSettings fb = s.fb;
      fb.box = s.box;
      fb.seed = s.seed;
      if (!fb.progress)
        fb.progress = [target = fb.target_fraction](const FbProgress& pr) {
          log::info("packing: force-biased fraction {:.4f} of {:.4f} (outer {:.4f}), {} iterations ({:.3g} "
                    "iterations/s), {:.0f} s",
                    pr.fraction, target, pr.outer_fraction, pr.iterations, pr.iterations_per_second, pr.seconds);
        };
      FbResult r = generate_force_biased_packing(fb);
      log::info("packing: force-biased stopped ({}): fraction {:.4f}, {} iterations in {:.1f} s", r.stop_reason,
                r.fraction, r.iterations, r.seconds);
      return std::move(r.packing);
    }
    case PackingSource::file: return read_packing(s.file);
    case PackingSource::lattice:
      return make_lattice_packing(s.box, s.simple_cubic ? LatticeKind::simple_cubic : LatticeKind::fcc,
                                  s.sites_per_edge);
    case PackingSource::jittered: return make_jittered_packing(s.box, s.sites_per_edge, s.jitter, s.seed);
  }
  throw InternalError("unknown packing source");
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

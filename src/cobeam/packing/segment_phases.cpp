#include "cobeam/packing/segment_phases.hpp"

#include <algorithm>

#include "cobeam/core/error.hpp"

namespace cobeam {

SegmentPhases segment_phases(const std::vector<Inclusion>& inclusions, std::size_t phases, const Vec3& xi,
                             const Vec3& xj, double split, std::uint8_t default_phase) {
  COBEAM_VERIFY(default_phase < phases && split >= 0 && split <= 1, "phase " << int(default_phase) << ", split " << split);
  SegmentPhases s{std::vector<double>(phases, 0.0), std::vector<double>(phases, 0.0)};
  double inside = 0, inside_i = 0;
  for (const Inclusion& inc : inclusions) {
    COBEAM_VERIFY(inc.phase < phases, "inclusion phase " << int(inc.phase));
    const auto chord = inc.shape.chord(xi, xj);
    if (!chord) continue;
    const double in = std::max(chord->first, 0.0), out = std::min(chord->second, 1.0);
    if (out <= in) continue;
    s.whole[inc.phase] += out - in;
    inside += out - in;
    const double out_i = std::min(out, split);
    if (out_i > in) s.end_i[inc.phase] += out_i - in, inside_i += out_i - in;
  }
  s.whole[default_phase] += 1.0 - inside;
  s.end_i[default_phase] += split - inside_i;
  return s;
}

}  // namespace cobeam

#include "cobeam/thermal/uniform_history.hpp"

#include <fmt/format.h>

namespace cobeam {

std::string UniformHistory::describe() const {
  const auto& t = change_.times();
  const auto& v = change_.values();
  if (t.size() == 1) return fmt::format("uniform dT = {:g} K", v[0]);
  return fmt::format("uniform dT(t), {} points from {:g} K at {:g} s to {:g} K at {:g} s, then held", t.size(),
                     v.front(), t.front(), v.back(), t.back());
}

}  // namespace cobeam

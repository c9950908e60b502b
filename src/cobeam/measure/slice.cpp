#include "cobeam/measure/slice.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cobeam/core/atomic_file.hpp"

namespace cobeam {

std::size_t write_slice_csv(const std::filesystem::path& path, const SliceSettings& slice, const Particles& p,
                            const ParticleStress& stress, const SliceState& state) {
  const int a = slice.axis, u = (a + 1) % 3, v = (a + 2) % 3;
  const char* names = "xyz";
  std::string text = fmt::format(
      "# slice normal {} at {:g} m, thickness {:g} m, step {}, time {:g} s, temperature_change {:g} K, in-plane axes {} {}\n",
      names[a], slice.position, slice.thickness, state.step, state.time, state.temperature_change, names[u], names[v]);
  text +=
      "id,u_m,v_m,x_m,y_m,z_m,radius_m,phase,alive,stress_first_invariant_Pa,stress_mean_Pa,stress_von_mises_Pa,"
      "stress_xx_Pa,stress_yy_Pa,stress_zz_Pa,stress_yz_Pa,stress_xz_Pa,stress_xy_Pa,temperature_change_K\n";
  std::size_t count = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (std::abs(p.initial_position[i][a] - slice.position) >= 0.5 * slice.thickness) continue;
    const Vec3& x = p.position[i];
    const Mat3& s = stress.tensor[i];
    text += fmt::format(
        "{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n",
        i, x[u], x[v], x.x(), x.y(), x.z(), p.radius[i], int(p.phase[i]), int(p.alive[i]), stress.first_invariant[i],
        stress.mean[i], stress.von_mises[i], s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1),
        p.temperature.at(i));
    ++count;
  }
  write_file_atomically(path, text);
  return count;
}

}  // namespace cobeam

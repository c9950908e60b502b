#include "cobeam/geometry/face_layers.hpp"

namespace cobeam {

FaceLayers find_face_layers(const Particles& p, const Box& box, double thickness) {
  FaceLayers layers;
  layers.thickness = thickness;
  for (std::size_t k = 0; k < p.size(); ++k) {
    for (int f = 0; f < 6; ++f) {
      const int a = face_axis(f);
      const double distance =
          face_is_max(f) ? box.hi[a] - p.initial_position[k][a] : p.initial_position[k][a] - box.lo[a];
      if (distance <= thickness) layers.members[static_cast<std::size_t>(f)].push_back(static_cast<std::uint32_t>(k));
    }
  }
  return layers;
}

}  // namespace cobeam

#include "cobeam/sim/boundary_stage.hpp"

#include <string>

#include <nlohmann/json.hpp>

#include "cobeam/core/log.hpp"

namespace cobeam {

RunBoundary set_up_boundaries(const RunSettings& s, const Model& model) {
  const double thickness = s.layer_thickness.value_or(2.0 * model.particles.mean_radius());
  FaceLayers layers = find_face_layers(model.particles, model.box, thickness);
  Constraints constraints(s.faces, layers, model.particles.size());
  nlohmann::json counts;
  for (std::size_t f = 0; f < 6; ++f) {
    counts[std::string(face_names[f])] = layers.members[f].size();
    if (layers.members[f].empty())
      log::warn("face layer {} is empty (thickness {:g} m): its measurements are meaningless", face_names[f],
                thickness);
  }
  log::info("face layers (thickness {:.4g} m): {}", thickness, counts.dump());
  return {thickness, std::move(layers), std::move(constraints)};
}

}  // namespace cobeam

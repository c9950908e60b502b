#pragma once
// Face-layer measurements of a box sample: mean normal displacement and mean centre coordinate of
// each face layer, and the macroscopic CTE from the gauge strain between opposite layers:
//   alpha_k = (<u_k>_max - <u_k>_min) / ((<X_k>_max - <X_k>_min) dT)
// where X is the initial centre coordinate. With a symmetric face at k_min (<u_k> = 0 there) this
// is the paper's "free-face displacement over L_k dT", with L_k measured between the layers'
// centre planes rather than between the box walls (they differ by about one diameter).
#include <array>

#include "cobeam/core/vec.hpp"
#include "cobeam/geometry/face_layers.hpp"

namespace cobeam {

struct FaceMeasures {
  std::array<double, 6> mean_displacement{};  // normal component, m
  std::array<double, 6> mean_coordinate{};    // initial centre coordinate along the normal, m
  Vec3 gauge_length = Vec3::Zero();           // <X>_max - <X>_min per axis, m
  Vec3 strain = Vec3::Zero();                 // (<u>_max - <u>_min) / gauge length; NaN without a gauge
};

FaceMeasures measure_faces(const Particles& particles, const FaceLayers& layers);

/// Macro CTE per axis: strain / dT (NaN when dT == 0).
Vec3 macro_cte(const FaceMeasures& m, double temperature_change);

}  // namespace cobeam

#pragma once
// The run's regions and constraints: the face layers (particles within the layer thickness of each
// face, used by the constraints and by the face measurements) and the faces' conditions on them.
#include "cobeam/io/run_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/solver/constraints.hpp"

namespace cobeam {

struct RunBoundary {
  double thickness = 0;  // m
  FaceLayers layers;
  Constraints constraints;
};

RunBoundary set_up_boundaries(const RunSettings& settings, const Model& model);

}  // namespace cobeam

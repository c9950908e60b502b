#pragma once
// The face conditions a case can choose (boundary.FACE.type) and the built-in ones for code that
// builds constraints itself.
#include "cobeam/core/component_table.hpp"
#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/solver/face_condition.hpp"

namespace cobeam {

/// Every face condition, by its case-file name.
const ComponentTable<FaceConditionPtr>& face_conditions();

FaceConditionPtr free_face();
/// Normal translation blocked; with block_in_plane_rotations also the two in-plane rotations
/// (mirror symmetry).
FaceConditionPtr symmetric_face(bool block_in_plane_rotations = true);
FaceConditionPtr fixed_face();  // all six DOFs
/// Normal displacement u(t) along +axis, m.
FaceConditionPtr displacement_face(PiecewiseLinear displacement);

}  // namespace cobeam

#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {

// One line per face condition; each is defined, with its keys, in its own file.
Component<FaceConditionPtr> free_face_component();
Component<FaceConditionPtr> symmetric_face_component();
Component<FaceConditionPtr> fixed_face_component();
Component<FaceConditionPtr> displacement_face_component();

const ComponentTable<FaceConditionPtr>& face_conditions() {
  static const ComponentTable<FaceConditionPtr> table(
      "face condition", "type",
      {free_face_component(), symmetric_face_component(), fixed_face_component(), displacement_face_component()});
  return table;
}

}  // namespace cobeam

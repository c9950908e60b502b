// A free face: its layer is only measured, nothing acts on it.
#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {
namespace {

class FreeFace final : public FaceCondition {
 public:
  std::uint8_t blocked_translations(int) const override { return 0; }
  std::uint8_t blocked_rotations(int) const override { return 0; }
  void enforce_positions(std::span<const std::uint32_t>, int, double, Particles&) const override {}
};

}  // namespace

FaceConditionPtr free_face() { return std::make_shared<FreeFace>(); }

Component<FaceConditionPtr> free_face_component() {
  return {"free", "nothing acts on the layer", {}, [](const config::Config&, const std::string&, config::Problems&) {
            return free_face();
          }};
}

}  // namespace cobeam

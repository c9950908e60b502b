// A clamped face: every translation and rotation of the layer blocked, at its initial position.
#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {
namespace {

class FixedFace final : public FaceCondition {
 public:
  std::uint8_t blocked_translations(int) const override { return 7; }
  std::uint8_t blocked_rotations(int) const override { return 7; }
  void enforce_positions(std::span<const std::uint32_t> members, int, double, Particles& p) const override {
    for (std::uint32_t k : members) p.position[k] = p.initial_position[k];
  }
};

}  // namespace

FaceConditionPtr fixed_face() { return std::make_shared<FixedFace>(); }

Component<FaceConditionPtr> fixed_face_component() {
  return {"fixed", "all DOFs blocked", {}, [](const config::Config&, const std::string&, config::Problems&) {
            return fixed_face();
          }};
}

}  // namespace cobeam

// A symmetry plane: the layer's normal translation is blocked, and for mirror symmetry also its
// two in-plane rotations (the paper's "symmetric boundary conditions" on x = 0, y = 0, z = 0).
#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {
namespace {

class SymmetricFace final : public FaceCondition {
 public:
  explicit SymmetricFace(bool block_in_plane_rotations) : block_rotations_(block_in_plane_rotations) {}
  std::uint8_t blocked_translations(int normal) const override { return static_cast<std::uint8_t>(1u << normal); }
  std::uint8_t blocked_rotations(int normal) const override {
    return block_rotations_ ? static_cast<std::uint8_t>(7u & ~(1u << normal)) : 0;
  }
  // The normal velocity is zero, so the positions stay put; pinned anyway so that round-off can
  // never move a blocked coordinate.
  void enforce_positions(std::span<const std::uint32_t> members, int normal, double, Particles& p) const override {
    for (std::uint32_t k : members) p.position[k][normal] = p.initial_position[k][normal];
  }

 private:
  bool block_rotations_;
};

}  // namespace

FaceConditionPtr symmetric_face(bool block_in_plane_rotations) {
  return std::make_shared<SymmetricFace>(block_in_plane_rotations);
}

Component<FaceConditionPtr> symmetric_face_component() {
  return {"symmetric", "normal displacement blocked",
          [](config::Schema& s, const std::string& table) {
            s.add(config::choice(table + ".rotations", {"blocked", "free"},
                                 "Symmetric faces: in-plane rotations blocked (mirror symmetry) or free")
                      .default_value("blocked"));
          },
          [](const config::Config& c, const std::string& table, config::Problems&) {
            return symmetric_face(c.string(table + ".rotations") == "blocked");
          }};
}

}  // namespace cobeam

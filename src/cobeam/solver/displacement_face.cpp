// A face moved along its normal by a prescribed history u(t): the layer's normal coordinate is
// x0 + u(t) exactly (no accumulated drift) and its normal velocity u'(t); the rest is free.
#include "cobeam/core/case_values.hpp"
#include "cobeam/solver/face_conditions.hpp"

namespace cobeam {
namespace {

class DisplacementFace final : public FaceCondition {
 public:
  explicit DisplacementFace(PiecewiseLinear u) : u_(std::move(u)) {}
  std::uint8_t blocked_translations(int normal) const override { return static_cast<std::uint8_t>(1u << normal); }
  std::uint8_t blocked_rotations(int) const override { return 0; }
  void enforce_positions(std::span<const std::uint32_t> members, int normal, double time, Particles& p) const override {
    const double u = u_.value(time);
    for (std::uint32_t k : members) p.position[k][normal] = p.initial_position[k][normal] + u;
  }
  void enforce_velocities(std::span<const std::uint32_t> members, int normal, double time,
                          Particles& p) const override {
    const double rate = u_.slope(time);
    for (std::uint32_t k : members) p.velocity[k][normal] = rate;
  }
  double settled_time() const override { return u_.end_time(); }

 private:
  PiecewiseLinear u_;
};

}  // namespace

FaceConditionPtr displacement_face(PiecewiseLinear displacement) {
  return std::make_shared<DisplacementFace>(std::move(displacement));
}

Component<FaceConditionPtr> displacement_face_component() {
  return {"displacement", "prescribed normal displacement",
          [](config::Schema& s, const std::string& table) {
            s.add(config::real_table(table + ".displacement", "s, m",
                                     "Displacement faces: normal displacement [[t, u], ...] along +axis")
                      .optional()
                      .row_length(2)
                      .min_length(1));
          },
          [](const config::Config& c, const std::string& table, config::Problems& problems) -> FaceConditionPtr {
            const std::string key = table + ".displacement";
            if (!c.has(key)) {
              problems.add(c.where(table), key, "a displacement face needs a displacement table [[t, u], ...]");
              return free_face();
            }
            const auto u = read_history(c, key, problems);
            return u ? displacement_face(*u) : free_face();
          }};
}

}  // namespace cobeam

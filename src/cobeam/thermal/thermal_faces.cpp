// The thermal face conditions (thermal/thermal_face.hpp) with their keys. A value that may vary in
// time is a number or a table [[t, value], ...] (piecewise linear, held after its last point).
#include <fmt/format.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/core/piecewise_linear.hpp"
#include "cobeam/thermal/thermal_face.hpp"

namespace cobeam {
namespace {

using namespace config;

class Insulated final : public ThermalFaceCondition {
 public:
  std::string describe() const override { return "insulated"; }
};

class HeldTemperature final : public ThermalFaceCondition {
 public:
  explicit HeldTemperature(PiecewiseLinear t) : temperature_(std::move(t)) {}
  std::optional<double> held_temperature(double time) const override { return temperature_.value(time); }
  std::string describe() const override { return fmt::format("held at dT(t), {:g} K at t = 0", temperature_.value(0)); }

 private:
  PiecewiseLinear temperature_;  // K
};

class Flux final : public ThermalFaceCondition {
 public:
  explicit Flux(PiecewiseLinear q) : flux_(std::move(q)) {}
  double heat_in(double time, double, double area) const override { return flux_.value(time) * area; }
  std::string describe() const override { return fmt::format("heat flux q(t) in, {:g} W/m^2 at t = 0", flux_.value(0)); }

 private:
  PiecewiseLinear flux_;  // W/m^2, into the body
};

class Convection final : public ThermalFaceCondition {
 public:
  Convection(double h, PiecewiseLinear ambient) : h_(h), ambient_(std::move(ambient)) {}
  double heat_in(double time, double temperature, double area) const override {
    return h_ * area * (ambient_.value(time) - temperature);
  }
  double surface_conductance() const override { return h_; }
  std::string describe() const override {
    return fmt::format("convection, h = {:g} W/(m^2 K) to a fluid at dT = {:g} K at t = 0", h_, ambient_.value(0));
  }

 private:
  double h_;                 // W/(m^2 K)
  PiecewiseLinear ambient_;  // K, the fluid's temperature change
};

// t.NAME (a number) or t.NAME_table (a history): exactly one of the two.
std::optional<PiecewiseLinear> value_or_table(const Config& c, const std::string& t, const std::string& name,
                                              Problems& problems) {
  const std::string value = t + "." + name, table = value + "_table";
  if (c.has(value) == c.has(table)) {
    problems.add(c.where(t), t, fmt::format("give either {} or {} (a history [[t, value], ...])", value, table));
    return std::nullopt;
  }
  if (c.has(value)) return PiecewiseLinear::constant(c.real(value));
  return read_history(c, table, problems);
}

void declare_table(Schema& s, const std::string& key, const std::string& unit) {
  s.add(real_table(key + "_table", "s, " + unit, "A history [[t0, v0], [t1, v1], ...] instead of one value, held after")
            .optional()
            .row_length(2)
            .min_length(1));
}

Component<ThermalFacePtr> insulated_component() {
  return {"insulated", "no heat crosses the face", nullptr,
          [](const Config&, const std::string&, Problems&) -> ThermalFacePtr { return std::make_shared<Insulated>(); }};
}

// A condition set by one value in time: t.KEY (within [-bound, bound]) or t.KEY_table.
template <class Condition>
Component<ThermalFacePtr> one_history_component(std::string name, std::string doc, std::string key, std::string unit,
                                                std::string key_doc, double bound) {
  return {std::move(name), std::move(doc),
          [=](Schema& s, const std::string& t) {
            s.add(real(t + "." + key, unit, key_doc).optional().range(-bound, bound));
            declare_table(s, t + "." + key, unit);
          },
          [key](const Config& c, const std::string& t, Problems& problems) -> ThermalFacePtr {
            auto history = value_or_table(c, t, key, problems);
            return history ? std::make_shared<Condition>(*history) : nullptr;
          }};
}

Component<ThermalFacePtr> temperature_component() {
  return one_history_component<HeldTemperature>(
      "temperature", "the face's layer held at a temperature change (a number or a table in time)", "temperature", "K",
      "Temperature change the face's layer is held at", 1e4);
}

Component<ThermalFacePtr> flux_component() {
  return one_history_component<Flux>("flux",
                                     "a heat flux into the body through the face, shared by its layer's particles by area",
                                     "flux", "W/m^2", "Heat flux into the body (negative: out)", 1e9);
}

Component<ThermalFacePtr> convection_component() {
  return {"convection", "heat exchanged with a fluid, h (T_fluid - T), as a quench",
          [](Schema& s, const std::string& t) {
            s.add(real(t + ".h", "W/(m^2 K)", "Convection: heat transfer coefficient").optional().range_open_closed(0.0, 1e8));
            s.add(real(t + ".ambient", "K", "Convection: the fluid's temperature change").optional().range(-1e4, 1e4));
            declare_table(s, t + ".ambient", "K");
          },
          [](const Config& c, const std::string& t, Problems& problems) -> ThermalFacePtr {
            if (!c.has(t + ".h")) {
              problems.add(c.where(t), t + ".h", "convection needs h, the heat transfer coefficient");
              return nullptr;
            }
            auto history = value_or_table(c, t, "ambient", problems);
            return history ? std::make_shared<Convection>(c.real(t + ".h"), *history) : nullptr;
          }};
}

}  // namespace

ThermalFacePtr insulated_face() { return std::make_shared<Insulated>(); }

const ComponentTable<ThermalFacePtr>& thermal_face_conditions() {
  static const ComponentTable<ThermalFacePtr> table(
      "thermal face condition", "type",
      {insulated_component(), temperature_component(), flux_component(), convection_component()});
  return table;
}

}  // namespace cobeam

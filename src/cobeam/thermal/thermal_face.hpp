#pragma once
// What a face of the box does to the heat (temperature.faces.FACE.type): insulated, held at a
// temperature, a prescribed flux, or convection to a fluid. One interface; each condition with its
// keys in thermal/thermal_faces.cpp, the table of them there too. The conduction source applies
// them to the particles of the face's layer, each with its share of the face's area.
#include <memory>
#include <optional>
#include <string>

#include "cobeam/core/component_table.hpp"

namespace cobeam {

class ThermalFaceCondition {
 public:
  virtual ~ThermalFaceCondition() = default;
  /// The temperature change (K) the face's particles are held at, at time t; empty: not held.
  virtual std::optional<double> held_temperature(double /*time*/) const { return std::nullopt; }
  /// Heat into a particle of the face (W) with this share of the face's area (m^2) at temperature
  /// change `temperature` (K), at time t.
  virtual double heat_in(double /*time*/, double /*temperature*/, double /*area*/) const { return 0; }
  /// d(heat_in)/d(-temperature) per unit area, W/(m^2 K): what the face adds to a particle's
  /// conductance in the stable step (convection: h).
  virtual double surface_conductance() const { return 0; }
  /// For the log: what the face does.
  virtual std::string describe() const = 0;
};

using ThermalFacePtr = std::shared_ptr<const ThermalFaceCondition>;

const ComponentTable<ThermalFacePtr>& thermal_face_conditions();
/// The default condition: no heat crosses the face.
ThermalFacePtr insulated_face();

}  // namespace cobeam

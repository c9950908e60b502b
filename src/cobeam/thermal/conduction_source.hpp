#pragma once
// The conducting temperature source (temperature.source = "conduction"; the case keys and the
// method in docs/theory/heat_conduction.md), for code that builds one without a case (benches).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "cobeam/geometry/face_layers.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/thermal/temperature_source.hpp"
#include "cobeam/thermal/thermal_face.hpp"

namespace cobeam {

struct ConductionSettings {
  double initial = 0;                          // K, from the bonding state
  std::map<std::string, double> initial_by_material;  // K: the particles of these materials start here instead
  std::optional<double> interface_conductance;  // W/(m^2 K)
  double density_scale = 1;                    // divided out of the capacities
  std::array<ThermalFacePtr, 6> faces;          // face_names order; empty: insulated
  // Backward Euler instead of forward Euler: in steps of implicit_step (s), or, without it, one
  // step from each call's time to the next (a static run: one per increment).
  bool implicit = false;
  std::optional<double> implicit_step;
};

/// Builds the network of `model` (whose materials must have conductivity_micro and specific_heat)
/// and applies `settings.faces` to the layers. Throws UserError when initial_by_material names a
/// material no particle has. The model and the layers must outlive the source.
std::shared_ptr<TemperatureSource> make_conduction_source(const Model& model, const FaceLayers& layers,
                                                          const ConductionSettings& settings);

}  // namespace cobeam

#include "cobeam/calibrate/conductivity.hpp"

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/thermal/steady_conduction.hpp"
#include "cobeam/thermal/thermal_network.hpp"

namespace cobeam {

ConductivityMeasurement measure_conductivity(const Packing& packing, Material material,
                                             const ModelBuildOptions& build) {
  COBEAM_VERIFY(material.conductivity_micro && *material.conductivity_micro > 0, "no conductivity_micro");
  if (!(material.youngs_modulus_micro > 0)) material.youngs_modulus_micro = 1;  // the network does not use it
  const Model model = build_model(packing, {material}, std::vector<std::uint8_t>(packing.size(), 0), build);
  // A steady field does not depend on the heat capacities: any positive c_p builds the network.
  const ThermalNetwork network = build_thermal_network(model, {{*material.conductivity_micro, 1.0}});
  ConductivityMeasurement m;
  m.conductivity_micro = *material.conductivity_micro;
  for (int axis = 0; axis < 3; ++axis)
    m.conductivity[axis] = steady_slab(model, network, axis, 2.0 * packing.mean_radius()).conductivity;
  return m;
}

ConductivityCalibration calibrate_conductivity(const Packing& packing, const Material& material, double target,
                                               const ModelBuildOptions& build) {
  COBEAM_VERIFY(target > 0, "target conductivity " << target);
  Material trial = material;
  trial.conductivity_micro = 1.0;
  ConductivityCalibration c;
  c.unit = measure_conductivity(packing, trial, build);
  c.conductivity_micro = target / c.unit.mean();
  trial.conductivity_micro = c.conductivity_micro;
  c.check = measure_conductivity(packing, trial, build);
  log::info("  lambda_mu = {:.6g} W/(m K): lambda = {:.6g} W/(m K) (x {:.6g}, y {:.6g}, z {:.6g}), target {:g}",
            c.conductivity_micro, c.check.mean(), c.check.conductivity.x(), c.check.conductivity.y(),
            c.check.conductivity.z(), target);
  return c;
}

}  // namespace cobeam

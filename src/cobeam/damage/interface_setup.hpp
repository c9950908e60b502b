#pragma once
// Turns every intact beam joining two phases into a DDZM interface spring (paper section 4.3,
// docs/theory/damage.md) and sets each spring's parameters from the case:
//   K0   = the beam's axial stiffness k_n (default) or the given stiffness;
//   A_s  = tributary area: interface area / number of springs ("auto"), the beam section pi a^2
//          ("beam"), or a given area;
//   u_c  = the given critical opening, or sigma_G A_s / K0 from a strength; with a fracture
//          energy too, u_c = G_c / (2.5 sigma_G) and K0 = 2.5 sigma_G^2 A_s / G_c (so that the
//          spring's work to failure 2.5 K0 u_c^2 is G_c A_s and its peak force sigma_G A_s);
//   u_d  = decay_ratio u_c, u_break = break_ratio u_c;
//   K_s  = K0 k_t / k_n with k_t = 12 E I / L0^3 of the beam (shear "degraded" or "mixed"), or 0.
#include <string>
#include <vector>

#include "cobeam/damage/damage_settings.hpp"
#include "cobeam/model/model.hpp"
#include "cobeam/packing/phase_geometry.hpp"

namespace cobeam {

struct InterfaceSetupReport {
  std::size_t springs = 0;
  double interface_area = 0;         // m^2, the shapes' surface inside the box (area "auto"), else 0
  double mean_area = 0;              // m^2, mean A_s
  double mean_stiffness = 0;         // N/m, mean K0
  double mean_critical_opening = 0;  // m, mean u_c
  double mean_peak_force = 0;        // N, mean K0 u_c
  double total_fracture_work = 0;    // J, sum over springs of the work to break by pure opening
  std::string area_source;           // "auto", "beam" or "given"
};

/// Throws UserError when the area is "auto" but an inclusion's surface in the box cannot be
/// computed exactly (only box-aligned cylinders whose cross-section lies in the box, and spheres
/// inside the box, can): give damage.interface.area then.
InterfaceSetupReport make_interface_springs(Model& model, const InterfaceSpringSettings& settings,
                                            const std::vector<Inclusion>& inclusions);

}  // namespace cobeam

#pragma once
// Running totals of the energy that enters and leaves a dynamic run, for the balance
//   thermal_work = elastic + kinetic + damping + interface_dissipation + breakage + removal
// (boundary work of prescribed displacements is not tracked; symmetric faces do no work).
namespace cobeam {

struct EnergyLedger {
  double thermal_work = 0;           // J, done on the bonds by the temperature changes
  double damping_dissipation = 0;    // J, taken out by the damping forces
  double interface_dissipation = 0;  // J, dissipated by the damage growth of interface springs
  double breakage_energy = 0;        // J, stored energy of bonds and springs deleted by breakage
  double removal_energy = 0;         // J, stored energy of the bonds and kinetic energy of removed particles

  double dissipated() const { return damping_dissipation + interface_dissipation + breakage_energy + removal_energy; }
};

}  // namespace cobeam

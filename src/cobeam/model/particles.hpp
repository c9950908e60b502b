#pragma once
// Particle state as a structure of arrays: one contiguous array per field, indexed by a stable
// particle id. This file owns the layout only; kernels and integrators are free functions elsewhere.
#include <cstdint>
#include <vector>

#include "cobeam/core/vec.hpp"
#include "cobeam/model/temperature_field.hpp"

namespace cobeam {

struct Particles {
  // Kinematics (world frame, SI).
  std::vector<Vec3> position;          // m
  std::vector<Vec3> initial_position;  // m, at bonding time; displacement = position - initial
  std::vector<Vec3> velocity;          // m/s
  std::vector<Quat> orientation;       // body -> world
  std::vector<Vec3> angular_velocity;  // rad/s, world frame
  // Accumulated actions of the current step.
  std::vector<Vec3> force;   // N
  std::vector<Vec3> torque;  // N m
  // N m: sum of d . f over the particle's bonds (Zhou's stress trace x 2 Omega), filled only by a
  // gather asked for it, from the bond kernel's observations (physics/bond_observation.hpp).
  std::vector<double> virial;
  // Properties.
  std::vector<double> radius;       // m
  std::vector<double> mass;         // kg (includes the density scale factor)
  std::vector<double> inertia;      // kg m^2, isotropic (2/5) m R^2
  std::vector<std::uint8_t> phase;  // index into Model::materials
  std::vector<std::uint8_t> alive;  // 1 = in the system; 0 = removed (damage)
  // dT of each particle, K (uniform unless a source sets one per particle).
  TemperatureField temperature;

  std::size_t size() const { return position.size(); }
  double mean_radius() const {
    double sum = 0;
    for (double r : radius) sum += r;
    return radius.empty() ? 0.0 : sum / static_cast<double>(radius.size());
  }

  void resize(std::size_t n) {
    position.resize(n, Vec3::Zero());
    initial_position.resize(n, Vec3::Zero());
    velocity.resize(n, Vec3::Zero());
    orientation.resize(n, Quat::Identity());
    angular_velocity.resize(n, Vec3::Zero());
    force.resize(n, Vec3::Zero());
    torque.resize(n, Vec3::Zero());
    radius.resize(n, 0.0);
    mass.resize(n, 0.0);
    inertia.resize(n, 0.0);
    phase.resize(n, 0);
    alive.resize(n, 1);
  }
};

}  // namespace cobeam

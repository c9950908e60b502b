#include "cobeam/model/memory_footprint.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fstream>
#include <vector>

namespace cobeam {
namespace {

template <class... V>
std::size_t bytes(const V&... v) {
  return ((v.capacity() * sizeof(typename V::value_type)) + ... + 0);
}

}  // namespace

MemoryFootprint memory_footprint(const Model& m) {
  const Particles& p = m.particles;
  const Bonds& b = m.bonds;
  const Incidence& c = m.incidence;
  const InterfaceSprings& s = m.springs;
  MemoryFootprint f;
  f.particles = bytes(p.position, p.initial_position, p.velocity, p.orientation, p.angular_velocity, p.force, p.torque,
                      p.virial, p.radius, p.mass, p.inertia, p.phase, p.alive) +
                p.temperature.bytes();
  f.bonds = bytes(b.i, b.j, b.rest_length, b.cte, b.cte_end_i, b.axial_stiffness, b.bending_stiffness,
                  b.torsion_stiffness, b.section_radius, b.axis, b.broken, b.law, b.force_on_i, b.moment_on_i,
                  b.moment_on_j, b.energy, b.virial, b.thermal_work, b.image, b.shift);
  f.incidence = bytes(c.i_begin, c.j_offsets, c.j_bond);
  f.springs = bytes(s.bond, s.parameters, s.state, s.dissipated, s.step_dissipated, s.step_released, s.step_broke);
  return f;
}

std::size_t peak_rss_bytes() {
  rusage u{};
  if (getrusage(RUSAGE_SELF, &u) != 0) return 0;
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;  // Linux reports KiB
}

std::size_t physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
  return pages > 0 && size > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(size) : 0;
}

std::size_t current_rss_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t total_pages = 0, resident_pages = 0;
  if (!(statm >> total_pages >> resident_pages)) return 0;
  return resident_pages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

}  // namespace cobeam

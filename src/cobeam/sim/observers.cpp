#include "cobeam/sim/observers.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "cobeam/measure/stress_zhou.hpp"

namespace cobeam {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> series_header(bool energy_ledger, bool damage) {
  std::vector<std::string> h{"step", "time_s", "temperature_change_K"};
  for (auto f : face_names) h.push_back(fmt::format("displacement_{}_m", f));
  for (auto f : face_names) h.push_back(fmt::format("reaction_{}_N", f));
  for (auto a : {"x", "y", "z"}) h.push_back(fmt::format("cte_{}_per_K", a));
  h.insert(h.end(), {"kinetic_energy_J", "elastic_energy_J"});
  if (energy_ledger)
    h.insert(h.end(), {"thermal_work_J", "damping_dissipation_J", "interface_dissipation_J", "breakage_energy_J",
                       "removal_energy_J", "energy_balance_error_J"});
  if (damage)
    h.insert(h.end(), {"removed_particles", "orphan_particles", "removed_mass_fraction", "broken_bonds",
                       "interface_springs_damaged", "interface_springs_broken"});
  return h;
}

// Largest damage D of the interface springs at each particle (0 without springs), for the VTU frames.
std::vector<double> particle_interface_damage(const Model& m) {
  std::vector<double> d(m.particles.size(), 0.0);
  for (std::size_t q = 0; q < m.springs.size(); ++q) {
    const std::uint32_t k = m.springs.bond[q];
    const double value = m.bonds.broken[k] ? 1.0 : m.springs.state[q].damage;
    d[m.bonds.i[k]] = std::max(d[m.bonds.i[k]], value);
    d[m.bonds.j[k]] = std::max(d[m.bonds.j[k]], value);
  }
  return d;
}

}  // namespace

SeriesWriter::SeriesWriter(const fs::path& file, bool energy_ledger, bool damage)
    : csv_(file.string(), series_header(energy_ledger, damage)), energy_ledger_(energy_ledger), damage_(damage) {}

FaceMeasures SeriesWriter::write(const SeriesPoint& s, const Particles& particles, const FaceLayers& layers,
                                 const Constraints& constraints) {
  const FaceMeasures faces = measure_faces(particles, layers);
  const Vec3 cte = macro_cte(faces, s.temperature_change);
  std::vector<double> row{static_cast<double>(s.step), s.time, s.temperature_change};
  for (double u : faces.mean_displacement) row.push_back(u);
  for (int f = 0; f < 6; ++f) row.push_back(constraints.reactions()[static_cast<std::size_t>(f)][face_axis(f)]);
  for (int a = 0; a < 3; ++a) row.push_back(cte[a]);
  row.push_back(s.kinetic);
  row.push_back(s.elastic);
  if (energy_ledger_) {
    const EnergyLedger& l = *s.ledger;
    row.insert(row.end(),
               {l.thermal_work, l.damping_dissipation, l.interface_dissipation, l.breakage_energy, l.removal_energy,
                s.initial_energy + l.thermal_work - (s.elastic + s.kinetic + l.dissipated())});
  }
  if (damage_) {
    const DamageCounts& c = *s.damage;
    row.insert(row.end(), {static_cast<double>(c.removed_particles), static_cast<double>(c.orphan_particles),
                           c.removed_mass_fraction, static_cast<double>(c.broken_bonds),
                           static_cast<double>(c.springs_damaged), static_cast<double>(c.springs_broken)});
  }
  csv_.row(row);
  return faces;
}

FrameWriter::FrameWriter(const fs::path& out, std::optional<SliceSettings> slice, StressVolume volume)
    : dir_(out / "vtu"),
      slice_dir_(out / "slices"),
      series_((out / "particles.pvd").string()),
      slice_(slice),
      volume_(volume) {
  fs::create_directories(dir_);
  if (slice_) fs::create_directories(slice_dir_);
}

void FrameWriter::write(const Model& m, std::int64_t step, double time, double temperature_change) {
  const Particles& p = m.particles;
  displacement_.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) displacement_[k] = p.position[k] - p.initial_position[k];
  const ParticleStress stress = zhou_particle_stress(m, volume_);
  interface_damage_ = particle_interface_damage(m);
  if (slice_)
    write_slice_csv(slice_dir_ / fmt::format("slice_{:06d}.csv", frames_), *slice_, p, stress,
                    {step, time, temperature_change});
  std::vector<io::PointField> fields = {io::PointField::vector("displacement", displacement_),
                                        io::PointField::vector("velocity", p.velocity),
                                        io::PointField::vector("angular_velocity", p.angular_velocity),
                                        io::PointField::vector("net_force", p.force),
                                        io::PointField::tensor("stress", stress.tensor),
                                        io::PointField::scalar("stress_mean", stress.mean),
                                        io::PointField::scalar("stress_first_invariant", stress.first_invariant),
                                        io::PointField::scalar("stress_von_mises", stress.von_mises),
                                        io::PointField::scalar("radius", p.radius),
                                        io::PointField::uint8("phase", p.phase),
                                        io::PointField::uint8("alive", p.alive),
                                        io::PointField::scalar("interface_damage", interface_damage_)};
  if (!p.temperature.uniform()) {  // a uniform field is the series' temperature_change_K column
    temperature_ = p.temperature.per_particle();
    fields.push_back(io::PointField::scalar("temperature_change", temperature_));
  }
  const std::string name = fmt::format("particles_{:06d}.vtu", frames_++);
  io::write_particles_vtu((dir_ / name).string(), p.position, fields);
  series_.add_frame(time, "vtu/" + name);
  last_step_ = step;
}

std::optional<SliceSettings> resolve_slice(const RunSettings& s, const Model& model) {
  if (!s.slice.enabled) return std::nullopt;
  const int a = s.slice.axis;
  return SliceSettings{true, a, s.slice.position.value_or(0.5 * (model.box.lo[a] + model.box.hi[a])),
                       s.slice.thickness.value_or(2.0 * model.particles.mean_radius())};
}

}  // namespace cobeam

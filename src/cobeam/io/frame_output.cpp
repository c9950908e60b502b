// The VTU frames (vtu/particles_NNNNNN.vtu) and their ParaView collection (particles.pvd): every
// output.vtu_every steps, the first and the last, and every static increment.
#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_settings.hpp"
#include "cobeam/io/vtu_writer.hpp"

namespace cobeam {
namespace {

using namespace config;
namespace fs = std::filesystem;

// Largest damage D of the interface springs at each particle (0 without springs).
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

class FrameWriter final : public OutputWriter {
 public:
  FrameWriter(const fs::path& out, const OutputSettings& settings, bool resuming)
      : dir_(out / "vtu"), pvd_path_(out / "particles.pvd"), every_(settings.vtu_every), bonds_(settings.bonds) {
    options_.compress = settings.vtu_compress;
    fs::create_directories(dir_);
    if (!resuming) series_.emplace(pvd_path_.string());
  }
  void save(ArchiveWriter& out) const override {
    out.put<std::uint64_t>(series_->frames().size());
    for (const io::PvdSeries::Frame& f : series_->frames()) out.put(f.time), out.put(f.file);
  }
  void restore(ArchiveReader& in) override {
    std::vector<io::PvdSeries::Frame> frames(in.get<std::uint64_t>("frame count"));
    if (frames.size() > 100'000'000) in.fail("frame count", "not a frame count");
    for (io::PvdSeries::Frame& f : frames) f.time = in.get<double>("frame time"), f.file = in.get_string("frame", 4096);
    frames_ = static_cast<int>(frames.size());
    series_.emplace(pvd_path_.string(), std::move(frames));
  }

  bool due(std::int64_t step, std::int64_t last) const override {
    return frame_due(every_, step, last);
  }

  void write(const WriterState& s) override {
    const Particles& p = s.model.particles;
    displacement_.resize(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) displacement_[k] = p.position[k] - p.initial_position[k];
    const ParticleStress& stress = s.stress();
    interface_damage_ = particle_interface_damage(s.model);
    if (id_.size() != p.size()) {  // the particle's index in the model: the same in every frame
      id_.resize(p.size());
      for (std::size_t k = 0; k < p.size(); ++k) id_[k] = static_cast<std::int32_t>(k);
    }
    std::vector<io::PointField> fields = {io::PointField::int32("id", id_),
                                          io::PointField::vector("displacement", displacement_),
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
    options_.field_data = {{"TimeValue", s.time}};
    if (!p.temperature.uniform()) {
      temperature_ = p.temperature.per_particle();
      fields.push_back(io::PointField::scalar("temperature_change", temperature_));
    } else {
      options_.field_data.emplace_back("uniform_temperature_change", p.temperature.mean());
    }
    const std::string name = fmt::format("particles_{:06d}.vtu", frames_++);
    if (bonds_) fill_bond_cells(s.model);
    io::write_particles_vtu((dir_ / name).string(), p.position, fields, lines_, options_);
    series_->add_frame(s.time, "vtu/" + name);
  }

 private:
  fs::path dir_, pvd_path_;
  std::optional<io::PvdSeries> series_;
  // Every bond as a line cell, with its kind, state and loads (output.bonds).
  void fill_bond_cells(const Model& m) {
    const Bonds& b = m.bonds;
    lines_.resize(b.size()), kind_.resize(b.size()), broken_.resize(b.size());
    force_.resize(b.size()), normal_force_.resize(b.size()), damage_.assign(b.size(), 0.0);
    for (std::size_t k = 0; k < b.size(); ++k) {
      lines_[k] = {b.i[k], b.j[k]};
      kind_[k] = static_cast<std::uint8_t>(b.law[k] + 1);
      broken_[k] = b.broken[k];
      const Vec3 d = bond_chord(m.particles, b, k);
      force_[k] = b.force_on_i[k].norm();
      normal_force_[k] = d.norm() > 0 ? b.force_on_i[k].dot(d) / d.norm() : 0.0;  // on i, toward j: tension
      if (b.broken[k]) damage_[k] = 1.0;
    }
    for (std::size_t q = 0; q < m.springs.size(); ++q)
      if (!b.broken[m.springs.bond[q]]) damage_[m.springs.bond[q]] = m.springs.state[q].damage;
    options_.bond_fields = {io::PointField::uint8("cell_kind", kind_), io::PointField::uint8("bond_broken", broken_),
                            io::PointField::scalar("bond_force", force_),
                            io::PointField::scalar("bond_normal_force", normal_force_),
                            io::PointField::scalar("bond_damage", damage_)};
  }

  std::int64_t every_;
  bool bonds_;
  io::VtuOptions options_;
  std::vector<io::BondLine> lines_;
  std::vector<std::uint8_t> kind_, broken_;
  std::vector<double> force_, normal_force_, damage_;
  std::vector<Vec3> displacement_;
  std::vector<double> interface_damage_, temperature_;
  std::vector<std::int32_t> id_;
  int frames_ = 0;
};

void declare_frame_keys(Schema& s) {
  s.add(integer("output.vtu_every", "steps", "Steps between VTU frames; 0 = first and last only")
            .default_value(0)
            .min(0));
  s.add(choice("output.vtu_compression", {"zlib", "none"},
               "VTU arrays zlib-compressed (smaller; slower to write at millions of particles) or raw")
            .default_value("zlib"));
  s.add(boolean("output.bonds",
                "Every bond as a line cell in the VTU frames, with cell_kind (1 beam, 2 interface spring; 0 the "
                "particles' own cells), bond_broken, bond_force, bond_normal_force (tension positive) and bond_damage")
            .default_value(false));
}

void read_frame_keys(const Config& c, OutputSettings& s, Problems&) {
  s.vtu_every = c.integer("output.vtu_every");
  s.vtu_compress = choose<bool>(c, "output.vtu_compression", {{"zlib", true}, {"none", false}});
  s.bonds = c.boolean("output.bonds");
}

}  // namespace

OutputWriterEntry frame_output() {
  return {"frames", declare_frame_keys, read_frame_keys, [](const OutputContext& c) -> std::unique_ptr<OutputWriter> {
            return std::make_unique<FrameWriter>(c.out, c.settings.output, c.resuming);
          }};
}

}  // namespace cobeam

// The particles as LAMMPS-style text dumps (dump/particles_NNNNNN.dump) at every VTU frame, for
// OVITO and the tools that read LAMMPS (output.lammps_dump). One file per frame, numbered as the
// VTU frames; OVITO opens the sequence with the pattern particles_*.dump.
#include <fmt/format.h>

#include <iterator>

#include "cobeam/core/atomic_file.hpp"
#include "cobeam/core/case_values.hpp"
#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_settings.hpp"

namespace cobeam {
namespace {

using namespace config;
namespace fs = std::filesystem;

// The columns, in SI. LAMMPS names where LAMMPS has one (OVITO maps id, type, x y z, radius,
// vx vy vz and fx fy fz to its own properties); type = phase + 1, as LAMMPS types start at 1.
constexpr const char* kColumns =
    "id type x y z radius vx vy vz fx fy fz ux uy uz alive phase stress_xx stress_yy stress_zz stress_yz stress_xz "
    "stress_xy stress_first_invariant";

class LammpsDumpWriter final : public OutputWriter {
 public:
  LammpsDumpWriter(const fs::path& out, std::int64_t every) : dir_(out / "dump"), every_(every) {
    fs::create_directories(dir_);
  }
  bool due(std::int64_t step, std::int64_t last) const override { return frame_due(every_, step, last); }

  void write(const WriterState& s) override {
    const Particles& p = s.model.particles;
    const Box& box = s.model.box;
    const ParticleStress& stress = s.stress();
    std::string text;
    text.reserve(p.size() * 260 + 512);
    auto out = std::back_inserter(text);
    fmt::format_to(out, "ITEM: TIME\n{:.17g}\nITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n{}\n", s.time, s.step,
                   p.size());
    fmt::format_to(out, "ITEM: BOX BOUNDS ff ff ff\n{:.17g} {:.17g}\n{:.17g} {:.17g}\n{:.17g} {:.17g}\n", box.lo.x(),
                   box.hi.x(), box.lo.y(), box.hi.y(), box.lo.z(), box.hi.z());
    fmt::format_to(out, "ITEM: ATOMS {}\n", kColumns);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 &x = p.position[i], &v = p.velocity[i], &f = p.force[i];
      const Vec3 u = x - p.initial_position[i];
      const Mat3& t = stress.tensor[i];
      fmt::format_to(out, "{} {} {:.10g} {:.10g} {:.10g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} ", i + 1,
                     int(p.phase[i]) + 1, x.x(), x.y(), x.z(), p.radius[i], v.x(), v.y(), v.z(), f.x(), f.y(), f.z());
      fmt::format_to(out, "{:.6g} {:.6g} {:.6g} {} {} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g} {:.6g}\n", u.x(), u.y(),
                     u.z(), int(p.alive[i]), int(p.phase[i]), t(0, 0), t(1, 1), t(2, 2), t(1, 2), t(0, 2), t(0, 1),
                     stress.first_invariant[i]);
    }
    write_file_atomically(dir_ / fmt::format("particles_{:06d}.dump", dumps_++), text);
  }

  void save(ArchiveWriter& out) const override { out.put<std::int64_t>(dumps_); }
  void restore(ArchiveReader& in) override { dumps_ = static_cast<int>(in.get<std::int64_t>("dump count")); }

 private:
  fs::path dir_;
  std::int64_t every_;
  int dumps_ = 0;
};

void declare_lammps_dump_keys(Schema& s) {
  s.add(boolean("output.lammps_dump",
                "The particles also as LAMMPS-style text dumps (dump/particles_NNNNNN.dump) at every VTU frame, for "
                "OVITO: id (1-based), type (phase + 1), position, radius, velocity, force, displacement, alive, "
                "phase, Zhou stress, tr(sigma)")
            .default_value(false));
}

void read_lammps_dump_keys(const Config& c, OutputSettings& s, Problems&) {
  s.lammps_dump = c.boolean("output.lammps_dump");
}

}  // namespace

OutputWriterEntry lammps_dump_output() {
  return {"lammps_dump", declare_lammps_dump_keys, read_lammps_dump_keys,
          [](const OutputContext& c) -> std::unique_ptr<OutputWriter> {
            if (!c.settings.output.lammps_dump) return nullptr;
            return std::make_unique<LammpsDumpWriter>(c.out, c.settings.output.vtu_every);
          }};
}

}  // namespace cobeam

// series.csv: a row at every observed state (output.series_every steps, the last, every static
// increment): the face measurements, the CTE, the energies, and the ledger and damage counts
// when the run keeps them.
#include <fmt/format.h>

#include "cobeam/core/error.hpp"
#include "cobeam/io/csv_writer.hpp"
#include "cobeam/io/output_writer.hpp"
#include "cobeam/io/run_settings.hpp"

namespace cobeam {
namespace {

using namespace config;

std::vector<std::string> series_header(bool energy_ledger, bool damage, bool heat) {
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
  if (heat) {
    for (auto f : face_names) h.push_back(fmt::format("heat_{}_J", f));
    h.insert(h.end(), {"stored_heat_J", "removed_heat_J", "heat_balance_error_J"});
  }
  return h;
}

class SeriesWriter final : public OutputWriter {
 public:
  SeriesWriter(const OutputContext& c, const OutputSettings& s)
      : path_(c.out / "series.csv"), settings_(s), energy_ledger_(c.energy_ledger), damage_(c.damage), heat_(c.heat) {
    if (!c.resuming) csv_.emplace(path_.string(), series_header(energy_ledger_, damage_, heat_));
  }
  void save(ArchiveWriter& out) const override { out.put<std::uint64_t>(csv_->bytes()); }
  void restore(ArchiveReader& in) override {
    csv_.emplace(path_.string(), series_header(energy_ledger_, damage_, heat_), in.get<std::uint64_t>("series.csv size"));
  }

  bool due(std::int64_t step, std::int64_t last) const override { return observation_due(settings_, step, last); }

  void write(const WriterState& s) override {
    COBEAM_VERIFY(s.observation != nullptr, "a series row at step " << s.step << ", which the run did not observe");
    const Observation& o = *s.observation;
    const Vec3 cte = macro_cte(o.faces, s.temperature_change);
    std::vector<double> row{static_cast<double>(s.step), s.time, s.temperature_change};
    for (double u : o.faces.mean_displacement) row.push_back(u);
    for (int f = 0; f < 6; ++f) row.push_back(s.constraints.reactions()[static_cast<std::size_t>(f)][face_axis(f)]);
    for (int a = 0; a < 3; ++a) row.push_back(cte[a]);
    row.push_back(o.kinetic);
    row.push_back(o.elastic);
    if (energy_ledger_) {
      const EnergyLedger& l = *o.ledger;
      row.insert(row.end(),
                 {l.thermal_work, l.damping_dissipation, l.interface_dissipation, l.breakage_energy, l.removal_energy,
                  o.initial_energy + l.thermal_work - (o.elastic + o.kinetic + l.dissipated())});
    }
    if (damage_) {
      const DamageCounts& c = *o.damage;
      row.insert(row.end(), {static_cast<double>(c.removed_particles), static_cast<double>(c.orphan_particles),
                             c.removed_mass_fraction, static_cast<double>(c.broken_bonds),
                             static_cast<double>(c.springs_damaged), static_cast<double>(c.springs_broken)});
    }
    if (heat_) {
      COBEAM_VERIFY(o.heat != nullptr, "a conducting run without its heat ledger");
      row.insert(row.end(), o.heat->face_heat.begin(), o.heat->face_heat.end());
      row.insert(row.end(), {o.heat->stored, o.heat->removed, o.heat->balance_error()});
    }
    csv_->row(row);
  }

 private:
  std::filesystem::path path_;
  std::optional<io::CsvWriter> csv_;
  OutputSettings settings_;
  bool energy_ledger_, damage_, heat_;
};

void declare_series_keys(Schema& s) {
  s.add(integer("output.series_every", "steps", "Steps between rows of series.csv").default_value(100).min(1));
}

void read_series_keys(const Config& c, OutputSettings& s, Problems&) { s.series_every = c.integer("output.series_every"); }

}  // namespace

OutputWriterEntry series_output() {
  return {"series", declare_series_keys, read_series_keys, [](const OutputContext& c) -> std::unique_ptr<OutputWriter> {
            return std::make_unique<SeriesWriter>(c, c.settings.output);
          }};
}

}  // namespace cobeam

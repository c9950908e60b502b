// temperature.source = "conduction": the field evolves by heat conduction through the bonds
// (docs/theory/heat_conduction.md), from an initial temperature change (uniform, or per material), with a thermal
// condition on each face of the box. Forward Euler, in as many equal sub-steps per call as its
// stable step needs (one per mechanical step in practice: the thermal step is far longer).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/core/parallel.hpp"
#include "cobeam/thermal/backward_euler.hpp"
#include "cobeam/thermal/conduction.hpp"
#include "cobeam/thermal/conduction_source.hpp"
#include "cobeam/thermal/temperature_sources.hpp"
#include "cobeam/thermal/thermal_face.hpp"
#include "cobeam/thermal/thermal_network.hpp"

namespace cobeam {
namespace {

using namespace config;

// The faces' particles and their shares of the face's area (by R^2).
struct FaceShares {
  std::array<std::vector<std::uint32_t>, 6> members;
  std::array<std::vector<double>, 6> area;  // m^2 per member
};

FaceShares face_shares(const Model& model, const FaceLayers& layers) {
  FaceShares shares;
  const Vec3 size = model.box.size();
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    const double face_area = size[(axis + 1) % 3] * size[(axis + 2) % 3];
    shares.members[f] = layers.members[f];
    double sum = 0;
    for (std::uint32_t p : layers.members[f]) sum += model.particles.radius[p] * model.particles.radius[p];
    for (std::uint32_t p : layers.members[f])
      shares.area[f].push_back(face_area * model.particles.radius[p] * model.particles.radius[p] / sum);
  }
  return shares;
}

std::vector<ThermalMaterial> thermal_materials(const std::vector<Material>& materials) {
  std::vector<ThermalMaterial> out;
  for (const Material& m : materials) {
    if (!m.conductivity_micro || !m.specific_heat)
      throw UserError(fmt::format("temperature.source = \"conduction\" needs materials.{0}.conductivity_micro (or "
                                  "materials.{0}.conductivity with calibration = \"auto\", or `cobeam calibrate`) and "
                                  "materials.{0}.specific_heat",
                                  m.name));
    out.push_back({*m.conductivity_micro, *m.specific_heat});
  }
  return out;
}

// The field at t = 0: `initial`, or the value given for the particle's material.
std::vector<double> initial_field(const Model& model, const ConductionSettings& s) {
  std::vector<double> by_phase(model.materials.size(), s.initial);
  for (const auto& [name, value] : s.initial_by_material) {
    const auto it = std::find_if(model.materials.begin(), model.materials.end(),
                                 [&](const Material& m) { return m.name == name; });
    if (it == model.materials.end())
      throw UserError(fmt::format("temperature.initial_by_material.{}: no particle is made of '{}'", name, name));
    by_phase[static_cast<std::size_t>(it - model.materials.begin())] = value;
  }
  std::vector<double> field(model.particles.size());
  for (std::size_t p = 0; p < field.size(); ++p) field[p] = by_phase[model.particles.phase[p]];
  return field;
}

std::string describe_start(const ConductionSettings& s) {
  std::string text = fmt::format("dT = {:g} K", s.initial);
  for (const auto& [name, value] : s.initial_by_material) text += fmt::format(", {} at {:g} K", name, value);
  return text;
}

// Faces left empty are insulated.
std::array<ThermalFacePtr, 6> with_insulated(std::array<ThermalFacePtr, 6> faces) {
  for (ThermalFacePtr& f : faces)
    if (!f) f = insulated_face();
  return faces;
}

class ConductionSource final : public TemperatureSource {
 public:
  ConductionSource(const Model& model, const FaceLayers& layers, const ConductionSettings& s)
      : model_(model),
        faces_(with_insulated(s.faces)),
        network_(build_thermal_network(model, thermal_materials(model.materials),
                                       {s.interface_conductance, s.density_scale})),
        shares_(face_shares(model, layers)),
        temperature_(initial_field(model, s)),
        heat_(model.particles.size(), 0.0),
        counted_(model.particles.alive),
        initial_(temperature_),
        exposure_(surface_exposure()),
        start_(describe_start(s)) {
    step_ = s.implicit ? s.implicit_step.value_or(std::numeric_limits<double>::infinity()) : stable_step();
    implicit_ = s.implicit;
    hold(0.0);
    ledger_.stored = stored_heat();
  }

  void apply(double time, Particles& particles) override {
    if (time > time_) {
      const double span = time - time_;
      const auto substeps = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(span / step_)));
      for (std::int64_t k = 1; k <= substeps; ++k) {
        const double h = span / static_cast<double>(substeps), to = k == substeps ? time : time_ + span * k / substeps;
        implicit_ ? advance_implicit(h, to) : advance(h, to);
      }
      time_ = time;
    }
    particles.temperature.assign_per_particle(temperature_);
  }
  double settled_time() const override { return std::numeric_limits<double>::infinity(); }
  std::string describe() const override {
    std::string faces;
    for (int f = 0; f < 6; ++f)
      if (faces_[f]->describe() != "insulated") faces += fmt::format("; {} {}", face_names[f], faces_[f]->describe());
    const std::string scheme = !implicit_ ? fmt::format("explicit, stable step {:.4g} s", step_)
                               : std::isfinite(step_) ? fmt::format("implicit, step {:.4g} s", step_)
                                                      : std::string("implicit, one step per load time");
    return fmt::format("heat conduction from {}, {}{}", start_, scheme,
                       faces.empty() ? "; every face insulated" : faces);
  }
  void save(ArchiveWriter& out) const override {
    out.put(time_);
    out.put(temperature_);
    out.put(counted_);
    out.put(ledger_);
  }
  void restore(ArchiveReader& in) override {
    time_ = in.get<double>("conduction time");
    temperature_ = in.get_vector<double>("conduction field", model_.particles.size());
    counted_ = in.get_vector<std::uint8_t>("conduction particles", model_.particles.size());
    if (temperature_.size() != model_.particles.size() || counted_.size() != model_.particles.size())
      in.fail("conduction field", "not one value per particle");
    ledger_ = in.get<HeatLedger>("heat ledger");
  }
  const HeatLedger* heat_ledger() const override { return &ledger_; }

 private:
  // Per particle, the conductance its faces give it to the outside (h A on a convective face),
  // W/K: fixed, as the faces' h are.
  std::vector<double> surface_exposure() const {
    std::vector<double> exposure(model_.particles.size(), 0.0);
    for (int f = 0; f < 6; ++f)
      for (std::size_t k = 0; k < shares_.members[f].size(); ++k)
        exposure[shares_.members[f][k]] += faces_[f]->surface_conductance() * shares_.area[f][k];
    return exposure;
  }

  // min_i C_i / (sum of its bonds' G + h A on a convective face): forward Euler's stable step.
  double stable_step() const { return stable_thermal_step(model_, network_, exposure_); }

  // Adds the flux and convection faces' heat at `time` into `heat` (W per present particle) and
  // books h times it to each face.
  void add_face_heat(double time, double h, std::vector<double>& heat) {
    for (int f = 0; f < 6; ++f)
      for (std::size_t k = 0; k < shares_.members[f].size(); ++k) {
        const std::uint32_t p = shares_.members[f][k];
        if (!model_.particles.alive[p]) continue;
        const double q = faces_[f]->heat_in(time, temperature_[p], shares_.area[f][k]);
        heat[p] += q;
        ledger_.face_heat[f] += h * q;
      }
  }

  // One Euler step of length h, from the field at time_ (its heat flows) to the field at `to`.
  void advance(double h, double to) {
    count_removals();
    bond_heat_flow(model_, network_, temperature_, heat_);
    add_face_heat(to - h, h, heat_);
    const Particles& particles = model_.particles;
    const auto n = static_cast<std::ptrdiff_t>(temperature_.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
    for (std::ptrdiff_t p = 0; p < n; ++p)
      if (particles.alive[p]) temperature_[p] += h * heat_[p] / network_.capacity[p];
    hold(to);
    ledger_.stored = stored_heat();
  }

  // One backward-Euler step of length h to the time `to`. The held particles take the new
  // time's values first; a held particle's face is booked the heat its change took beyond what
  // its bonds and the other faces brought it, so the books close to the solver's tolerance.
  void advance_implicit(double h, double to) {
    count_removals();
    const std::size_t n = temperature_.size();
    const std::vector<double> old = temperature_;
    std::vector<int> held_face(n, -1);
    for (int f = 0; f < 6; ++f)
      if (const auto value = faces_[f]->held_temperature(to))
        for (std::uint32_t p : shares_.members[f])
          if (model_.particles.alive[p]) temperature_[p] = *value, held_face[p] = f;
    std::vector<std::uint8_t> held(n, 0);
    for (std::size_t p = 0; p < n; ++p) held[p] = held_face[p] >= 0;
    SurfaceExchange exchange{std::vector<double>(n, 0.0), exposure_};
    for (int f = 0; f < 6; ++f)
      for (std::size_t k = 0; k < shares_.members[f].size(); ++k)
        exchange.gain[shares_.members[f][k]] += faces_[f]->heat_in(to, 0.0, shares_.area[f][k]);
    backward_euler_step(model_, network_, held, exchange, h, temperature_);

    std::vector<double> surface(n, 0.0);  // W per particle from the flux and convection faces
    add_face_heat(to, h, surface);
    bond_heat_flow(model_, network_, temperature_, heat_);
    for (std::size_t p = 0; p < n; ++p)
      if (held_face[p] >= 0)
        ledger_.face_heat[held_face[p]] += network_.capacity[p] * (temperature_[p] - old[p]) - h * (heat_[p] + surface[p]);
    ledger_.stored = stored_heat();
  }

  // The held faces' present particles at their temperature at time t; the heat that takes is
  // the face's.
  void hold(double t) {
    for (int f = 0; f < 6; ++f)
      if (const auto held = faces_[f]->held_temperature(t))
        for (std::uint32_t p : shares_.members[f]) {
          if (!model_.particles.alive[p]) continue;
          ledger_.face_heat[f] += network_.capacity[p] * (*held - temperature_[p]);
          temperature_[p] = *held;
        }
  }

  // A particle removed since the last step takes its stored heat with it.
  void count_removals() {
    for (std::size_t p = 0; p < counted_.size(); ++p)
      if (counted_[p] && !model_.particles.alive[p]) {
        counted_[p] = 0;
        ledger_.removed += network_.capacity[p] * (temperature_[p] - initial_[p]);
      }
  }

  double stored_heat() const {
    return deterministic_sum(static_cast<std::ptrdiff_t>(temperature_.size()), [&](std::ptrdiff_t p) {
      return counted_[static_cast<std::size_t>(p)] ? network_.capacity[static_cast<std::size_t>(p)] *
                                                         (temperature_[static_cast<std::size_t>(p)] - initial_[static_cast<std::size_t>(p)])
                                                   : 0.0;
    });
  }

  const Model& model_;
  std::array<ThermalFacePtr, 6> faces_;
  ThermalNetwork network_;
  FaceShares shares_;
  std::vector<double> temperature_, heat_;  // K per particle; W per particle (scratch)
  std::vector<std::uint8_t> counted_;       // the particles whose heat the ledger still stores
  double step_ = 0, time_ = 0;              // s: the sub-step (explicit: the stable one), the field's time
  bool implicit_ = false;
  std::vector<double> initial_;             // K per particle: the field at t = 0, the stored heat's zero
  std::vector<double> exposure_;            // W/K per particle: surface_exposure()
  std::string start_;                       // the initial field, for describe()
  HeatLedger ledger_;
};

void declare_keys(Schema& s, const std::string& t) {
  s.add(real(t + ".initial", "K", "Conduction: the uniform temperature change at t = 0, from the stress-free bonding state (a quench from an unstressed body: 0)").default_value(0.0).range(-1e4, 1e4));
  s.add(real(t + ".initial_by_material.*", "K",
             "Conduction: the temperature change at t = 0 of the particles of material NAME (the key), instead of "
             "initial")
            .optional()
            .range(-1e4, 1e4));
  s.add(choice(t + ".integration", {"explicit", "implicit"},
               "Conduction: forward Euler at its stable step (explicit), or backward Euler (implicit; conjugate "
               "gradients), stable at any step")
            .default_value("explicit"));
  s.add(real(t + ".implicit_step", "s",
             "Conduction, implicit: the step; absent: one step from each load time to the next (a static "
             "increment, an explicit step)")
            .optional()
            .positive());
  s.add(real(t + ".interface_conductance", "W/(m^2 K)",
             "Conduction: a Kapitza conductance on the bonds between two phases (absent: perfect contact)")
            .optional()
            .range_open_closed(0.0, 1e12));
  for (auto face : face_names)
    thermal_face_conditions().declare(s, t + ".faces." + std::string(face), "Thermal condition on the face's layer",
                                      "insulated");
}

TemperatureSourceMaker read_keys(const Config& c, const std::string& t, Problems& problems) {
  ConductionSettings s;
  s.initial = c.real(t + ".initial");
  const auto materials = c.names("materials");
  for (const std::string& name : c.names(t + ".initial_by_material")) {
    const std::string key = t + ".initial_by_material." + name;
    if (std::find(materials.begin(), materials.end(), name) == materials.end())
      problems.add(c.where(key), key, fmt::format("no material named '{}' (defined: {})", name, fmt::join(materials, ", ")));
    else
      s.initial_by_material[name] = c.real(key);
  }
  if (c.has(t + ".interface_conductance")) s.interface_conductance = c.real(t + ".interface_conductance");
  s.density_scale = c.real("dynamics.density_scale");
  for (int f = 0; f < 6; ++f)
    s.faces[f] = thermal_face_conditions().read(c, t + ".faces." + std::string(face_names[f]), problems);
  if (c.string("solver") == "static" && c.is_auto("static.load_time"))
    problems.add(c.where(t + ".source"), "static.load_time",
                 "a conducting field never settles: the static solver needs static.load_time, the time (s) of its "
                 "last increment");
  s.implicit = c.string(t + ".integration") == "implicit";
  if (c.has(t + ".implicit_step")) {
    s.implicit_step = c.real(t + ".implicit_step");
    if (!s.implicit)
      problems.add(c.where(t + ".implicit_step"), t + ".implicit_step",
                   "implicit_step is the step of integration = \"implicit\" (explicit takes its stable step)");
  }
  return [s](const TemperatureContext& context) -> std::shared_ptr<TemperatureSource> {
    COBEAM_VERIFY(context.model != nullptr && context.layers != nullptr, "conduction needs the model");
    return make_conduction_source(*context.model, *context.layers, s);
  };
}

}  // namespace

std::shared_ptr<TemperatureSource> make_conduction_source(const Model& model, const FaceLayers& layers,
                                                          const ConductionSettings& settings) {
  return std::make_shared<ConductionSource>(model, layers, settings);
}

Component<TemperatureSourceMaker> conduction_component() {
  return {"conduction", "the field conducted through the bonds from a uniform start, with a condition on each face",
          declare_keys, read_keys};
}

}  // namespace cobeam

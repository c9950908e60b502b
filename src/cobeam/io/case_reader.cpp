#include "cobeam/io/case_reader.hpp"

#include "cobeam/io/damage_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "cobeam/core/case_values.hpp"
#include "cobeam/core/error.hpp"
#include "cobeam/solver/face_conditions.hpp"
#include "cobeam/thermal/temperature_sources.hpp"

namespace cobeam::io {
namespace {

using namespace cobeam::config;
namespace fs = std::filesystem;

// title, [bonding], [materials.NAME] and [phases].
void add_bonding_and_phase_keys(Schema& s) {
  s.add(string("title", "One line that says what the case is: the title of its figures (tools/plot_*.py)").optional());
  // [bonding]
  s.add(real("bonding.gap_tolerance", "mean diameters",
             "A pair whose gap |x_i - x_j| - R_i - R_j is at most this (times the mean diameter) is bonded")
            .default_value(0.1)
            .non_negative());
  s.add(real("bonding.coordination", "",
             "Target mean coordination 2 N_b / N: the gap tolerance becomes the smallest that reaches it "
             "(instead of bonding.gap_tolerance)")
            .optional()
            .range_open(0.0, 20.0));
  s.add(choice("bonding.particle_order", {"morton", "packing"},
               "Numbering of the model's particles: along a Morton curve (memory locality: faster kernels) or "
               "that of the packing (model particle k = packing particle k, less the unbonded ones)")
            .default_value("morton"));
  // [materials.NAME] and [phases]
  // Ranges that hold every solid (aerogels to osmium, gels to diamond and beyond), so that an input
  // off by many orders of magnitude is refused here, not as an overflow in the time step.
  s.add(real("materials.*.density", "kg/m^3", "Density of the continuum material").required().range(1e-2, 1e6));
  s.add(real("materials.*.youngs_modulus_micro", "Pa",
             "E_mu: Young's modulus of the beams (required by run; found by calibrate)")
            .optional()
            .range(1.0, 1e15));
  s.add(real("materials.*.radius_ratio", "",
             "r_mu: beam radius a = r_mu (R_i + R_j)/2 (paper eq. 1; required by run; found by calibrate)")
            .optional()
            .range_open_closed(0.0, 2.0));
  s.add(real("materials.*.youngs_modulus", "Pa", "Macroscopic E: the calibration target").optional().range(1.0, 1e15));
  s.add(
      real("materials.*.poisson_ratio", "", "Macroscopic nu: the calibration target").optional().range_open(-1.0, 0.5));
  s.add(choice("materials.*.calibration", {"none", "auto"},
               "none: use the micro parameters given; auto: reuse calibration.file if it matches the packing "
               "and targets, else calibrate first")
            .default_value("none"));
  s.add(real("materials.*.poisson_ratio_micro", "", "nu_mu: sets the beams' G_mu = E_mu / (2 (1 + nu_mu))")
            .default_value(0.3)
            .range_open(-1.0, 0.5));
  s.add(
      real("materials.*.cte", "1/K", "alpha_mu: thermal expansion coefficient of the beams (paper eq. 7)")
          .required()
          .range(-1e-3, 1e-3));
  // Ranges from aerogels (0.01 W/(m K)) to diamond (2000) and beyond, and the specific heats of solids.
  s.add(real("materials.*.conductivity_micro", "W/(m K)",
             "lambda_mu: thermal conductivity of the bonds (heat conduction; docs/theory/heat_conduction.md)")
            .optional()
            .range(1e-4, 1e5));
  s.add(real("materials.*.conductivity", "W/(m K)",
             "Macroscopic lambda: the calibration target of conductivity_micro (cobeam calibrate, or auto)")
            .optional()
            .range(1e-3, 1e4));
  s.add(real("materials.*.specific_heat", "J/(kg K)", "c_p: specific heat of the material (heat conduction)")
            .optional()
            .range(1.0, 1e5));
  s.add(string("phases.default",
               "Material of every particle outside the inclusions: the matrix (name of a [materials.NAME] table)")
            .required());
  s.add(choice("phases.mixing.stiffness", {"harmonic", "arithmetic", "matrix", "geometric", "rigidity"},
               "Bonds between two phases: E_mu harmonic mean (series half-beams) or arithmetic mean, with r_mu and "
               "nu_mu averaged; or all three from the matrix; geometric: every bond that an inclusion's surface "
               "cuts, by the lengths of its segment in each phase; rigidity: the two half-beams in series for "
               "the axial and the bending rigidity (docs/theory/composite.md)")
            .default_value("harmonic"));
  s.add(choice("phases.mixing.cte", {"series", "arithmetic", "matrix", "geometric"},
               "Bonds between two phases: alpha = (R_i alpha_i + R_j alpha_j)/(R_i + R_j) (series), the arithmetic "
               "mean, or the matrix's; geometric: every bond that an inclusion's surface cuts, alpha weighted by "
               "the lengths of its segment in each phase")
            .default_value("series"));
  s.add(choice("phases.assignment", {"centre", "volume"},
               "Which particles belong to an inclusion: those whose centre lies inside it (centre), or the ones "
               "nearest its inside surface whose volume makes its geometric share of the particles' volume "
               "(volume; docs/theory/composite.md)")
            .default_value("centre"));
  s.add(table("phases.inclusions",
              "Inclusions, one [[phases.inclusions]] table each; a particle whose centre is "
              "inside belongs to its material; inclusions must not overlap"));
  s.add(string("phases.inclusions.[].material", "Material of the inclusion (name of a [materials.NAME] table)")
            .required());
  s.add(string("phases.inclusions.[].name", "Name used in messages and outputs (default: inclusion_INDEX)").optional());
  s.add(choice("phases.inclusions.[].shape", {"cylinder", "sphere", "box"},
               "cylinder: infinite, through centre along axis; sphere: centre and radius; box: box = [lo, hi]")
            .required());
  s.add(real_array("phases.inclusions.[].centre", "m", "Cylinder: a point on the axis; sphere: the centre")
            .optional()
            .length(3));
  s.add(real_array("phases.inclusions.[].axis", "", "Cylinder: axis direction (normalised by the reader)")
            .optional()
            .length(3));
  s.add(real("phases.inclusions.[].radius", "m", "Cylinder and sphere: radius").optional().positive());
  s.add(real_array("phases.inclusions.[].box", "m", "Box: xmin ymin zmin xmax ymax zmax").optional().length(6));
  // [phases.fibres]: a random array of parallel fibres (packing/fibre_array.hpp)
  s.add(string("phases.fibres.material", "A random array of parallel fibres in a periodic cell: their material "
                                         "(docs/theory/periodic_cell.md)")
            .optional());
  s.add(integer("phases.fibres.count", "", "Fibre array: number of fibres N").optional().range(1, 10000));
  s.add(real("phases.fibres.fraction", "", "Fibre array: N pi r^2 over the cell's section (sets the radius r)")
            .optional()
            .range_open(0.0, 0.9));
  s.add(real("phases.fibres.min_gap", "m", "Fibre array: least distance between two fibres' surfaces")
            .default_value(0.0)
            .min(0.0));
  s.add(choice("phases.fibres.axis", {"x", "y", "z"}, "Fibre array: the box axis the fibres run along")
            .default_value("x"));
  s.add(integer("phases.fibres.seed", "", "Fibre array: random seed of the arrangement").default_value(1).min(0));
  s.add(integer("phases.fibres.sweeps", "", "Fibre array: Monte Carlo sweeps from the square start arrangement")
            .default_value(2000)
            .range(0, 1000000));
  s.add(string("phases.fibres.name", "Fibre array: name of its inclusions (NAME_k, and NAME_k_image across a face)")
            .default_value("fibre"));
}

// [probes.NAME], solver and [static].
void add_probe_and_solver_keys(Schema& s) {
  // [probes.NAME]
  s.add(real_array("probes.*.position", "m", "Probe point: the Zhou stress averaged over a sphere around it")
            .required()
            .length(3));
  s.add(real("probes.*.radius", "mean diameters",
             "Averaging radius r_p (summary.json also reports 2 and 5 mean diameters)")
            .default_value(3.0)
            .positive());
  // solver and [static]
  s.add(choice("solver", {"explicit", "static"},
               "explicit: velocity Verlet with damping ([dynamics]); static: the equilibrium under the final loads, "
               "found directly ([static]; docs/theory/static_solver.md)")
            .default_value("explicit"));
  s.add(real("static.residual_tolerance", "",
             "Converged when max unbalanced force (and moment / mean radius) is at most this x the mean bond force")
            .default_value(1e-6)
            .positive());
  s.add(integer("static.max_newton_iterations", "", "Newton iterations at most per increment")
            .default_value(10)
            .range(1, 1000));
  s.add(integer("static.max_linear_iterations", "", "Conjugate-gradient iterations at most per linear solve")
            .default_value(5000)
            .range(1, 10000000));
  s.add(choice("static.preconditioner", {"multigrid", "block_jacobi"},
               "Preconditioner of the conjugate gradients: smoothed-aggregation multigrid or 6x6 block Jacobi")
            .default_value("multigrid"));
  s.add(integer("static.increments", "", "Equilibria at evenly spaced load times up to static.load_time")
            .default_value(1)
            .range(1, 100000));
  s.add(real_or_auto("static.load_time", "s",
                     "Time at which the loads (temperature, prescribed displacements) are taken; \"auto\" = the end of "
                     "the last load table")
            .default_value("auto")
            .non_negative());
}

// [dynamics], [temperature] and [boundary].
void add_dynamics_keys(Schema& s) {
  // [dynamics]
  s.add(real_or_auto("dynamics.dt", "s", "Time step; \"auto\" = safety_factor x critical estimate")
            .default_value("auto")
            .positive());
  s.add(real("dynamics.safety_factor", "", "Fraction of the critical time step used when dt = \"auto\"")
            .default_value(0.5)
            .range_open_closed(0.0, 1.0));
  s.add(boolean("dynamics.allow_unstable_dt", "Accept a user dt above the critical estimate").default_value(false));
  s.add(integer("dynamics.critical_dt_iterations", "", "Power iterations for the critical time step estimate")
            .default_value(40)
            .range(5, 10000));
  s.add(integer("dynamics.steps", "", "Number of time steps (give steps or duration)").optional().min(1));
  s.add(real("dynamics.duration", "s", "Simulated time (give steps or duration)").optional().positive());
  s.add(real("dynamics.density_scale", "", "Mass scaling factor s_rho applied to every mass and inertia")
            .default_value(1.0)
            .positive());
  s.add(boolean("dynamics.correct_density_for_packing_fraction",
                "Particle density = material density / packing fraction (true) or = material density")
            .default_value(true));
  s.add(choice("dynamics.damping.kind", {"local", "viscous", "none"},
               "local: Cundall non-viscous; viscous: F -= c m v, M -= c J w")
            .default_value("local"));
  s.add(real("dynamics.damping.coefficient", "", "local: beta in [0, 1); viscous: c in 1/s")
            .default_value(0.5)
            .non_negative());
  // [temperature]
  temperature_sources().declare(s, "temperature", "How the particles' temperature change is set", "uniform");
  // [boundary]
  s.add(real_or_auto("boundary.layer_thickness", "m",
                     "Face layer: particles whose centre is within this of a face; \"auto\" = mean diameter")
            .default_value("auto")
            .positive());
  for (auto face : face_names)
    face_conditions().declare(s, "boundary." + std::string(face), "Condition on the face's layer", "free");
}

// [calibration].
void add_calibration_keys(Schema& s) {
  // [calibration]
  s.add(real("calibration.poisson_tolerance", "", "Stop the r_mu search when |nu - target| is at most this")
            .default_value(0.005)
            .positive());
  s.add(real("calibration.radius_ratio_min", "", "Search interval for r_mu: lower end").default_value(0.05).positive());
  s.add(real("calibration.radius_ratio_max", "", "Search interval for r_mu: upper end").default_value(1.5).positive());
  s.add(integer("calibration.max_iterations", "", "Secant iterations at most").default_value(20).range(1, 1000));
  s.add(choice("calibration.solver", {"static", "explicit"},
               "How each tensile test reaches equilibrium: the static solver, or damped explicit dynamics")
            .default_value("static"));
  s.add(real("calibration.strain", "", "Imposed strain of the virtual tensile tests")
            .default_value(1e-4)
            .range_open(0.0, 0.01));
  s.add(real("calibration.residual_tolerance", "",
             "Equilibrium: max unbalanced particle force / mean bond force at most this")
            .default_value(1e-5)
            .positive());
  s.add(integer("calibration.max_steps", "steps", "Steps at most per tensile test").default_value(200000).min(100));
  s.add(string("calibration.file",
               "calibration.json read (and written) by calibration = \"auto\"; relative to the case file")
            .default_value("calibration.json")
            .relative_to_case_file());
}

// [output].
void add_output_keys(Schema& s) {
  // [output]: the writers' own keys (io/output_writers.cpp), then the run's.
  for (const OutputWriterEntry& writer : output_writers()) writer.declare_keys(s);
  s.add(boolean("output.progress", "Progress lines on the terminal for long runs").default_value(true));
  s.add(integer("output.checkpoint_every", "steps",
                "Explicit runs: steps between checkpoints (checkpoint/state.bin; cobeam resume DIR); 0 = by the clock only")
            .default_value(0)
            .min(0));
  s.add(real("output.checkpoint_minutes", "min",
             "Explicit runs: wall-clock minutes between checkpoints; 0 = by step count only. Ctrl-C and SIGTERM "
             "always write one")
            .default_value(30.0)
            .min(0.0));
  s.add(boolean("output.energy_balance",
                "Explicit runs: keep the energy ledger (thermal work, damping, damage) in series.csv and summary.json; "
                "always on when damage is active; costs a pass over the bonds per step while the temperature changes")
            .default_value(false));
  s.add(
      choice("output.stress_volume", {"layered", "sample"},
             "Particle volume of the Zhou stress, Omega_i = V_i / phi: layered = phi of the surface layer or of the "
             "bulk, whichever holds the particle (walls loosen the layer next to them); sample = one phi (paper eq. 9)")
          .default_value("layered"));
}

Schema make_schema() {
  Schema s;
  declare_packing_keys(s);
  add_bonding_and_phase_keys(s);
  add_probe_and_solver_keys(s);
  add_dynamics_keys(s);
  add_calibration_keys(s);
  add_output_keys(s);
  add_damage_keys(s);
  return s;
}

// The [calibration] keys of one virtual tensile test (cobeam tensile, and each test of a calibration).
TensileOptions read_tensile_options(const Config& c) {
  TensileOptions o;
  o.solver =
      choose<SolverKind>(c, "calibration.solver",
                         {{"static", SolverKind::static_equilibrium}, {"explicit", SolverKind::explicit_dynamics}});
  o.strain = c.real("calibration.strain");
  o.residual_tolerance = c.real("calibration.residual_tolerance");
  o.max_steps = c.integer("calibration.max_steps");
  return o;
}

CalibrationOptions read_calibration_options(const Config& c, Problems& problems) {
  CalibrationOptions o;
  o.poisson_tolerance = c.real("calibration.poisson_tolerance");
  o.radius_ratio_min = c.real("calibration.radius_ratio_min");
  o.radius_ratio_max = c.real("calibration.radius_ratio_max");
  if (o.radius_ratio_min >= o.radius_ratio_max)
    problems.add(c.where("calibration.radius_ratio_max"), "calibration.radius_ratio_max",
                 "must exceed calibration.radius_ratio_min");
  o.max_iterations = static_cast<int>(c.integer("calibration.max_iterations"));
  o.tensile = read_tensile_options(c);
  return o;
}

BondingSettings read_bonding(const Config& c, Problems& problems) {
  BondingSettings b;
  b.gap_tolerance = c.real("bonding.gap_tolerance");
  b.locality_order = c.string("bonding.particle_order") == "morton";
  if (c.has("bonding.coordination")) {
    b.coordination = c.real("bonding.coordination");
    if (c.where("bonding.gap_tolerance").file != "default")
      problems.add(c.where("bonding.gap_tolerance"), "bonding.gap_tolerance",
                   "give bonding.gap_tolerance or bonding.coordination, not both");
  }
  return b;
}

// phases.default must name a [materials.NAME] table.
bool default_material_exists(const Config& c, Problems& problems) {
  const std::string& name = c.string("phases.default");
  const auto names = c.names("materials");
  if (std::find(names.begin(), names.end(), name) != names.end()) return true;
  problems.add(c.where("phases.default"), "phases.default",
               fmt::format("no material named '{}' (defined: {})", name, fmt::join(names, ", ")));
  return false;
}

// The material named `name`; `need_micro`: the beam parameters must be given (cobeam run), unless
// the material asks for calibration = "auto".
Material read_material(const Config& c, const std::string& name, bool need_micro, Problems& problems) {
  const std::string m = "materials." + name + ".";
  if (c.string(m + "calibration") == "auto") {
    need_micro = false;
    for (const char* key : {"youngs_modulus_micro", "radius_ratio"})
      if (c.has(m + key))
        problems.add(c.where(m + key), m + key,
                     fmt::format("{}{} is found by calibration = \"auto\": remove one of the two", m, key));
    if (c.has(m + "conductivity") && c.has(m + "conductivity_micro"))
      problems.add(c.where(m + "conductivity_micro"), m + "conductivity_micro",
                   fmt::format("{}conductivity_micro is found from {}conductivity by calibration = \"auto\": "
                               "remove one of the two",
                               m, m));
    for (const char* key : {"youngs_modulus", "poisson_ratio"})
      if (!c.has(m + key))
        problems.add(c.where(m + "calibration"), m + key,
                     fmt::format("calibration = \"auto\" needs the target {}{}", m, key));
  }
  Material mat;
  mat.name = name;
  mat.density = c.real(m + "density");
  mat.poisson_ratio_micro = c.real(m + "poisson_ratio_micro");
  mat.cte = c.real(m + "cte");
  for (const char* key : {"youngs_modulus_micro", "radius_ratio"}) {
    if (c.has(m + key)) continue;
    if (need_micro)
      problems.add(c.where(m + key), m + key,
                   fmt::format("{}{} is required to run (give it, or find it with `cobeam calibrate` from "
                               "{}youngs_modulus and {}poisson_ratio)",
                               m, key, m, m));
  }
  if (c.has(m + "youngs_modulus")) mat.youngs_modulus = c.real(m + "youngs_modulus");
  if (c.has(m + "poisson_ratio")) mat.poisson_ratio = c.real(m + "poisson_ratio");
  if (c.has(m + "youngs_modulus_micro")) mat.youngs_modulus_micro = c.real(m + "youngs_modulus_micro");
  if (c.has(m + "radius_ratio")) mat.radius_ratio = c.real(m + "radius_ratio");
  if (c.has(m + "conductivity_micro")) mat.conductivity_micro = c.real(m + "conductivity_micro");
  if (c.has(m + "conductivity")) mat.conductivity = c.real(m + "conductivity");
  if (c.has(m + "specific_heat")) mat.specific_heat = c.real(m + "specific_heat");
  return mat;
}

Shape read_shape(const Config& c, const std::string& k, Problems& problems) {
  Shape shape;
  const std::string& kind = c.string(k + "shape");
  shape.kind = choose<ShapeKind>(
      c, k + "shape", {{"cylinder", ShapeKind::cylinder}, {"sphere", ShapeKind::sphere}, {"box", ShapeKind::box}});
  const bool round = shape.kind != ShapeKind::box;
  // Each key is needed by some shapes and refused by the others, so that a typo'd shape is caught.
  const auto need = [&](const char* key, bool needed, const char* what) {
    if (needed && !c.has(k + key))
      problems.add(c.where(k.substr(0, k.size() - 1)), k + key,
                   fmt::format("a {} inclusion needs {}{} ({})", kind, k, key, what));
    if (!needed && c.has(k + key))
      problems.add(c.where(k + key), k + key, fmt::format("{}{} is not used by a {} inclusion", k, key, kind));
    return needed && c.has(k + key);
  };
  if (need("centre", round, "m")) {
    const auto x = c.reals(k + "centre");
    shape.centre = Vec3(x[0], x[1], x[2]);
  }
  if (need("radius", round, "m")) shape.radius = c.real(k + "radius");
  if (need("axis", shape.kind == ShapeKind::cylinder, "direction")) {
    const auto a = c.reals(k + "axis");
    const Vec3 axis(a[0], a[1], a[2]);
    if (axis.norm() == 0)
      problems.add(c.where(k + "axis"), k + "axis", "the axis must not be the zero vector");
    else
      shape.axis = axis.normalized();
  }
  if (need("box", shape.kind == ShapeKind::box, "xmin ymin zmin xmax ymax zmax")) {
    const auto b = c.reals(k + "box");
    shape.box.lo = Vec3(b[0], b[1], b[2]);
    shape.box.hi = Vec3(b[3], b[4], b[5]);
    if (!(shape.box.hi.array() > shape.box.lo.array()).all())
      problems.add(c.where(k + "box"), k + "box", "each max must exceed its min (xmin ymin zmin xmax ymax zmax)");
  }
  return shape;
}

// The phase of the material named by `key`: its index in `phase_names`, where it is appended when
// new; nothing (and a problem) when no [materials.NAME] table has that name.
std::optional<std::uint8_t> phase_of_material(const Config& c, const std::string& key,
                                              std::vector<std::string>& phase_names, Problems& problems) {
  const std::string& material = c.string(key);
  const auto names = c.names("materials");
  if (std::find(names.begin(), names.end(), material) == names.end()) {
    problems.add(c.where(key), key,
                 fmt::format("no material named '{}' (defined: {})", material, fmt::join(names, ", ")));
    return std::nullopt;
  }
  const auto index = std::find(phase_names.begin(), phase_names.end(), material) - phase_names.begin();
  if (index == static_cast<std::ptrdiff_t>(phase_names.size())) phase_names.push_back(material);
  return static_cast<std::uint8_t>(index);
}

// [phases.fibres]: the random array's cylinders, appended to the inclusions. It fills a cell that
// is periodic across the fibres.
void read_fibre_array(const Config& c, RunSettings& s, std::vector<std::string>& phase_names, Problems& problems) {
  const bool given = c.has("phases.fibres.material") || c.has("phases.fibres.count") || c.has("phases.fibres.fraction");
  if (!given) return;
  for (const char* key : {"material", "count", "fraction"})
    if (!c.has(std::string("phases.fibres.") + key))
      problems.add(c.where("phases.fibres"), std::string("phases.fibres.") + key,
                   "a fibre array needs phases.fibres.material, count and fraction");
  if (!c.has("phases.fibres.material") || !c.has("phases.fibres.count") || !c.has("phases.fibres.fraction")) return;
  FibreArraySettings f;
  f.axis = c.string("phases.fibres.axis")[0] - 'x';
  f.count = static_cast<int>(c.integer("phases.fibres.count"));
  f.fraction = c.real("phases.fibres.fraction");
  f.min_gap = c.real("phases.fibres.min_gap");
  f.seed = static_cast<std::uint64_t>(c.integer("phases.fibres.seed"));
  f.sweeps = static_cast<int>(c.integer("phases.fibres.sweeps"));
  const PeriodicAxes& periodic = s.packing.common.periodic;
  if (!periodic[static_cast<std::size_t>((f.axis + 1) % 3)] || !periodic[static_cast<std::size_t>((f.axis + 2) % 3)]) {
    problems.add(c.where("phases.fibres"), "phases.fibres",
                 "a fibre array fills a cell periodic across the fibres: packing.periodic must hold both axes "
                 "normal to phases.fibres.axis");
    return;
  }
  const std::optional<std::uint8_t> phase = phase_of_material(c, "phases.fibres.material", phase_names, problems);
  if (!phase) return;
  try {
    s.fibre_array = random_fibre_array(s.packing.common.box, f);
  } catch (const UserError& e) {
    problems.add(c.where("phases.fibres"), "phases.fibres", e.what());
    return;
  }
  for (Inclusion& inc : fibre_inclusions(*s.fibre_array, s.packing.common.box, *phase, c.string("phases.fibres.name")))
    s.inclusions.push_back(std::move(inc));
}

// The materials in phase order (the default first, then each inclusion's, once each), the
// inclusions, the mixing rules and the materials to calibrate.
void read_phases(const Config& c, RunSettings& s, Problems& problems) {
  std::vector<std::string> phase_names;
  if (!default_material_exists(c, problems)) return;
  phase_names.push_back(c.string("phases.default"));
  for (std::size_t k = 0; k < c.count("phases.inclusions"); ++k) {
    const std::string key = fmt::format("phases.inclusions.{}.", k);
    Inclusion inc;
    inc.name = c.has(key + "name") ? c.string(key + "name") : fmt::format("inclusion_{}", k);
    const std::optional<std::uint8_t> phase = phase_of_material(c, key + "material", phase_names, problems);
    if (!phase) continue;
    inc.phase = *phase;
    inc.shape = read_shape(c, key, problems);
    s.inclusions.push_back(inc);
  }
  read_fibre_array(c, s, phase_names, problems);
  if (phase_names.size() > 255) problems.add(c.where("phases"), "phases", "at most 255 phases");
  for (std::size_t ph = 0; ph < phase_names.size(); ++ph) {
    const std::string m = "materials." + phase_names[ph] + ".";
    s.materials.push_back(read_material(c, phase_names[ph], true, problems));
    if (c.string(m + "calibration") == "auto" && c.has(m + "youngs_modulus") && c.has(m + "poisson_ratio"))
      s.auto_calibration.materials.push_back(ph);
  }
  if (s.auto_calibration.enabled()) {
    s.auto_calibration.file = relative_to_case(c, c.string("calibration.file"));
    s.auto_calibration.options = read_calibration_options(c, problems);
  }
  s.mixing.stiffness = choose<StiffnessMixing>(c, "phases.mixing.stiffness",
                                               {{"harmonic", StiffnessMixing::harmonic},
                                                {"arithmetic", StiffnessMixing::arithmetic},
                                                {"matrix", StiffnessMixing::matrix},
                                                {"geometric", StiffnessMixing::geometric},
                                                {"rigidity", StiffnessMixing::rigidity}});
  s.phase_by_volume = c.string("phases.assignment") == "volume";
  s.mixing.cte = choose<CteMixing>(c, "phases.mixing.cte",
                                   {{"series", CteMixing::series},
                                    {"arithmetic", CteMixing::arithmetic},
                                    {"matrix", CteMixing::matrix},
                                    {"geometric", CteMixing::geometric}});
}

// What a periodic cell (packing.periodic) runs with: the static solver (the cell's stretch is an
// unknown of its equilibrium), no face condition on a periodic axis (there is no face), and
// neither heat conduction nor a calibration on the cell (both read the faces).
void check_periodic_cell(const Config& c, const RunSettings& s, Problems& problems) {
  const PeriodicAxes& periodic = s.packing.common.periodic;
  if (!any_periodic(periodic)) return;
  const std::string axes = c.string("packing.periodic");
  if (s.solver != SolverKind::static_equilibrium)
    problems.add(c.where("solver"), "solver",
                 fmt::format("a periodic cell (packing.periodic = \"{}\") needs solver = \"static\": the cell's "
                             "stretch under zero mean stress is found with the particles' equilibrium",
                             axes));
  for (std::size_t f = 0; f < 6; ++f) {
    const std::string key = "boundary." + std::string(face_names[f]);
    if (periodic[static_cast<std::size_t>(face_axis(static_cast<int>(f)))] && c.has(key))
      problems.add(c.where(key), key,
                   fmt::format("the box repeats along {} (packing.periodic = \"{}\"): that face has no condition",
                               static_cast<char>('x' + face_axis(static_cast<int>(f))), axes));
  }
  if (s.heat_conduction)
    problems.add(c.where("temperature.source"), "temperature.source",
                 "heat conduction in a periodic cell is not available: give the temperature field by a table or a "
                 "ramp");
  if (s.auto_calibration.enabled())
    problems.add(c.where("calibration"), "calibration",
                 "a periodic cell is not calibrated on itself (the tensile test pulls on faces): calibrate a walled "
                 "case of the same packing statistics and give its micro parameters (youngs_modulus_micro, "
                 "radius_ratio)");
}

RunSettings translate(const Config& c) {
  Problems problems(c.file());
  RunSettings s;
  s.packing = read_packing_settings(c, problems);
  s.bonding = read_bonding(c, problems);

  read_phases(c, s, problems);
  s.solver = choose<SolverKind>(
      c, "solver", {{"explicit", SolverKind::explicit_dynamics}, {"static", SolverKind::static_equilibrium}});
  s.static_solver.options.residual_tolerance = c.real("static.residual_tolerance");
  s.static_solver.options.max_newton_iterations = static_cast<int>(c.integer("static.max_newton_iterations"));
  s.static_solver.options.max_linear_iterations = static_cast<int>(c.integer("static.max_linear_iterations"));
  s.static_solver.options.preconditioner = choose<StaticPreconditioner>(
      c, "static.preconditioner",
      {{"multigrid", StaticPreconditioner::multigrid}, {"block_jacobi", StaticPreconditioner::block_jacobi}});
  s.static_solver.increments = static_cast<int>(c.integer("static.increments"));
  if (!c.is_auto("static.load_time")) s.static_solver.load_time = c.real("static.load_time");

  // Dynamics.
  if (!c.is_auto("dynamics.dt")) s.dt = c.real("dynamics.dt");
  s.safety_factor = c.real("dynamics.safety_factor");
  s.allow_unstable_dt = c.boolean("dynamics.allow_unstable_dt");
  s.power_iterations = static_cast<int>(c.integer("dynamics.critical_dt_iterations"));
  if (s.solver == SolverKind::explicit_dynamics && c.has("dynamics.steps") == c.has("dynamics.duration"))
    problems.add(c.where("dynamics"), "dynamics", "give exactly one of dynamics.steps and dynamics.duration");
  if (c.has("dynamics.steps")) s.steps = c.integer("dynamics.steps");
  if (c.has("dynamics.duration")) s.duration = c.real("dynamics.duration");
  s.density_scale = c.real("dynamics.density_scale");
  s.correct_density_for_packing_fraction = c.boolean("dynamics.correct_density_for_packing_fraction");
  s.damping.kind = choose<DampingKind>(
      c, "dynamics.damping.kind",
      {{"local", DampingKind::local}, {"viscous", DampingKind::viscous}, {"none", DampingKind::none}});
  s.damping.coefficient = c.real("dynamics.damping.coefficient");
  if (s.damping.kind == DampingKind::local && s.damping.coefficient >= 1)
    problems.add(c.where("dynamics.damping.coefficient"), "dynamics.damping.coefficient",
                 fmt::format("local damping needs beta in [0, 1), found {}", s.damping.coefficient));

  // Temperature.
  s.temperature = temperature_sources().read(c, "temperature", problems);
  s.heat_conduction = c.string("temperature.source") == "conduction";

  // Boundary.
  if (!c.is_auto("boundary.layer_thickness")) s.layer_thickness = c.real("boundary.layer_thickness");
  for (std::size_t f = 0; f < 6; ++f)
    s.faces[f] = face_conditions().read(c, "boundary." + std::string(face_names[f]), problems);

  for (const std::string& name : c.names("probes")) {
    const std::string k = "probes." + name + ".";
    const auto x = c.reals(k + "position");
    const Vec3 position(x[0], x[1], x[2]);
    if (!(position.array() >= s.packing.common.box.lo.array()).all() ||
        !(position.array() <= s.packing.common.box.hi.array()).all())
      problems.add(c.where(k + "position"), k + "position", "the probe point is outside packing.box");
    s.probes.push_back({name, position, c.real(k + "radius")});
  }
  s.stress_volume = choose<StressVolume>(c, "output.stress_volume",
                                         {{"sample", StressVolume::sample}, {"layered", StressVolume::layered}});
  for (const OutputWriterEntry& writer : output_writers()) writer.read(c, s.output, problems);
  s.progress = c.boolean("output.progress");
  s.checkpoint.every_steps = c.integer("output.checkpoint_every");
  s.checkpoint.every_minutes = c.real("output.checkpoint_minutes");
  s.energy_balance = c.boolean("output.energy_balance");
  s.damage = read_damage(c, s.materials, problems);
  if (s.damage.any() && s.solver == SolverKind::static_equilibrium)
    problems.add(c.where("damage"), "damage",
                 "damage needs solver = \"explicit\": removals, failures and softening springs change the system "
                 "during the loading");
  check_periodic_cell(c, s, problems);
  problems.throw_if_any();
  return s;
}

CalibrationSettings translate_calibration(const Config& c) {
  Problems problems(c.file());
  CalibrationSettings s;
  s.packing = read_packing_settings(c, problems);
  if (any_periodic(s.packing.common.periodic))
    problems.add(c.where("packing.periodic"), "packing.periodic",
                 "the tensile tests of a calibration pull on the box's faces: calibrate on a walled packing "
                 "(packing.periodic = \"none\")");
  s.bonding = read_bonding(c, problems);
  s.correct_density_for_packing_fraction = c.boolean("dynamics.correct_density_for_packing_fraction");
  for (const std::string& name : c.names("materials")) {
    const std::string m = "materials." + name + ".";
    const bool has_e = c.has(m + "youngs_modulus"), has_nu = c.has(m + "poisson_ratio");
    if (has_e != has_nu) {
      problems.add(c.where(m + (has_e ? "youngs_modulus" : "poisson_ratio")),
                   m + (has_e ? "poisson_ratio" : "youngs_modulus"),
                   "a calibration target needs both youngs_modulus and poisson_ratio");
      continue;
    }
    const bool has_lambda = c.has(m + "conductivity");
    if (!has_e && !has_lambda) continue;
    CalibrationSettings::Target t;
    t.material = read_material(c, name, false, problems);
    if (has_e) {
      t.youngs_modulus = c.real(m + "youngs_modulus");
      t.poisson_ratio = c.real(m + "poisson_ratio");
    } else if (!c.has(m + "radius_ratio")) {
      problems.add(c.where(m + "conductivity"), m + "radius_ratio",
                   "a conductivity target without youngs_modulus and poisson_ratio needs the radius_ratio given "
                   "(it sets the bonds' sections)");
    }
    t.conductivity = t.material.conductivity;
    s.targets.push_back(t);
  }
  if (s.targets.empty() && problems.empty())
    problems.add(c.where("materials"), "materials",
                 "nothing to calibrate: give youngs_modulus and poisson_ratio, or conductivity, for at least one "
                 "material");
  s.options = read_calibration_options(c, problems);
  problems.throw_if_any();
  return s;
}

TensileSettings translate_tensile(const Config& c) {
  Problems problems(c.file());
  TensileSettings s;
  s.packing = read_packing_settings(c, problems);
  s.bonding = read_bonding(c, problems);
  s.correct_density_for_packing_fraction = c.boolean("dynamics.correct_density_for_packing_fraction");
  if (default_material_exists(c, problems)) s.material = read_material(c, c.string("phases.default"), true, problems);
  s.options = read_tensile_options(c);
  problems.throw_if_any();
  return s;
}

}  // namespace

PackingCase read_packing_case(const std::string& path, const std::vector<std::string>& overrides) {
  Config c = parse_case_file(path, run_case_schema(), overrides);
  Problems problems(c.file());
  PackingSettings s = read_packing_settings(c, problems);
  const BondingSettings bonding = read_bonding(c, problems);
  problems.throw_if_any();
  return {std::move(c), std::move(s), bonding};
}

TensileCase read_tensile_case(const std::string& path, const std::vector<std::string>& overrides) {
  Config c = parse_case_file(path, run_case_schema(), overrides);
  TensileSettings s = translate_tensile(c);
  return {std::move(c), std::move(s)};
}

CalibrationCase read_calibration_case(const std::string& path, const std::vector<std::string>& overrides) {
  Config c = parse_case_file(path, run_case_schema(), overrides);
  CalibrationSettings s = translate_calibration(c);
  return {std::move(c), std::move(s)};
}

const Schema& run_case_schema() {
  static const Schema schema = make_schema();
  return schema;
}

RunCase read_run_case(const std::string& path, const std::vector<std::string>& overrides) {
  Config c = parse_case_file(path, run_case_schema(), overrides);
  RunSettings s = translate(c);
  return {std::move(c), std::move(s)};
}

RunCase read_run_case_string(std::string_view text, std::string_view display_name,
                             const std::vector<std::string>& overrides) {
  Config c = parse_case_string(text, display_name, run_case_schema(), overrides);
  RunSettings s = translate(c);
  return {std::move(c), std::move(s)};
}

}  // namespace cobeam::io

#include "cobeam/packing/bonding.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <tuple>

#include "cobeam/core/error.hpp"
#include "cobeam/packing/locality_order.hpp"
#include "cobeam/packing/packing_stats.hpp"
#include "cobeam/packing/pair_search.hpp"
#include "cobeam/packing/segment_phases.hpp"
#include "cobeam/physics/beam_bond.hpp"

namespace cobeam {
namespace {

// Parameters of a bond between two materials (docs/theory/composite.md defaults): CTE by the
// length-weighted series rule, E_mu by the harmonic mean (series springs), r_mu and nu_mu by the
// arithmetic mean. For one material these reduce to that material's values.
// cte_end_i: the part of cte that end i's half carries when the ends' temperatures differ
// (Bonds::cte_end_i): each half expands with its own material over its share of the length,
// R_i / (R_i + R_j) for the series rule and the matrix rule, one half each for the arithmetic
// mean (the rule of two equal halves).
struct BondMaterial {
  double youngs_modulus, shear_modulus, radius_ratio, cte, cte_end_i;
};
// The geometric rules: each phase's share w of the segment (segment_phases) weights its CTE
// (free lengths add: alpha = sum w alpha), its compliance (springs in series: 1/E = sum w / E),
// nu_mu and r_mu (length-weighted means).
void mix_geometric(const std::vector<Material>& materials, const MixingRules& rules, const SegmentPhases& seg,
                   BondMaterial& m) {
  if (rules.stiffness == StiffnessMixing::geometric) {
    double compliance = 0, nu = 0, ratio = 0;
    for (std::size_t ph = 0; ph < materials.size(); ++ph) {
      if (seg.whole[ph] == 0) continue;
      compliance += seg.whole[ph] / materials[ph].youngs_modulus_micro;
      nu += seg.whole[ph] * materials[ph].poisson_ratio_micro;
      ratio += seg.whole[ph] * materials[ph].radius_ratio;
    }
    m.youngs_modulus = 1.0 / compliance;
    m.shear_modulus = m.youngs_modulus / (2.0 * (1.0 + nu));
    m.radius_ratio = ratio;
  }
  if (rules.cte == CteMixing::geometric) {
    m.cte = m.cte_end_i = 0;
    for (std::size_t ph = 0; ph < materials.size(); ++ph) {
      m.cte += seg.whole[ph] * materials[ph].cte;
      m.cte_end_i += seg.end_i[ph] * materials[ph].cte;
    }
  }
}

// `seg`: the segment's shares, when a rule is geometric (else null).
BondMaterial mix(const std::vector<Material>& materials, const MixingRules& rules, std::uint8_t phase_a,
                 std::uint8_t phase_b, double ra, double rb, const SegmentPhases* seg) {
  const Material& a = materials[phase_a];
  const Material& b = materials[phase_b];
  // A segment all in one material takes its values, whatever the rule.
  const bool one_material = phase_a == phase_b && (!seg || seg->whole[phase_a] == 1.0);
  if (one_material)
    return {a.youngs_modulus_micro, a.shear_modulus_micro(), a.radius_ratio, a.cte, ra * a.cte / (ra + rb)};
  const Material& matrix = materials[0];
  BondMaterial m{};
  switch (rules.stiffness) {
    case StiffnessMixing::matrix:
      m.youngs_modulus = matrix.youngs_modulus_micro;
      m.shear_modulus = matrix.shear_modulus_micro();
      m.radius_ratio = matrix.radius_ratio;
      break;
    case StiffnessMixing::harmonic:
    case StiffnessMixing::arithmetic: {
      const double ea = a.youngs_modulus_micro, eb = b.youngs_modulus_micro;
      m.youngs_modulus = rules.stiffness == StiffnessMixing::harmonic ? 2.0 * ea * eb / (ea + eb) : 0.5 * (ea + eb);
      m.shear_modulus = m.youngs_modulus / (2.0 * (1.0 + 0.5 * (a.poisson_ratio_micro + b.poisson_ratio_micro)));
      m.radius_ratio = 0.5 * (a.radius_ratio + b.radius_ratio);
      break;
    }
    case StiffnessMixing::rigidity: {
      // Half-beams of lengths in the ratio R_a : R_b, each with its material's E_mu and section
      // radius r_mu R (R the bond's mean radius): E A ~ E r^2 and E I ~ E r^4 (the same factors
      // of pi and R for both phases) add as springs in series; the one beam with both has
      // r^2 = (E r^4) / (E r^2) and E = (E r^2) / r^2.
      const double wa = ra / (ra + rb), wb = rb / (ra + rb);
      const double axial_a = a.youngs_modulus_micro * a.radius_ratio * a.radius_ratio;
      const double axial_b = b.youngs_modulus_micro * b.radius_ratio * b.radius_ratio;
      const double bending_a = axial_a * a.radius_ratio * a.radius_ratio;
      const double bending_b = axial_b * b.radius_ratio * b.radius_ratio;
      const double axial = 1.0 / (wa / axial_a + wb / axial_b), bending = 1.0 / (wa / bending_a + wb / bending_b);
      m.radius_ratio = std::sqrt(bending / axial);
      m.youngs_modulus = axial / (m.radius_ratio * m.radius_ratio);
      m.shear_modulus = m.youngs_modulus / (2.0 * (1.0 + 0.5 * (a.poisson_ratio_micro + b.poisson_ratio_micro)));
      break;
    }
    case StiffnessMixing::geometric:  // from the segment's shares: mix_geometric below
      break;
  }
  switch (rules.cte) {
    case CteMixing::series:
      m.cte = (ra * a.cte + rb * b.cte) / (ra + rb);
      m.cte_end_i = ra * a.cte / (ra + rb);
      break;
    case CteMixing::arithmetic:
      m.cte = 0.5 * (a.cte + b.cte);
      m.cte_end_i = 0.5 * a.cte;
      break;
    case CteMixing::matrix:
      m.cte = matrix.cte;
      m.cte_end_i = ra * matrix.cte / (ra + rb);
      break;
    case CteMixing::geometric:  // mix_geometric below
      break;
  }
  if (seg) mix_geometric(materials, rules, *seg, m);
  return m;
}

// A bonded pair: j, or j's image `image` cell lengths away on the periodic axes.
struct BondedPair {
  std::uint32_t i, j;
  ImageOffset image;
};

// Bonded pairs (i < j), in (i, j) order: centre distance to j or to its nearest image <= R_i + R_j
// + tolerance.
std::vector<BondedPair> bonded_pairs(const Packing& packing, double gap_tolerance) {
  std::vector<BondedPair> pairs, partners;
  std::size_t current = 0;
  auto flush = [&]() {
    std::sort(partners.begin(), partners.end(), [](const BondedPair& x, const BondedPair& y) {
      return std::tie(x.j, x.image) < std::tie(y.j, y.image);
    });
    pairs.insert(pairs.end(), partners.begin(), partners.end());
    partners.clear();
  };
  for_each_close_pair(packing, gap_tolerance, [&](std::size_t i, std::size_t j, double, const Vec3&, ImageOffset image) {
    if (i != current) flush(), current = i;
    partners.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), image});
  });
  flush();
  return pairs;
}

bool geometric(const MixingRules& rules) {
  return rules.stiffness == StiffnessMixing::geometric || rules.cte == CteMixing::geometric;
}

}  // namespace

ModelBuildOptions model_build_options(const Packing& packing, const BondingSettings& bonding,
                                      bool correct_density_for_packing_fraction, double density_scale) {
  ModelBuildOptions o;
  const double diameter = 2.0 * packing.mean_radius();
  o.gap_tolerance = bonding.coordination
                        ? gap_tolerance_for_coordination(packing, *bonding.coordination, 0.5 * diameter)
                        : bonding.gap_tolerance * diameter;
  o.correct_density_for_packing_fraction = correct_density_for_packing_fraction;
  o.density_scale = density_scale;
  o.locality_order = bonding.locality_order;
  return o;
}

Model build_model(const Packing& packing, const std::vector<Material>& materials,
                  const std::vector<std::uint8_t>& phase, const ModelBuildOptions& options) {
  const std::size_t n_in = packing.size();
  COBEAM_VERIFY(phase.size() == n_in, "phase array size " << phase.size() << " != " << n_in);
  COBEAM_VERIFY(options.gap_tolerance >= 0, "gap tolerance " << options.gap_tolerance);
  for (std::uint8_t ph : phase) COBEAM_VERIFY(ph < materials.size(), "phase " << int(ph));

  const std::vector<BondedPair> pairs = bonded_pairs(packing, options.gap_tolerance);
  std::vector<std::uint32_t> degree(n_in, 0);
  for (const BondedPair& pair : pairs) ++degree[pair.i], ++degree[pair.j];

  // Unbonded particles are not part of the solid: they would float in place and bias face means.
  std::vector<std::uint32_t> new_id(n_in, 0);
  std::vector<std::size_t> kept;
  for (std::size_t k = 0; k < n_in; ++k)
    if (degree[k] > 0 || !options.drop_unbonded) kept.push_back(k);
  if (options.locality_order) kept = morton_order(packing.centre, kept, packing.box);
  for (std::size_t k = 0; k < kept.size(); ++k) new_id[kept[k]] = static_cast<std::uint32_t>(k);
  // Bonds in (i, j) order of the new ids, i < j, so the kernel also walks memory in order (a
  // pair turned round sees the other's image from the other side).
  std::vector<BondedPair> bonded;
  bonded.reserve(pairs.size());
  for (const BondedPair& pair : pairs) {
    const bool turned = new_id[pair.i] > new_id[pair.j];
    BondedPair b{std::min(new_id[pair.i], new_id[pair.j]), std::max(new_id[pair.i], new_id[pair.j]), pair.image};
    if (turned)
      for (auto& n : b.image) n = static_cast<std::int8_t>(-n);
    bonded.push_back(b);
  }
  if (options.locality_order)
    std::sort(bonded.begin(), bonded.end(), [](const BondedPair& a, const BondedPair& b) {
      return std::tie(a.i, a.j, a.image) < std::tie(b.i, b.j, b.image);
    });

  Model m;
  m.box = packing.box;
  m.cell.periodic = packing.periodic;
  m.materials = materials;
  m.packing_fraction = packing.packing_fraction();
  m.dropped_unbonded = n_in - kept.size();
  Particles& p = m.particles;
  p.resize(kept.size());
  const double pi = 3.14159265358979323846;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const std::size_t src = kept[k];
    const Material& mat = materials[phase[src]];
    const double density =
        (options.correct_density_for_packing_fraction ? mat.density / m.packing_fraction : mat.density) *
        options.density_scale;
    const double r = packing.radius[src];
    p.position[k] = p.initial_position[k] = packing.centre[src];  // inside the box on a periodic axis
    p.radius[k] = r;
    p.mass[k] = density * 4.0 / 3.0 * pi * r * r * r;
    p.inertia[k] = 0.4 * p.mass[k] * r * r;
    p.phase[k] = phase[src];
  }

  Bonds& b = m.bonds;
  b.reserve(bonded.size());  // push_back's doubling would leave up to twice the memory a 2 M model needs
  const Vec3 cell = packing.box.size();
  for (const auto& [i, j, image] : bonded) {
    const Vec3 shift = Vec3(image[0], image[1], image[2]).cwiseProduct(cell);
    const Vec3 d = p.position[j] + shift - p.position[i];
    const double length = d.norm();
    COBEAM_VERIFY(length > 0, "particles " << kept[i] << " and " << kept[j] << " of the packing coincide");
    const Vec3 n0 = d / length;
    std::optional<SegmentPhases> seg;
    if (geometric(options.mixing))
      seg = segment_phases(options.inclusions, materials.size(), p.position[i], p.position[i] + d,
                           p.radius[i] / (p.radius[i] + p.radius[j]));
    const BondMaterial bm = mix(materials, options.mixing, p.phase[i], p.phase[j], p.radius[i], p.radius[j],
                                seg ? &*seg : nullptr);
    const double a = bm.radius_ratio * 0.5 * (p.radius[i] + p.radius[j]);
    const BeamStiffness k = beam_stiffness(bm.youngs_modulus, bm.shear_modulus, a, length);
    b.i.push_back(i);
    b.j.push_back(j);
    b.rest_length.push_back(length);
    b.cte.push_back(bm.cte);
    b.cte_end_i.push_back(bm.cte_end_i);
    b.axial_stiffness.push_back(k.axial);
    b.bending_stiffness.push_back(k.bending);
    b.torsion_stiffness.push_back(k.torsion);
    b.section_radius.push_back(a);
    COBEAM_VERIFY(p.orientation[i].coeffs() == Quat::Identity().coeffs() &&
                      p.orientation[j].coeffs() == Quat::Identity().coeffs(),
                  "bonds are made with every orientation at the identity (Bonds::axis)");
    b.axis.push_back(n0);
    b.broken.push_back(0);
    b.law.push_back(beam_law);
    if (m.cell.any()) b.image.push_back(image);
  }
  update_bond_shifts(b, cell);
  const std::size_t nb = b.size();
  b.force_on_i.assign(nb, Vec3::Zero());
  b.moment_on_i.assign(nb, Vec3::Zero());
  b.moment_on_j.assign(nb, Vec3::Zero());
  m.incidence = Incidence::build(b, p.size());
  return m;
}

BondingStats bonding_stats(const Model& model) {
  BondingStats s;
  const std::size_t n = model.particles.size();
  for (std::size_t k = 0; k < model.bonds.size(); ++k) s.bonds += model.bonds.broken[k] ? 0 : 1;
  s.coordination = n ? 2.0 * static_cast<double>(s.bonds) / static_cast<double>(n) : 0.0;
  for (std::size_t p = 0; p < n; ++p)
    if (model.incidence.degree(p) == 0) ++s.isolated_particles;
  return s;
}

}  // namespace cobeam

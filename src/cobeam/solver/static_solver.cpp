#include "cobeam/solver/static_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "cobeam/core/error.hpp"
#include "cobeam/core/log.hpp"
#include "cobeam/physics/bond_law.hpp"
#include "cobeam/solver/lattice_tangent.hpp"
#include "cobeam/solver/rigid_modes.hpp"

namespace cobeam {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void evaluate_loads(Model& m) {
  compute_bond_loads(m.particles, m.bonds, {});
  gather_bond_loads(m.bonds, m.incidence, m.particles);
}

struct Measure {
  double force = 0, moment = 0;  // max |F|, max |M| (or |M| / l) over free unknowns
  Measure& operator+=(const Measure& o) {
    force = std::max(force, o.force);
    moment = std::max(moment, o.moment);
    return *this;
  }
  double max() const { return std::max(force, moment); }
};

Measure largest_free_loads(const Particles& p, const FreeMask& free) {
  return chunked_sum(static_cast<std::ptrdiff_t>(p.size()), Measure{}, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Measure acc;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      Vec3 f = p.force[kk], m = p.torque[kk];
      for (int a = 0; a < 3; ++a) {
        if (!is_free(free, kk, a)) f[a] = 0;
        if (!is_free(free, kk, 3 + a)) m[a] = 0;
      }
      acc.force = std::max(acc.force, f.norm());
      acc.moment = std::max(acc.moment, m.norm());
    }
    return acc;
  });
}

/// (F, M / l) per particle, zero where not free.
void load_vector(const Particles& p, const FreeMask& free, double scale, Vector& f) {
  f.resize(static_cast<Eigen::Index>(6 * p.size()));
  for_each_chunk(static_cast<std::ptrdiff_t>(p.size()), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      f.segment<3>(6 * k) = p.force[static_cast<std::size_t>(k)];
      f.segment<3>(6 * k + 3) = p.torque[static_cast<std::size_t>(k)] / scale;
    }
  });
  zero_fixed(free, f);
}

/// x += u, q <- exp(theta) q, for an increment (u, l theta) that is zero where not free.
void move_particles(Particles& p, double scale, const Vector& delta) {
  for_each_chunk(static_cast<std::ptrdiff_t>(p.size()), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      p.position[kk] += delta.segment<3>(6 * k);
      const Vec3 theta = delta.segment<3>(6 * k + 3) / scale;
      if (theta.squaredNorm() > 0) p.orientation[kk] = turned(p.orientation[kk], theta);
    }
  });
}

class Preconditioner {
 public:
  Preconditioner(const LatticeTangent& a, const Particles& p, const FreeMask& free, const RigidModes& modes,
                 const StaticOptions& o)
      : free_(free), modes_(modes) {
    if (o.preconditioner == StaticPreconditioner::block_jacobi) {
      jacobi_ = inverse_diagonal_blocks(a);
      return;
    }
    std::vector<Mat6> near_null(p.size());
    for (std::size_t k = 0; k < p.size(); ++k) {
      Mat6 t = modes.particle_block(p.position[k]);
      for (int d = 0; d < 6; ++d)
        if (!is_free(free, k, d)) t.row(d).setZero();
      near_null[k] = t;
    }
    multigrid_ = std::make_unique<SmoothedAggregation>(a, p.position, modes.centre(), std::move(near_null),
                                                       modes.modes(), o.multigrid);
  }
  void apply(const Vector& r, Vector& z) const {
    if (multigrid_) {
      multigrid_->apply(r, z);
    } else {
      multiply_blocks(jacobi_, r, z);
    }
    zero_fixed(free_, z);
    modes_.project(z);
  }
  std::size_t bytes() const { return multigrid_ ? multigrid_->stats().bytes : jacobi_.size() * sizeof(Mat6); }
  MultigridStats stats() const { return multigrid_ ? multigrid_->stats() : MultigridStats{}; }

 private:
  const FreeMask& free_;
  const RigidModes& modes_;
  std::vector<Mat6> jacobi_;
  std::unique_ptr<SmoothedAggregation> multigrid_;
};

struct LinearSolve {
  int iterations = 0;
  double relative_residual = 0;  // 2-norm
};

/// The largest particle load of a (F, M / l) vector: what the residual measure takes the max of.
double largest_load(const Vector& r) {
  return chunked_sum(r.size() / 6, Measure{},
                     [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
                       Measure acc;
                       for (std::ptrdiff_t k = lo; k < hi; ++k) {
                         acc.force = std::max(acc.force, r.segment<3>(6 * k).norm());
                         acc.moment = std::max(acc.moment, r.segment<3>(6 * k + 3).norm());
                       }
                       return acc;
                     })
      .max();
}

/// Preconditioned conjugate gradients for A x = b from x = 0, with b and every search direction
/// kept orthogonal to the free rigid motions (A's null space). Stops when the largest particle
/// load of the residual is below `goal`.
LinearSolve conjugate_gradients(const LatticeTangent& a, const Preconditioner& m, const RigidModes& modes,
                                const Vector& b, Vector& x, double goal, int max_iterations) {
  LinearSolve out;
  x.setZero(b.size());
  Vector r = b, z, q;
  modes.project(r);
  const double b_norm = std::sqrt(dot(r, r));
  if (b_norm == 0) return out;
  m.apply(r, z);
  Vector p = z;
  double rz = dot(r, z);
  for (int it = 1; it <= max_iterations; ++it) {
    a.multiply(p, q);
    const double curvature = dot(p, q);
    if (!(curvature > 0)) {  // only round-off can do this to a positive (semi-)definite operator
      log::warn("static solve: conjugate gradients lost positive curvature after {} iterations", it - 1);
      break;
    }
    const double alpha = rz / curvature;
    axpy(alpha, p, x);
    axpy(-alpha, q, r);
    out.iterations = it;
    out.relative_residual = std::sqrt(dot(r, r)) / b_norm;
    if (largest_load(r) < goal) break;
    m.apply(r, z);
    const double rz_next = dot(r, z);
    xpby(z, rz_next / rz, p);
    rz = rz_next;
  }
  return out;
}

// What every Newton step of solve_static reuses: the start state's stiffness restricted to the
// free unknowns, its preconditioner and rigid modes, the mask and the length scale.
struct NewtonSystem {
  const LatticeTangent& matrix;
  const Preconditioner& preconditioner;
  const RigidModes& modes;
  const FreeMask& free;
  double scale;
};

// Unknowns: the free components of every particle with an intact bond (one without is left
// where it is).
FreeMask free_unknowns(const Model& model, const Constraints& constraints) {
  const std::size_t n = model.particles.size();
  std::vector<std::uint8_t> bonded(n, 0);
  for (std::size_t k = 0; k < model.bonds.size(); ++k) {
    if (model.bonds.broken[k]) continue;
    bonded[model.bonds.i[k]] = bonded[model.bonds.j[k]] = 1;
  }
  FreeMask free(n, 0);
  for (std::size_t k = 0; k < n; ++k)
    if (bonded[k])
      free[k] = static_cast<std::uint8_t>((~constraints.translation_mask(k) & 7u) |
                                          ((~constraints.rotation_mask(k) & 7u) << 3));
  return free;
}

// The Newton steps from the current state, whose residual measure is `current` and right-hand
// side `rhs`; `measure` re-evaluates it after each step (and updates force_scale).
template <class MeasureFn>
void newton_iterations(Model& model, const NewtonSystem& sys, const StaticOptions& o, Vector& rhs, double current,
                       const double& force_scale, MeasureFn&& measure, StaticResult& result) {
  // Modified Newton: the stiffness of the start state serves every step. It lacks the geometric
  // stiffness of the bond forces, whose relative size is the strain, so each step multiplies the
  // residual by 10-30 x the strain (measured): two or three steps reach 1e-6.
  Vector delta;
  double useful = o.first_linear_reduction;  // the reduction beyond which a linear solve is wasted
  int stalled = 0;
  for (int it = 1; it <= o.max_newton_iterations; ++it) {
    const double reduction = std::clamp(std::max(0.1 * o.residual_tolerance / current, useful), 1e-12, 0.1);
    const double previous = current;
    const LinearSolve ls = conjugate_gradients(sys.matrix, sys.preconditioner, sys.modes, rhs, delta,
                                               reduction * current * force_scale, o.max_linear_iterations);
    sys.modes.remove_mean_motion(delta);
    move_particles(model.particles, sys.scale, delta);
    evaluate_loads(model);
    current = measure();
    result.newton_iterations = it;
    result.linear_iterations += ls.iterations;
    result.linear_history.push_back(ls.iterations);
    result.linear_residual = ls.relative_residual;
    log::debug("static solve: Newton step {}: {} CG iterations to {:.2e}, residual {:.3e}", it, ls.iterations,
               ls.relative_residual, current);
    if (current < o.residual_tolerance) {
      result.converged = true;
      break;
    }
    // Round-off floor: positions are absolute coordinates, so bond elongations carry an error of
    // ~1e-16 of the sample size, which caps how far the residual can fall (~1e-8 of the mean bond
    // force in a heated, nearly stress-free sample). Two steps in a row without halving it: stop.
    stalled = current > 0.5 * previous ? stalled + 1 : 0;
    if (stalled == 2) {
      log::warn("static solve: the residual stalls at {:.3g} (round-off), above the tolerance {:.3g}", current,
                o.residual_tolerance);
      break;
    }
    useful = 0.1 * current / previous;
    load_vector(model.particles, sys.free, sys.scale, rhs);
  }
}

}  // namespace

double mean_bond_force(const Bonds& b) {
  struct Sum {
    double force = 0, count = 0;
    Sum& operator+=(const Sum& o) {
      force += o.force;
      count += o.count;
      return *this;
    }
  };
  const Sum s = chunked_sum(static_cast<std::ptrdiff_t>(b.size()), Sum{}, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Sum acc;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      if (b.broken[static_cast<std::size_t>(k)]) continue;
      acc.force += b.force_on_i[static_cast<std::size_t>(k)].norm();
      acc.count += 1;
    }
    return acc;
  });
  return s.count > 0 ? s.force / s.count : 0.0;
}

StaticResult solve_static(Model& model, const Constraints& constraints, double time, const StaticOptions& o) {
  const auto t_setup = std::chrono::steady_clock::now();
  Particles& p = model.particles;
  const std::size_t n = p.size();
  StaticResult result;
  const double scale = p.mean_radius();
  COBEAM_VERIFY(scale > 0, "particles without radius");
  // The case reader refuses a static run with damage, the only source of such bonds.
  COBEAM_VERIFY(law_without_static_tangent(model).empty(),
                "bonds of the law '" << law_without_static_tangent(model) << "' have no static tangent");

  const FreeMask free = free_unknowns(model, constraints);

  // Loads at the entry state, then the prescribed positions. The first linear solve is about the
  // entry state with the prescribed increment as Dirichlet data, so it gives the linear answer
  // (the enforced state's residual would carry the non-linearity of the boundary bonds' large
  // local strain into the first step).
  evaluate_loads(model);
  Vector rhs;
  load_vector(p, free, scale, rhs);
  const std::vector<Vec3> entry_position = p.position;
  constraints.enforce_positions(p, time);
  Vector lift = Vector::Zero(static_cast<Eigen::Index>(6 * n));
  bool lifted = false;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec3 d = p.position[k] - entry_position[k];
    if (d.squaredNorm() == 0) continue;
    lift.segment<3>(6 * static_cast<Eigen::Index>(k)) = d;
    lifted = true;
  }
  if (lifted) evaluate_loads(model);
  const double start_force = mean_bond_force(model.bonds);
  double force_scale = 0;
  auto measure = [&]() {
    force_scale = std::max({mean_bond_force(model.bonds), 0.01 * start_force, o.minimum_force_scale});
    const Measure m = largest_free_loads(p, free);
    result.residual = force_scale > 0 ? m.force / force_scale : 0.0;
    result.moment_residual = force_scale > 0 ? m.moment / (force_scale * scale) : 0.0;
    const double worst = std::max(result.residual, result.moment_residual);
    result.residual_history.push_back(worst);
    return worst;
  };
  double current = measure();
  auto finish = [&]() {
    std::fill(p.velocity.begin(), p.velocity.end(), Vec3::Zero());
    std::fill(p.angular_velocity.begin(), p.angular_velocity.end(), Vec3::Zero());
  };
  if (current < o.residual_tolerance) {
    result.converged = true;
    result.setup_seconds = seconds_since(t_setup);
    finish();
    return result;
  }

  // The stiffness of the entry state, the linearisation point of the lift (formed at the
  // enforced state instead, the boundary bonds' tangents would be off by u / L, ~1e-2 in a large
  // tensile sample, and each Newton step would gain that little).
  std::vector<Vec3> enforced_position;
  if (lifted) {
    enforced_position = p.position;
    p.position = entry_position;
  }
  const LatticeTangent a(model, free, scale);
  if (lifted) {
    Vector lifted_load;
    a.multiply_unrestricted(lift, lifted_load);
    rhs -= lifted_load;
    zero_fixed(free, rhs);
  }
  lift.resize(0);
  // The rigid motions and the multigrid's near-null space at the same state, so that they are
  // exactly the null space of this stiffness.
  const RigidModes modes(model, free, scale);
  result.rigid_modes = modes.count();
  result.bodies = modes.bodies();
  if (modes.bodies() > 1)
    log::warn(
        "static solve: the bonds form {} separate bodies (the largest has {} of {} particles); "
        "each keeps its own free rigid motions",
        modes.bodies(), modes.largest_body(), n);
  const Preconditioner preconditioner(a, p, free, modes, o);
  if (lifted) p.position = std::move(enforced_position);
  result.matrix_bytes = a.bytes();
  result.preconditioner_bytes = preconditioner.bytes();
  result.multigrid = preconditioner.stats();
  result.setup_seconds = seconds_since(t_setup);

  const auto t_solve = std::chrono::steady_clock::now();
  NewtonSystem system{a, preconditioner, modes, free, scale};
  newton_iterations(model, system, o, rhs, current, force_scale, measure, result);
  result.solve_seconds = seconds_since(t_solve);
  finish();
  return result;
}

}  // namespace cobeam

#include "cobeam/solver/rigid_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <numeric>

#include "cobeam/solver/beam_tangent.hpp"

namespace cobeam {
namespace {

Mat6 mask_rows(Mat6 t, std::uint8_t free) {
  for (int d = 0; d < 6; ++d)
    if (!((free >> d) & 1u)) t.row(d).setZero();
  return t;
}

std::uint32_t root(std::vector<std::uint32_t>& parent, std::uint32_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

template <class T, class Term>
T sum_over(const std::vector<std::uint32_t>& particles, T zero, Term&& term) {
  return chunked_sum(static_cast<std::ptrdiff_t>(particles.size()), zero, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    T acc = zero;
    for (std::ptrdiff_t e = lo; e < hi; ++e) term(particles[static_cast<std::size_t>(e)], acc);
    return acc;
  });
}

struct Grams {
  Mat6 free = Mat6::Zero(), fixed = Mat6::Zero(), mean = Mat6::Zero();
  Grams& operator+=(const Grams& o) {
    free += o.free;
    fixed += o.fixed;
    mean += o.mean;
    return *this;
  }
};

struct Mean {
  Vec6 sum = Vec6::Zero();
  Mean& operator+=(const Mean& o) {
    sum += o.sum;
    return *this;
  }
};

}  // namespace

RigidModes::RigidModes(const Model& model, const FreeMask& free, double rotation_scale)
    : position_(model.particles.position),
      free_(free),
      scale_(rotation_scale),
      periodic_(model.cell.periodic),
      cell_(cell_length(model.box, model.cell)),
      lattice_modes_(6, 0) {
  const std::size_t n = position_.size();
  const Bonds& b = model.bonds;
  // Bodies: components of the intact bonds (serial union-find), numbered by their first particle.
  constexpr std::uint32_t none = ~0u;
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  std::vector<std::uint8_t> bonded(n, 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.broken[k]) continue;
    bonded[b.i[k]] = bonded[b.j[k]] = 1;
    const std::uint32_t ri = root(parent, b.i[k]), rj = root(parent, b.j[k]);
    if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
  }
  std::vector<std::uint32_t> body_of(n, none);
  std::vector<std::vector<std::uint32_t>> members;
  std::vector<std::uint32_t> all;
  for (std::size_t k = 0; k < n; ++k) {
    if (!bonded[k]) continue;
    const std::uint32_t r = root(parent, static_cast<std::uint32_t>(k));
    if (body_of[r] == none) {
      body_of[r] = static_cast<std::uint32_t>(members.size());
      members.emplace_back();
    }
    members[body_of[r]].push_back(static_cast<std::uint32_t>(k));
    all.push_back(static_cast<std::uint32_t>(k));
  }
  bodies_ = members.size();
  if (all.empty()) return;
  auto centroid = [&](const std::vector<std::uint32_t>& particles) {
    struct Sum {
      Vec3 x = Vec3::Zero();
      Sum& operator+=(const Sum& o) {
        x += o.x;
        return *this;
      }
    };
    const Sum s = sum_over(particles, Sum{}, [&](std::uint32_t k, Sum& acc) { acc.x += position_[k]; });
    return Vec3(s.x / static_cast<double>(particles.size()));
  };
  centre_ = centroid(all);
  lattice_modes_ = free_modes(all, centre_).z;
  for (auto& particles : members) {
    largest_ = std::max(largest_, particles.size());
    Body body;
    body.centre = members.size() == 1 ? centre_ : centroid(particles);
    const Modes m = free_modes(particles, body.centre);
    if (m.z.cols() == 0) continue;
    count_ += static_cast<int>(m.z.cols());
    body.projector = m.projector;
    body.gauge = m.gauge;
    body.particles = std::move(particles);
    singular_.push_back(std::move(body));
  }
}

Mat6 RigidModes::particle_block(const Vec3& position, const Vec3& centre) const {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>().setIdentity();
  t.topRightCorner<3, 3>() = -cross_matrix(position - centre);  // u = omega x (x - c)
  t.bottomRightCorner<3, 3>() = scale_ * Mat3::Identity();
  return t;
}

// A mode is free when (almost) none of its motion falls on blocked unknowns: the generalised
// eigenvalue is the blocked fraction of its squared norm. Blocking one face layer of a body of N
// particles gives a fraction of order N^(-1/3), far above the threshold.
RigidModes::Modes RigidModes::free_modes(const std::vector<std::uint32_t>& particles, const Vec3& centre) const {
  Grams g = sum_over(particles, Grams{}, [&](std::uint32_t k, Grams& acc) {
    const Mat6 t = particle_block(position_[k], centre);
    const Mat6 tf = mask_rows(t, free_[k]), tb = t - tf;
    acc.free.noalias() += tf.transpose() * tf;
    acc.fixed.noalias() += tb.transpose() * tb;
    acc.mean += tf;
  });
  // A periodic axis a blocks the rotations that turn it: the crossing bonds' shifts (along a) do
  // not turn with the particles. Counted as a blocked fraction of order one.
  for (int a = 0; a < 3; ++a) {
    if (!periodic_[static_cast<std::size_t>(a)]) continue;
    const Mat3 turn = cross_matrix(Vec3::Unit(a));
    g.fixed.bottomRightCorner<3, 3>() +=
        static_cast<double>(particles.size()) * cell_[a] * cell_[a] * (turn.transpose() * turn);
  }
  Modes m;
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> eig(g.fixed, g.free + g.fixed);
  int count = 0;
  while (count < 6 && eig.eigenvalues()[count] < 1e-9) ++count;
  m.z = eig.eigenvectors().leftCols(count);
  if (count == 0) return m;
  Mat6 mean = g.mean / static_cast<double>(particles.size());
  mean.bottomRows<3>() /= scale_;  // the mean of theta, not of l theta
  const Eigen::MatrixXd gram = m.z.transpose() * g.free * m.z;
  const Eigen::MatrixXd gamma = m.z.transpose() * mean * m.z;
  m.projector = m.z * gram.llt().solve(m.z.transpose());
  m.gauge = m.z * gamma.fullPivLu().solve(m.z.transpose());
  return m;
}

void RigidModes::subtract(const Body& body, const Vec6& coefficients, Vector& v) const {
  const auto n = static_cast<std::ptrdiff_t>(body.particles.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t e = 0; e < n; ++e) {
    const std::uint32_t k = body.particles[static_cast<std::size_t>(e)];
    v.segment<6>(6 * static_cast<Eigen::Index>(k)) -=
        mask_rows(particle_block(position_[k], body.centre), free_[k]) * coefficients;
  }
}

void RigidModes::project(Vector& v) const {
  for (const Body& body : singular_) {
    const Mean s = sum_over(body.particles, Mean{}, [&](std::uint32_t k, Mean& acc) {
      acc.sum.noalias() += mask_rows(particle_block(position_[k], body.centre), free_[k]).transpose() *
                           v.segment<6>(6 * static_cast<Eigen::Index>(k));
    });
    subtract(body, body.projector * s.sum, v);
  }
}

void RigidModes::remove_mean_motion(Vector& v) const {
  for (const Body& body : singular_) {
    const Mean s = sum_over(body.particles, Mean{}, [&](std::uint32_t k, Mean& acc) {
      acc.sum += v.segment<6>(6 * static_cast<Eigen::Index>(k));
    });
    Vec6 mean = s.sum / static_cast<double>(body.particles.size());
    mean.tail<3>() /= scale_;
    subtract(body, body.gauge * mean, v);
  }
}

}  // namespace cobeam

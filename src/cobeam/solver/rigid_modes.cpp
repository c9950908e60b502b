#include "cobeam/solver/rigid_modes.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "cobeam/solver/beam_tangent.hpp"

namespace cobeam {
namespace {

Mat6 mask_rows(Mat6 t, std::uint8_t free) {
  for (int d = 0; d < 6; ++d)
    if (!((free >> d) & 1u)) t.row(d).setZero();
  return t;
}

}  // namespace

RigidModes::RigidModes(const Particles& p, const FreeMask& free, const std::vector<std::uint8_t>& bonded,
                       double rotation_scale)
    : position_(p.position), free_(free), bonded_(bonded), scale_(rotation_scale), modes_(6, 0) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  struct Sums {
    Mat6 free_gram = Mat6::Zero(), fixed_gram = Mat6::Zero(), mean_map = Mat6::Zero();
    Vec3 position = Vec3::Zero();
    double count = 0;
    Sums& operator+=(const Sums& o) {
      free_gram += o.free_gram;
      fixed_gram += o.fixed_gram;
      mean_map += o.mean_map;
      position += o.position;
      count += o.count;
      return *this;
    }
  };
  const Sums where = chunked_sum(n, Sums{}, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Sums s;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      if (!bonded[static_cast<std::size_t>(k)]) continue;
      s.position += p.position[static_cast<std::size_t>(k)];
      s.count += 1;
    }
    return s;
  });
  if (where.count == 0) return;
  centre_ = where.position / where.count;
  const Sums sums = chunked_sum(n, Sums{}, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Sums s;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (!bonded[kk]) continue;
      const Mat6 t = particle_block(p.position[kk]);
      const Mat6 tf = mask_rows(t, free[kk]);
      s.free_gram.noalias() += tf.transpose() * tf;
      const Mat6 tb = t - tf;
      s.fixed_gram.noalias() += tb.transpose() * tb;
      s.mean_map += tf;
    }
    return s;
  });
  // A mode is free when (almost) none of its motion falls on blocked unknowns: the generalised
  // eigenvalue is the blocked fraction of its squared norm. Blocking one face layer of a sample of
  // N particles gives a fraction of order N^(-1/3), far above the threshold.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> eig(sums.fixed_gram, sums.free_gram + sums.fixed_gram);
  int m = 0;
  while (m < 6 && eig.eigenvalues()[m] < 1e-9) ++m;
  if (m == 0) return;
  modes_ = eig.eigenvectors().leftCols(m);
  Mat6 mean_map = sums.mean_map / where.count;
  mean_map.bottomRows<3>() /= scale_;  // mean of theta, not of l theta
  const Eigen::MatrixXd g = modes_.transpose() * sums.free_gram * modes_;
  const Eigen::MatrixXd gamma = modes_.transpose() * mean_map * modes_;
  projector_ = modes_ * g.llt().solve(modes_.transpose());
  gauge_ = modes_ * gamma.fullPivLu().solve(modes_.transpose());
}

Mat6 RigidModes::particle_block(const Vec3& position) const {
  Mat6 t = Mat6::Zero();
  t.topLeftCorner<3, 3>().setIdentity();
  t.topRightCorner<3, 3>() = -cross_matrix(position - centre_);
  t.bottomRightCorner<3, 3>() = scale_ * Mat3::Identity();
  return t;
}

void RigidModes::subtract(const Vec6& coefficients, Vector& v) const {
  const auto n = static_cast<std::ptrdiff_t>(position_.size());
#pragma omp parallel for schedule(static) if (n >= parallel_min_items())
  for (std::ptrdiff_t k = 0; k < n; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (!bonded_[kk]) continue;
    v.segment<6>(6 * k) -= mask_rows(particle_block(position_[kk]), free_[kk]) * coefficients;
  }
}

void RigidModes::project(Vector& v) const {
  if (count() == 0) return;
  const auto n = static_cast<std::ptrdiff_t>(position_.size());
  const Vec6 s = chunked_sum(n, Vec6(Vec6::Zero()), [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Vec6 acc = Vec6::Zero();
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      if (!bonded_[kk]) continue;
      acc.noalias() += mask_rows(particle_block(position_[kk]), free_[kk]).transpose() * v.segment<6>(6 * k);
    }
    return acc;
  });
  subtract(projector_ * s, v);
}

void RigidModes::remove_mean_motion(Vector& v) const {
  if (count() == 0) return;
  const auto n = static_cast<std::ptrdiff_t>(position_.size());
  struct Mean {
    Vec6 sum = Vec6::Zero();
    double count = 0;
    Mean& operator+=(const Mean& o) {
      sum += o.sum;
      count += o.count;
      return *this;
    }
  };
  const Mean mean = chunked_sum(n, Mean{}, [&](std::ptrdiff_t lo, std::ptrdiff_t hi) {
    Mean acc;
    for (std::ptrdiff_t k = lo; k < hi; ++k) {
      if (!bonded_[static_cast<std::size_t>(k)]) continue;
      acc.sum += v.segment<6>(6 * k);
      acc.count += 1;
    }
    return acc;
  });
  Vec6 g = mean.sum / mean.count;
  g.tail<3>() /= scale_;
  subtract(gauge_ * g, v);
}

}  // namespace cobeam

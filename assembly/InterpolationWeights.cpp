#include "assembly/InterpolationWeights.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace oversea {
namespace {

void inverse_distance(const Vec3& receptor, std::span<const Vec3> stencil, Real h,
                      std::span<Real> w) {
  // The tiny floor only guards against a receptor sitting on a donor centre,
  // where that donor then takes (almost) all the weight.
  const Real floor = 1e-24 * h * h + 1e-300;
  Real sum = 0;
  for (std::size_t i = 0; i < stencil.size(); ++i) {
    w[i] = 1.0 / ((stencil[i] - receptor).squaredNorm() + floor);
    sum += w[i];
  }
  for (Real& x : w)
    x /= sum;
}

}  // namespace

InterpolationMethod interpolation_weights(const Vec3& receptor, std::span<const Vec3> stencil,
                                          const AssemblyOptions& options, std::span<Real> weights) {
  const std::size_t n = stencil.size();
  Real h = 0;
  for (const Vec3& x : stencil)
    h = std::max(h, (x - receptor).norm());
  if (n == 1 || h == 0) {
    inverse_distance(receptor, stencil, h, weights);
    return InterpolationMethod::inverse_distance;
  }

  // Normal matrix of the weighted fit in coordinates scaled by h, so its
  // condition number measures the stencil's shape, not its size.
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  for (const Vec3& x : stencil) {
    Eigen::Vector4d row;
    row << 1.0, (x - receptor) / h;
    const Real omega = 1.0 / (row.tail<3>().squaredNorm() + 0.01);
    normal += omega * row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(normal);
  const Eigen::Vector4d lambda = eigen.eigenvalues();
  const Real lambda_max = lambda.maxCoeff();
  // Eigenvalues at round-off level are directions the stencil does not span
  // (z in a one-cell-thick 2-D grid): drop them. Anything between round-off
  // and max_condition counts as ill-conditioned.
  const Real drop = 1e-12 * lambda_max;
  Real lambda_min_kept = lambda_max;
  Eigen::Matrix4d pinv = Eigen::Matrix4d::Zero();
  for (int k = 0; k < 4; ++k) {
    if (lambda[k] <= drop)
      continue;
    lambda_min_kept = std::min(lambda_min_kept, lambda[k]);
    pinv += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose() / lambda[k];
  }
  bool good = lambda_max / lambda_min_kept <= options.max_condition;
  if (good) {
    const Eigen::Vector4d first = pinv.row(0).transpose();
    Real sum = 0;
    Vec3 moment = Vec3::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::Vector4d row;
      row << 1.0, (stencil[i] - receptor) / h;
      const Real omega = 1.0 / (row.tail<3>().squaredNorm() + 0.01);
      weights[i] = omega * first.dot(row);
      sum += weights[i];
      moment += weights[i] * row.tail<3>();
      good = good && weights[i] >= options.min_weight && weights[i] <= options.max_weight;
    }
    // Exactness for linear fields is what the fit is for; a dropped direction
    // the receptor is not flat in (too few or collinear donors) breaks it.
    good = good && std::abs(sum - 1) <= 1e-9 && moment.norm() <= 1e-9;
  }
  if (good)
    return InterpolationMethod::linear;
  inverse_distance(receptor, stencil, h, weights);
  return InterpolationMethod::inverse_distance;
}

bool quadratic_interpolation_weights(const Vec3& receptor, std::span<const Vec3> stencil,
                                     const AssemblyOptions& options, std::span<Real> weights) {
  using Basis = Eigen::Matrix<Real, 10, 1>;
  using Normal = Eigen::Matrix<Real, 10, 10>;
  const std::size_t n = stencil.size();
  Real h = 0;
  for (const Vec3& x : stencil)
    h = std::max(h, (x - receptor).norm());
  if (n < 6 || h == 0)
    return false;
  // 1, x, y, z, x², y², z², xy, xz, yz in coordinates scaled by h.
  auto basis = [&](const Vec3& point) {
    const Vec3 x = (point - receptor) / h;
    Basis b;
    b << 1.0, x.x(), x.y(), x.z(), x.x() * x.x(), x.y() * x.y(), x.z() * x.z(), x.x() * x.y(),
        x.x() * x.z(), x.y() * x.z();
    return b;
  };
  auto weight_of = [](const Basis& b) { return 1.0 / (b.segment<3>(1).squaredNorm() + 0.01); };
  Normal normal = Normal::Zero();
  for (const Vec3& x : stencil) {
    const Basis b = basis(x);
    normal += weight_of(b) * b * b.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Normal> eigen(normal);
  const Basis lambda = eigen.eigenvalues();
  const Real lambda_max = lambda.maxCoeff();
  const Real drop = 1e-12 * lambda_max;
  Real lambda_min_kept = lambda_max;
  Normal pinv = Normal::Zero();
  for (int k = 0; k < 10; ++k) {
    if (lambda[k] <= drop)
      continue;
    lambda_min_kept = std::min(lambda_min_kept, lambda[k]);
    pinv += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose() / lambda[k];
  }
  if (lambda_max / lambda_min_kept > options.max_condition)
    return false;
  const Basis first = pinv.row(0).transpose();
  Basis moments = Basis::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Basis b = basis(stencil[i]);
    weights[i] = weight_of(b) * first.dot(b);
    moments += weights[i] * b;
    if (weights[i] < options.min_weight || weights[i] > options.max_weight)
      return false;
  }
  // Exact for every quadratic: the weighted moments are those of the receptor.
  Basis exact = Basis::Zero();
  exact[0] = 1.0;
  return (moments - exact).norm() <= 1e-9;
}

}  // namespace oversea

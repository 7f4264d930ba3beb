#pragma once
// Fixed-size value types of rigid-body dynamics. Six-vectors are ordered
// [X Y Z K M N] for loads and [u v w p q r] for velocities (body axes, seed
// ch. 2.1); the 13-vector is the integrated state (BodyState.hpp).

#include "core/Types.hpp"

namespace oversea {

using Vec4 = Eigen::Matrix<Real, 4, 1>;
using Vec6 = Eigen::Matrix<Real, 6, 1>;
using Mat6 = Eigen::Matrix<Real, 6, 6>;
/// Integrated state y = [u v w p q r, x0 y0 z0, qw qx qy qz] and its rate.
using Vec13 = Eigen::Matrix<Real, 13, 1>;
/// Jacobian of the 13 equations with respect to the 13 rates.
using Mat13 = Eigen::Matrix<Real, 13, 13>;

}  // namespace oversea

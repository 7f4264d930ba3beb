#pragma once
// Fixed-size value types shared by every module (Eigen).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>

namespace oversea {

using Real = double;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
/// Index of a cell, face or vertex inside one mesh (local to a rank).
using Index = std::int32_t;
/// Index that is unique over all ranks of one grid.
using GlobalIndex = std::int64_t;

}  // namespace oversea

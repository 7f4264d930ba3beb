#include "grids/PointWelding.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace oversea {
namespace {

using CellKey = std::array<std::int64_t, 3>;

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    // Large odd multipliers spread neighbouring cells over the table.
    return static_cast<std::size_t>(k[0]) * 0x9e3779b97f4a7c15ULL ^
           static_cast<std::size_t>(k[1]) * 0xc2b2ae3d27d4eb4fULL ^
           static_cast<std::size_t>(k[2]) * 0x165667b19e3779f9ULL;
  }
};

}  // namespace

WeldedPoints weld_points(std::span<const Vec3> points, Real tolerance) {
  if (!(tolerance > 0))
    throw std::logic_error("weld_points: the tolerance must be positive");
  WeldedPoints out;
  out.index_of.resize(points.size());
  if (points.empty())
    return out;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Cell indices must fit 64-bit integers (and the caller's finite points).
  if (!((hi - lo).maxCoeff() / tolerance < 1e15))
    throw std::logic_error("weld_points: tolerance too small for the points' extent");
  // Cells of the tolerance's size: a point within the tolerance of another
  // lies in the same cell or in one of its 26 neighbours.
  auto cell_of = [&](const Vec3& p) {
    const Vec3 s = (p - lo) / tolerance;
    return CellKey{static_cast<std::int64_t>(std::floor(s.x())),
                   static_cast<std::int64_t>(std::floor(s.y())),
                   static_cast<std::int64_t>(std::floor(s.z()))};
  };
  std::unordered_map<CellKey, std::vector<Index>, CellKeyHash> cells;
  cells.reserve(points.size());
  const Real tolerance2 = tolerance * tolerance;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i];
    const CellKey c = cell_of(p);
    Index found = -1;
    for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx) {
      for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy) {
        for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
          auto it = cells.find(CellKey{c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells.end())
            continue;
          for (Index q : it->second) {
            if ((out.points[q] - p).squaredNorm() <= tolerance2) {
              found = q;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<Index>(out.points.size());
      out.points.push_back(p);
      cells[c].push_back(found);
    }
    out.index_of[i] = found;
  }
  return out;
}

}  // namespace oversea

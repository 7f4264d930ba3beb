#pragma once
// Clearance between bodies (DESIGN.md: exit status 4 when bodies touch): the
// closed surfaces of the case's bodies as FCL bounding-volume hierarchies,
// built once in each body's frame, and the distance between two of them
// wherever their rigid transforms place them. FCL types stay inside
// BodyClearance.cpp.

#include <memory>
#include <vector>

#include "mesh/RigidTransform.hpp"
#include "mesh/SurfaceMesh.hpp"

namespace oversea {

/// Distance queries between body surfaces placed by rigid transforms.
class BodyClearance {
 public:
  /// One model per surface (in its grid's reference frame). InputError
  /// naming the surface if it has no triangle.
  explicit BodyClearance(const std::vector<const SurfaceMesh*>& surfaces);
  ~BodyClearance();
  BodyClearance(const BodyClearance&) = delete;
  BodyClearance& operator=(const BodyClearance&) = delete;

  /// Smallest distance between surfaces a and b placed by `ta` and `tb`
  /// [m]; 0 when they touch or cross.
  Real distance(int a, int b, const RigidTransform& ta, const RigidTransform& tb) const;
  /// Number of surfaces.
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

}  // namespace oversea

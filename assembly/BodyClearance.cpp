#include "assembly/BodyClearance.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "core/Error.hpp"

namespace oversea {

struct BodyClearance::Impl {
  std::vector<std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>> models;
};

namespace {

fcl::Transform3d to_fcl(const RigidTransform& t) {
  fcl::Transform3d out = fcl::Transform3d::Identity();
  out.linear() = t.rotation.normalized().toRotationMatrix();
  out.translation() = t.translation;
  return out;
}

}  // namespace

BodyClearance::BodyClearance(const std::vector<const SurfaceMesh*>& surfaces)
    : m_impl(std::make_unique<Impl>()) {
  for (const SurfaceMesh* s : surfaces) {
    if (s->triangles.empty())
      throw InputError("body surface '" + s->name + "' has no triangle: no clearance to it");
    auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> points(s->points.begin(), s->points.end());
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(s->triangles.size());
    for (const auto& t : s->triangles) {
      triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                             static_cast<std::size_t>(t[2]));
    }
    model->beginModel();
    model->addSubModel(points, triangles);
    model->endModel();
    m_impl->models.push_back(std::move(model));
  }
}

BodyClearance::~BodyClearance() = default;

int BodyClearance::size() const {
  return static_cast<int>(m_impl->models.size());
}

Real BodyClearance::distance(int a, int b, const RigidTransform& ta,
                             const RigidTransform& tb) const {
  const fcl::CollisionObjectd oa(m_impl->models.at(static_cast<std::size_t>(a)), to_fcl(ta));
  const fcl::CollisionObjectd ob(m_impl->models.at(static_cast<std::size_t>(b)), to_fcl(tb));
  // Crossing surfaces first: a mesh-mesh distance is not defined for them.
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision;
  fcl::collide(&oa, &ob, collision_request, collision);
  if (collision.isCollision())
    return 0.0;
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  fcl::DistanceResultd result;
  fcl::distance(&oa, &ob, request, result);
  return std::max(0.0, static_cast<Real>(result.min_distance));
}

}  // namespace oversea

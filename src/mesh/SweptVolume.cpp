#include "mesh/SweptVolume.hpp"

#include <stdexcept>
#include <string>

namespace oversea {
namespace {

// Swept volume of the triangle (a0, a1, a2) → (b0, b1, b2).
Real triangle_swept_volume(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0,
                           const Vec3& b1, const Vec3& b2) {
  auto area = [&](Real s) {
    const Vec3 p0 = a0 + s * (b0 - a0), p1 = a1 + s * (b1 - a1), p2 = a2 + s * (b2 - a2);
    return Vec3(0.5 * (p1 - p0).cross(p2 - p0));
  };
  const Vec3 mean_displacement = ((b0 - a0) + (b1 - a1) + (b2 - a2)) / 3.0;
  const Vec3 mean_area = (area(0.0) + 4.0 * area(0.5) + area(1.0)) / 6.0;
  return mean_displacement.dot(mean_area);
}

}  // namespace

Real face_swept_volume(std::span<const Vec3> old_loop, std::span<const Vec3> new_loop) {
  const std::size_t n = old_loop.size();
  if (n != new_loop.size() || n < 3) {
    throw std::invalid_argument("face_swept_volume: loops of " + std::to_string(n) + " and " +
                                std::to_string(new_loop.size()) +
                                " vertices (need the same number, at least 3)");
  }
  if (n == 3) {
    return triangle_swept_volume(old_loop[0], old_loop[1], old_loop[2], new_loop[0], new_loop[1],
                                 new_loop[2]);
  }
  Vec3 old_mean = Vec3::Zero(), new_mean = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    old_mean += old_loop[i];
    new_mean += new_loop[i];
  }
  old_mean /= static_cast<Real>(n);
  new_mean /= static_cast<Real>(n);
  Real volume = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    volume += triangle_swept_volume(old_mean, old_loop[i], old_loop[j], new_mean, new_loop[i],
                                    new_loop[j]);
  }
  return volume;
}

std::vector<Real> swept_volumes(const MeshTopology& mesh, const std::vector<Vec3>& old_points,
                                const std::vector<Vec3>& new_points) {
  const std::size_t n_points = static_cast<std::size_t>(mesh.n_points());
  if (old_points.size() != n_points || new_points.size() != n_points) {
    throw std::invalid_argument("swept_volumes: " + std::to_string(old_points.size()) +
                                " old and " + std::to_string(new_points.size()) +
                                " new points for a mesh of " + std::to_string(n_points));
  }
  std::vector<Real> volumes(static_cast<std::size_t>(mesh.n_faces()));
  std::vector<Vec3> old_loop, new_loop;
  for (Index f = 0; f < mesh.n_faces(); ++f) {
    old_loop.clear();
    new_loop.clear();
    for (Index i = mesh.face_vertex_offsets[f]; i < mesh.face_vertex_offsets[f + 1]; ++i) {
      old_loop.push_back(old_points[mesh.face_vertices[i]]);
      new_loop.push_back(new_points[mesh.face_vertices[i]]);
    }
    volumes[f] = face_swept_volume(old_loop, new_loop);
  }
  return volumes;
}

}  // namespace oversea

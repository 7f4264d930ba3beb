#pragma once
// A key that identifies a triangle or quadrilateral face by its vertex set,
// whatever its orientation and first vertex: how importers find which faces
// two cells share and which lie on the boundary, before MeshBuilder runs.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Types.hpp"

namespace oversea {

/// Sorted vertex indices of a face of 3 or 4 vertices; a triangle's unused
/// slot holds -1 (first after sorting).
using FaceKey = std::array<Index, 4>;

/// The key of a face given as a vertex loop of 3 or 4 vertices.
inline FaceKey face_key(std::span<const Index> loop) {
  FaceKey key{-1, -1, -1, -1};
  std::copy(loop.begin(), loop.end(), key.begin() + (4 - loop.size()));
  std::sort(key.begin(), key.end());
  return key;
}

/// Hash of a FaceKey for unordered containers: each vertex folded in
/// through the splitmix64 finaliser, so keys of neighbouring vertices, which
/// differ in few low bits, spread over all buckets.
struct FaceKeyHash {
  std::size_t operator()(const FaceKey& key) const {
    std::uint64_t h = 0;
    for (Index v : key) {
      h ^= static_cast<std::uint32_t>(v);
      h += 0x9e3779b97f4a7c15ULL;
      h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
      h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
      h ^= h >> 31;
    }
    return static_cast<std::size_t>(h);
  }
};

}  // namespace oversea

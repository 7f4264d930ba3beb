#pragma once
// Contact between the bodies of a case (DESIGN.md: exit status 4): the
// clearance between every two bodies' surfaces wherever the grids carrying
// them are placed. A body is a grid with a body surface, named by the free
// body it belongs to or else by its grid; surfaces of one body (a hull and
// its sail grid) are not paired, and two bodies' clearance is the least over
// their surfaces (a tanker's keel to the submarine's hull or sail).

#include <string>
#include <vector>

#include "assembly/BodyClearance.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/FreeBody.hpp"

namespace oversea {

/// The pairs of bodies of a case and their clearances.
class BodyContact {
 public:
  /// `labels[g]`: the body grid g belongs to (its free body's name, or its
  /// own). Grids without a body surface take no part.
  BodyContact(const std::vector<ComponentGrid>& grids, const std::vector<std::string>& labels);
  /// Number of pairs of bodies.
  std::size_t n_pairs() const { return m_pairs.size(); }
  /// "a|b" for pair k.
  std::string pair_name(std::size_t k) const;
  /// The two bodies of pair k.
  const std::string& first(std::size_t k) const { return m_pairs[k].first; }
  const std::string& second(std::size_t k) const { return m_pairs[k].second; }
  /// Each pair's clearance [m], the least between any surface of one and any
  /// of the other, with grid g placed by `placement[g]`.
  std::vector<Real> clearances(const std::vector<RigidTransform>& placement) const;
  /// Throws InputError naming the first pair closer than `limit` [m] with
  /// the grids so placed (bodies that start in contact).
  void require_apart(const std::vector<RigidTransform>& placement, Real limit) const;

 private:
  struct BodyPair {
    std::string first, second;
    std::vector<std::pair<std::size_t, std::size_t>> surfaces;
  };
  std::vector<std::size_t> m_grid;  // per surface: its grid
  std::vector<BodyPair> m_pairs;
  std::unique_ptr<BodyClearance> m_clearance;
};

/// Per grid, the body it belongs to: its free body's name, or its own.
std::vector<std::string> body_labels(const std::vector<ComponentGrid>& grids,
                                     const std::vector<FreeBodySpec>& bodies);

}  // namespace oversea

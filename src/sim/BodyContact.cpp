#include "sim/BodyContact.hpp"

#include <algorithm>
#include <limits>
#include <sstream>

#include "core/Error.hpp"

namespace oversea {

BodyContact::BodyContact(const std::vector<ComponentGrid>& grids,
                         const std::vector<std::string>& labels) {
  std::vector<const SurfaceMesh*> surfaces;
  std::vector<std::string> label;  // per surface: its body
  for (std::size_t g = 0; g < grids.size(); ++g) {
    if (!grids[g].body_surface)
      continue;
    m_grid.push_back(g);
    label.push_back(labels[g]);
    surfaces.push_back(&*grids[g].body_surface);
  }
  for (std::size_t a = 0; a < m_grid.size(); ++a) {
    for (std::size_t b = a + 1; b < m_grid.size(); ++b) {
      if (label[a] == label[b])
        continue;
      auto same = [&](const BodyPair& p) {
        return (p.first == label[a] && p.second == label[b]) ||
               (p.first == label[b] && p.second == label[a]);
      };
      auto pair = std::find_if(m_pairs.begin(), m_pairs.end(), same);
      if (pair == m_pairs.end())
        pair = m_pairs.insert(m_pairs.end(), BodyPair{label[a], label[b], {}});
      pair->surfaces.emplace_back(a, b);
    }
  }
  if (!m_pairs.empty())
    m_clearance = std::make_unique<BodyClearance>(surfaces);
}

std::string BodyContact::pair_name(std::size_t k) const {
  return first(k) + "|" + second(k);
}

std::vector<Real> BodyContact::clearances(const std::vector<RigidTransform>& placement) const {
  std::vector<Real> out;
  for (const BodyPair& pair : m_pairs) {
    Real least = std::numeric_limits<Real>::infinity();
    for (const auto& [a, b] : pair.surfaces) {
      least = std::min(least, m_clearance->distance(static_cast<int>(a), static_cast<int>(b),
                                                    placement[m_grid[a]], placement[m_grid[b]]));
    }
    out.push_back(least);
  }
  return out;
}

void BodyContact::require_apart(const std::vector<RigidTransform>& placement, Real limit) const {
  const std::vector<Real> c = clearances(placement);
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c[k] <= limit) {
      std::ostringstream out;
      out << "bodies '" << first(k) << "' and '" << second(k) << "' start in contact: their "
          << "surfaces are " << c[k] << " m apart (assembly.contact_clearance " << limit
          << " m); place them apart";
      throw InputError(out.str());
    }
  }
}

std::vector<std::string> body_labels(const std::vector<ComponentGrid>& grids,
                                     const std::vector<FreeBodySpec>& bodies) {
  std::vector<std::string> labels;
  for (const ComponentGrid& g : grids) {
    std::string label = g.body ? *g.body : g.name;
    for (const FreeBodySpec& b : bodies) {
      if (std::find(b.grids.begin(), b.grids.end(), g.name) != b.grids.end())
        label = b.name;
    }
    labels.push_back(label);
  }
  return labels;
}

}  // namespace oversea

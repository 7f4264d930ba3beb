#include "fv/OversetRows.hpp"

#include <cmath>

namespace oversea {

std::vector<ExtraCoupling> overset_pattern(const OversetRows& rows) {
  std::vector<ExtraCoupling> pattern;
  pattern.reserve(rows.donors.size());
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    for (Index k = rows.donor_offsets[i]; k < rows.donor_offsets[i + 1]; ++k)
      pattern.push_back({rows.receptors[i], rows.donors[k], 0.0});
  }
  return pattern;
}

void impose_overset_rows(const OversetRows& rows, const std::vector<Real>& x_current, Index n_owned,
                         Index n_internal_faces, const std::vector<Index>& owner,
                         const std::vector<Index>& neighbour, FaceMatrix& m) {
  if (rows.role.empty())
    return;
  std::vector<Real> scale(rows.receptors.size());
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    const Real d = std::abs(m.diagonal[rows.receptors[i]]);
    scale[i] = d > 0 ? d : 1.0;
  }
  for (Index f = 0; f < n_internal_faces; ++f) {
    if (rows.role[owner[f]] != OversetRole::field)
      m.upper[f] = 0.0;
    if (neighbour[f] < n_owned && rows.role[neighbour[f]] != OversetRole::field)
      m.lower[f] = 0.0;
  }
  for (Index c = 0; c < n_owned; ++c) {
    if (rows.role[c] == OversetRole::hole) {
      const Real d = std::abs(m.diagonal[c]) > 0 ? std::abs(m.diagonal[c]) : 1.0;
      m.diagonal[c] = d;
      m.source[c] = d * x_current[c];
    }
  }
  m.extra.clear();
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    const Index r = rows.receptors[i];
    m.diagonal[r] = scale[i];
    m.source[r] = 0.0;
    for (Index k = rows.donor_offsets[i]; k < rows.donor_offsets[i + 1]; ++k)
      m.extra.push_back({r, rows.donors[k], -scale[i] * rows.weights[k]});
  }
}

void interpolate_receptors(const OversetRows& rows, std::vector<Real>& x) {
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    Real v = 0;
    for (Index k = rows.donor_offsets[i]; k < rows.donor_offsets[i + 1]; ++k)
      v += rows.weights[k] * x[rows.donors[k]];
    x[rows.receptors[i]] = v;
  }
}

std::vector<int> iblank_of(const OversetRows& rows, Index n) {
  std::vector<int> out(static_cast<std::size_t>(n), 1);
  for (Index c = 0; c < n && !rows.role.empty(); ++c) {
    out[c] = rows.role[c] == OversetRole::field      ? 1
             : rows.role[c] == OversetRole::receptor ? -1
                                                     : 0;
  }
  return out;
}

void interpolate_selected(const OversetRows& rows, const std::vector<char>& selected,
                          std::vector<Real>& x) {
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    if (!selected[rows.receptors[i]])
      continue;
    Real v = 0;
    for (Index k = rows.donor_offsets[i]; k < rows.donor_offsets[i + 1]; ++k)
      v += rows.weights[k] * x[rows.donors[k]];
    x[rows.receptors[i]] = v;
  }
}

void interpolate_receptors(const OversetRows& rows, std::vector<Vec3>& x) {
  for (std::size_t i = 0; i < rows.receptors.size(); ++i) {
    Vec3 v = Vec3::Zero();
    for (Index k = rows.donor_offsets[i]; k < rows.donor_offsets[i + 1]; ++k)
      v += rows.weights[k] * x[rows.donors[k]];
    x[rows.receptors[i]] = v;
  }
}

}  // namespace oversea

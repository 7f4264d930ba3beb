#pragma once
// Grid families for verification (issue 7): one case key, `grid_family:
// coarse | medium | fine`, scales every generated grid by a constant ratio
// √2 in every direction from the grids as written (medium): cell counts by
// the ratio, wall spacings by its inverse and geometric growth ratios r by
// r^(1/ratio), so the coarse, medium and fine grids map their cells alike and
// an observed order can be computed from them.

#include <string>

#include "core/Types.hpp"

namespace oversea {

/// The level of a family: coarse = ratio 1/√2, medium = 1, fine = √2.
enum class GridLevel { coarse, medium, fine };

/// Case-file name of a level.
std::string to_string(GridLevel level);

/// How a level scales what the generators read.
class GridFamily {
 public:
  GridFamily() = default;  ///< medium: the grids as written
  explicit GridFamily(GridLevel level) : m_level(level) {}

  GridLevel level() const { return m_level; }
  /// Refinement ratio of this level against medium [-].
  Real ratio() const;
  /// A cell count scaled and rounded, at least 1; a count of 1 (a 2-D grid's
  /// one layer) stays 1.
  Index count(Index n) const;
  /// As count, rounded to an even number (rings that fold in two).
  Index even_count(Index n) const;
  /// A cell size scaled by the inverse ratio [m].
  Real spacing(Real h) const;
  /// A geometric growth ratio r ≥ 1 as r^(1/ratio), so that the same length
  /// is filled by ratio times the layers.
  Real growth(Real r) const;
  /// One line for the log, e.g. "grid family: fine (ratio 1.41421 against
  /// the grids as written)".
  std::string describe() const;

 private:
  GridLevel m_level = GridLevel::medium;
};

}  // namespace oversea

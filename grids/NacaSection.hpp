#pragma once
// NACA four-digit symmetric sections (Abbott & von Doenhoff, "Theory of Wing
// Sections", 1959, §6.4): the thickness distribution the STR-like sail
// (NACA 0020) and tail fins are built from (issue 7; PHYSICS.md).

#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// Half-thickness y_t/c of a NACA 00tt section at x/c = `x` in [0, 1]:
///   y_t = 5 t (0.2969 √x − 0.1260 x − 0.3516 x² + 0.2843 x³ − a4 x⁴),
/// t = `thickness_ratio` (0.20 for NACA 0020), a4 = 0.1015 as published
/// (a trailing edge 0.0021 t thick) or 0.1036 for a closed trailing edge.
/// InputError unless 0 < t < 1 and 0 ≤ x ≤ 1.
Real naca_half_thickness(Real x, Real thickness_ratio, bool closed_trailing_edge = false);

/// Slope d(y_t/c)/d(x/c) of the half-thickness at x/c = `x` in (0, 1] (it is
/// infinite at the leading edge). InputError as naca_half_thickness.
Real naca_half_thickness_slope(Real x, Real thickness_ratio, bool closed_trailing_edge = false);

/// Cross-section area over c² of the section, ∫₀¹ 2 y_t dx in closed form
/// (0.68508 t as published, 0.68088 t closed).
Real naca_section_area(Real thickness_ratio, bool closed_trailing_edge = false);

/// Points (x/c, ±y_t/c) of the outline, leading edge to trailing edge on the
/// upper side and back on the lower, with `n` intervals per side spaced by
/// x = (1 − cos β)/2 (fine at both edges); the closed-edge section ends in
/// one trailing-edge point. InputError unless n ≥ 2.
std::vector<Vec3> naca_outline(Real thickness_ratio, int n, bool closed_trailing_edge = true);

}  // namespace oversea

#pragma once
// Spacing grid points along a curve by a measure sampled on it: the hull and
// appendage generators blend arc length with the turning of the wall normal,
// so that cells gather where the offset layers fan out (bilges, ends, edges).

#include <functional>
#include <utility>
#include <vector>

#include "core/Types.hpp"

namespace oversea {

/// t^a / (t^a + (1 − t)^a) for t ∈ [0, 1], a ≥ 1: samples a parameter densely at
/// both ends, where a body's slopes are singular like a power of the distance
/// to the end (a = p resolves a (1 − u^p)^(1/p) ending).
Real end_graded(Real t, Real a);

/// Inverts a sampled, nondecreasing measure m(τ_q) with m.front() = 0 and
/// m.back() = 1 at increasing targets in [0, 1]: the parameters τ where m
/// equals each, linear between samples (the first sample reaching a target
/// where m is flat); targets 0 and 1 give τ.front() and τ.back() exactly.
std::vector<Real> invert_measure(const std::vector<Real>& tau, const std::vector<Real>& m,
                                 const std::vector<Real>& targets);

/// invert_measure at the n + 1 targets k / n, k = 0 … n.
std::vector<Real> equal_measure(const std::vector<Real>& tau, const std::vector<Real>& m, Index n);

/// Stations x_0 … x_n along [start, start + length], spaced by a blend of
/// length (share 1 − weight) and of the turning of two profile curves of a
/// body that closes at both ends (share weight): each curve's outward normal
/// (−f', 1) turns by π from one end to the other, `slopes(x)` giving
/// (f1'(x), f2'(x)) strictly inside. Samples are graded toward both ends by
/// `grading` (end_graded), where the slopes are singular.
std::vector<Real> stations_by_turning(Real start, Real length, Index n, Real weight, Real grading,
                                      const std::function<std::pair<Real, Real>(Real)>& slopes);

}  // namespace oversea

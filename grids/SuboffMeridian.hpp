#pragma once
// The DARPA SUBOFF bare hull (DTRC models 5470 and 5471) as a meridian for the
// body-of-revolution generator. The radius equations are those of Groves, Huang
// & Chang (1989), "Geometric Characteristics of DARPA SUBOFF Models",
// DTRC/SHD-1298-01, Table 1 and Appendix A, as transcribed in
// shared/reference/suboff_hull.json: a bow, a parallel midbody, an afterbody and
// an elliptic afterbody cap, in feet with x aft from the nose. Here everything
// is in metres and scaled, so that scale 1 is the 4.356 m model and scale 24
// the full-scale hull the model represents.

#include "core/Types.hpp"
#include "grids/RadiusProfile.hpp"

namespace oversea {

/// Overall length of the SUBOFF bare hull [m]: 343/24 ft (printed 14.291667 ft)
/// times `scale`, 4.3561 m for the model (scale 1). Throws InputError unless
/// scale > 0.
Real suboff_length(Real scale = 1.0);

/// Radius of the SUBOFF bare hull [m] at x [m] aft of the nose, for the hull
/// scaled by `scale` (1 = model): the published equation of the segment that
/// holds x, 0 outside [0, suboff_length(scale)]. Throws InputError unless scale > 0.
Real suboff_radius(Real x, Real scale = 1.0);

/// Default table intervals per curved segment of suboff_meridian: volume and
/// area within 3e-6 (relative) of the converged values.
inline constexpr int k_suboff_samples_per_segment = 256;

/// The SUBOFF bare-hull meridian as a table (the polyline through samples of
/// suboff_radius), nose at x = 0. The bow, the afterbody and the cap get
/// `samples_per_segment` intervals each, spaced so the polyline's volume and
/// area converge at second order despite the poles' infinite slope (r ∝
/// x^(1/2.1) at the nose, an ellipse at the tail); the midbody is one segment.
/// Throws InputError naming `scale` (> 0) or `samples_per_segment` (>= 4).
RadiusProfile suboff_meridian(Real scale = 1.0,
                              int samples_per_segment = k_suboff_samples_per_segment);

}  // namespace oversea

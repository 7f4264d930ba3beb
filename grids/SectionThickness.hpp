#pragma once
// The thickness distribution of a symmetric appendage section: half-thickness
// over chord y_t(x) for x = x/c in [0, 1], round at the leading edge
// (y_t ∝ √x) and closed at the trailing edge. The NACA four-digit family
// (NacaSection, closed edge) for the STR-like sail and fins; the DARPA
// SUBOFF fairwater (sail) and stern appendage sections from their published
// equations (Groves, Huang & Chang 1989, DTRC/SHD-1298-01; the coefficients
// as shared/reference/suboff_hull.json transcribes them).

#include <string>

#include "core/Types.hpp"

namespace oversea {

/// One section shape.
class SectionThickness {
 public:
  /// NACA 00tt, the trailing edge closed (a4 = 0.1036). InputError unless
  /// 0 < t < 1.
  static SectionThickness naca(Real thickness_ratio);
  /// SUBOFF's sail: forebody, parallel middle and afterbody in the report's
  /// feet (length 1.208333 ft, largest half-thickness 0.109375 ft, so
  /// t/c = 0.181), scaled to unit chord.
  static SectionThickness suboff_sail();
  /// SUBOFF's stern appendages: 0.2969√x − 0.126x − 0.3516x² + 0.2852x³ −
  /// 0.1045x⁴ (closed at x = 1; about 20 % thick).
  static SectionThickness suboff_fin();

  /// y_t/c at x/c = x in [0, 1].
  Real half_thickness(Real x) const;
  /// d(y_t/c)/d(x/c) at x in (0, 1].
  Real slope(Real x) const;
  /// The largest thickness over chord, 2 max y_t [-].
  Real thickness_ratio() const;
  /// e.g. "NACA 0020" or "SUBOFF sail (Groves, Huang & Chang 1989)".
  std::string describe() const;

 private:
  enum class Kind { naca, suboff_sail, suboff_fin };
  SectionThickness(Kind kind, Real t) : m_kind(kind), m_t(t) {}
  Kind m_kind;
  Real m_t;
};

}  // namespace oversea

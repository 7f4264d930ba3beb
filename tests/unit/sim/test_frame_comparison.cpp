// The force-history comparison of the frame-comparison verification: RMS
// difference over the analysis window, relative to the amplitude.
#include "sim/FrameComparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(ForceRmsError, RelativeToTheAmplitudeOfTheLargestComponent) {
  // F_a = (3 sin t, 0.1, 0); F_b off by a constant 0.03 in x, and by 0.04
  // in y, only after t = 2: over the window the RMS is 0.05, amplitude 3.
  std::vector<std::pair<Real, Vec3>> a, b;
  for (int k = 0; k <= 4000; ++k) {
    const Real t = 0.005 * k;
    const Vec3 f(3 * std::sin(t), 0.1, 0);
    a.emplace_back(t, f);
    b.emplace_back(t, f + Vec3(0.03, t >= 2 ? 0.04 : 5.0, 0));
  }
  EXPECT_NEAR(force_rms_error(a, b, 2.0), 0.05 / 3.0, 1e-4);
  EXPECT_NEAR(force_rms_error(a, a, 0.0), 0.0, 1e-15);
}

TEST(ForceRmsError, MismatchedHistoriesAreRefused) {
  const std::vector<std::pair<Real, Vec3>> a = {{0.0, Vec3(1, 0, 0)}, {1.0, Vec3(2, 0, 0)}};
  const std::vector<std::pair<Real, Vec3>> shorter = {{0.0, Vec3(1, 0, 0)}};
  const std::vector<std::pair<Real, Vec3>> later = {{0.0, Vec3(1, 0, 0)}, {1.5, Vec3(2, 0, 0)}};
  EXPECT_THROW(force_rms_error(a, shorter, 0.0), std::invalid_argument);
  EXPECT_THROW(force_rms_error(a, later, 0.0), std::invalid_argument);
  EXPECT_THROW(force_rms_error(a, a, 2.0), InputError);  // no sample in the window
}

}  // namespace
}  // namespace oversea

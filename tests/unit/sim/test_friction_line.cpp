#include "sim/FrictionLine.hpp"

#include <gtest/gtest.h>

#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(FrictionLine, Ittc1957AtRoundReynoldsNumbers) {
  // log10 Re − 2 is 5 and 7 exactly: 0.075/25 and 0.075/49.
  EXPECT_NEAR(ittc1957_friction(1e7), 0.003, 1e-15);
  EXPECT_NEAR(ittc1957_friction(1e9), 0.075 / 49, 1e-15);
  // SUBOFF's tow at 5.92 knots (Re 1.32e7): about 0.00286.
  EXPECT_NEAR(ittc1957_friction(1.3213e7), 0.0028599, 1e-7);
}

TEST(FrictionLine, FallsWithReynoldsNumber) {
  Real previous = ittc1957_friction(1e4);
  for (Real re = 2e4; re < 1e10; re *= 2) {
    const Real cf = ittc1957_friction(re);
    EXPECT_LT(cf, previous) << "Re " << re;
    previous = cf;
  }
}

TEST(FrictionLine, RejectsReynoldsNumbersOutsideItsRange) {
  EXPECT_THROW(ittc1957_friction(100.0), InputError);
  EXPECT_THROW(ittc1957_friction(-1.0), InputError);
  EXPECT_THROW(ittc1957_friction(std::nan("")), InputError);
}

}  // namespace
}  // namespace oversea

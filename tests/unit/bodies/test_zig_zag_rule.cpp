// The zig-zag switching rule on a scripted angle: idle before the start,
// the first command turns the angle positive, and it reverses each time the
// angle reaches the switch angle in the direction being turned.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/ZigZagRule.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(ZigZagRule, ReversesAtTheSwitchAngleInTheDirectionTurned) {
  ZigZagOptions o;
  o.deflection = 0.2;
  o.switch_angle = 0.1;
  o.start_time = 1;
  ZigZagRule rule(o);
  EXPECT_TRUE(std::isnan(rule.update(0.5, 0)));
  EXPECT_EQ(rule.update(1.0, 0.0), -0.2);    // bow up: δs < 0
  EXPECT_EQ(rule.update(2.0, 0.09), -0.2);   // not there yet
  EXPECT_EQ(rule.update(3.0, 0.1), 0.2);     // reached: reverse
  EXPECT_EQ(rule.update(4.0, 0.15), 0.2);    // overshoot, still turning back
  EXPECT_EQ(rule.update(5.0, -0.05), 0.2);   // the other way, not yet
  EXPECT_EQ(rule.update(6.0, -0.12), -0.2);  // reached −0.1: reverse again
  ASSERT_EQ(rule.switch_times().size(), 2u);
  EXPECT_EQ(rule.switch_times()[1], 6.0);
}

TEST(ZigZagRule, RejectsBadOptions) {
  ZigZagOptions o;
  o.deflection = 0.2;
  EXPECT_THROW(ZigZagRule{o}, InputError);  // no switch angle
  o.switch_angle = 0.1;
  o.plane_sign = 0.5;
  EXPECT_THROW(ZigZagRule{o}, InputError);
}

}  // namespace
}  // namespace oversea

// Command schedules with the seed's Table 5.1 sequences: step lookup at and
// between tags.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bodies/CommandSchedule.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

constexpr Real deg = std::numbers::pi / 180;

TEST(CommandSchedule, StepLookupAtAndBetweenTags) {
  // S1: δs −20° at 0 s, −1° at 17 s, 3° at 38 s; trim 0.5° before.
  const CommandSchedule s1(0.5 * deg, {{0, -20 * deg}, {17, -1 * deg}, {38, 3 * deg}});
  EXPECT_EQ(s1.value_at(-1), 0.5 * deg);
  EXPECT_EQ(s1.value_at(0), -20 * deg);  // a tag applies from its own time
  EXPECT_EQ(s1.value_at(16.999), -20 * deg);
  EXPECT_EQ(s1.value_at(17), -1 * deg);
  EXPECT_EQ(s1.value_at(37.9), -1 * deg);
  EXPECT_EQ(s1.value_at(38), 3 * deg);
  EXPECT_EQ(s1.value_at(1e6), 3 * deg);
  EXPECT_EQ(s1.next_change(0), 17.0);
  EXPECT_EQ(s1.next_change(16.5), 17.0);
  EXPECT_EQ(s1.last_change(20), 17.0);
  EXPECT_TRUE(std::isinf(s1.next_change(38)));
  EXPECT_TRUE(std::isinf(s1.last_change(-0.1)));
  // Speed: 6 m/s from 0 s, 3 m/s before.
  CommandSchedule speed(3);
  speed.add(0, 6);
  EXPECT_EQ(speed.value_at(-0.01), 3.0);
  EXPECT_EQ(speed.value_at(0.01), 6.0);
}

TEST(CommandSchedule, RejectsUnorderedOrNonFiniteTags) {
  EXPECT_THROW(CommandSchedule(0, {{0, 1}, {0, 2}}), InputError);
  EXPECT_THROW(CommandSchedule(0, {{5, 1}, {3, 2}}), InputError);
  CommandSchedule s;
  EXPECT_THROW(s.add(NAN, 1), InputError);
}

}  // namespace
}  // namespace oversea

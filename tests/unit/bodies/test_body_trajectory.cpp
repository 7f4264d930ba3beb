// A free body's recorded motion: levels and the pending iterate answer at
// their times, and nothing else does.
#include "bodies/BodyTrajectory.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace oversea {
namespace {

BodyState at(Real x) {
  BodyState s;
  s.position = Vec3(x, 0, 0);
  return s;
}

TEST(BodyTrajectory, LevelsAndTheIterateAnswerAtTheirTimes) {
  BodyTrajectory t(0.0, at(1.0));
  EXPECT_EQ(t.state_at(0.0).position.x(), 1.0);
  t.set_iterate(0.1, at(2.0));
  EXPECT_EQ(t.state_at(0.1).position.x(), 2.0);
  t.set_iterate(0.1, at(3.0));  // a corrector moved it
  EXPECT_EQ(t.state_at(0.1 + 1e-12).position.x(), 3.0);
  t.accept_iterate();
  EXPECT_EQ(t.last().position.x(), 3.0);
  t.set_iterate(0.2, at(4.0));
  EXPECT_EQ(t.state_at(0.0).position.x(), 1.0);
  EXPECT_EQ(t.state_at(0.1).position.x(), 3.0);
  EXPECT_EQ(t.state_at(0.2).position.x(), 4.0);
}

TEST(BodyTrajectory, TheFutureAndBadOrderAreRefused) {
  BodyTrajectory t(0.0, at(1.0));
  EXPECT_THROW(t.state_at(0.05), std::out_of_range);
  EXPECT_THROW(t.set_iterate(0.0, at(2.0)), std::logic_error);
  EXPECT_THROW(t.accept_iterate(), std::logic_error);
  t.set_iterate(0.1, at(2.0));
  t.accept_iterate();
  EXPECT_THROW(t.state_at(0.2), std::out_of_range);
  EXPECT_THROW(t.set_iterate(0.05, at(2.0)), std::logic_error);
}

TEST(BodyTrajectory, ResumeKeepsTheStartAndContinuesFromTheGivenLevel) {
  BodyTrajectory t(0.0, at(1.0));
  t.set_iterate(0.1, at(2.0));
  t.accept_iterate();
  t.set_iterate(0.2, at(3.0));
  t.resume(0.5, at(7.0));
  EXPECT_EQ(t.state_at(0.0).position.x(), 1.0);
  EXPECT_EQ(t.state_at(0.5).position.x(), 7.0);
  EXPECT_EQ(t.last().position.x(), 7.0);
  EXPECT_THROW(t.state_at(0.1), std::out_of_range);  // dropped
  EXPECT_THROW(t.state_at(0.2), std::out_of_range);  // the iterate too
  EXPECT_THROW(t.accept_iterate(), std::logic_error);
  t.set_iterate(0.6, at(8.0));
  EXPECT_EQ(t.state_at(0.6).position.x(), 8.0);
  EXPECT_THROW(t.resume(0.0, at(1.0)), std::logic_error);
}

}  // namespace
}  // namespace oversea

// The text reader behind the ASCII grid files: lines counted from 1 across
// blank lines and CRLF endings, tokens across lines, numbers checked.
#include "grids/GridTextReader.hpp"

#include <gtest/gtest.h>

#include "GridChecks.hpp"

namespace oversea {
namespace {

TEST(GridTextReader, CountsLinesAndSplitsTokens) {
  GridTextReader r("first  line\r\n\n   \n3 4\n5", "f.txt");
  EXPECT_EQ(r.where(), "f.txt");
  ASSERT_TRUE(r.next_line());
  EXPECT_EQ(r.line(), 1);
  ASSERT_EQ(r.tokens().size(), 2u);
  EXPECT_EQ(r.tokens()[1], "line");
  EXPECT_EQ(r.line_text(), "first  line");
  std::string_view token;
  ASSERT_TRUE(r.next_token(token));  // after the line next_line() read
  EXPECT_EQ(token, "3");
  EXPECT_EQ(r.where(), "f.txt:4");
  ASSERT_TRUE(r.next_token(token));
  ASSERT_TRUE(r.next_token(token));
  EXPECT_EQ(token, "5");
  EXPECT_EQ(r.line(), 5);
  EXPECT_EQ(r.remaining_bytes(), 0u);
  EXPECT_FALSE(r.next_token(token));
  EXPECT_FALSE(r.next_line());
}

TEST(GridTextReader, NumbersAreCheckedWithThePosition) {
  GridTextReader r("x\n", "f.txt");
  ASSERT_TRUE(r.next_line());
  EXPECT_EQ(r.integer("+12", "a count"), 12);
  EXPECT_DOUBLE_EQ(r.real("-1.5D-02", "x"), -0.015);
  EXPECT_DOUBLE_EQ(r.real("+2e3", "x"), 2000);
  EXPECT_EQ(parse_integer("-7"), -7);
  EXPECT_FALSE(parse_integer("7a").has_value());
  EXPECT_FALSE(parse_real("inf").has_value());
  // A callable builds the message only when the token is bad.
  int built = 0;
  auto what = [&] {
    ++built;
    return std::string("point 3");
  };
  EXPECT_EQ(r.real("1.0", what), 1.0);
  EXPECT_EQ(built, 0);
  test::expect_input_error([&] { r.real("one", what); }, {"f.txt:1: expected point 3"});
  EXPECT_EQ(built, 1);
  test::expect_input_error([&] { r.integer("1.5", "the count"); },
                           {"f.txt:1: expected the count (an integer), got '1.5'"});
  test::expect_input_error([&] { r.integer("0", "the count", 1, 9); },
                           {"f.txt:1: the count is 0; expected 1 to 9"});
  test::expect_input_error([&] { r.real("1e999", "x"); }, {"f.txt:1:", "finite", "'1e999'"});
  test::expect_input_error([&] { r.real("", "x"); }, {"expected x (a finite number), got ''"});
  test::expect_input_error([&] { r.fail("custom"); }, {"f.txt:1: custom"});
}

TEST(GridTextReader, MissingFileNamesIt) {
  test::expect_input_error([] { read_grid_file("/nonexistent/x.msh"); },
                           {"cannot read grid file '/nonexistent/x.msh'"});
}

}  // namespace
}  // namespace oversea

// Checkpoint records: what is written is read back bit for bit, and any
// mismatch of layout or size is an error naming the file.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/BinaryStream.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(BinaryStream, RoundTripIsBitForBit) {
  BinaryWriter w;
  w.tag("state");
  w.value(std::int64_t{-42});
  const std::vector<double> v = {1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e300};
  w.vector(v);
  w.vector(std::vector<int>{});
  BinaryReader r(w.bytes(), "test.bin");
  r.expect_tag("state");
  EXPECT_EQ(r.value<std::int64_t>(), -42);
  std::vector<double> back(4);
  r.vector_into(back, "field");
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_EQ(std::memcmp(&back[i], &v[i], sizeof(double)), 0) << i;
  EXPECT_TRUE(r.vector<int>().empty());
  EXPECT_NO_THROW(r.expect_end());
}

TEST(BinaryStream, SizeMismatchNamesTheFileAndTheArray) {
  BinaryWriter w;
  w.vector(std::vector<double>(5, 1.0));
  BinaryReader r(w.bytes(), "cp/flow_rank0.bin");
  std::vector<double> wrong(6);
  try {
    r.vector_into(wrong, "pressure");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("cp/flow_rank0.bin"), std::string::npos) << m;
    EXPECT_NE(m.find("pressure has 5 entries, this run expects 6"), std::string::npos) << m;
  }
}

TEST(BinaryStream, TruncationAndWrongTagsAreErrors) {
  BinaryWriter w;
  w.tag("velocity");
  w.vector(std::vector<double>(10, 2.0));
  std::string bytes = w.bytes();
  bytes.resize(bytes.size() - 3);
  BinaryReader truncated(bytes, "a.bin");
  truncated.expect_tag("velocity");
  std::vector<double> v(10);
  EXPECT_THROW(truncated.vector_into(v, "u"), InputError);

  BinaryReader tagged(w.bytes(), "b.bin");
  EXPECT_THROW(tagged.expect_tag("pressure"), InputError);

  BinaryReader leftover(w.bytes(), "c.bin");
  leftover.expect_tag("velocity");
  EXPECT_THROW(leftover.expect_end(), InputError);
}

}  // namespace
}  // namespace oversea

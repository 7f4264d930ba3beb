// Free/fixed degrees of freedom by flag and by name.
#include <gtest/gtest.h>

#include "bodies/DofMask.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

TEST(DofMask, NamedMasksAndApply) {
  EXPECT_EQ(DofMask::all_free().n_free(), 6);
  const DofMask shp = DofMask::surge_heave_pitch();
  EXPECT_EQ(shp.n_free(), 3);
  EXPECT_TRUE(shp.is_free(0));
  EXPECT_FALSE(shp.is_free(1));
  EXPECT_TRUE(shp.is_free(4));
  const DofMask named = DofMask::from_names({"surge", "heave", "pitch"});
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(named.is_free(i), shp.is_free(i));
  Vec6 v;
  v << 1, 2, 3, 4, 5, 6;
  Vec6 expected;
  expected << 1, 0, 3, 0, 5, 0;
  EXPECT_EQ(shp.apply(v), expected);
  EXPECT_EQ(dof_names()[3], "roll");
}

TEST(DofMask, UnknownNameListsTheValidOnes) {
  try {
    DofMask::from_names({"surge", "heav"});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'heav'; valid: surge, sway, heave"), std::string::npos);
  }
}

}  // namespace
}  // namespace oversea

// The orphan limit: within it nothing happens; above it the error names each
// grid with orphans, its count, the first locations and, when given, the
// file that holds them all.
#include <gtest/gtest.h>

#include <string>

#include "assembly/Assemble.hpp"
#include "core/Error.hpp"

namespace oversea {
namespace {

OversetConnectivity two_orphans_on_grid_one() {
  OversetConnectivity c;
  c.statistics.resize(2);
  c.statistics[0].name = "background";
  c.statistics[1].name = "hull";
  c.statistics[1].n_orphan = 2;
  c.orphans.push_back({CellRef{1, 7}, Vec3(1.5, 0, 0)});
  c.orphans.push_back({CellRef{1, 9}, Vec3(2.5, 0, 0)});
  return c;
}

TEST(OrphanLimit, WithinTheLimitNothingHappens) {
  EXPECT_NO_THROW(check_orphan_limit(two_orphans_on_grid_one(), 2));
  EXPECT_NO_THROW(check_orphan_limit(OversetConnectivity{}, 0));
}

TEST(OrphanLimit, AboveItTheErrorSaysWhereAndHowMany) {
  try {
    check_orphan_limit(two_orphans_on_grid_one(), 1, "out/vtk/orphans.vtp");
    FAIL() << "no error above the limit";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("2 orphan cells"), std::string::npos) << m;
    EXPECT_NE(m.find("max_orphans (1)"), std::string::npos) << m;
    EXPECT_NE(m.find("grid 'hull': 2 orphans"), std::string::npos) << m;
    EXPECT_EQ(m.find("grid 'background'"), std::string::npos) << m;
    EXPECT_NE(m.find("cell 7 (1.5, 0, 0)"), std::string::npos) << m;
    EXPECT_NE(m.find("out/vtk/orphans.vtp"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace oversea

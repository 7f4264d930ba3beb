// Assembly throughput, for the record and not asserted on (unit tests are not
// timed). Run with
//   unit_assembly --gtest_also_run_disabled_tests --gtest_filter='*Timing*'
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "AssemblyTestGrids.hpp"
#include "assembly/Assemble.hpp"

namespace oversea {
namespace {

TEST(AssemblyTiming, DISABLED_FullAndHintedReassemblyPerMillionCells) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto background = test::box_grid(Vec3(-3, -3, -3), Vec3(3, 3, 3), 80, 80, 80);
  const auto shell = test::cubed_sphere_shell(0.5, 1.5, 24, 30);
  const SurfaceMesh sphere = test::sphere_surface(0.5, 48, 96);
  std::vector<OversetGrid> grids;
  grids.push_back(make_overset_grid("background", background->topology, background->geometry));
  grids.push_back(make_overset_grid("shell", shell->topology, shell->geometry, &sphere));
  grids[1].overset_patches = {"outer"};
  const auto t1 = std::chrono::steady_clock::now();
  const Real n_million = (background->topology.n_cells() + shell->topology.n_cells()) / Real(1e6);

  grids[1].transform = RigidTransform::from_euler(0.01, 0.02, 0.0, Vec3(0.013, -0.021, 0.017));
  const OversetConnectivity full = assemble(grids);
  grids[1].transform =
      RigidTransform::from_euler(0.0105, 0.0203, 0.0004, Vec3(0.015, -0.02, 0.019));
  const OversetConnectivity fresh = assemble(grids);
  const OversetConnectivity hinted = assemble(grids, {}, &full);
  EXPECT_EQ(fresh.status, hinted.status);
  std::printf(
      "[timing] %.3f M cells (setup incl. grid build %.2f s): full %.3f s = %.3f s/Mcell, "
      "fresh after motion %.3f s/Mcell, hinted re-assembly %.3f s = %.3f s/Mcell; "
      "receptors %d, orphans %zu\n",
      n_million, std::chrono::duration<double>(t1 - t0).count(), full.seconds,
      full.seconds / n_million, fresh.seconds / n_million, hinted.seconds,
      hinted.seconds / n_million, hinted.n_receptors(), hinted.orphans.size());
  for (const GridStatistics& s : hinted.statistics)
    std::printf("[timing]   %s: %d cells, %d field %d receptor %d hole, %.3f s\n", s.name.c_str(),
                s.n_cells, s.n_field, s.n_receptor, s.n_hole, s.seconds);
}

}  // namespace
}  // namespace oversea

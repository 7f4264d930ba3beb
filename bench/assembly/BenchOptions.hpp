#pragma once
// Command line of the assembly benchmark driver.

#include <string>
#include <vector>

#include "core/Types.hpp"

namespace oversea::bench {

/// What one run of oversea_assembly_bench does.
struct BenchOptions {
  /// Total cells aimed at; the grids' counts scale together to come closest.
  Index target_cells = 1200000;
  /// Orphans accepted over all grids and both assemblies; more fail the run.
  int max_orphans = 0;
  /// Translation of each moving body, in background cell sizes (along x).
  Real move_cells = 0.1;
  /// Rotation of each moving body about its centre [deg].
  Real rotate_deg = 0.2;
  /// Also assemble the moved grids without hints, to check that hints change
  /// the speed and not the answer.
  bool unhinted_check = true;
  /// Root the sail inside the hull (a wing–body junction) instead of 0.05 m
  /// clear of it; today's assembly leaves orphans there, so raise max_orphans.
  bool sail_junction = false;
  bool help = false;
};

/// Parses argv. Throws InputError naming the bad argument and the valid ones.
BenchOptions parse_bench_options(const std::vector<std::string>& args);

/// The --help text.
std::string bench_usage();

}  // namespace oversea::bench

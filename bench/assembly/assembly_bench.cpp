// Assembly benchmark of issue 4: full overset assembly and hinted re-assembly
// after a small rigid motion, of a ≥ 4-grid 3-D configuration, timed inside
// the program (grid generation excluded) and reported per million cells.
// bench/assembly/run.py repeats it; bench/README.md describes the case.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <exception>
#include <iostream>
#include <numbers>
#include <string>
#include <vector>

#include "BenchConfiguration.hpp"
#include "BenchOptions.hpp"
#include "assembly/Assemble.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"

namespace oversea::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Goals of issue 4, seconds per million cells on one core.
constexpr Real full_goal_s_per_mcell = 2.0;
constexpr Real reassembly_goal_s_per_mcell = 0.5;

Real seconds_since(Clock::time_point start) {
  return std::chrono::duration<Real>(Clock::now() - start).count();
}

// CPU time of this process [s]: on a shared machine it varies less than wall
// time, since time spent waiting for the core is not counted.
Real cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<Real>(t.tv_sec) + 1e-9 * static_cast<Real>(t.tv_nsec);
}

// Rotation by `angle` about unit `axis` through `centre`, then translation by
// `shift` (inertial frame).
RigidTransform motion_about(const Vec3& centre, const Vec3& axis, Real angle, const Vec3& shift) {
  RigidTransform m;
  m.rotation = Eigen::AngleAxisd(angle, axis.normalized());
  m.translation = centre + shift - m.rotation * centre;
  return m;
}

struct TimedAssembly {
  OversetConnectivity connectivity;
  Real seconds = 0;      ///< wall time around assemble() [s]
  Real cpu_seconds = 0;  ///< CPU time of the process during assemble() [s]
};

// `stage` names the assembly in errors (orphans above the limit, say).
TimedAssembly timed_assemble(const std::string& stage, const std::vector<OversetGrid>& grids,
                             const AssemblyOptions& options, const OversetConnectivity* hints) {
  TimedAssembly t;
  const Real cpu_start = cpu_seconds();
  const Clock::time_point start = Clock::now();
  try {
    t.connectivity = assemble(grids, options, hints);
  } catch (const InputError& e) {
    throw InputError(stage + ": " + e.what() + " (--max-orphans sets the limit)");
  }
  t.seconds = seconds_since(start);
  t.cpu_seconds = cpu_seconds() - cpu_start;
  return t;
}

long long as_count(Index n) {
  return static_cast<long long>(n);
}

Json assembly_json(const TimedAssembly& t, Real n_million) {
  Json j = Json::object();
  j["seconds"] = t.seconds;
  j["s_per_mcell"] = t.seconds / n_million;
  j["cpu_s"] = t.cpu_seconds;
  j["cpu_s_per_mcell"] = t.cpu_seconds / n_million;
  j["seconds_reported_by_assemble"] = t.connectivity.seconds;
  j["receptors"] = as_count(t.connectivity.n_receptors());
  j["orphans"] = static_cast<long long>(t.connectivity.orphans.size());
  j["indirect_donor_cases"] = static_cast<long long>(t.connectivity.indirect_donor_cases.size());
  Json grids = Json::array();
  for (const GridStatistics& s : t.connectivity.statistics) {
    Json g = Json::object();
    g["name"] = s.name;
    g["cells"] = as_count(s.n_cells);
    g["field"] = as_count(s.n_field);
    g["receptor"] = as_count(s.n_receptor);
    g["hole"] = as_count(s.n_hole);
    g["body_hole"] = as_count(s.n_body_hole);
    g["orphan"] = as_count(s.n_orphan);
    g["inverse_distance"] = as_count(s.n_inverse_distance);
    g["indirect_donor"] = as_count(s.n_indirect_donor);
    g["overlap_volume_m3"] = s.overlap_volume;
    g["seconds"] = s.seconds;
    grids.push_back(g);
  }
  j["grids"] = grids;
  return j;
}

// Cells whose status differs between two assemblies of the same grids.
Index status_differences(const OversetConnectivity& a, const OversetConnectivity& b) {
  Index n = 0;
  for (std::size_t g = 0; g < a.status.size(); ++g) {
    for (std::size_t c = 0; c < a.status[g].size(); ++c)
      n += a.status[g][c] != b.status[g][c];
  }
  return n;
}

long long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<long long>(u.ru_maxrss) * 1024;  // KiB on Linux
}

int run(const BenchOptions& o) {
  const Clock::time_point generation_start = Clock::now();
  const BenchConfiguration config = make_bench_configuration(
      resolution_for_cells(o.target_cells), o.sail_junction ? SailRoot::junction : SailRoot::gap);
  const Real generation_s = seconds_since(generation_start);
  const Index n_cells = config.n_cells();
  const Real n_million = static_cast<Real>(n_cells) / 1e6;

  // Cell locators and body trees are built once per grid for the whole run
  // (grids move rigidly), so they are timed apart from assembly.
  const Real preprocessing_cpu_start = cpu_seconds();
  const Clock::time_point preprocessing_start = Clock::now();
  std::vector<OversetGrid> grids;
  for (const auto& g : config.grids) {
    OversetGrid d = make_overset_grid(g->name, g->topology, g->geometry,
                                      g->body_surface ? &*g->body_surface : nullptr);
    d.transform = g->placement;
    d.overset_patches = g->overset_patches;
    d.wall_patches = g->wall_patches;
    grids.push_back(std::move(d));
  }
  const Real preprocessing_s = seconds_since(preprocessing_start);
  const Real preprocessing_cpu_s = cpu_seconds() - preprocessing_cpu_start;

  AssemblyOptions options;
  options.max_orphans = o.max_orphans;
  const TimedAssembly full = timed_assemble("full assembly", grids, options, nullptr);

  // Hull and sail pitch about the hull's centre and the sphere yaws about its
  // own, each also shifting by move_cells background cells.
  const Real h = config.background_spacing;
  const Real angle = o.rotate_deg * std::numbers::pi / 180;
  const RigidTransform hull_motion = motion_about(config.hull_centre, Vec3::UnitY(), angle,
                                                  o.move_cells * h * Vec3(1, 0, 0.5).normalized());
  const RigidTransform sphere_motion = motion_about(
      config.sphere_centre, Vec3::UnitZ(), angle, o.move_cells * h * Vec3(-0.5, 1, 0).normalized());
  int n_moved = 0;
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const RigidBody b = config.grids[g]->moved_by;
    if (b == RigidBody::none)
      continue;
    grids[g].transform = (b == RigidBody::hull ? hull_motion : sphere_motion) * grids[g].transform;
    ++n_moved;
  }
  const TimedAssembly moved =
      timed_assemble("re-assembly after the motion", grids, options, &full.connectivity);

  Json j = Json::object();
  j["benchmark"] = "assembly";
  j["target_cells"] = as_count(o.target_cells);
  j["cells"] = as_count(n_cells);
  j["n_grids"] = static_cast<int>(grids.size());
  j["resolution_factor"] = config.resolution.factor;
  j["sail_root"] = o.sail_junction ? "junction" : "gap";
  Json cells = Json::object();
  for (const auto& g : config.grids)
    cells[g->name] = as_count(g->topology.n_cells());
  j["cells_per_grid"] = cells;
  Json motion = Json::object();
  motion["moved_grids"] = n_moved;
  motion["background_spacing_m"] = h;
  motion["translation_m"] = o.move_cells * h;
  motion["translation_cells"] = o.move_cells;
  motion["rotation_deg"] = o.rotate_deg;
  j["motion"] = motion;
  j["generation_s"] = generation_s;
  j["preprocessing_s"] = preprocessing_s;
  j["preprocessing_s_per_mcell"] = preprocessing_s / n_million;
  j["preprocessing_cpu_s"] = preprocessing_cpu_s;
  j["full"] = assembly_json(full, n_million);
  j["reassembly"] = assembly_json(moved, n_million);
  j["receptor_change"] =
      as_count(moved.connectivity.n_receptors() - full.connectivity.n_receptors());
  if (o.unhinted_check) {
    const TimedAssembly fresh =
        timed_assemble("unhinted assembly after the motion", grids, options, nullptr);
    j["unhinted_after_motion"] = assembly_json(fresh, n_million);
    j["hinted_vs_unhinted_status_differences"] =
        as_count(status_differences(moved.connectivity, fresh.connectivity));
  }
  Json goals = Json::object();
  goals["full_s_per_mcell"] = full_goal_s_per_mcell;
  goals["reassembly_s_per_mcell"] = reassembly_goal_s_per_mcell;
  goals["full_met"] = full.seconds / n_million <= full_goal_s_per_mcell;
  goals["reassembly_met"] = moved.seconds / n_million <= reassembly_goal_s_per_mcell;
  j["goals"] = goals;
  j["max_orphans"] = o.max_orphans;
  j["peak_rss_bytes"] = peak_rss_bytes();
  // Flushed before the summary line, so a log of both streams holds the JSON whole.
  std::cout << j.dump(2) << std::endl;

  std::fprintf(stderr,
               "assembly bench: %.3f M cells, %zu grids: full %.3f s (%.3f s/M cells, goal %.1f), "
               "re-assembly %.3f s (%.3f s/M cells, goal %.1f); receptors %d -> %d, orphans %zu, "
               "%zu; search structures %.3f s, generation %.2f s\n",
               n_million, grids.size(), full.seconds, full.seconds / n_million,
               full_goal_s_per_mcell, moved.seconds, moved.seconds / n_million,
               reassembly_goal_s_per_mcell, full.connectivity.n_receptors(),
               moved.connectivity.n_receptors(), full.connectivity.orphans.size(),
               moved.connectivity.orphans.size(), preprocessing_s, generation_s);
  return 0;
}

}  // namespace
}  // namespace oversea::bench

int main(int argc, char** argv) {
  using namespace oversea;
  try {
    const bench::BenchOptions options =
        bench::parse_bench_options(std::vector<std::string>(argv + 1, argv + argc));
    if (options.help) {
      std::cout << bench::bench_usage();
      return 0;
    }
    return bench::run(options);
  } catch (const Error& e) {
    std::cerr << "oversea_assembly_bench: " << e.what() << '\n';
    return static_cast<int>(e.status());
  } catch (const std::exception& e) {
    std::cerr << "oversea_assembly_bench: internal error: " << e.what() << '\n';
    return static_cast<int>(ExitStatus::internal);
  }
}

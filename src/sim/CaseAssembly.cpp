#include "sim/CaseAssembly.hpp"

#include <limits>
#include <sstream>

#include "assembly/Assemble.hpp"
#include "sim/VtkWriter.hpp"

namespace oversea {

bool needs_assembly(const std::vector<ComponentGrid>& grids) {
  // A lone grid with overset patches has nothing to take values from: it is
  // meshed as it is (a component shown on its own) and refused by the flow.
  return grids.size() > 1;
}

AssemblyOptions read_assembly_options(const CaseSection& root) {
  AssemblyOptions o;
  if (auto s = root.optional_section("assembly")) {
    o.fringe_layers = s->optional<int>("fringe_layers", o.fringe_layers, Range::between(1, 4));
    o.max_orphans = s->optional<int>("max_orphans", o.max_orphans, Range::non_negative());
    o.implicit_hole_cutting = s->optional<bool>("implicit_hole_cutting", o.implicit_hole_cutting);
    o.volume_ratio_margin = s->optional<double>("volume_ratio_margin", o.volume_ratio_margin,
                                                Range::between(0.01, 1.0));
    o.interpolation_degree =
        s->choice("interpolation", {"linear", "quadratic"}, "linear") == "quadratic" ? 2 : 1;
    o.contact_clearance =
        s->optional<double>("contact_clearance", o.contact_clearance, Range::non_negative());
    s->finish();
  }
  return o;
}

std::unique_ptr<CaseAssembly> assemble_case(const std::vector<ComponentGrid>& grids,
                                            const AssemblyOptions& options, Log& log,
                                            const std::filesystem::path& orphan_file) {
  auto a = std::make_unique<CaseAssembly>();
  for (const ComponentGrid& g : grids) {
    OversetGrid d = make_overset_grid(g.name, g.topology, g.geometry,
                                      g.body_surface ? &*g.body_surface : nullptr);
    d.transform = g.transform;
    d.priority = g.priority;
    for (std::size_t p = 0; p < g.patches.size(); ++p) {
      if (g.patches[p].type == "overset")
        d.overset_patches.push_back(g.topology.patches[p].name);
      if (g.patches[p].type == "wall")
        d.wall_patches.push_back(g.topology.patches[p].name);
    }
    a->descriptors.push_back(std::move(d));
  }
  AssemblyOptions unlimited = options;
  unlimited.max_orphans = std::numeric_limits<int>::max();
  a->connectivity = assemble(a->descriptors, unlimited);
  for (const GridStatistics& s : a->connectivity.statistics) {
    std::ostringstream line;
    line << "assembly: grid '" << s.name << "': " << s.n_field << " field, " << s.n_receptor
         << " receptor, " << s.n_hole << " hole (" << s.n_body_hole << " inside bodies), "
         << s.n_orphan << " orphan cells; overlap " << s.overlap_volume << " m^3";
    if (s.n_inverse_distance > 0)
      line << "; " << s.n_inverse_distance << " receptors with inverse-distance weights";
    if (s.n_indirect_donor > 0)
      line << "; " << s.n_indirect_donor << " receptors from field cells around a non-field cell";
    if (s.n_near_donor > 0)
      line << "; " << s.n_near_donor << " receptors just outside another grid's wall cells";
    log.info(line.str());
  }
  log.info("assembly: " + std::to_string(a->connectivity.n_receptors()) + " receptors, " +
           std::to_string(a->connectivity.orphans.size()) + " orphans in " +
           std::to_string(a->connectivity.seconds) + " s");
  std::string where_written;
  if (!a->connectivity.orphans.empty() && !orphan_file.empty()) {
    std::vector<Vec3> centres;
    std::vector<int> grid, cell;
    for (const auto& o : a->connectivity.orphans) {
      centres.push_back(o.location);
      grid.push_back(o.cell.grid);
      cell.push_back(static_cast<int>(o.cell.cell));
    }
    std::filesystem::create_directories(orphan_file.parent_path());
    write_points_vtp(orphan_file, centres, {{"grid", grid}, {"cell", cell}});
    where_written = orphan_file.string();
    log.info("assembly: orphan cells written to " + where_written);
  }
  check_orphan_limit(a->connectivity, options.max_orphans, where_written);
  return a;
}

Json assembly_json(const CaseAssembly& assembly) {
  Json j = Json::object();
  Json grids = Json::array();
  for (const GridStatistics& s : assembly.connectivity.statistics) {
    Json g = Json::object();
    g["name"] = s.name;
    g["field"] = static_cast<long long>(s.n_field);
    g["receptor"] = static_cast<long long>(s.n_receptor);
    g["hole"] = static_cast<long long>(s.n_hole);
    g["body_hole"] = static_cast<long long>(s.n_body_hole);
    g["orphan"] = static_cast<long long>(s.n_orphan);
    g["inverse_distance"] = static_cast<long long>(s.n_inverse_distance);
    g["indirect_donor"] = static_cast<long long>(s.n_indirect_donor);
    g["near_donor"] = static_cast<long long>(s.n_near_donor);
    g["overlap_volume"] = s.overlap_volume;
    g["seconds"] = s.seconds;
    grids.push_back(g);
  }
  j["grids"] = grids;
  j["receptors"] = static_cast<long long>(assembly.connectivity.n_receptors());
  j["orphans"] = static_cast<long long>(assembly.connectivity.orphans.size());
  j["seconds"] = assembly.connectivity.seconds;
  return j;
}

}  // namespace oversea

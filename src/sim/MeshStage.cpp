#include "sim/MeshStage.hpp"

#include <cstdio>
#include <sstream>

#include "mesh/MeshQuality.hpp"
#include "mesh/Partition.hpp"
#include "sim/VtkWriter.hpp"

namespace oversea {
namespace {

std::string format(const char* fmt, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, value);
  return buf;
}

// Quality fields of the owned cells of a local mesh, taken from the global ones.
CellFields quality_fields(const LocalMesh& local, const CellQuality& q, const MeshGeometry& g,
                          int rank) {
  const MeshTopology& t = local.topology;
  std::vector<double> volume, ortho, skew, aspect, closed;
  std::vector<int> owner_rank(t.n_owned_cells, rank);
  for (Index c = 0; c < t.n_owned_cells; ++c) {
    const auto id = static_cast<std::size_t>(t.cell_global_ids[c]);
    volume.push_back(g.cell_volume[id]);
    ortho.push_back(q.non_orthogonality_deg[id]);
    skew.push_back(q.skewness[id]);
    aspect.push_back(q.aspect_ratio[id]);
    closed.push_back(q.closedness[id]);
  }
  CellFields f(t.n_owned_cells);
  f.add_scalar("volume", volume);
  f.add_scalar("non_orthogonality_deg", ortho);
  f.add_scalar("skewness", skew);
  f.add_scalar("aspect_ratio", aspect);
  f.add_scalar("closedness", closed);
  f.add_integer("rank", owner_rank);
  return f;
}

}  // namespace

Json mesh_grids(const std::vector<ComponentGrid>& grids, const OutputDirectory& out, bool write_vtk,
                const Communicator& comm, Log& log, const CaseAssembly* assembly) {
  Json result = Json::array();
  PvdCollection grid_series, body_series;
  for (std::size_t gi = 0; gi < grids.size(); ++gi) {
    const ComponentGrid& grid = grids[gi];
    // Every rank holds the whole grid, so the check and the statistics are the
    // same everywhere and an error is raised on all ranks alike (no hang).
    const CellQuality q = cell_quality(grid.topology, grid.geometry);
    check_mesh(grid.name, grid.topology, grid.geometry, q);
    const MeshQualityStats s = quality_stats(grid.topology, grid.geometry, q);

    std::ostringstream line;
    line << "grid '" << grid.name << "' (" << grid.generator << "): " << s.n_cells << " cells, "
         << s.n_faces << " faces, " << grid.topology.n_points() << " points";
    log.info(line.str());
    for (const auto& note : grid.notes)
      log.info("  " + note);
    for (std::size_t p = 0; p < grid.topology.patches.size(); ++p) {
      log.info("  patch " + grid.topology.patches[p].name + ": " +
               std::to_string(grid.topology.patches[p].n_faces) + " faces, type " +
               grid.patches[p].type);
    }
    // The centroid of the enclosed volume, the centre of buoyancy of a
    // submerged body, in the inertial frame.
    const Vec3 centre = grid.body_surface
                            ? grid.transform.apply_to_point(grid.body_surface->enclosed_centroid())
                            : Vec3::Zero();
    if (grid.body_surface) {
      log.info("  body surface: volume " + format("%.6g", grid.body_surface->enclosed_volume()) +
               " m^3, area " + format("%.6g", grid.body_surface->area()) +
               " m^2 (the closed surface), centre of volume (" + format("%.6g", centre.x()) + ", " +
               format("%.6g", centre.y()) + ", " + format("%.6g", centre.z()) + ") m");
    }
    log.info("  volume " + format("%.6g", s.total_volume) + " m^3, cell volume " +
             format("%.3g", s.min_volume) + " .. " + format("%.3g", s.max_volume) + " m^3");
    log.info("  non-orthogonality max " + format("%.2f", s.max_non_orthogonality_deg) +
             " deg, mean " + format("%.2f", s.mean_non_orthogonality_deg) + " deg; skewness max " +
             format("%.3f", s.max_skewness) + "; aspect ratio max " +
             format("%.1f", s.max_aspect_ratio) + "; closedness max " +
             format("%.1e", s.max_closedness));

    Json j = Json::object();
    j["name"] = grid.name;
    j["generator"] = grid.generator;
    j["cells"] = static_cast<long long>(s.n_cells);
    j["faces"] = static_cast<long long>(s.n_faces);
    j["internal_faces"] = static_cast<long long>(s.n_internal_faces);
    j["points"] = static_cast<long long>(grid.topology.n_points());
    Json patches = Json::array();
    for (std::size_t p = 0; p < grid.topology.patches.size(); ++p) {
      Json pj = Json::object();
      pj["name"] = grid.topology.patches[p].name;
      pj["type"] = grid.patches[p].type;
      pj["faces"] = static_cast<long long>(grid.topology.patches[p].n_faces);
      patches.push_back(pj);
    }
    j["patches"] = patches;
    j["volume"] = s.total_volume;
    j["min_cell_volume"] = s.min_volume;
    j["max_cell_volume"] = s.max_volume;
    j["max_non_orthogonality_deg"] = s.max_non_orthogonality_deg;
    j["mean_non_orthogonality_deg"] = s.mean_non_orthogonality_deg;
    j["max_skewness"] = s.max_skewness;
    j["max_aspect_ratio"] = s.max_aspect_ratio;
    j["max_closedness"] = s.max_closedness;
    if (grid.body_surface) {
      Json b = Json::object();
      b["triangles"] = static_cast<long long>(grid.body_surface->triangles.size());
      b["volume"] = grid.body_surface->enclosed_volume();
      b["area"] = grid.body_surface->area();
      b["closed"] = grid.body_surface->is_closed_and_oriented();
      Json c = Json::array();
      for (int d = 0; d < 3; ++d)
        c.push_back(centre[d]);
      b["centre_of_volume"] = c;
      j["body_surface"] = b;
    }
    Json notes = Json::array();
    for (const auto& note : grid.notes)
      notes.push_back(note);
    j["notes"] = notes;

    // Distribute over the ranks and write this rank's piece.
    const auto cell_rank = partition_rcb(grid.geometry.cell_centre, comm.size());
    const LocalMesh local =
        extract_local_mesh(grid.topology, grid.geometry, cell_rank, comm.rank());
    j["cells_per_rank_max"] = comm.max(static_cast<double>(local.topology.n_owned_cells));
    if (write_vtk) {
      CellFields fields = quality_fields(local, q, grid.geometry, comm.rank());
      if (assembly) {
        const std::vector<int> iblank = assembly->connectivity.iblank_of(static_cast<int>(gi));
        std::vector<double> mine(local.topology.n_owned_cells);
        for (Index c = 0; c < local.topology.n_owned_cells; ++c)
          mine[c] = iblank[local.topology.cell_global_ids[c]];
        fields.add_scalar("iblank", std::move(mine));
      }
      const auto points = transform_points(local.topology.points, grid.transform);
      std::string index_file;
      if (comm.size() == 1) {
        index_file = grid.name + ".vtu";
        write_grid_vtu(out.vtk() / index_file, local.topology, points, fields);
      } else {
        const std::string piece = grid.name + "_rank" + std::to_string(comm.rank()) + ".vtu";
        write_grid_vtu(out.vtk() / piece, local.topology, points, fields);
        index_file = grid.name + ".pvtu";
        if (comm.rank() == 0) {
          std::vector<std::string> pieces;
          for (int r = 0; r < comm.size(); ++r)
            pieces.push_back(grid.name + "_rank" + std::to_string(r) + ".vtu");
          write_pvtu(out.vtk() / index_file, pieces, fields);
        }
      }
      grid_series.add(0.0, index_file, static_cast<int>(gi));
      if (grid.body_surface && comm.rank() == 0) {
        const std::string body_file = grid.name + "_body.vtp";
        write_surface_vtp(out.vtk() / body_file, *grid.body_surface,
                          transform_points(grid.body_surface->points, grid.transform));
        body_series.add(0.0, body_file, static_cast<int>(gi));
      }
    }
    result.push_back(j);
  }
  if (write_vtk && comm.rank() == 0) {
    grid_series.write(out.vtk() / "grids.pvd");
    body_series.write(out.vtk() / "bodies.pvd");
  }
  comm.barrier();
  return result;
}

}  // namespace oversea

#include "sim/Commands.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/CaseFile.hpp"
#include "core/Error.hpp"
#include "linalg/LinearSolver.hpp"
#include "sim/BodyContact.hpp"
#include "sim/BuildInfo.hpp"
#include "sim/CaseAssembly.hpp"
#include "sim/ComponentGrid.hpp"
#include "sim/DemoCase.hpp"
#include "sim/FlowCase.hpp"
#include "sim/FlowRun.hpp"
#include "sim/FrameComparison.hpp"
#include "sim/LightBodyComparison.hpp"
#include "sim/ManoeuvreCase.hpp"
#include "sim/ManoeuvreRun.hpp"
#include "sim/ManufacturedSolution.hpp"
#include "sim/MeshStage.hpp"
#include "sim/OutputDirectory.hpp"
#include "sim/TaylorGreen.hpp"

namespace oversea {
namespace {

enum class Mode { mesh, run, check, demo };

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::mesh:
      return "mesh";
    case Mode::run:
      return "run";
    case Mode::check:
      return "check";
    case Mode::demo:
      return "demo";
  }
  return "?";
}

// The clearance between every two bodies as placed (an FCL distance query
// between their triangulations; a body of several grids, a hull and its
// sail, counts its closest surface), logged and put in the summary; returns
// the smallest.
Real report_clearances(const BodyContact& contact, const std::vector<RigidTransform>& placement,
                       Json& summary, Log& log) {
  const std::vector<Real> c = contact.clearances(placement);  // per pair of bodies
  Json pairs = Json::array();
  Real smallest = std::numeric_limits<Real>::infinity();
  for (std::size_t k = 0; k < c.size(); ++k) {
    const std::string name = contact.first(k) + " to " + contact.second(k);
    const Real clearance = c[k];
    std::ostringstream line;
    line.precision(6);
    line << "clearance " << name << ": " << clearance
         << " m (distance between the bodies' surface triangulations)";
    log.info(line.str());
    Json j = Json::object();
    j["bodies"] = name;
    j["clearance_m"] = clearance;
    pairs.push_back(j);
    smallest = std::min(smallest, clearance);
  }
  summary["clearances"] = pairs;
  return smallest;
}

// Top-level keys of a case in this version, read into this small struct.
struct CaseHeader {
  std::string name;
  std::string description;
  bool write_vtk = true;
  int vtk_interval = 0;         ///< flow fields every N steps (0: at the end only)
  int checkpoint_interval = 0;  ///< checkpoints every N steps (0: at the end only)
};

CaseHeader read_header(const CaseSection& root, const std::string& fallback_name) {
  CaseHeader h;
  h.name = root.optional<std::string>("name", fallback_name);
  h.description = root.optional<std::string>("description", "");
  if (auto output = root.optional_section("output")) {
    h.write_vtk = output->optional<bool>("vtk", true);
    h.vtk_interval = output->optional<int>("interval", 0, Range::non_negative());
    h.checkpoint_interval = output->optional<int>("checkpoint_interval", 0, Range::non_negative());
    output->finish();
  }
  return h;
}

void log_banner(Log& log, const Communicator& comm, Mode mode, const std::string& case_label) {
  std::ostringstream libs;
  for (const auto& [name, version] : library_versions())
    libs << name << ' ' << version << "; ";
  log.info("oversea " + oversea_version() + " " + mode_name(mode) + " " + case_label + " on " +
           std::to_string(comm.size()) + " rank(s)");
  log.info("built with " + libs.str());
}

// The case's grids refined by 2^k in every direction that has more than one
// cell (k = 0 … levels − 1), generated from the same case with the cell
// counts overridden. Only Cartesian boxes can be refined this way so far
// (their `distortion` maps every level alike, so a distorted box is a
// curvilinear grid refined).
std::vector<std::vector<ComponentGrid>> refined_levels(const CaseDocument& doc,
                                                       const CaseSection& root,
                                                       std::vector<ComponentGrid>& base,
                                                       int levels) {
  const std::vector<CaseSection> grid_sections = root.sections("grids");
  for (std::size_t g = 0; g < base.size(); ++g) {
    if (base[g].generator != "cartesian-box") {
      throw InputError(grid_sections[g].where("generator") +
                       ": verification: a manufactured-solution study refines cartesian-box "
                       "grids only; grid '" +
                       base[g].name + "' is a " + base[g].generator);
    }
  }
  // Stretching is refined with the grid so the levels map the same way: a
  // geometric ratio r becomes r^(1/2^k), an end-cell size h becomes h/2^k.
  struct Stretch {
    std::string axis, key;
    double value;
    bool is_ratio;
  };
  std::vector<std::vector<int>> cells(base.size());
  std::vector<std::vector<Stretch>> stretches(base.size());
  for (std::size_t g = 0; g < base.size(); ++g) {
    const CaseSection generator = grid_sections[g].section("generator");
    cells[g] = generator.required<std::vector<int>>("cells");
    if (auto st = generator.optional_section("stretching")) {
      for (const std::string axis : {"x", "y", "z"}) {
        if (auto a = st->optional_section(axis)) {
          if (a->has("growth_ratio"))
            stretches[g].push_back(
                {axis, "growth_ratio", a->required<double>("growth_ratio"), true});
          if (a->has("first_cell_height")) {
            stretches[g].push_back(
                {axis, "first_cell_height", a->required<double>("first_cell_height"), false});
          }
        }
      }
    }
  }
  std::vector<std::vector<ComponentGrid>> out;
  out.push_back(std::move(base));
  for (int k = 1; k < levels; ++k) {
    std::vector<std::string> overrides;
    for (std::size_t g = 0; g < cells.size(); ++g) {
      std::ostringstream set;
      set << "grids." << g << ".generator.cells=[";
      for (std::size_t d = 0; d < cells[g].size(); ++d)
        set << (d ? "," : "") << (cells[g][d] > 1 ? cells[g][d] << k : cells[g][d]);
      set << "]";
      overrides.push_back(set.str());
      for (const Stretch& st : stretches[g]) {
        std::ostringstream o;
        o.precision(17);
        const double factor = std::pow(2.0, k);
        o << "grids." << g << ".generator.stretching." << st.axis << "." << st.key << "="
          << (st.is_ratio ? std::pow(st.value, 1.0 / factor) : st.value / factor);
        overrides.push_back(o.str());
      }
    }
    const CaseDocument refined = CaseDocument::parse(doc.dump(), root.file(), overrides);
    out.push_back(read_component_grids(refined.root()));
  }
  return out;
}

// What every run does first: the log file, the effective case, the banner,
// and the summary's first keys (status "running" until it ends).
Json start_run(Mode mode, const CaseDocument& doc, const CaseHeader& header,
               const std::string& case_label, const OutputDirectory& out, const Communicator& comm,
               Log& log) {
  if (comm.rank() == 0) {
    log.open_file(out.log());
    write_file_atomically(out.effective_case(), doc.dump());
  }
  log_banner(log, comm, mode, case_label);
  log.info("case '" + header.name + "'" +
           (header.description.empty() ? "" : ": " + header.description));
  log.info("output directory " + out.root().string());
  Json summary = Json::object();
  summary["oversea_version"] = oversea_version();
  summary["command"] = mode_name(mode);
  summary["case"] = header.name;
  summary["case_file"] = case_label;
  summary["ranks"] = comm.size();
  summary["status"] = "running";
  return summary;
}

// A fast-mode case: one submarine, coefficient loads, no grids (issue 8).
// Its outputs are a CFD run's: log, effective case, history, summary, VTK.
int execute_manoeuvre(Mode mode, const CaseDocument& doc, const CaseHeader& header,
                      const std::string& case_label, const CommandArguments& args,
                      const Communicator& comm, Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const CaseSection root = doc.root();
  const ManoeuvreCase mc = read_manoeuvre_case(
      root, mode == Mode::demo ? std::filesystem::path(".") : args.case_file.parent_path());
  root.finish();
  if (mode == Mode::check) {
    log.info("case " + case_label + " is valid: fast mode, submarine '" + mc.options.name + "', " +
             std::to_string(mc.steps) + " steps");
    return 0;
  }
  if (mode == Mode::mesh)
    throw InputError(case_label +
                     ": a fast-mode case (hydrodynamics: coefficients) has no grids "
                     "to mesh; use oversea run");
  if (args.restart || args.stop_after > 0)
    throw InputError(
        "--restart/--stop-after: a fast-mode run takes seconds and keeps no "
        "checkpoint; run it from the start");
  const std::filesystem::path out_path =
      args.out ? *args.out : std::filesystem::path("out") / header.name;
  const OutputDirectory out(out_path, comm.rank() == 0);
  if (comm.rank() != 0)
    return 0;  // one body, no flow: rank 0 does it all
  Json summary = start_run(mode, doc, header, case_label, out, comm, log);
  summary["solver"] = "none: fast mode, loads from the coefficient model";
  summary["cells_total"] = 0;
  try {
    summary["manoeuvre"] = run_manoeuvre(mc, out, header.write_vtk, log);
    summary["wall_time_s"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary["status"] = "ok";
    out.write_summary(summary);
  } catch (const Error& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["exit_status"] = static_cast<int>(e.status());
    out.write_summary(summary);
    throw;
  }
  return 0;
}

int execute(Mode mode, const CaseDocument& doc, const std::string& case_label,
            const std::string& fallback_name, const CommandArguments& args,
            const Communicator& comm, Log& log) {
  const auto start = std::chrono::steady_clock::now();
  const CaseSection root = doc.root();
  const CaseHeader header = read_header(root, fallback_name);
  if (is_fast_mode(root))
    return execute_manoeuvre(mode, doc, header, case_label, args, comm, log);
  std::vector<ComponentGrid> grids = read_component_grids(root);
  const AssemblyOptions assembly_options = read_assembly_options(root);
  std::optional<FlowCase> flow;
  if (has_flow(root))
    flow = read_flow_case(root);
  root.finish();

  std::int64_t cells_total = 0;
  for (const auto& g : grids)
    cells_total += g.topology.n_cells();
  const std::size_t n_grids = grids.size();

  if (mode == Mode::check) {
    // PETSc judges the solver options; build the solvers once to ask it.
    if (flow) {
      const LinearSolver pressure(comm, "pressure", flow->pressure_solver, "solver.pressure");
      const LinearSolver momentum(comm, "momentum", flow->momentum_solver, "solver.momentum");
    }
    log.info("case " + case_label + " is valid: " + std::to_string(grids.size()) + " grid(s), " +
             std::to_string(cells_total) + " cells");
    return 0;
  }

  const std::filesystem::path out_path =
      args.out ? *args.out : std::filesystem::path("out") / header.name;
  const OutputDirectory out(out_path, comm.rank() == 0);
  comm.barrier();
  Json summary = start_run(mode, doc, header, case_label, out, comm, log);
  try {
    {
      // Bodies that start in contact: before the assembly, which would
      // only see orphans between them.
      std::vector<RigidTransform> placement;
      for (const ComponentGrid& g : grids)
        placement.push_back(g.transform);
      const BodyContact contact(
          grids, body_labels(grids, flow ? flow->bodies : std::vector<FreeBodySpec>{}));
      contact.require_apart(placement, assembly_options.contact_clearance);
      if (contact.n_pairs() > 0)
        summary["clearance_m"] = report_clearances(contact, placement, summary, log);
    }
    std::unique_ptr<CaseAssembly> assembly;
    if (needs_assembly(grids)) {
      assembly =
          assemble_case(grids, assembly_options, log,
                        header.write_vtk ? out.vtk() / "orphans.vtp" : std::filesystem::path{});
      summary["assembly"] = assembly_json(*assembly);
      summary["orphans_total"] = static_cast<long long>(assembly->connectivity.orphans.size());
      summary["assembly_time_s"] = assembly->connectivity.seconds;
    }
    Json grid_json = mesh_grids(grids, out, header.write_vtk, comm, log, assembly.get());
    summary["cells_total"] = static_cast<long long>(cells_total);
    summary["grids"] = grid_json;
    if (args.restart && flow && flow->verification &&
        (flow->verification->type == "manufactured-solution" ||
         flow->verification->type == "taylor-green")) {
      throw InputError("--restart: a " + flow->verification->type +
                       " study solves a sequence of grids afresh and has no checkpoint");
    }
    if (args.restart && !flow)
      throw InputError("--restart: the case has no flow section, so there is nothing to restart");
    if (flow && flow->verification &&
        (flow->verification->type == "manufactured-solution" ||
         flow->verification->type == "taylor-green")) {
      for (const ComponentGrid& g : grids) {
        if (g.motion) {
          throw InputError("grid '" + g.name + "': motion: a " + flow->verification->type +
                           " study solves fixed grids; remove the motion");
        }
      }
    }
    if (mode != Mode::mesh && flow && flow->verification &&
        flow->verification->type == "manufactured-solution") {
      summary["flow"] = run_manufactured_solution(
          refined_levels(doc, root, grids, flow->verification->levels), *flow, assembly_options,
          comm, log, header.write_vtk ? out.vtk() : std::filesystem::path{});
      summary["solver"] = "SIMPLE";
    } else if (mode != Mode::mesh && flow && flow->verification &&
               flow->verification->type == "taylor-green") {
      if (grids.size() != 1)
        throw InputError("a Taylor-Green study runs on one grid");
      summary["flow"] =
          run_taylor_green(grids.front(), *flow, flow->verification->levels, comm, log);
      summary["solver"] = "PIMPLE";
    } else if (mode != Mode::mesh && flow) {
      const std::filesystem::path case_dir =
          mode == Mode::demo ? std::filesystem::path(".") : args.case_file.parent_path();
      FlowRunOptions options;
      options.case_directory = case_dir;
      options.write_vtk = header.write_vtk;
      options.vtk_interval = header.vtk_interval;
      options.checkpoint_interval = header.checkpoint_interval;
      options.restart_from = args.restart;
      options.stop_after = args.stop_after;
      const bool comparison =
          flow->verification && (flow->verification->type == "light-body" ||
                                 flow->verification->type == "frame-comparison");
      if (comparison && (args.restart || args.stop_after > 0)) {
        throw InputError("verification.type " + flow->verification->type +
                         " compares two runs made side by side, which a checkpoint does not "
                         "hold: run it from the start, without --restart or --stop-after");
      }
      options.assembly = assembly.get();
      options.assembly_options = assembly_options;
      if (flow->verification && flow->verification->type == "light-body")
        summary["flow"] = run_light_body_comparison(grids, *flow, options, out, comm, log);
      else if (flow->verification && flow->verification->type == "frame-comparison")
        summary["flow"] = run_frame_comparison(std::move(grids), *flow, options, out, comm, log);
      else
        summary["flow"] = run_flow(std::move(grids), *flow, options, out, comm, log);
      if (args.restart)
        summary["restarted_from"] = args.restart->string();
      summary["solver"] = flow->pimple.steady ? "SIMPLE" : "PIMPLE";
    } else if (mode != Mode::mesh) {
      summary["solver"] =
          "none: the case has no flow section, so only the grids were built and written";
      log.warn(
          "the case has no flow section: the grids were built and written, nothing was solved");
    }
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    summary["wall_time_s"] = comm.max(wall);
    summary["status"] = "ok";
    log.info("total " + std::to_string(cells_total) + " cells in " + std::to_string(n_grids) +
             " grid(s); wall time " + std::to_string(comm.max(wall)) + " s");
    if (comm.rank() == 0)
      out.write_summary(summary);
  } catch (const Error& e) {
    summary["status"] = "failed";
    summary["error"] = e.what();
    summary["exit_status"] = static_cast<int>(e.status());
    if (comm.rank() == 0)
      out.write_summary(summary);
    throw;
  }

  if (mode == Mode::demo && comm.rank() == 0) {
    // Plots come from the post-processing scripts (Python, matplotlib + vtk);
    // a machine without them still gets the VTK files and the summary.
    std::vector<std::string> scripts = {"plot_mesh_quality.py"};
    if (std::filesystem::exists(out.root() / "history.csv"))
      scripts.push_back("plot_history.py");
    bool plotted = true;
    for (const std::string& script : scripts) {
      const std::string command =
          OVERSEA_PYTHON " \"" OVERSEA_POST_DIR "/" + script + "\" \"" + out.root().string() + "\"";
      if (std::system(command.c_str()) != 0) {
        plotted = false;
        log.warn("plotting failed (" + command + "); the VTK files and summary.json are complete");
      }
    }
    if (plotted)
      log.info("plots written to " + (out.root() / "plots").string());
  }
  return 0;
}

int case_command(Mode mode, const CommandArguments& args, const Communicator& comm, Log& log) {
  const CaseDocument doc = CaseDocument::load(args.case_file, args.overrides);
  return execute(mode, doc, args.case_file.string(), args.case_file.stem().string(), args, comm,
                 log);
}

}  // namespace

int mesh_command(const CommandArguments& args, const Communicator& comm, Log& log) {
  return case_command(Mode::mesh, args, comm, log);
}

int run_command(const CommandArguments& args, const Communicator& comm, Log& log) {
  return case_command(Mode::run, args, comm, log);
}

int check_command(const CommandArguments& args, const Communicator& comm, Log& log) {
  return case_command(Mode::check, args, comm, log);
}

int demo_command(const CommandArguments& args, const Communicator& comm, Log& log) {
  const CaseDocument doc =
      CaseDocument::parse(demo_case_text(), "<built-in demo case>", args.overrides);
  return execute(Mode::demo, doc, "<built-in demo case>", "demo", args, comm, log);
}

std::string demo_case_text() {
  return k_demo_case_yaml;
}

}  // namespace oversea

#include "sim/FlowCheckpoint.hpp"

#include <fstream>
#include <sstream>

#include "core/AtomicFile.hpp"
#include "core/Error.hpp"
#include "core/Json.hpp"

namespace oversea {
namespace {

// 2: pressure-probe samples; 3: moving grids and free bodies, run maxima;
// 4: turbulence fields
constexpr int format_version = 5;  // 5: submarine subsystems of free bodies

std::filesystem::path rank_file(const std::filesystem::path& dir, int rank) {
  return dir / ("flow_rank" + std::to_string(rank) + ".bin");
}

std::string read_whole_file(const std::filesystem::path& path, const std::string& hint) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(path.string() + ": cannot be read" + hint);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_vector(BinaryWriter& out, const std::string& text) {
  out.vector(std::vector<char>(text.begin(), text.end()));
}

}  // namespace

void write_flow_checkpoint(const std::filesystem::path& dir, const PimpleSolver& solver,
                           const FlowRunProgress& progress, const Communicator& comm) {
  if (comm.rank() == 0) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec)
      throw InputError("cannot create checkpoint directory '" + dir.string() +
                       "': " + ec.message());
  }
  comm.barrier();
  BinaryWriter out;
  out.tag("oversea-flow-checkpoint");
  out.value(static_cast<std::int32_t>(format_version));
  out.value(static_cast<std::int32_t>(comm.size()));
  out.value(static_cast<std::int32_t>(comm.rank()));
  out.value(static_cast<std::int64_t>(progress.step));
  out.value(progress.time);
  out.value(static_cast<std::int64_t>(progress.outer_total));
  out.value(static_cast<std::int64_t>(progress.pressure_iterations));
  write_vector(out, progress.history_rows);
  out.vector(progress.sample_time);
  out.vector(progress.sample_cd);
  out.vector(progress.sample_cl);
  out.vector(progress.sample_delta_p);
  out.value(progress.max_continuity);
  out.value(progress.max_fringe);
  out.value(progress.max_orphans);
  out.value(progress.max_revived);
  out.vector(progress.min_clearance);
  out.vector(progress.min_clearance_time);
  out.vector(progress.body_records);
  write_vector(out, progress.motion_state);
  write_vector(out, progress.turbulence_state);
  out.value(progress.moving_ghosts_until);
  solver.write_checkpoint(out);
  out.tag("end");
  write_file_atomically(rank_file(dir, comm.rank()), out.bytes());
  comm.barrier();
  if (comm.rank() == 0) {
    Json j = Json::object();
    j["format"] = format_version;
    j["step"] = progress.step;
    j["time"] = progress.time;
    j["ranks"] = comm.size();
    write_file_atomically(dir / "checkpoint.json", j.dump(2));
  }
  comm.barrier();
}

FlowRunProgress read_flow_checkpoint(const std::filesystem::path& run_dir, PimpleSolver& solver,
                                     const Communicator& comm, Real moving_ghosts_until) {
  const std::filesystem::path dir = run_dir / "checkpoint";
  const std::string hint =
      " (--restart takes the output directory of an earlier run of this case, which holds "
      "checkpoint/)";
  const std::filesystem::path index = dir / "checkpoint.json";
  const Json j = Json::parse(read_whole_file(index, hint), index.string());
  const int ranks = static_cast<int>(j.at("ranks").number());
  if (static_cast<int>(j.at("format").number()) != format_version)
    throw InputError(index.string() + ": checkpoint format " +
                     std::to_string(static_cast<int>(j.at("format").number())) +
                     ", this oversea reads format " + std::to_string(format_version));
  if (ranks != comm.size())
    throw InputError(index.string() + ": written on " + std::to_string(ranks) +
                     " rank(s); restart it on the same number (this run has " +
                     std::to_string(comm.size()) + ")");
  const std::filesystem::path file = rank_file(dir, comm.rank());
  BinaryReader in(read_whole_file(file, hint), file.string());
  in.expect_tag("oversea-flow-checkpoint");
  in.value<std::int32_t>();  // format, checked above
  if (in.value<std::int32_t>() != comm.size() || in.value<std::int32_t>() != comm.rank())
    throw InputError(file.string() + ": written by another rank layout than checkpoint.json says");
  FlowRunProgress p;
  p.step = static_cast<int>(in.value<std::int64_t>());
  p.time = in.value<Real>();
  p.outer_total = static_cast<int>(in.value<std::int64_t>());
  p.pressure_iterations = in.value<std::int64_t>();
  const auto rows = in.vector<char>();
  p.history_rows.assign(rows.begin(), rows.end());
  p.sample_time = in.vector<Real>();
  p.sample_cd = in.vector<Real>();
  p.sample_cl = in.vector<Real>();
  p.sample_delta_p = in.vector<Real>();
  p.max_continuity = in.value<Real>();
  p.max_fringe = in.value<Real>();
  p.max_orphans = in.value<std::int64_t>();
  p.max_revived = in.value<std::int64_t>();
  p.min_clearance = in.vector<Real>();
  p.min_clearance_time = in.vector<Real>();
  p.body_records = in.vector<BodyRunRecord>();
  const auto motion = in.vector<char>();
  p.motion_state.assign(motion.begin(), motion.end());
  const auto turbulence = in.vector<char>();
  p.turbulence_state.assign(turbulence.begin(), turbulence.end());
  p.moving_ghosts_until = in.value<Real>();
  if (p.moving_ghosts_until != moving_ghosts_until) {
    auto until = [](Real t) {
      return t < 0 ? std::string("none") : "t = " + std::to_string(t) + " s";
    };
    throw InputError(
        file.string() + ": its moving grids' ghost cells were found for their motion up to " +
        until(p.moving_ghosts_until) + ", this run's up to " + until(moving_ghosts_until) +
        ". On several ranks a moving overset run gives each rank from the start every cell its "
        "motions can bring within reach until the end (time.steps), so its restart needs the "
        "time.steps it was started with");
  }
  try {
    solver.read_checkpoint(in);
  } catch (const InputError& e) {
    throw InputError(file.string() + ": " + e.what());
  }
  in.expect_tag("end");
  in.expect_end();
  return p;
}

}  // namespace oversea

#pragma once
// The `oversea` sub-commands (DESIGN.md, "Command line"), each taking its
// parsed arguments and returning the exit status. Errors are exceptions that
// main() turns into messages and statuses.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/Communicator.hpp"
#include "core/Log.hpp"

namespace oversea {

/// Arguments shared by run, mesh, check and demo.
struct CommandArguments {
  std::filesystem::path case_file;               ///< empty for demo
  std::optional<std::filesystem::path> out;      ///< --out DIR
  std::vector<std::string> overrides;            ///< --set key.path=value
  std::optional<std::filesystem::path> restart;  ///< --restart DIR (run only)
  int stop_after = 0;                            ///< --stop-after N (run only; 0: none)
};

/// `oversea mesh CASE`: build, check, assemble (later) and write the grids.
int mesh_command(const CommandArguments& args, const Communicator& comm, Log& log);
/// `oversea run CASE`: builds the grids and solves the case's flow (or only
/// writes the grids when it has none); --restart continues from a checkpoint.
int run_command(const CommandArguments& args, const Communicator& comm, Log& log);
/// `oversea check CASE`: validate the case (grids are generated, nothing is written).
int check_command(const CommandArguments& args, const Communicator& comm, Log& log);
/// `oversea demo`: the built-in default case, with its plots.
int demo_command(const CommandArguments& args, const Communicator& comm, Log& log);

/// The built-in demo case (cases/demo.yaml, compiled in).
std::string demo_case_text();

}  // namespace oversea

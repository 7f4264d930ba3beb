#pragma once
// Parsing of the `oversea` command line into a sub-command and its arguments.

#include <string>
#include <vector>

#include "sim/Commands.hpp"

namespace oversea {

/// What the command line asks for.
struct CommandLine {
  std::string command;  ///< run, mesh, check, demo, version, help
  CommandArguments arguments;
};

/// Parses argv[1..]. Throws InputError with a usage hint for anything it does
/// not understand (unknown sub-command or option, missing case file or value).
CommandLine parse_command_line(const std::vector<std::string>& args);

/// The text of `oversea --help`.
std::string usage_text();

}  // namespace oversea

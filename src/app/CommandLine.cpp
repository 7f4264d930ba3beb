#include "app/CommandLine.hpp"

#include <stdexcept>
#include <string>

#include "core/ClosestMatch.hpp"
#include "core/Error.hpp"

namespace oversea {

std::string usage_text() {
  return R"(oversea: overset-grid multi-body URANS for ship-submarine interaction

usage:
  oversea run CASE.yaml [--out DIR] [--restart DIR] [--stop-after N]
                      [--set key.path=value ...]
                          run a case; --restart continues the run whose output
                          directory DIR holds a checkpoint/ (same ranks);
                          --stop-after ends after N steps with a checkpoint,
                          as a batch job's time limit would
  oversea mesh CASE.yaml [--out DIR] [--set key.path=value ...]
                          build and check the grids, write them for ParaView
  oversea check CASE.yaml [--set key.path=value ...]
                          validate a case and exit
  oversea demo [--out DIR] run the built-in demo case, with plots
  oversea --version       version of oversea and of the libraries it uses
  oversea --help          this text

--set overrides any case key: grids.0.generator.n_radial=32 or
grids.sphere.generator.n_radial=32 (a list element by index or by name).
The output directory defaults to out/<case name>.

exit status: 0 success, 2 bad input, 3 numerical failure, 4 bodies in contact
)";
}

CommandLine parse_command_line(const std::vector<std::string>& args) {
  const std::string hint = " (see 'oversea --help')";
  CommandLine cl;
  if (args.empty())
    throw InputError("no command given" + hint);
  const std::string& first = args[0];
  if (first == "--help" || first == "-h" || first == "help") {
    cl.command = "help";
    return cl;
  }
  if (first == "--version" || first == "version") {
    cl.command = "version";
    return cl;
  }
  const std::vector<std::string> commands = {"run", "mesh", "check", "demo"};
  bool known = false;
  for (const auto& c : commands)
    known = known || c == first;
  if (!known) {
    const auto near = closest_match(first, commands);
    throw InputError("unknown command '" + first + "'" +
                     (near ? "; did you mean '" + *near + "'?" : "") + hint);
  }
  cl.command = first;
  bool has_case = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* option) -> const std::string& {
      if (i + 1 >= args.size())
        throw InputError(std::string(option) + " needs a value" + hint);
      return args[++i];
    };
    if (a == "--out") {
      if (cl.command == "check")
        throw InputError("'check' writes nothing, so it takes no --out" + hint);
      cl.arguments.out = value("--out");
    } else if (a == "--set") {
      cl.arguments.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      cl.arguments.overrides.push_back(a.substr(6));
    } else if (a == "--restart") {
      if (cl.command != "run")
        throw InputError("--restart is an option of 'run' only" + hint);
      cl.arguments.restart = value("--restart");
    } else if (a == "--stop-after") {
      if (cl.command != "run")
        throw InputError("--stop-after is an option of 'run' only" + hint);
      const std::string& n = value("--stop-after");
      std::size_t used = 0;
      int steps = 0;
      try {
        steps = std::stoi(n, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != n.size() || steps < 1)
        throw InputError("--stop-after takes a whole number of steps, at least 1; got '" + n + "'" +
                         hint);
      cl.arguments.stop_after = steps;
    } else if (a.rfind("-", 0) == 0) {
      throw InputError("unknown option '" + a + "' for '" + cl.command + "'" + hint);
    } else if (cl.command == "demo") {
      throw InputError("'demo' takes no case file (it runs the built-in case); got '" + a + "'" +
                       hint);
    } else if (has_case) {
      throw InputError("more than one case file given ('" + cl.arguments.case_file.string() +
                       "' and '" + a + "')" + hint);
    } else {
      cl.arguments.case_file = a;
      has_case = true;
    }
  }
  if (cl.command != "demo" && !has_case) {
    throw InputError("'" + cl.command + "' needs a case file: oversea " + cl.command +
                     " CASE.yaml" + hint);
  }
  return cl;
}

}  // namespace oversea

#include "BenchOptions.hpp"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "core/Error.hpp"

namespace oversea::bench {
namespace {

const char* const valid_options =
    "--cells N, --max-orphans N, --move-cells X, --rotate-deg X, --no-unhinted-check, "
    "--sail-junction, "
    "--help";

// The value after option `name`, parsed whole as a number.
Real number_after(const std::vector<std::string>& args, std::size_t& i) {
  const std::string& name = args[i];
  require_input(i + 1 < args.size(), "assembly bench: " + name + " needs a value");
  const std::string& text = args[++i];
  char* end = nullptr;
  const Real value = std::strtod(text.c_str(), &end);
  require_input(!text.empty() && *end == '\0' && std::isfinite(value),
                "assembly bench: " + name + " '" + text + "' is not a number");
  return value;
}

Index count_after(const std::vector<std::string>& args, std::size_t& i) {
  const std::string name = args[i];
  const Real value = number_after(args, i);
  require_input(
      value >= 0 && value == std::floor(value) && value <= std::numeric_limits<Index>::max(),
      "assembly bench: " + name + " '" + args[i] + "' must be a non-negative integer");
  return static_cast<Index>(value);
}

}  // namespace

BenchOptions parse_bench_options(const std::vector<std::string>& args) {
  BenchOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--cells") {
      o.target_cells = count_after(args, i);
    } else if (a == "--max-orphans") {
      o.max_orphans = count_after(args, i);
    } else if (a == "--move-cells") {
      o.move_cells = number_after(args, i);
    } else if (a == "--rotate-deg") {
      o.rotate_deg = number_after(args, i);
    } else if (a == "--no-unhinted-check") {
      o.unhinted_check = false;
    } else if (a == "--sail-junction") {
      o.sail_junction = true;
    } else if (a == "--help" || a == "-h") {
      o.help = true;
    } else {
      throw InputError("assembly bench: unknown argument '" + a + "'; valid: " + valid_options);
    }
  }
  return o;
}

std::string bench_usage() {
  return R"(usage: oversea_assembly_bench [options]

Times overset assembly of a 4-grid 3-D configuration (stretched background,
spheroid hull, sail, sphere; see bench/README.md): (a) full assembly from
scratch, (b) re-assembly after a small rigid motion of hull+sail and sphere
with the previous assembly as search hints. Grid generation and the one-off
search structures (cell locators, body trees) are timed apart. Prints one JSON
object on stdout and a summary line on stderr.

  --cells N            total cells aimed at (default 1200000; at least 40000)
  --max-orphans N      orphans accepted per assembly, else exit 2 (default 0)
  --move-cells X       translation of each moving body in background cells (default 0.1)
  --rotate-deg X       rotation of each moving body about its centre (default 0.2)
  --no-unhinted-check  skip the unhinted assembly of the moved grids
  --sail-junction      root the sail inside the hull instead of 0.05 m clear of
                       it: a wing-body junction, where today's assembly leaves
                       orphans (about 300 at 1.2 M cells), so raise --max-orphans
  --help               this text
)";
}

}  // namespace oversea::bench

#pragma once
// The registry of grid generators a case can name (`generator: {type: ...}`),
// each with the reader of its own case section. Names are validated against
// the registry, and an unknown name lists the valid ones.

#include <functional>
#include <string>
#include <vector>

#include "core/CaseSection.hpp"
#include "grids/GeneratedGrid.hpp"
#include "grids/GridFamily.hpp"

namespace oversea {

/// Builds a grid from its `generator` section (already positioned on it).
using GridGenerator = std::function<GeneratedGrid(
    const CaseSection& generator, const std::string& grid_name, const GridFamily& family)>;

/// One named generator with a one-line description for `--help`-style listings.
struct GridGeneratorEntry {
  std::string name;
  std::string description;
  GridGenerator generate;
};

/// The generators this build knows, in listing order.
std::vector<GridGeneratorEntry> grid_generators();

/// Reads `generator.type`, then the generator's own keys, and builds the grid
/// at the family's level (counts and spacings scaled; medium as written).
/// Throws InputError (with file:line) for an unknown type or bad options.
GeneratedGrid generate_grid(const CaseSection& generator, const std::string& grid_name,
                            const GridFamily& family = GridFamily{});

}  // namespace oversea

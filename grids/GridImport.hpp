#pragma once
// A component grid read from a user's grid file: the case's `import:`
// section, the alternative to `generator:`.
//
//   import:
//     format: plot3d            # plot3d | gmsh
//     file: hull.xyz            # relative to the case file's directory
//     plot3d_form: formatted    # plot3d: formatted | unformatted | binary
//                               #   (default: told from the file's first bytes)
//     scale: 1.0                # optional factor on coordinates (0.001: mm → m)
//     patches:                  # plot3d: block faces → patch names
//       - {block: 1, face: kmin, patch: wall}   # blocks from 1; imin ... kmax
//     default_patch: outer      # every other boundary face (default: boundary)
//     weld_tolerance: 1.0e-9    # plot3d: points closer than this fraction of
//                               #   the bounding-box diagonal are one point
//
// A Gmsh file names its own patches (physical surfaces). When the grid has a
// patch named `wall` whose faces close, they are the body surface (hole
// cutting); otherwise the grid has none, and a note says so.

#include <filesystem>
#include <string>

#include "core/CaseSection.hpp"
#include "grids/GeneratedGrid.hpp"

namespace oversea {

/// Reads the `import` section (already positioned on it) and the file it
/// names, relative to `case_directory`. Throws InputError with the section's
/// file:line and key for bad options, and with the grid file's own position
/// for a malformed file.
GeneratedGrid import_grid(const CaseSection& import, const std::string& grid_name,
                          const std::filesystem::path& case_directory);

}  // namespace oversea

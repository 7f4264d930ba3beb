#pragma once
// Which part of a body's section a grid covers: all of it, or the half on
// one side of the plane y = 0 through the body (a symmetry plane of the
// domain). The ship-hull and appendage grids share it.

#include <string>

namespace oversea {

enum class HullSides { both, y_positive, y_negative };

/// Case-file name of a side: "both", "y-positive", "y-negative".
std::string to_string(HullSides sides);

}  // namespace oversea

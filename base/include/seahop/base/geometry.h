#pragma once
// A point of the apex plane (apex speed, apex height) or of any plot: the one point type the regions, the
// boundaries and the plotter share.
#include <utility>

namespace seahop {

using Point2 = std::pair<double, double>;

}  // namespace seahop

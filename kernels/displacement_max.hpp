// displacement_max.hpp: the largest squared displacement over a set of balls, as the Verlet
// check and the stability monitor read it (kernels/neighbour_list.cpp). A maximum is exact and
// does not depend on the order it is taken in, so any split into tasks gives the same bits. A
// NaN (a position that is not finite) is kept, where std::max would drop it.
#pragma once
#include <algorithm>
#include <limits>

namespace gf {

// One task's running maximum of |x - x_build|^2.
struct DisplacementMax {
  double max2 = 0.0;
  bool finite = true;
  void add(double d2) {
    max2 = std::max(max2, d2);
    finite = finite && d2 == d2;
  }
  double value() const { return finite ? max2 : std::numeric_limits<double>::quiet_NaN(); }
  // Two tasks' values (value()) joined.
  static double join(double a, double b) {
    return a != a || b != b ? std::numeric_limits<double>::quiet_NaN() : std::max(a, b);
  }
};

}  // namespace gf

#pragma once
// The operating point (J, pitch, alpha, beta) of a format 2 table's coordinates (J_axial, pitch,
// J_cross) with the cross-flow turned by psi in the disk plane: (u, v, w) = (J_axial, J_cross
// cos psi, J_cross sin psi), alpha = atan2(w, u), beta = asin(v / J). The bench's random points
// in every inflow direction.
#include "model/operating_point.hpp"

#include <cmath>

namespace propload::bench {

inline OperatingPoint in_cross_flow_direction(double j_axial, double pitch_rad, double j_cross,
                                              double psi) {
    const double v = j_cross * std::cos(psi), w = j_cross * std::sin(psi);
    const double J = std::hypot(j_axial, j_cross);
    return {J, pitch_rad, std::atan2(w, j_axial), J > 0.0 ? std::asin(v / J) : 0.0};
}

} // namespace propload::bench

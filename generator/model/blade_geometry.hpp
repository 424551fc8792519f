#pragma once
// Blade planform: number of blades, hub and tip radius, chord and twist over the non-dimensional
// radius ndr = (r - R_hub) / (R_tip - R_hub) (thesis eq. 3.12, as corrected in the README), each
// by a natural cubic spline (sec. 3.3). Lengths in metres, angles in radians.
#include "cubic_spline.hpp"

#include <numbers>

namespace propload {

inline constexpr double max_tip_radius_m = 50.0; // README, "Limits"

struct BladeGeometry {
    int blade_count = 0;
    double hub_radius_m = 0.0;
    double tip_radius_m = 0.0;
    CubicSpline chord_m;   // chord against ndr
    CubicSpline twist_rad; // twist against ndr; local blade angle theta = twist + pitch (sec. 2.1)

    double ndr_of_radius(double r_m) const {
        return (r_m - hub_radius_m) / (tip_radius_m - hub_radius_m);
    }
    double chord_at(double r_m) const { return chord_m(ndr_of_radius(r_m)); }
    double twist_at(double r_m) const { return twist_rad(ndr_of_radius(r_m)); }
    // Solidity sigma = c Nb / (2 pi r) (sec. 2.3, below eq. 2.39).
    double solidity_at(double r_m) const {
        return chord_at(r_m) * blade_count / (2.0 * std::numbers::pi * r_m);
    }
};

} // namespace propload

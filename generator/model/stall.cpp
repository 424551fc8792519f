#include "stall.hpp"

#include <numbers>

namespace propload {

namespace {

// The angle of extreme cL over 0 to 30 deg in the direction of sign (+1 maximum, -1 minimum).
double angle_of_extreme_lift(const AirfoilSet::AtRadius& airfoil, double sign) {
    const double step = sign * 0.25 * std::numbers::pi / 180.0;
    double best_angle = 0.0, best_lift = -1e300;
    for (int k = 0; k <= 120; ++k) {
        const double lift = sign * airfoil.at(k * step).lift;
        if (lift > best_lift) {
            best_lift = lift;
            best_angle = k * step;
        }
    }
    return best_angle;
}

} // namespace

double angle_of_maximum_lift(const AirfoilSet::AtRadius& airfoil) {
    return angle_of_extreme_lift(airfoil, 1.0);
}

double angle_of_minimum_lift(const AirfoilSet::AtRadius& airfoil) {
    return angle_of_extreme_lift(airfoil, -1.0);
}

bool stalled_at_075R(const Propeller& propeller, const OperatingPoint& op) {
    constexpr double x = 0.75;
    const auto airfoil = propeller.airfoil_at(x);
    const auto solution = solve_section(propeller.section_geometry(x, op.pitch_rad), airfoil,
                                        Propeller::inflow(op, x, 0.0));
    return solution.equations.alpha_b >= angle_of_maximum_lift(airfoil);
}

bool ring_stalled_at_075R(const Propeller& propeller, const OperatingPoint& op) {
    constexpr double x = 0.75;
    const auto airfoil = propeller.airfoil_at(x);
    const auto geometry = propeller.section_geometry(x, op.pitch_rad);
    const double highest = angle_of_maximum_lift(airfoil), lowest = angle_of_minimum_lift(airfoil);
    const double gamma_c = Propeller::cross_flow_azimuth(op);
    for (const double gamma : {gamma_c, gamma_c + std::numbers::pi}) {
        const double angle =
            solve_section(geometry, airfoil, Propeller::inflow(op, x, gamma)).equations.alpha_b;
        if (angle >= highest || angle <= lowest) return true;
    }
    return false;
}

} // namespace propload

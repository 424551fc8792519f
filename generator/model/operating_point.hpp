#pragma once
// An operating point of the propeller (thesis sec. 2.1, fig. 2.3): advance ratio J = V/(nD),
// blade pitch added to the twist, inflow angle alpha and sideslip beta between the propeller axis
// and the free stream. Radians.

namespace propload {

// The range the model is computed over (README, "Limits"): beyond it the BEM equations lose
// meaning long before the arithmetic overflows, and the integrals cost unbounded time.
inline constexpr double max_advance_ratio = 20.0;
inline constexpr double max_frequency_ratio = 100.0; // f/n: 100 excitations per revolution
inline constexpr double min_tolerance = 1e-7;        // relative integration tolerance
inline constexpr double max_tolerance = 0.1;

struct OperatingPoint {
    double advance_ratio = 0.0; // J = V / (n D) = pi * lambda (eq. 2.44)
    double pitch_rad = 0.0;
    double alpha_rad = 0.0;
    double beta_rad = 0.0;
};

} // namespace propload

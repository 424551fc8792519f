#pragma once
// Theodorsen's function C(k) = H1(k) / (H1(k) + i H0(k)), H_n = H_n^(2) the Hankel functions of
// the second kind (thesis eq. 2.78), and the factor (i k / 2 + C(k)) of eq. 2.74 by which the
// normal-force slope of an oscillating section is multiplied.
#include <complex>

namespace propload {

// Reduced frequency k >= 0. C(0) = 1 and C(k) -> 1/2 as k -> infinity are returned as limits.
// Between k = 1e-8 and 1e4 from a table in ln k built once from theodorsen_from_hankel (within
// 1e-9 of it).
std::complex<double> theodorsen(double reduced_frequency);
// The same with ln k given (the unsteady model forms ln k as ln(frequency) plus a section's ln(k
// per unit frequency), one logarithm per frequency and one per section instead of one per pair).
std::complex<double> theodorsen(double reduced_frequency, double log_reduced_frequency);
// C(k) from the Bessel functions of the first and second kind (the reference of the table).
std::complex<double> theodorsen_from_hankel(double reduced_frequency);

// i k / 2 + C(k) (eq. 2.74): apparent mass plus circulatory lift.
inline std::complex<double> oscillating_normal_force_factor(double reduced_frequency) {
    return std::complex<double>(0.0, 0.5 * reduced_frequency) + theodorsen(reduced_frequency);
}
inline std::complex<double> oscillating_normal_force_factor(double reduced_frequency,
                                                            double log_reduced_frequency) {
    return std::complex<double>(0.0, 0.5 * reduced_frequency) +
           theodorsen(reduced_frequency, log_reduced_frequency);
}

} // namespace propload

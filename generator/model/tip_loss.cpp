#include "tip_loss.hpp"

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace propload {

namespace {

// With theta = arccos(e^-f) (F = 2 theta / pi) and r = sqrt(2 f):
// - f <= 1: theta = r P(f) and cot(theta) = e^-f / sqrt(1 - e^-2f) = Q(f) / r, with P and Q
//   analytic (theta ~ r and 1 - e^-2f ~ r^2 at small f: neither e^-f nor 1 - e^-2f, which loses
//   digits there, is formed);
// - f > 1: theta = pi/2 - asin(g) = pi/2 - g A(g^2), g = e^-f <= 1/e, and cot(theta) = g /
//   sqrt(1 - g^2).
// The coefficients are those of Chebyshev interpolants, from scripts/fit_tip_loss.py, which
// also gives each one's largest relative error in double precision.
// largest relative error in double: 1.00e-16
constexpr std::array<double, 15> p_coefficients{
    1.0,
    -0.16666666666666655,
    0.008333333333323924,
    0.0029761904764654115,
    -0.0001736111152984395,
    -0.00014993683050183246,
    6.279663518379369e-06,
    9.473732786923713e-06,
    -2.9873880505885174e-07,
    -6.643388920832888e-07,
    9.887092595587053e-09,
    5.660861236352632e-08,
    -4.005321708281541e-09,
    -3.824410403248018e-09,
    7.499598983378071e-10,
};
// largest relative error in double: 2.17e-16
constexpr std::array<double, 16> q_coefficients{
    1.0,
    -0.5000000000000003,
    0.041666666666696946,
    0.020833333332308853,
    -0.0015624999817393352,
    -0.001649305753033348,
    8.163996512284119e-05,
    0.0001420854735091071,
    -5.011025091633478e-06,
    -1.2780095838812775e-05,
    4.7021708725101097e-07,
    9.921806053177456e-07,
    1.527184228423398e-07,
    -2.3897060536425704e-07,
    6.483192635346782e-08,
    -6.128049695493434e-09,
};
// largest relative error in double: 1.11e-16
constexpr std::array<double, 12> a_coefficients{
    1.0,
    0.1666666666666668,
    0.07499999999995358,
    0.04464285714923502,
    0.030381943992760743,
    0.022372177913206146,
    0.01735226897504231,
    0.013973385279393314,
    0.011454328590841481,
    0.01048661942618582,
    0.005059046681554754,
    0.01553588401387846,
};

// sum c[First + i] x^i, i < Count, by Estrin's scheme: split at the largest power of two below
// Count, low + x^half high, recursively, so that the two halves are independent (a shorter
// chain of dependent operations than Horner's rule, which the solver's Newton iterations wait
// on). powers[k] = x^(2^k).
template <std::size_t First, std::size_t Count, std::size_t N>
double estrin(const std::array<double, N>& c, const double* powers) {
    if constexpr (Count == 1) {
        return c[First];
    } else {
        constexpr int level = std::bit_width(Count - 1) - 1;
        constexpr std::size_t half = std::size_t{1} << level;
        return estrin<First, half>(c, powers) +
               powers[level] * estrin<First + half, Count - half>(c, powers);
    }
}

template <std::size_t N>
double polynomial(const std::array<double, N>& c, double x) {
    static_assert(N <= 16);
    const double x2 = x * x, x4 = x2 * x2;
    const double powers[4] = {x, x2, x4, x4 * x4};
    return estrin<0, N>(c, powers);
}

} // namespace

TipLoss prandtl_tip_loss(double exponent_scale, double phi) {
    return prandtl_tip_loss(exponent_scale, std::sin(phi), std::cos(phi));
}

TipLoss prandtl_tip_loss(double exponent_scale, double sin_phi, double cos_phi) {
    constexpr double pi = std::numbers::pi;
    const double abs_sin = std::abs(sin_phi);
    if (exponent_scale <= 0.0) return {0.0, 0.0}; // at the tip the loading vanishes
    // f beyond ~700 underflows exp(-f): F is 1 to machine precision and flat.
    if (abs_sin * 700.0 <= exponent_scale) return {1.0, 0.0};
    const double f = exponent_scale / abs_sin; // eq. 2.33
    const double cot_phi = cos_phi / sin_phi;
    // F = 2/pi theta (eq. 2.32); dF/dphi = (2/pi) cot(theta) df/dphi, df/dphi = -f cot(phi)
    if (f <= 1.0) {
        const double r = std::sqrt(2.0 * f);
        const double p = polynomial(p_coefficients, f), q = polynomial(q_coefficients, f);
        return {2.0 / pi * r * p, -1.0 / pi * r * q * cot_phi}; // f cot(theta) = r q / 2
    }
    const double g = std::exp(-f), g_sq = g * g;
    return {1.0 - 2.0 / pi * g * polynomial(a_coefficients, g_sq),
            -2.0 / pi * f * g / std::sqrt(1.0 - g_sq) * cot_phi};
}

} // namespace propload

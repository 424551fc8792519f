#pragma once
// The sine and cosine of one angle together, for the angle entry points of the lookups (two
// pairs per lookup, a third of its time with libm's sin and cos). One reduction to r in
// [-pi/4, pi/4] with x = r + k pi/2 (pi/2 in three parts, so that k pi/2 is exact for |k| <
// 2^20 and the reduction loses no digit), then the Taylor series of sin r and cos r to the
// terms r^17 / 17! and r^16 / 16!, whose remainders are below 3e-18 there: within 2 units in
// the last place of the correctly rounded values (tests/unit/test_sin_cos.cpp checks against
// libm). Beyond |x| = 1e5 (no physical angle) and for infinities and NaN, libm.
#include "ieee_arithmetic.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace propload::rt {

struct SinCos {
    double sin, cos;
};

[[gnu::always_inline]] inline SinCos sin_cos(double x) {
    if (!(std::abs(x) <= 1e5)) return {std::sin(x), std::cos(x)};
    if (x == 0.0) return {x, 1.0}; // the sign of zero kept
    constexpr double two_over_pi = 0.63661977236758134308;
    // pi/2 = p1 + p2 + p3 to 1e-37: p1 and p2 with at most 33 significant bits, so that k p1
    // and k p2 are exact for |k| < 2^20.
    constexpr double p1 = 1.5707963267341256, p2 = 6.077100506303966e-11,
                     p3 = 2.0222662487959506e-21;
    // Round to nearest without a rounding instruction (none in baseline x86-64): adding 1.5 *
    // 2^52 leaves no fraction bit.
    constexpr double shift = 6755399441055744.0;
    const double k = (x * two_over_pi + shift) - shift;
    const double r = ((x - k * p1) - k * p2) - k * p3;
    // The two series in z = r^2 by Estrin's scheme (four levels of dependent operations where
    // Horner's takes nine): sin r = r + r z S(z), cos r = 1 + z C(z).
    const double z = r * r, z2 = z * z, z4 = z2 * z2;
    const auto estrin = [z, z2, z4](const double(&a)[8]) {
        return ((a[0] + a[1] * z) + z2 * (a[2] + a[3] * z)) +
               z4 * ((a[4] + a[5] * z) + z2 * (a[6] + a[7] * z));
    };
    constexpr double sine[8] = {
        -1.0 / 6,        1.0 / 120,        -1.0 / 5040,          1.0 / 362880,
        -1.0 / 39916800, 1.0 / 6227020800, -1.0 / 1307674368000, 1.0 / 355687428096000};
    constexpr double cosine[8] = {
        -0.5,           1.0 / 24,        -1.0 / 720,         1.0 / 40320,
        -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200, 1.0 / 20922789888000};
    const double s = r + (r * z) * estrin(sine);
    const double c = 1.0 + z * estrin(cosine);
    // The quadrant q of x = r + k pi/2: (sin, cos) x = (s, c), (c, -s), (-s, -c), (-c, s) for
    // q = 0..3, by bit operations (a branch on q mispredicts at random angles).
    const auto q = static_cast<std::uint64_t>(static_cast<std::int64_t>(k));
    const std::uint64_t swap = 0 - (q & 1), sign = std::uint64_t{1} << 63;
    const std::uint64_t sb = std::bit_cast<std::uint64_t>(s), cb = std::bit_cast<std::uint64_t>(c);
    const std::uint64_t sin_bits = ((sb & ~swap) | (cb & swap)) ^ ((q & 2) ? sign : 0);
    const std::uint64_t cos_bits = ((cb & ~swap) | (sb & swap)) ^ (((q + 1) & 2) ? sign : 0);
    return {std::bit_cast<double>(sin_bits), std::bit_cast<double>(cos_bits)};
}

} // namespace propload::rt

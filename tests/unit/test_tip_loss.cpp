// Prandtl's tip-loss factor (tip_loss.hpp): its limits, its slope against a finite difference,
// and its value and slope over the whole range of f against the closed form evaluated another
// way, through libm's asin and expm1: arccos(g) = 2 arcsin(sqrt((1 - g) / 2)), 1 - e^-f =
// -expm1(-f), and e^-f / sqrt(1 - e^-2f) with 1 - e^-2f = -expm1(-2f), which keep their digits
// at small f where arccos(exp(-f)) does not.
#include "model/tip_loss.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <initializer_list>
#include <numbers>

using namespace propload;

namespace {

constexpr double pi = std::numbers::pi;

double factor_by_half_angle(double f) {
    return 4.0 / pi * std::asin(std::sqrt(-std::expm1(-f) / 2.0));
}
double slope_by_expm1(double f, double phi) {
    return -2.0 / pi * std::exp(-f) / std::sqrt(-std::expm1(-2.0 * f)) * f * std::cos(phi) /
           std::sin(phi);
}

} // namespace

BOOST_AUTO_TEST_CASE(tip_loss_limits_and_slope) {
    // F = 0 at the tip, F -> 1 far inboard, and dF/dphi against a finite difference.
    BOOST_TEST(prandtl_tip_loss(0.0, 0.3).factor == 0.0);
    BOOST_TEST(prandtl_tip_loss(50.0, 0.3).factor == 1.0, boost::test_tools::tolerance(1e-12));
    for (const double phi : {0.05, 0.3, 1.2, -0.4, 2.5}) {
        const double K = 0.4, h = 1e-7;
        const double fd =
            (prandtl_tip_loss(K, phi + h).factor - prandtl_tip_loss(K, phi - h).factor) / (2.0 * h);
        BOOST_TEST(prandtl_tip_loss(K, phi).slope == fd, boost::test_tools::tolerance(1e-6));
        // Glauert's closed form: F = (2/pi) arccos(exp(-K/|sin phi|)).
        BOOST_TEST(prandtl_tip_loss(K, phi).factor ==
                       2.0 / pi * std::acos(std::exp(-K / std::abs(std::sin(phi)))),
                   boost::test_tools::tolerance(1e-14));
    }
}

BOOST_AUTO_TEST_CASE(tip_loss_to_round_off_over_the_whole_range) {
    // f from 1e-12 to 699 (from 700 on F is 1 and flat), across the boundary of the two rules at
    // f = 1, at phi of every quadrant; f = K / |sin phi| with K chosen to give it.
    double worst_factor = 0.0, worst_slope = 0.0, previous_factor = 0.0;
    constexpr int count = 20000;
    for (int k = 0; k <= count; ++k) {
        const double f = std::pow(10.0, -12.0 + (12.0 + std::log10(699.0)) * k / count);
        for (const double phi : {0.3, 1.2, 2.5, -0.7, -2.9}) {
            const double K = f * std::abs(std::sin(phi));
            const double f_used = K / std::abs(std::sin(phi)); // the f the function forms
            const auto tip = prandtl_tip_loss(K, phi);
            const double factor = factor_by_half_angle(f_used);
            const double slope = slope_by_expm1(f_used, phi);
            worst_factor = std::max(worst_factor, std::abs(tip.factor - factor) / factor);
            worst_slope = std::max(worst_slope, std::abs(tip.slope - slope) / std::abs(slope));
        }
        const double factor = prandtl_tip_loss(f, pi / 2).factor;
        BOOST_TEST(factor >= previous_factor); // F increases with f
        previous_factor = factor;
    }
    BOOST_TEST_MESSAGE("largest relative differences: factor " << worst_factor << ", slope "
                                                               << worst_slope);
    BOOST_TEST(worst_factor <= 2e-15);
    BOOST_TEST(prandtl_tip_loss(700.0, pi / 2).factor == 1.0);
    BOOST_TEST(prandtl_tip_loss(700.0, pi / 2).slope == 0.0);
    BOOST_TEST(worst_slope <= 4e-15);
    // Across the boundary, within a few ulps either side.
    const double below = prandtl_tip_loss(std::nextafter(1.0, 0.0), pi / 2).factor;
    const double above = prandtl_tip_loss(std::nextafter(1.0, 2.0), pi / 2).factor;
    BOOST_TEST(below <= above);
    BOOST_TEST(above - below <= 4e-16);
}

// The bounds of F's derivatives in u = |sin phi| (tip_loss.hpp) hold against central differences
// of the factor over u and c = exponent_scale spanning the blade (c -> 0 at the tip), and are
// reached where f = c / u takes the value that maximises each.
BOOST_AUTO_TEST_CASE(bounds_of_the_derivatives_in_u_hold_and_are_reached) {
    const auto factor = [](double c, double u) {
        return prandtl_tip_loss(c, u, std::sqrt(1.0 - u * u)).factor;
    };
    double log_slope_reached = 0.0, per_u_reached = 0.0, per_c_reached = 0.0;
    for (const double c : {1e-3, 1e-2, 0.05, 0.2, 0.7, 2.0}) {
        for (int k = 0; k <= 400; ++k) {
            // u log-spaced over [1e-3, 0.999], and u where f = 0.797, 1.86 and 2.98
            const double spaced = 1e-3 * std::pow(999.0, k / 400.0);
            for (const double u : {spaced, c / 0.797, c / 1.862, c / 2.977}) {
                if (!(u >= 1e-3 && u <= 0.999)) continue;
                const double h = 1e-4 * u;
                const double minus = factor(c, u - h), mid = factor(c, u), plus = factor(c, u + h);
                const double slope = (plus - minus) / (2.0 * h);
                const double second = (plus - 2.0 * mid + minus) / (h * h);
                const double log_slope = std::abs(u * slope);
                const double curvature = std::abs(2.0 * slope + u * second);
                BOOST_TEST_CONTEXT("c " << c << " u " << u) {
                    BOOST_TEST(slope <= 1e-9);
                    BOOST_TEST(log_slope <= tip_loss_log_slope_bound * (1.0 + 1e-6));
                    BOOST_TEST(curvature * u <= tip_loss_curvature_per_u * (1.0 + 1e-4) + 1e-6);
                    BOOST_TEST(curvature * c <= tip_loss_curvature_per_c * (1.0 + 1e-4) + 1e-6);
                }
                log_slope_reached = std::max(log_slope_reached, log_slope);
                per_u_reached = std::max(per_u_reached, curvature * u);
                per_c_reached = std::max(per_c_reached, curvature * c);
            }
        }
    }
    BOOST_TEST(log_slope_reached >= 0.999 * tip_loss_log_slope_bound);
    BOOST_TEST(per_u_reached >= 0.99 * tip_loss_curvature_per_u);
    BOOST_TEST(per_c_reached >= 0.99 * tip_loss_curvature_per_c);
}

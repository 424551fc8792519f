// The analytic partial derivatives of the section equations (appendix A, re-derived: reading
// notes 4 and 5) against central finite differences, and Prandtl's tip loss.
#include "model/section_equations.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>

using namespace propload;

namespace {

struct Fixture {
    const Propeller& propeller = test::bundled_case("navy5868-9");
};

// Residuals at perturbed (lambda_a, lambda_r, lambda_x, lambda_t).
std::array<double, 2> residuals(const SectionGeometry& g, const AirfoilSet::AtRadius& a,
                                std::array<double, 4> q) {
    const auto eq = evaluate_section_equations(g, a, {q[2], q[3]}, q[0], q[1]);
    return {eq.f1, eq.f2};
}

void check_partials(const Propeller& propeller, double x, double pitch, std::array<double, 4> q) {
    const auto g = propeller.section_geometry(x, pitch);
    const auto airfoil = propeller.airfoils().at_radius(
        propeller.geometry().ndr_of_radius(x * propeller.geometry().tip_radius_m));
    const auto eq = evaluate_section_equations(g, airfoil, {q[2], q[3]}, q[0], q[1]);
    const auto partials = affine_residual_partials(eq, g); // the steady Jacobian: factor 1
    const auto analytic = [&](std::size_t e, std::size_t k) {
        return partials.base[e][k] + partials.per_factor[e][k];
    };
    for (std::size_t k = 0; k < 4; ++k) {
        const double h = 1e-6;
        auto plus = q, minus = q;
        plus[k] += h;
        minus[k] -= h;
        const auto fp = residuals(g, airfoil, plus), fm = residuals(g, airfoil, minus);
        for (std::size_t e = 0; e < 2; ++e) {
            const double fd = (fp[e] - fm[e]) / (2.0 * h);
            BOOST_TEST_CONTEXT("x " << x << " equation " << e << " q " << k << " state " << q[0]
                                    << ' ' << q[1] << ' ' << q[2] << ' ' << q[3]) {
                BOOST_TEST(std::abs(analytic(e, k) - fd) <= 1e-6 * (1.0 + std::abs(fd)));
            }
        }
    }
}

} // namespace

BOOST_FIXTURE_TEST_CASE(jacobian_matches_finite_differences, Fixture) {
    // Forward flow, reversed flow through the disk (|u| branch), near the tip, and at high angle.
    check_partials(propeller, 0.5, 25.0 * test::deg, {0.05, 0.01, 0.3, 0.5});
    check_partials(propeller, 0.7, 25.0 * test::deg, {0.02, 0.004, 0.25, 0.7});
    check_partials(propeller, 0.7, 10.0 * test::deg, {-0.35, 0.02, 0.25, 0.7}); // u < 0
    check_partials(propeller, 0.97, 35.0 * test::deg, {0.08, 0.02, 0.4, 0.95}); // strong tip loss
    check_partials(propeller, 0.3, 55.0 * test::deg, {0.1, 0.05, 0.1, 0.3});    // stalled section
}

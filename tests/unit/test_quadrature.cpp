// The disk quadrature: the Clenshaw-Curtis rule against analytic integrals, and the tolerance
// meaning what it says: at random operating points of two bundled cases, attached and stalled,
// the default rule at --tol T is within T of the thesis's adaptive Simpson refined to 1e-9 (the
// converged reference), each component's error measured against the largest component
// (disk_integration.hpp).
#include "model/clenshaw_curtis.hpp"
#include "model/disk_integration.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace propload;

BOOST_AUTO_TEST_CASE(clenshaw_curtis_integrates_polynomials_exactly) {
    for (int level = 0; level < clenshaw_curtis_levels; ++level) {
        const auto& rule = clenshaw_curtis_rule(level);
        const int n = static_cast<int>(rule.nodes.size()) - 1;
        BOOST_TEST(rule.nodes.front() == 0.0);
        BOOST_TEST(rule.nodes.back() == 1.0, boost::test_tools::tolerance(1e-15));
        // Exact for degree <= n: int_0^1 t^d dt = 1 / (d + 1).
        for (int degree = 0; degree <= n; degree += std::max(1, n / 8)) {
            double sum = 0.0;
            for (std::size_t i = 0; i < rule.nodes.size(); ++i)
                sum += rule.weights[i] * std::pow(rule.nodes[i], degree);
            BOOST_TEST_CONTEXT("n " << n << " degree " << degree) {
                BOOST_TEST(std::abs(sum - 1.0 / (degree + 1)) <= 1e-13);
            }
        }
        if (level > 0) { // nested: the nodes of the coarser rule are the even nodes of this one
            const auto& coarser = clenshaw_curtis_rule(level - 1);
            for (std::size_t i = 0; i < coarser.nodes.size(); ++i)
                BOOST_TEST(rule.nodes[2 * i] == coarser.nodes[i],
                           boost::test_tools::tolerance(1e-15));
        }
    }
}

BOOST_AUTO_TEST_CASE(tolerance_bounds_the_error_against_the_converged_reference) {
    std::mt19937_64 rng(12);
    const auto uniform = [&](double a, double b) {
        return std::uniform_real_distribution<double>(a, b)(rng);
    };
    SteadyOptions reference;
    reference.integration.tolerance = 1e-9;
    reference.integration.radial_rule = RadialRule::adaptive_simpson;
    reference.integration.azimuth_rule = AzimuthRule::adaptive_simpson;
    for (const char* name : {"thesis_listing31", "navy5868-9"}) {
        const auto& p = test::bundled_case(name);
        for (int k = 0; k < 6; ++k) {
            const bool axial = k < 3;
            const OperatingPoint op{uniform(0.0, 2.0), uniform(10.0, 45.0) * test::deg,
                                    axial ? 0.0 : uniform(-30.0, 30.0) * test::deg,
                                    axial ? 0.0 : uniform(-20.0, 20.0) * test::deg};
            const auto exact = p.steady(op, reference).coefficients;
            double largest = 0.0;
            for (const double c : exact)
                largest = std::max(largest, std::abs(c));
            for (const double tol : {1e-4, 1e-5}) {
                SteadyOptions o;
                o.integration.tolerance = tol;
                const auto result = p.steady(op, o);
                BOOST_TEST(result.converged());
                double worst = 0.0;
                for (std::size_t j = 0; j < exact.size(); ++j) {
                    worst = std::max(worst, std::abs(result.coefficients[j] - exact[j]) / largest);
                }
                BOOST_TEST_MESSAGE(name << " J " << op.advance_ratio << " alpha "
                                        << op.alpha_rad / test::deg << " beta "
                                        << op.beta_rad / test::deg << " tol " << tol << ": error "
                                        << worst << ", " << result.counts.sections << " solves");
                BOOST_TEST_CONTEXT(name << " point " << k << " tol " << tol) {
                    BOOST_TEST(worst <= tol);
                }
            }
        }
    }
}

// Adaptive Simpson from 129 equally spaced nodes (simpson_from_nested_nodes): against the
// analytic integral of a smooth part plus none, one or seven jumps, within the tolerance; where f
// is smooth, no new evaluation; with jumps, fewer than Algorithm 2 started from the nodes' 64
// panels without a reserve for the jumps (simpson_from_nodes), which refines each to the depth
// limit.
BOOST_AUTO_TEST_CASE(simpson_from_the_trapezoid_nodes_reuses_them) {
    constexpr double pi = std::numbers::pi;
    const std::vector<std::vector<double>> jump_sets = {
        {}, {1.234}, {0.3, 0.71, 1.234, 1.5, 2.2, 2.9, 3.0}};
    for (const auto& jumps : jump_sets) {
        int evaluations = 0;
        auto f = [&](double x) {
            ++evaluations;
            double step = 0.0;
            for (const double at : jumps)
                step += x > at ? 0.5 : 0.0;
            return std::array<double, 2>{2.0 + std::cos(3.0 * x) + step, std::sin(x)};
        };
        std::array<double, 2> exact{2.0 * pi, 2.0};
        for (const double at : jumps)
            exact[0] += 0.5 * (pi - at);
        std::vector<std::array<double, 2>> nodes;
        for (int k = 0; k <= 128; ++k)
            nodes.push_back(f(pi * k / 128));
        for (const double tolerance : {1e-4, 1e-5}) {
            IntegrationReport report;
            evaluations = 0;
            const auto nested =
                detail::simpson_from_nested_nodes(f, 0.0, pi, nodes, tolerance, report);
            const int nested_evaluations = evaluations;
            evaluations = 0;
            const auto from_panels =
                detail::simpson_from_nodes(f, 0.0, pi, nodes, tolerance, true, report);
            BOOST_TEST_CONTEXT(jumps.size() << " jumps, tol " << tolerance) {
                BOOST_TEST(report.converged);
                for (std::size_t j = 0; j < 2; ++j) {
                    BOOST_TEST(std::abs(nested[j] - exact[j]) <= tolerance * std::abs(exact[j]));
                    BOOST_TEST(std::abs(from_panels[j] - exact[j]) <=
                               tolerance * std::abs(exact[j]));
                }
                if (jumps.empty())
                    BOOST_TEST(nested_evaluations == 0);
                else
                    BOOST_TEST(nested_evaluations < evaluations);
                BOOST_TEST_MESSAGE(jumps.size()
                                   << " jumps, tol " << tolerance << ": " << nested_evaluations
                                   << " evaluations, " << evaluations << " from 64 panels");
            }
        }
    }
}

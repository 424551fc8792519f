// A polar's coefficients: wrapped into [-pi, pi), continued with period pi beyond a table that
// covers less than the circle (cL = sin 2a, cD ~ sin^2 a repeat every 180 deg), and the scan's
// values alone (lift_drag_at) equal to at()'s, bit for bit, at every angle.
#include "model/polar.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

using namespace propload;

namespace {

constexpr double pi = std::numbers::pi;

// A flat plate's cL = sin 2a, cD = 0.01 + 2 sin^2 a, tabulated every 2 deg over [low, high] deg.
Polar flat_plate(double low_deg, double high_deg) {
    PolarTable t;
    for (double a = low_deg; a <= high_deg + 1e-9; a += 2.0) {
        const double r = a * pi / 180.0;
        t.alpha_rad.push_back(r);
        t.lift.push_back(std::sin(2.0 * r));
        t.drag.push_back(0.01 + 2.0 * std::sin(r) * std::sin(r));
    }
    t.source = "flat plate";
    return Polar(t);
}

} // namespace

BOOST_AUTO_TEST_CASE(values_alone_equal_the_coefficients) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> angle(-4.0 * pi, 4.0 * pi);
    for (const auto& polar : {flat_plate(-180.0, 180.0), flat_plate(-20.0, 30.0)}) {
        std::vector<double> angles{-pi, pi, 0.0, -0.0, pi - 1e-10, -pi + 1e-12, 3.0 * pi};
        for (int k = 0; k < 5000; ++k)
            angles.push_back(angle(random));
        for (const double a : angles) {
            const auto full = polar.at(a);
            const auto alone = polar.lift_drag_at(a);
            BOOST_TEST(alone.lift == full.lift, "alpha " << a);
            BOOST_TEST(alone.drag == full.drag, "alpha " << a);
        }
    }
}

BOOST_AUTO_TEST_CASE(wraps_and_continues_with_period_pi) {
    const Polar circle = flat_plate(-180.0, 180.0), part = flat_plate(-20.0, 30.0);
    for (const double deg : {-170.0, -95.0, -10.0, 5.0, 25.0, 100.0, 175.0}) {
        const double a = deg * pi / 180.0;
        // The whole circle's table interpolates the plate; the angle wraps with period 2 pi (to the
        // round-off of a + 2 pi).
        BOOST_TEST(std::abs(circle.at(a).lift - std::sin(2.0 * a)) < 1e-4);
        BOOST_TEST(std::abs(circle.at(a + 2.0 * pi).lift - circle.at(a).lift) < 1e-12);
        // The part table continues with period pi: 100 deg reads as -80 deg, held at its end
        // value -20 deg where even that leaves its range; inside it, the table itself.
        if (deg >= -20.0 && deg <= 30.0)
            BOOST_TEST(std::abs(part.at(a).lift - std::sin(2.0 * a)) < 1e-4);
    }
    BOOST_TEST(std::abs(part.at(160.0 * pi / 180.0).lift - std::sin(2.0 * (-20.0) * pi / 180.0)) <
               1e-12);
}

// A run of cL's sign (Polar::lift_sign_run, the section solver's quiet side): on every bundled
// polar, at random angles and at the knots, cL sampled densely over the whole run has the run's
// sign by more than the margin and cD >= 0, the run holds the angle, and it is maximal (the cells
// just beyond it have no run of the same sign). Angles outside the table have no run.
BOOST_AUTO_TEST_CASE(runs_of_lift_sign_hold_their_sign_and_are_maximal) {
    std::mt19937 random(13);
    int signed_runs[2] = {0, 0};
    // and a table reaching past +-180 deg whose cL keeps its sign across them
    PolarTable past_the_circle;
    for (double a = -200.0; a <= 200.0 + 1e-9; a += 5.0) {
        past_the_circle.alpha_rad.push_back(a * pi / 180.0);
        past_the_circle.lift.push_back(0.5 + 0.2 * std::cos(a * pi / 180.0));
        past_the_circle.drag.push_back(0.05);
    }
    past_the_circle.source = "past the circle";
    std::vector<Polar> polars{flat_plate(-180.0, 180.0), flat_plate(-20.0, 30.0),
                              Polar(past_the_circle)};
    for (const char* name : {"thesis_listing31", "navy5868-9", "beaver", "apc10x7sf", "apce10x5",
                             "nr640_3blade", "nr640_2blade"}) {
        for (const auto& section : test::bundled_case(name).airfoils().sections())
            polars.push_back(section.polar);
    }
    for (const auto& polar : polars) {
        const auto& alpha = polar.table().alpha_rad;
        std::uniform_real_distribution<double> inside(alpha.front(), alpha.back());
        std::vector<double> angles{alpha.front() - 0.1, alpha.back() + 0.1};
        for (int k = 0; k < 300; ++k)
            angles.push_back(inside(random));
        for (std::size_t i = 1; i + 1 < alpha.size(); ++i)
            angles.push_back(alpha[i]);
        for (const double a : angles) {
            const auto run = polar.lift_sign_run(a);
            if (!(a > alpha.front() && a < alpha.back() && a < pi - 1e-9)) {
                BOOST_TEST(run.sign == 0.0, polar.table().source << " alpha " << a);
                continue;
            }
            if (run.sign == 0.0) continue;
            ++signed_runs[run.sign > 0.0];
            BOOST_TEST_CONTEXT(polar.table().source << " alpha " << a) {
                BOOST_TEST(std::abs(run.sign) == 1.0);
                // within the circle: at() wraps angles beyond it, whatever rows the table has
                BOOST_TEST((run.low_rad >= -pi && run.high_rad < pi));
                BOOST_TEST((run.low_rad <= a && a <= run.high_rad));
                bool holds = true;
                for (int j = 0; j <= 2000; ++j) {
                    const auto c =
                        polar.at(run.low_rad + (run.high_rad - run.low_rad) * j / 2000.0);
                    holds = holds && run.sign * c.lift > lift_sign_margin && c.drag >= 0.0;
                }
                BOOST_TEST(holds);
                for (const double beyond :
                     {std::nextafter(run.low_rad, -10.0), std::nextafter(run.high_rad, 10.0)})
                    BOOST_TEST(polar.lift_sign_run(beyond).sign != run.sign);
            }
        }
    }
    BOOST_TEST(signed_runs[0] > 100); // runs of both signs were checked
    BOOST_TEST(signed_runs[1] > 100);
}

// visit_cells_from visits the cells from the one holding the angle, one after the other in the
// direction asked, to the table's end; each cell's bounds hold cL and cD sampled densely on it.
BOOST_AUTO_TEST_CASE(cells_are_visited_in_order_with_their_bounds) {
    const auto& polar = test::bundled_case("thesis_listing31").airfoils().sections()[0].polar;
    const auto& alpha = polar.table().alpha_rad;
    std::mt19937 random(17);
    std::uniform_real_distribution<double> inside(alpha.front(), alpha.back());
    for (int k = 0; k < 50; ++k) {
        const double a = inside(random);
        for (const double direction : {1.0, -1.0}) {
            std::vector<PolarCellBounds> visited;
            polar.visit_cells_from(a, direction, [&](const PolarCellBounds& cell) {
                visited.push_back(cell);
                return true;
            });
            BOOST_TEST_CONTEXT("alpha " << a << " direction " << direction) {
                BOOST_TEST_REQUIRE(!visited.empty());
                BOOST_TEST((visited.front().low_rad <= a && a < visited.front().high_rad));
                // to the table's end, or the circle's where the table reaches past it
                BOOST_TEST((direction > 0.0
                                ? visited.back().high_rad >= std::min(alpha.back(), pi) - 1e-8
                                : visited.back().low_rad == std::max(alpha.front(), -pi)));
                BOOST_TEST((visited.back().high_rad < pi && visited.back().low_rad >= -pi));
                for (std::size_t i = 0; i < visited.size(); ++i) {
                    const auto& cell = visited[i];
                    if (i > 0) {
                        BOOST_TEST((direction > 0.0 ? cell.low_rad == visited[i - 1].high_rad
                                                    : cell.high_rad == visited[i - 1].low_rad));
                    }
                    for (int j = 0; j <= 200; ++j) {
                        const auto c =
                            polar.at(cell.low_rad + (cell.high_rad - cell.low_rad) * j / 200.0);
                        BOOST_TEST(
                            (cell.lift_low <= c.lift + 1e-12 && c.lift <= cell.lift_high + 1e-12));
                        BOOST_TEST(
                            (cell.drag_low <= c.drag + 1e-12 && c.drag <= cell.drag_high + 1e-12));
                    }
                }
            }
            int count = 0;
            polar.visit_cells_from(a, direction,
                                   [&](const PolarCellBounds&) { return ++count < 3; });
            BOOST_TEST(count == std::min<int>(3, static_cast<int>(visited.size())));
        }
    }
    int outside = 0;
    polar.visit_cells_from(alpha.back() + 0.1, 1.0,
                           [&](const PolarCellBounds&) { return ++outside; });
    BOOST_TEST(outside == 0);
}

// The ranges of cL, cD and their slopes over an interval of angles hold every value the polar
// takes there, sampled densely (slopes from at(), values checked against them); the curvature
// coefficient holds |cL''| + 2 |cL'| + |cL| + |cD''| + 2 |cD'| + |cD| at every sample (cL'' and
// cD'' from differences of the slopes). None beyond the table, or where at() wraps.
BOOST_AUTO_TEST_CASE(ranges_over_an_interval_hold_the_polar_there) {
    for (const char* name : {"thesis_listing31", "apc10x7sf"}) {
        const auto& polar = test::bundled_case(name).airfoils().sections()[0].polar;
        const auto& alpha = polar.table().alpha_rad;
        const double low_end = std::max(alpha.front(), -pi), high_end = std::min(alpha.back(), pi);
        std::mt19937 random(23);
        std::uniform_real_distribution<double> inside(low_end + 1e-6, high_end - 0.05),
            width(0.0, 0.05);
        for (int k = 0; k < 200; ++k) {
            const double low = inside(random), high = low + width(random);
            const auto ranges = polar.ranges_over(low, high);
            const auto coefficient = polar.curvature_coefficient_over(low, high);
            BOOST_TEST_CONTEXT(name << " [" << low << ", " << high << "]") {
                BOOST_TEST_REQUIRE(ranges.has_value());
                BOOST_TEST_REQUIRE(coefficient.has_value());
                const auto holds = [](Interval r, double v) {
                    return r.low <= v + 1e-12 && v <= r.high + 1e-12;
                };
                constexpr int samples = 400;
                const double step = (high - low) / samples;
                for (int j = 0; j <= samples; ++j) {
                    const double a = low + step * j;
                    const auto c = polar.at(a);
                    BOOST_TEST(holds(ranges->lift, c.lift));
                    BOOST_TEST(holds(ranges->drag, c.drag));
                    BOOST_TEST(holds(ranges->lift_slope, c.lift_slope));
                    BOOST_TEST(holds(ranges->drag_slope, c.drag_slope));
                    if (j == 0 || step < 1e-9) continue;
                    const auto before = polar.at(a - step);
                    const double lift_curvature = std::abs(c.lift_slope - before.lift_slope) / step;
                    const double drag_curvature = std::abs(c.drag_slope - before.drag_slope) / step;
                    BOOST_TEST(*coefficient * (1.0 + 1e-9) >=
                               lift_curvature + 2.0 * std::abs(c.lift_slope) + std::abs(c.lift) +
                                   drag_curvature + 2.0 * std::abs(c.drag_slope) +
                                   std::abs(c.drag));
                }
            }
        }
        BOOST_TEST(!polar.ranges_over(alpha.back() + 0.01, alpha.back() + 0.02).has_value());
        BOOST_TEST(!polar.curvature_coefficient_over(-4.0, -3.9).has_value());
    }
    // a table short of the circle, continued beyond its ends by at(): no ranges there
    const auto plate = flat_plate(-90.0, 90.0);
    BOOST_TEST(!plate.ranges_over(100.0 * pi / 180.0, 101.0 * pi / 180.0).has_value());
    BOOST_TEST(plate.ranges_over(10.0 * pi / 180.0, 11.0 * pi / 180.0).has_value());
}

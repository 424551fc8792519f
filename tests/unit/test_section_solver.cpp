// The section solver: its solution satisfies the BEM equations (2.50, 2.51), its state is the one
// its induced velocities define, and it is the valid solution nearest to the undisturbed inflow
// angle (the documented rule), checked by an independent fine scan that eliminates lambda_p with
// eq. 2.51 and looks for sign changes of f1.
#include "model/section_solver.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <vector>

using namespace propload;

namespace {

constexpr double pi = std::numbers::pi;

// All solutions (phi) on the circle from a 0.02 deg scan: for each phi, f2 = 0 gives
// lambda_p = 2 |sin phi| lambda_t F / (sigma cq / 2 + 2 |sin phi| cos phi F), then f1 is evaluated
// by the model's equations at that state.
std::vector<double> scanned_solutions(const SectionGeometry& g, const AirfoilSet::AtRadius& airfoil,
                                      SectionInflow in) {
    const auto f1_at = [&](double phi, double& lambda_p) {
        const double s = std::sin(phi), c = std::cos(phi);
        const auto coeff = airfoil.at(g.theta_rad - phi);
        const double cq = coeff.lift * s + coeff.drag * c;
        const double F = prandtl_tip_loss(g.tip_loss_exponent_scale, phi).factor;
        lambda_p = 2.0 * std::abs(s) * in.tangential * F /
                   (0.5 * g.solidity * cq + 2.0 * std::abs(s) * c * F);
        const auto eq = evaluate_section_equations(g, airfoil, in, lambda_p * s - in.axial,
                                                   in.tangential - lambda_p * c);
        return eq.f1 / std::max(eq.lambda_p_sq, 1e-300);
    };
    std::vector<double> roots;
    const int n = 18000;
    double lp_prev = 0.0, prev = f1_at(-pi, lp_prev);
    for (int k = 1; k <= n; ++k) {
        const double phi = -pi + 2.0 * pi * k / n;
        double lp = 0.0;
        const double f = f1_at(phi, lp);
        if (std::isfinite(f) && std::isfinite(prev) && lp > 1e-6 && lp_prev > 1e-6 &&
            (f > 0.0) != (prev > 0.0) && std::abs(f - prev) < 1.0) {
            roots.push_back(phi);
        }
        prev = f;
        lp_prev = lp;
    }
    return roots;
}

double angular_distance(double a, double b) {
    return std::abs(std::remainder(a - b, 2.0 * pi));
}

} // namespace

namespace {

// The solution satisfies eqs. 2.50-2.51, its state is the one its induced velocities define, and
// it is the valid solution nearest phi0, over a grid of sections of three bundled cases.
void check_solutions_and_rule(RootSearch search, std::initializer_list<double> advance_ratios,
                              std::initializer_list<double> alphas_deg,
                              std::initializer_list<double> radius_ratios) {
    long checked = 0, multiple = 0;
    for (const char* name : {"navy5868-9", "apc10x7sf", "beaver"}) {
        const auto& p = test::bundled_case(name);
        const double R = p.geometry().tip_radius_m;
        for (const double J : advance_ratios) {
            for (const double pitch_deg : {0.0, 15.0, 35.0}) {
                for (const double alpha_deg : alphas_deg) {
                    for (const double x : radius_ratios) {
                        for (const double gamma : {0.0, 2.0}) {
                            const OperatingPoint op{J, pitch_deg * test::deg, alpha_deg * test::deg,
                                                    0.0};
                            const auto g = p.section_geometry(x, op.pitch_rad);
                            const auto airfoil =
                                p.airfoils().at_radius(p.geometry().ndr_of_radius(x * R));
                            const auto in = Propeller::inflow(op, x, gamma);
                            const auto sol = solve_section(g, airfoil, in, search);
                            BOOST_TEST_CONTEXT(name << " J " << J << " pitch " << pitch_deg
                                                    << " alpha " << alpha_deg << " x " << x
                                                    << " gamma " << gamma) {
                                BOOST_TEST((sol.status == SectionStatus::newton ||
                                            sol.status == SectionStatus::fallback));
                                const auto& eq = sol.equations;
                                const double scale = 0.5 * g.solidity * eq.lambda_p_sq;
                                BOOST_TEST(std::abs(eq.f1) <= 1e-9 * scale);
                                BOOST_TEST(std::abs(eq.f2) <= 1e-9 * scale);
                                // The state built at the root is the one its induced velocities
                                // define (eqs. 2.49-2.52 evaluated afresh).
                                const auto fresh = evaluate_section_equations(
                                    g, airfoil, in, eq.lambda_a, eq.lambda_r);
                                const auto close = [](double a, double b) {
                                    return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b));
                                };
                                BOOST_TEST(close(eq.phi, fresh.phi));
                                BOOST_TEST(close(eq.alpha_b, fresh.alpha_b));
                                BOOST_TEST(close(eq.lambda_p_sq, fresh.lambda_p_sq));
                                BOOST_TEST(close(eq.ct, fresh.ct));
                                BOOST_TEST(close(eq.cq, fresh.cq));
                                BOOST_TEST(close(eq.tip_loss.factor, fresh.tip_loss.factor));
                                BOOST_TEST(close(eq.tip_loss.slope, fresh.tip_loss.slope));
                                BOOST_TEST(close(eq.airfoil.lift_slope, fresh.airfoil.lift_slope));
                                const auto roots = scanned_solutions(g, airfoil, in);
                                BOOST_TEST(!roots.empty());
                                const double phi0 = std::atan2(in.axial, in.tangential);
                                double nearest = 10.0;
                                for (const double r : roots)
                                    nearest = std::min(nearest, angular_distance(r, phi0));
                                // The chosen solution is the nearest one, to the scan's resolution.
                                BOOST_TEST(angular_distance(eq.phi, phi0) <=
                                           nearest + 2.0 * pi / 18000 + 1e-9);
                                multiple += roots.size() > 1;
                                ++checked;
                            }
                        }
                    }
                }
            }
        }
    }
    BOOST_TEST_MESSAGE(checked << " sections checked, " << multiple << " with several solutions");
    BOOST_TEST(checked > 500);
}

} // namespace

// The default scan, up to alpha 50 deg: at 60-75 deg, and near static thrust (J 0.08, x 0.28), a
// few sections of the APC 10x7 SF have two roots within one scan step, nearer than the one it
// finds (README, "Section solver").
BOOST_AUTO_TEST_CASE(solution_satisfies_equations_and_rule) {
    check_solutions_and_rule(RootSearch::scan, {0.0, 0.4, 0.9, 1.6}, {0.0, 30.0, 50.0},
                             {0.3, 0.55, 0.8, 0.95});
}

// With the search for root pairs, the rule holds there too (it fails there for the default
// scan).
BOOST_AUTO_TEST_CASE(the_search_for_root_pairs_keeps_the_rule_where_the_scan_does_not) {
    check_solutions_and_rule(RootSearch::resolve_pairs, {0.0, 0.08, 0.4, 0.9, 1.6},
                             {0.0, 30.0, 50.0, 60.0, 75.0}, {0.28, 0.3, 0.55, 0.8, 0.95});
}

// A disk edgewise to the flow (theta = 90 deg) at lambda = x: the retreating blade's section at
// that radius moves with the cross-flow and sees (almost) no flow; every root of its equations is
// trivial, and the section carries no load (it was reported failed, and flagged whole tables).
BOOST_AUTO_TEST_CASE(a_section_moving_with_the_cross_flow_has_no_flow) {
    const Propeller& p = test::bundled_case("nr640_3blade");
    const double x = 0.4775, J = pi * x; // lambda = J / pi = x
    const OperatingPoint edgewise{J, 0.0, 0.5 * pi, 0.0};
    const auto in = Propeller::inflow(edgewise, x, 0.0); // gamma = 0 is the retreating side here
    BOOST_TEST(std::abs(in.tangential) < 1e-6);
    const auto solution = solve_section(p.section_geometry(x, 0.0), p.airfoil_at(x), in);
    BOOST_TEST(static_cast<int>(solution.status) == static_cast<int>(SectionStatus::no_flow));
    // And the whole disk at the operating points that had failed sections converges.
    SteadyOptions options;
    options.integration.tolerance = 1e-4;
    BOOST_TEST(p.steady({1.5, 0.0, 0.5 * pi, 0.0}, options).converged());
    BOOST_TEST(test::bundled_case("beaver").steady({3.0, 0.0, 0.5 * pi, 0.0}, options).converged());
}

// Inside a 1 deg bracket the residual is smooth (the polars are C2 splines), so Newton converges
// without bisection. It used to iterate to a step of 1e-14: an iterate an ulp past the root became
// a bracket end, every later step landed on it and was bisected down to 1e-15 (829 of 2662
// sections of this point marked fallback, 30 % of all residual evaluations).
BOOST_AUTO_TEST_CASE(newton_needs_no_bisection) {
    const Propeller& p = test::bundled_case("thesis_listing31");
    for (const double J : {1.1, 1.6, 2.5}) {
        for (const double alpha_deg : {0.0, 10.0}) {
            const auto r = p.steady({J, 30.0 * test::deg, alpha_deg * test::deg, 0.0});
            BOOST_TEST_CONTEXT("J " << J << " alpha " << alpha_deg) {
                BOOST_TEST(r.counts.failed == 0);
                BOOST_TEST(r.counts.fallback == 0); // the rest: Newton, and the tip (no flow)
            }
        }
    }
}

// Where the disk is nearly edgewise to the flow, the retreating blade's inboard sections see the
// tangential flow reversed (lambda_t < 0, phi0 near +-180 deg) and the scan may step past 180 deg
// to the root: the state is still reported as eqs. 2.49-2.52 define it, phi = atan2(u, w) in
// (-pi, pi], and it satisfies the equations.
BOOST_AUTO_TEST_CASE(reversed_tangential_flow_states_are_the_equations_own) {
    const Propeller& p = test::bundled_case("navy5868-9");
    long reversed = 0;
    for (const double J : {2.0, 3.0}) {
        for (const double x : {0.2, 0.3, 0.5}) {
            for (int k = 0; k < 16; ++k) {
                const OperatingPoint op{J, 20.0 * test::deg, 85.0 * test::deg, 0.0};
                const double gamma = 2.0 * pi * k / 16;
                const auto g = p.section_geometry(x, op.pitch_rad);
                const auto airfoil = p.airfoil_at(x);
                const auto in = Propeller::inflow(op, x, gamma);
                const auto sol = solve_section(g, airfoil, in);
                if (sol.status != SectionStatus::newton && sol.status != SectionStatus::fallback)
                    continue;
                reversed += in.tangential < 0.0;
                const auto& eq = sol.equations;
                const auto fresh =
                    evaluate_section_equations(g, airfoil, in, eq.lambda_a, eq.lambda_r);
                BOOST_TEST_CONTEXT("J " << J << " x " << x << " gamma " << gamma) {
                    BOOST_TEST((eq.phi > -pi && eq.phi <= pi));
                    BOOST_TEST(std::abs(eq.phi - fresh.phi) <= 1e-12);
                    BOOST_TEST(std::abs(eq.alpha_b - fresh.alpha_b) <= 1e-12);
                    const double scale = 0.5 * g.solidity * eq.lambda_p_sq;
                    BOOST_TEST(std::abs(fresh.f1) <= 1e-9 * scale);
                    BOOST_TEST(std::abs(fresh.f2) <= 1e-9 * scale);
                }
            }
        }
    }
    BOOST_TEST(reversed > 0); // the case this test is about occurs
}

// The unsteady model: Theodorsen's function against exact values, the quasi-steady limit
// against central finite differences of the steady model, the axial-flow symmetry between alpha
// and beta, and the frequency dependence that C(k) predicts.
#include "model/section_solver.hpp"
#include "model/theodorsen.hpp"
#include "model/unsteady.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

using namespace propload;

namespace {

using Complex = std::complex<double>;

SteadyOptions fixed_rule() {
    // The same nodes for every evaluation, so that the finite difference of the integral is the
    // integral of the finite differences.
    SteadyOptions o;
    o.integration.fixed_radial_panels = 24;
    o.integration.fixed_azimuth_points = 32;
    return o;
}

LoadVector<double> central_difference(const Propeller& p, OperatingPoint op, InflowAngle wrt,
                                      double h) {
    auto plus = op, minus = op;
    (wrt == InflowAngle::alpha ? plus.alpha_rad : plus.beta_rad) += h;
    (wrt == InflowAngle::alpha ? minus.alpha_rad : minus.beta_rad) -= h;
    const auto a = p.steady(plus, fixed_rule()).coefficients,
               b = p.steady(minus, fixed_rule()).coefficients;
    LoadVector<double> d{};
    for (std::size_t j = 0; j < d.size(); ++j)
        d[j] = (a[j] - b[j]) / (2.0 * h);
    return d;
}

} // namespace

BOOST_AUTO_TEST_CASE(theodorsen_matches_exact_values) {
    std::ifstream in(test::source_path("validation/theodorsen_function/theodorsen_C_of_k.csv"));
    BOOST_REQUIRE(in);
    int rows = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#' || line[0] == 'k') continue;
        std::istringstream row(line);
        double k, F, G;
        char c;
        row >> k >> c >> F >> c >> G;
        const auto C = theodorsen(k);
        BOOST_TEST_CONTEXT("k " << k) {
            BOOST_TEST(std::abs(C.real() - F) <= 1e-6);
            BOOST_TEST(std::abs(C.imag() - G) <= 1e-6);
        }
        ++rows;
    }
    BOOST_TEST(rows > 20);
    // Limits: C -> 1 as k -> 0 and C -> 1/2 as k -> infinity, never NaN.
    for (const double k : {0.0, 1e-300, 1e-12, 1e-8})
        BOOST_TEST(std::abs(theodorsen(k) - 1.0) < 1e-6);
    for (const double k : {1e3, 1e5, 1e12, 1e300})
        BOOST_TEST(std::abs(theodorsen(k) - 0.5) < 1e-3);
    for (double k = 1e-9; k < 1e9; k *= 1.7) {
        BOOST_TEST(std::isfinite(theodorsen(k).real()));
        BOOST_TEST(std::isfinite(theodorsen(k).imag()));
    }
}

BOOST_AUTO_TEST_CASE(tabulated_theodorsen_is_the_hankel_value) {
    // Every decade of the table, at points between its nodes.
    double worst = 0.0;
    for (double lk = -8.0; lk <= 4.0; lk += 0.0137) {
        const double k = std::pow(10.0, lk);
        worst = std::max(worst, std::abs(theodorsen(k) - theodorsen_from_hankel(k)));
    }
    BOOST_TEST_MESSAGE("tabulated C(k): largest difference " << worst);
    BOOST_TEST(worst < 1e-9);
}

BOOST_AUTO_TEST_CASE(quasi_steady_limit_equals_finite_difference) {
    const auto& p = test::bundled_case("navy5868-9");
    const double pitch = p.pitch_for_beta75(25.0 * test::deg);
    for (const auto& op :
         {OperatingPoint{0.8, pitch, 0.0, 0.0}, OperatingPoint{0.8, pitch, 10.0 * test::deg, 0.0},
          OperatingPoint{1.0, pitch, 5.0 * test::deg, 4.0 * test::deg}}) {
        const double frequencies[] = {0.0, 1e-5};
        // Both angles in one integration, as the table generator computes them.
        constexpr InflowAngle angles[2] = {InflowAngle::alpha, InflowAngle::beta};
        const auto together = unsteady_derivatives(p, op, angles, frequencies, fixed_rule());
        for (const auto wrt : angles) {
            const auto u = unsteady_derivatives(p, op, wrt, frequencies, fixed_rule());
            const auto& shared = together[wrt == InflowAngle::alpha ? 0 : 1];
            const auto fd = central_difference(p, op, wrt, 1e-4);
            double largest = 0.0;
            for (const double v : fd)
                largest = std::max(largest, std::abs(v));
            double worst = 0.0;
            for (std::size_t j = 0; j < fd.size(); ++j) {
                const double scale = std::max(std::abs(fd[j]), 1e-3 * largest);
                worst = std::max(worst, std::abs(u.derivatives[0][j].real() - fd[j]) / scale);
                BOOST_TEST_CONTEXT("alpha " << op.alpha_rad / test::deg << " beta "
                                            << op.beta_rad / test::deg << " wrt "
                                            << (wrt == InflowAngle::alpha ? "alpha" : "beta")
                                            << " component " << j) {
                    BOOST_TEST(std::abs(u.derivatives[0][j].real() - fd[j]) <= 1e-4 * scale);
                    BOOST_TEST(std::abs(shared.derivatives[0][j].real() - fd[j]) <= 1e-4 * scale);
                    BOOST_TEST(u.derivatives[0][j].imag() == 0.0);
                    // freq -> 0: the imaginary part tends to zero with the frequency.
                    BOOST_TEST(std::abs(u.derivatives[1][j].imag()) <= 1e-3 * largest);
                }
            }
            BOOST_TEST_MESSAGE("quasi-steady identity: worst relative difference " << worst);
        }
    }
}

BOOST_AUTO_TEST_CASE(axial_flow_beta_is_alpha_turned_by_90_deg) {
    const auto& p = test::bundled_case("beaver");
    const OperatingPoint op{0.7, 0.0, 0.0, 0.0};
    const double frequencies[] = {0.0, 0.5, 1.0, 3.0};
    SteadyOptions o;
    o.integration.tolerance = 1e-7;
    const auto a = unsteady_derivatives(p, op, InflowAngle::alpha, frequencies, o);
    const auto b = unsteady_derivatives(p, op, InflowAngle::beta, frequencies, o);
    for (std::size_t f = 0; f < std::size(frequencies); ++f) {
        const auto& da = a.derivatives[f];
        const auto& db = b.derivatives[f];
        const double tol = 1e-6 * (std::abs(da[2]) + std::abs(da[5]));
        BOOST_TEST_CONTEXT("freq " << frequencies[f]) {
            BOOST_TEST(std::abs(db[1] - da[2]) <= tol);
            BOOST_TEST(std::abs(db[2] + da[1]) <= tol);
            BOOST_TEST(std::abs(db[4] - da[5]) <= tol);
            BOOST_TEST(std::abs(db[5] + da[4]) <= tol);
            BOOST_TEST(std::abs(da[0]) <= tol); // no first-order thrust change in axial flow
            BOOST_TEST(std::abs(da[3]) <= tol);
            BOOST_TEST(std::abs(da[2]) > 1e3 * tol);
        }
    }
}

BOOST_AUTO_TEST_CASE(phase_follows_theodorsen) {
    // Navy 5868-9 at J = 1.2, beta75 = 35 deg: the phase of dCFz/dalpha relative to its
    // quasi-steady value lags at low frequency, by less than arg(i k/2 + C(k)) of the 0.75 R
    // section (the induced flow responds as well), reaches its largest lag, and turns into a lead
    // once the apparent-mass term i k/2 dominates, as arg(i k/2 + C(k)) does.
    const auto& p = test::bundled_case("navy5868-9");
    const OperatingPoint op{1.2, p.pitch_for_beta75(35.0 * test::deg), 0.0, 0.0};
    std::vector<double> frequencies;
    for (double f = 0.0; f <= 6.0 + 1e-9; f += 0.25)
        frequencies.push_back(f);
    const auto u = unsteady_derivatives(p, op, InflowAngle::alpha, frequencies);
    const auto g = p.section_geometry(0.75, op.pitch_rad);
    const double lambda_p = std::hypot(1.2 / 3.14159265358979323846, 0.75); // induction neglected
    double largest_lag = 0.0, k_at_largest = 0.0;
    for (std::size_t f = 1; f < frequencies.size(); ++f) {
        const double phase = std::arg(u.derivatives[f][2] / u.derivatives[0][2]);
        const double k = frequencies[f] * g.chord_over_tip / (2.0 * lambda_p);
        const double predicted = std::arg(oscillating_normal_force_factor(k));
        BOOST_TEST_MESSAGE("freq " << frequencies[f] << " k75 " << k << " phase "
                                   << phase / test::deg << " deg, arg(ik/2+C) "
                                   << predicted / test::deg << " deg");
        if (k <= 0.15) {
            BOOST_TEST(phase < 0.0);
            BOOST_TEST(phase >= predicted - 1.0 * test::deg);
        }
        if (-phase > largest_lag) {
            largest_lag = -phase;
            k_at_largest = k;
        }
    }
    BOOST_TEST(k_at_largest > 0.02);
    BOOST_TEST(k_at_largest < 0.3);
    BOOST_TEST(std::arg(u.derivatives.back()[2] / u.derivatives[0][2]) >
               0.0); // a lead at k75 ~ 0.44
    BOOST_TEST(std::arg(oscillating_normal_force_factor(0.44)) > 0.0);
}

BOOST_AUTO_TEST_CASE(steady_phase_lag_at_0_6_R) {
    // Sec. 2.6: Delta_gamma at the 0.6 R section of the Navy 5868-9 at J = 1.2 (the thesis finds
    // 8.39 deg for the propeller of NACA TR 1205, fig. 4.11), against eq. 2.81 evaluated here.
    const auto& p = test::bundled_case("navy5868-9");
    const OperatingPoint op{1.2, p.pitch_for_beta75(35.0 * test::deg), 0.0, 0.0};
    const auto g = p.section_geometry(0.6, op.pitch_rad);
    const auto airfoil =
        p.airfoils().at_radius(p.geometry().ndr_of_radius(0.6 * p.geometry().tip_radius_m));
    const auto sol = solve_section(g, airfoil, Propeller::inflow(op, 0.6, 0.0));
    const double lag = Propeller::phase_lag_rad(g, sol.equations);
    const double k = g.chord_over_tip / (2.0 * std::sqrt(sol.equations.lambda_p_sq));
    const Complex T = Complex(0.0, 0.5 * k) + theodorsen(k);
    BOOST_TEST(lag == -std::atan2(T.imag(), T.real()), boost::test_tools::tolerance(1e-12));
    BOOST_TEST_MESSAGE("phase lag at 0.6 R: " << lag / test::deg << " deg, k = " << k);
    BOOST_TEST(lag > 0.0);
    BOOST_TEST(lag < 15.0 * test::deg);
}

BOOST_AUTO_TEST_CASE(phase_lag_option_turns_the_in_plane_loads) {
    // With the lag, the in-plane loads of an inclined propeller turn in the sense of rotation:
    // the side force and yawing moment pick up components of the other axis.
    const auto& p = test::bundled_case("navy5868-9");
    const OperatingPoint op{1.0, p.pitch_for_beta75(30.0 * test::deg), 10.0 * test::deg, 0.0};
    SteadyOptions lagged;
    lagged.phase_lag = true;
    const auto a = p.steady(op).coefficients, b = p.steady(op, lagged).coefficients;
    BOOST_TEST(a[0] == b[0], boost::test_tools::tolerance(
                                 1e-6)); // thrust and torque unchanged (to the tolerance)
    BOOST_TEST(a[3] == b[3], boost::test_tools::tolerance(1e-6));
    BOOST_TEST(std::abs(a[1]) < 1e-12);
    BOOST_TEST(std::abs(b[1]) > 1e-3 * std::abs(a[2])); // CFy appears
    BOOST_TEST(std::hypot(b[1], b[2]) == std::hypot(a[1], a[2]),
               boost::test_tools::tolerance(0.02));
}

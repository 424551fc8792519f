#include "unsteady.hpp"

#include "azimuth.hpp"
#include "inflow_field.hpp"
#include "theodorsen.hpp"

#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <optional>

namespace propload {

namespace {

constexpr double pi = std::numbers::pi;
using Complex = std::complex<double>;

// One solved section at one frequency: the elemental dCT and dCQ (eqs. 2.67-2.68) per unit
// d lambda_x and per unit d lambda_t. They are linear in the inflow derivative, so the loads of
// every azimuth and angle that share the steady solution follow by combination.
struct FrequencyResponse {
    double x;
    bool loaded;
    Complex ct_axial, ct_tangential, cq_axial, cq_tangential;

    // The six elemental load derivatives at azimuth gamma (its sine s and cosine c) for the inflow
    // derivative d_inflow (eq. 2.69, axes of propeller.hpp).
    LoadVector<Complex> load_derivative(SectionInflow d_inflow, double s, double c) const {
        if (!loaded) return {};
        const Complex dct = ct_axial * d_inflow.axial + ct_tangential * d_inflow.tangential;
        const Complex dcq = cq_axial * d_inflow.axial + cq_tangential * d_inflow.tangential;
        return {dct, dcq / x * s, -dcq / x * c, -dcq, dct * x * s, -dct * x * c};
    }
};

// One solved section linearised (eqs. 2.56-2.60, with cZ' times i k/2 + C(k), eq. 2.74). The
// residual partials are affine in the normal-force factor f, d(f) = d(0) + f (d(1) - d(0)), so
// they are computed once, real, and every frequency costs one C(k) and a 2x2 complex solve.
class SectionLinearisation {
  public:
    SectionLinearisation(const SectionGeometry& g, const SectionEquations& eq)
        : x_(g.radius_ratio), eq_(eq), loaded_(eq.lambda_p_sq > 0.0 && eq.tip_loss.factor != 0.0) {
        if (!loaded_) return;
        reduced_frequency_per_freq_ = g.chord_over_tip / (2.0 * std::sqrt(eq.lambda_p_sq));
        at_zero_ = residual_partials(eq, g, 0.0).d;
        const auto at_one = residual_partials(eq, g, 1.0).d;
        for (std::size_t i = 0; i < 2; ++i)
            for (std::size_t q = 0; q < 4; ++q)
                per_factor_[i][q] = at_one[i][q] - at_zero_[i][q];
    }

    FrequencyResponse at(double freq) const {
        if (!loaded_) return {x_, false, {}, {}, {}, {}};
        // eq. 2.79 with freq = f/n
        const Complex factor = oscillating_normal_force_factor(freq * reduced_frequency_per_freq_);
        std::array<std::array<Complex, 4>, 2> d;
        for (std::size_t i = 0; i < 2; ++i)
            for (std::size_t q = 0; q < 4; ++q)
                d[i][q] = at_zero_[i][q] + factor * per_factor_[i][q];
        const Complex inverse_det = 1.0 / (d[0][0] * d[1][1] - d[0][1] * d[1][0]); // Cramer
        const auto& eq = eq_;
        const double m = eq.momentum_sign, F = eq.tip_loss.factor;
        const double scale = 4.0 * x_ * m / pi;
        // dCT, dCQ for the inflow derivative (d lambda_x, d lambda_t)
        const auto respond = [&](double dx, double dt) {
            const Complex rhs1 = -(d[0][2] * dx + d[0][3] * dt);
            const Complex rhs2 = -(d[1][2] * dx + d[1][3] * dt);
            const Complex d_lambda_a = (d[1][1] * rhs1 - d[0][1] * rhs2) * inverse_det;
            const Complex d_lambda_r = (d[0][0] * rhs2 - d[1][0] * rhs1) * inverse_det;
            // eqs. 2.67-2.68 with |u|: d(4 x |u| lambda_a F / pi) and d(4 x^2 |u| lambda_r F / pi)
            const Complex du = dx + d_lambda_a;
            const Complex dw = dt - d_lambda_r;
            const Complex dphi = (eq.w * du - eq.u * dw) / eq.lambda_p_sq;
            const Complex dF = eq.tip_loss.slope * dphi;
            return std::pair{
                scale * (du * F * eq.lambda_a + eq.u * dF * eq.lambda_a + eq.u * F * d_lambda_a),
                scale * x_ *
                    (du * F * eq.lambda_r + eq.u * dF * eq.lambda_r + eq.u * F * d_lambda_r)};
        };
        const auto [ct_axial, cq_axial] = respond(1.0, 0.0);
        const auto [ct_tangential, cq_tangential] = respond(0.0, 1.0);
        return {x_, true, ct_axial, ct_tangential, cq_axial, cq_tangential};
    }

  private:
    double x_;
    SectionEquations eq_;
    bool loaded_;
    double reduced_frequency_per_freq_ = 0.0;
    std::array<std::array<double, 4>, 2> at_zero_{}, per_factor_{};
};

} // namespace

std::vector<UnsteadyResult> unsteady_derivatives(const Propeller& propeller,
                                                 const OperatingPoint& op,
                                                 std::span<const InflowAngle> angles,
                                                 std::span<const double> frequencies,
                                                 const SteadyOptions& options) {
    UnsteadyResult result;
    result.frequencies.assign(frequencies.begin(), frequencies.end());
    const std::size_t nf = frequencies.size(), na = angles.size();
    // The integrand: [angle][frequency][component], one set of nodes for all.
    const std::size_t per_angle = load_component_count * nf;
    const auto& geometry = propeller.geometry();
    const double R = geometry.tip_radius_m;
    const double x_hub = geometry.hub_radius_m / R;
    const bool axisymmetric = op.alpha_rad == 0.0 && op.beta_rad == 0.0;
    IntegrationReport report;

    const InflowField inflow_field(op);
    const Azimuth cross_flow = Azimuth::of(inflow_field.cross_flow_azimuth());
    const auto linearise = [&](const SectionGeometry& g, const SectionSolution& solution) {
        const SectionLinearisation section(g, solution.equations);
        std::vector<FrequencyResponse> per_frequency;
        per_frequency.reserve(nf);
        for (const double freq : frequencies)
            per_frequency.push_back(section.at(freq));
        return per_frequency;
    };
    // The derivatives of one section at the azimuths that share its steady solution (one, the
    // pair gamma_c +- delta, or in axial flow every azimuth), summed.
    const auto derivatives_at = [&](const std::vector<FrequencyResponse>& per_frequency,
                                    std::initializer_list<Azimuth> azimuths) {
        std::vector<Complex> values(per_angle * na);
        for (const Azimuth& azimuth : azimuths) {
            const double s = azimuth.sin, c = azimuth.cos;
            for (std::size_t a = 0; a < na; ++a) {
                const auto d_inflow = angles[a] == InflowAngle::alpha
                                          ? inflow_field.derivative_wrt_alpha(s, c)
                                          : inflow_field.derivative_wrt_beta(s, c);
                for (std::size_t f = 0; f < nf; ++f) {
                    const auto d = per_frequency[f].load_derivative(d_inflow, s, c);
                    for (std::size_t j = 0; j < load_component_count; ++j)
                        values[a * per_angle + f * load_component_count + j] += d[j];
                }
            }
        }
        return values;
    };
    const auto solve = [&](const SectionGeometry& g, const AirfoilSet::AtRadius& airfoil,
                           const Azimuth& azimuth) {
        auto solution =
            solve_section(g, airfoil, inflow_field.at(g.radius_ratio, azimuth.sin, azimuth.cos));
        result.counts.add(solution.status);
        return solution;
    };
    const auto ring_integral = [&](double x, const IntegrationSettings& ring_settings,
                                   double scale) {
        const auto g = propeller.section_geometry(x, op.pitch_rad);
        const auto airfoil = propeller.airfoil_at(x);
        // In axial flow every azimuth has the same steady solution: solve and linearise it once
        // per ring.
        std::optional<std::vector<FrequencyResponse>> shared;
        if (axisymmetric) shared = linearise(g, solve(g, airfoil, Azimuth::zero()));
        // A fixed rule keeps its nodes at gamma = 2 pi k / N (Propeller::steady does the same).
        const bool fixed_nodes = ring_settings.fixed_azimuth_points > 0;
        const Azimuth anchor = fixed_nodes ? Azimuth::zero() : cross_flow;
        const auto pair = [&](double delta) {
            const Azimuth offset = Azimuth::of(delta);
            const Azimuth plus = Azimuth::sum(anchor, offset);
            const Azimuth minus = Azimuth::sum(anchor, offset.mirrored());
            std::vector<FrequencyResponse> solved_here;
            if (!shared) solved_here = linearise(g, solve(g, airfoil, plus));
            const auto& at_plus = shared ? *shared : solved_here;
            if (delta == 0.0 || delta == pi) // the pair is one azimuth, counted twice
                return 2.0 * derivatives_at(at_plus, {plus});
            if (fixed_nodes && !shared)
                return derivatives_at(at_plus, {plus}) +
                       derivatives_at(linearise(g, solve(g, airfoil, minus)), {minus});
            return derivatives_at(at_plus, {plus, minus});
        };
        return integrate_ring(pair, ring_settings, report, scale);
    };
    const auto total = integrate_over_radius(ring_integral, x_hub, options.integration, report);
    result.integration_converged = report.converged;
    std::vector<UnsteadyResult> results(na, result);
    for (std::size_t a = 0; a < na; ++a) {
        for (std::size_t f = 0; f < nf; ++f) {
            LoadVector<Complex> d{};
            const auto first =
                total.begin() + static_cast<long>(a * per_angle + f * load_component_count);
            std::copy(first, first + static_cast<long>(load_component_count), d.begin());
            results[a].derivatives.push_back(d);
        }
    }
    return results;
}

UnsteadyResult unsteady_derivatives(const Propeller& propeller, const OperatingPoint& op,
                                    InflowAngle wrt, std::span<const double> frequencies,
                                    const SteadyOptions& options) {
    const InflowAngle angles[1] = {wrt};
    return std::move(unsteady_derivatives(propeller, op, angles, frequencies, options).front());
}

LoadVector<double> linear_approximation(const LoadVector<double>& steady,
                                        const LoadVector<std::complex<double>>& derivative,
                                        double delta_rad) {
    LoadVector<double> c = steady;
    for (std::size_t j = 0; j < c.size(); ++j)
        c[j] += derivative[j].real() * delta_rad; // eqs. 2.72-2.73
    return c;
}

} // namespace propload

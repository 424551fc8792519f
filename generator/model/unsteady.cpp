#include "unsteady.hpp"

#include "azimuth.hpp"
#include "inflow_field.hpp"
#include "integrand_allocator.hpp"
#include "theodorsen.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <numbers>

namespace propload {

namespace {

constexpr double pi = std::numbers::pi;
using Complex = std::complex<double>;
// The integrand at a node: [angle][frequency][component].
using Integrand = std::vector<Complex, IntegrandAllocator<Complex>>;

// a b without the library's recovery of an infinite product from NaN parts (C99 Annex G): the
// factors here are finite, and the test for NaN would be most of the product's cost. The same
// operations, so the same bits, as the library's for finite factors.
Complex product(const Complex& a, const Complex& b) {
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// The inflow derivatives of the azimuths that share one section's solution, projected as the
// loads are (eq. 2.69, axes of propeller.hpp): per component j, the sums over those azimuths of
// d lambda_x p_j and d lambda_t p_j, p = (1, s/x, -c/x, -1, x s, -x c) at azimuth gamma (sine s,
// cosine c). The same for every frequency.
struct ProjectedInflow {
    LoadVector<double> axial{}, tangential{};

    void add(SectionInflow d_inflow, double x, double s, double c) {
        const LoadVector<double> p{1.0, s / x, -c / x, -1.0, x * s, -x * c};
        for (std::size_t j = 0; j < load_component_count; ++j) {
            axial[j] += d_inflow.axial * p[j];
            tangential[j] += d_inflow.tangential * p[j];
        }
    }
};

// One solved section at one frequency: the elemental dCT and dCQ (eqs. 2.67-2.68) per unit
// d lambda_x and per unit d lambda_t. They are linear in the inflow derivative, so the loads of
// every azimuth and angle that share the steady solution follow by combination.
struct FrequencyResponse {
    bool loaded;
    Complex ct_axial, ct_tangential, cq_axial, cq_tangential;

    // The six elemental load derivatives summed over the azimuths of `inflow`, into out[0..5]:
    // CFx, CMy and CMz project dCT, CFy, CFz and CMx project dCQ.
    void load_derivative(const ProjectedInflow& inflow, Complex* out) const {
        if (!loaded) {
            std::fill_n(out, load_component_count, Complex{});
            return;
        }
        const auto projected = [&](std::size_t j, const Complex& axial, const Complex& tangential) {
            out[j] = axial * inflow.axial[j] + tangential * inflow.tangential[j];
        };
        projected(0, ct_axial, ct_tangential);
        projected(1, cq_axial, cq_tangential);
        projected(2, cq_axial, cq_tangential);
        projected(3, cq_axial, cq_tangential);
        projected(4, ct_axial, ct_tangential);
        projected(5, ct_axial, ct_tangential);
    }
};

// c0 + c1 f + c2 f^2 with real coefficients, at a complex f.
struct Quadratic {
    double c0 = 0.0, c1 = 0.0, c2 = 0.0;

    // (p0 + p1 f)(q0 + q1 f)
    static Quadratic product(double p0, double p1, double q0, double q1) {
        return {p0 * q0, p0 * q1 + p1 * q0, p1 * q1};
    }
    Quadratic operator-(const Quadratic& o) const { return {c0 - o.c0, c1 - o.c1, c2 - o.c2}; }
    // k0 this + ka a + kr r, real k
    static Quadratic combination(double k0, const Quadratic& d, double ka, const Quadratic& a,
                                 double kr, const Quadratic& r) {
        return {k0 * d.c0 + ka * a.c0 + kr * r.c0, k0 * d.c1 + ka * a.c1 + kr * r.c1,
                k0 * d.c2 + ka * a.c2 + kr * r.c2};
    }
    Complex at(const Complex& f, const Complex& f_squared) const {
        return c0 + c1 * f + c2 * f_squared;
    }
};

// One solved section linearised (eqs. 2.56-2.60, with cZ' times f = i k/2 + C(k), eq. 2.74). The
// residual partials are affine in f, d(f) = d(0) + f (d(1) - d(0)) (affine_residual_partials), so
// the Cramer solution of the 2x2 system and the elemental dCT, dCQ that follow (eqs. 2.67-2.68,
// linear in d lambda_a and d lambda_r) are ratios of quadratics in f with real coefficients:
// computed once per section, every frequency then costs one C(k), one complex division and four
// quadratics.
class SectionLinearisation {
  public:
    SectionLinearisation(const SectionGeometry& g, const SectionEquations& eq)
        : loaded_(eq.lambda_p_sq > 0.0 && eq.tip_loss.factor != 0.0) {
        if (!loaded_) return;
        reduced_frequency_per_freq_ = g.chord_over_tip / (2.0 * std::sqrt(eq.lambda_p_sq));
        log_reduced_frequency_per_freq_ = std::log(reduced_frequency_per_freq_);
        const auto partials = affine_residual_partials(eq, g);
        const auto& a = partials.base;       // d(0)
        const auto& b = partials.per_factor; // d(1) - d(0)
        // det = d00 d11 - d01 d10 (Cramer)
        determinant_ = Quadratic::product(a[0][0], b[0][0], a[1][1], b[1][1]) -
                       Quadratic::product(a[0][1], b[0][1], a[1][0], b[1][0]);
        const double x = g.radius_ratio, m = eq.momentum_sign, F = eq.tip_loss.factor;
        const double dF_dphi = eq.tip_loss.slope, u = eq.u, w = eq.w, p2 = eq.lambda_p_sq;
        const double scale = 4.0 * x * m / pi;
        // For the inflow derivative (d lambda_x, d lambda_t) = (1, 0), then (0, 1): the right-hand
        // side -(d0q, d1q), q = 2, 3; d lambda_a = N_a / det, d lambda_r = N_r / det with
        // N_a = d01 d1q - d11 d0q, N_r = d10 d0q - d00 d1q.
        for (std::size_t input = 0; input < 2; ++input) {
            const std::size_t q = 2 + input;
            const double dx = input == 0 ? 1.0 : 0.0, dt = input == 0 ? 0.0 : 1.0;
            const Quadratic n_a = Quadratic::product(a[0][1], b[0][1], a[1][q], b[1][q]) -
                                  Quadratic::product(a[1][1], b[1][1], a[0][q], b[0][q]);
            const Quadratic n_r = Quadratic::product(a[1][0], b[1][0], a[0][q], b[0][q]) -
                                  Quadratic::product(a[0][0], b[0][0], a[1][q], b[1][q]);
            // eqs. 2.67-2.68 with |u|: d(4 x |u| lambda_a F / pi) and d(4 x^2 |u| lambda_r F / pi),
            // with du = dx + d lambda_a, dw = dt - d lambda_r, dF = F' (w du - u dw) / lambda_p^2:
            // k (k0 + ka d lambda_a + kr d lambda_r), k = 4 x sign(u) / pi for dCT, times x for
            // dCQ.
            const double dphi_inflow = (w * dx - u * dt) / p2;
            const auto response = [&](double lambda, double k_own_a, double k_own_r, double k) {
                const double k0 = lambda * F * dx + u * lambda * dF_dphi * dphi_inflow;
                const double ka = lambda * F + u * lambda * dF_dphi * w / p2 + k_own_a;
                const double kr = u * lambda * dF_dphi * u / p2 + k_own_r;
                return Quadratic::combination(k * k0, determinant_, k * ka, n_a, k * kr, n_r);
            };
            thrust_[input] = response(eq.lambda_a, u * F, 0.0, scale);
            torque_[input] = response(eq.lambda_r, 0.0, u * F, scale * x);
        }
    }

    // At freq = f/n, with ln(freq) given.
    FrequencyResponse at(double freq, double log_freq) const {
        if (!loaded_) return {false, {}, {}, {}, {}};
        // eq. 2.79 with freq = f/n
        const Complex f = oscillating_normal_force_factor(
            freq * reduced_frequency_per_freq_, log_freq + log_reduced_frequency_per_freq_);
        const Complex f_squared = product(f, f);
        // 1 / det as conj(det) / |det|^2: det is bounded and non-zero at a solved section, so
        // the scaling and the infinity tests of the library's complex division are not needed.
        const Complex det = determinant_.at(f, f_squared);
        const Complex inverse_det = std::conj(det) / std::norm(det);
        return {true, product(thrust_[0].at(f, f_squared), inverse_det),
                product(thrust_[1].at(f, f_squared), inverse_det),
                product(torque_[0].at(f, f_squared), inverse_det),
                product(torque_[1].at(f, f_squared), inverse_det)};
    }

  private:
    bool loaded_;
    double reduced_frequency_per_freq_ = 0.0, log_reduced_frequency_per_freq_ = 0.0;
    Quadratic determinant_;
    // Numerators of dCT and dCQ over det, per unit d lambda_x ([0]) and d lambda_t ([1]).
    std::array<Quadratic, 2> thrust_{}, torque_{};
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
    std::vector<double> log_frequencies;
    for (const double freq : frequencies)
        log_frequencies.push_back(std::log(freq)); // -inf at 0, where C(0) = 1 needs no log
    // The section's response at every frequency, into per_frequency (its capacity kept, so that
    // a ring's sections allocate once).
    const auto linearise = [&](const SectionGeometry& g, const SectionSolution& solution,
                               std::vector<FrequencyResponse>& per_frequency)
        -> const std::vector<FrequencyResponse>& {
        const SectionLinearisation section(g, solution.equations);
        per_frequency.clear();
        for (std::size_t f = 0; f < nf; ++f)
            per_frequency.push_back(section.at(frequencies[f], log_frequencies[f]));
        return per_frequency;
    };
    // The derivatives of one section at the azimuths that share its steady solution (one, the
    // pair gamma_c +- delta, or in axial flow every azimuth), summed.
    const auto derivatives_at = [&](double x, const std::vector<FrequencyResponse>& per_frequency,
                                    std::initializer_list<Azimuth> azimuths) {
        Integrand values(per_angle * na);
        for (std::size_t a = 0; a < na; ++a) {
            ProjectedInflow inflow;
            for (const Azimuth& azimuth : azimuths) {
                const double s = azimuth.sin, c = azimuth.cos;
                inflow.add(angles[a] == InflowAngle::alpha ? inflow_field.derivative_wrt_alpha(s, c)
                                                           : inflow_field.derivative_wrt_beta(s, c),
                           x, s, c);
            }
            Complex* out = values.data() + a * per_angle; // [frequency][component]
            for (const FrequencyResponse& response : per_frequency) {
                response.load_derivative(inflow, out);
                out += load_component_count;
            }
        }
        return values;
    };
    const auto solve = [&](const SectionGeometry& g, const AirfoilSet::AtRadius& airfoil,
                           const Azimuth& azimuth) {
        auto solution =
            solve_section(g, airfoil, inflow_field.at(g.radius_ratio, azimuth.sin, azimuth.cos),
                          options.root_search);
        result.counts.add(solution.status);
        return solution;
    };
    // A fixed rule keeps its nodes at gamma = 2 pi k / N (Propeller::steady does the same).
    const bool fixed_nodes = options.integration.fixed_azimuth_points > 0;
    const Azimuth anchor = fixed_nodes ? Azimuth::zero() : cross_flow;
    const auto ring_pair = [&](double x) {
        const auto g = propeller.section_geometry(x, op.pitch_rad);
        const auto airfoil = propeller.airfoil_at(x);
        // In axial flow every azimuth has the same steady solution: solve and linearise it once
        // per ring.
        std::vector<FrequencyResponse> shared, at_plus, at_minus;
        if (axisymmetric) linearise(g, solve(g, airfoil, Azimuth::zero()), shared);
        return [&, x, g, airfoil, shared = std::move(shared), at_plus = std::move(at_plus),
                at_minus = std::move(at_minus)](double delta) mutable {
            const Azimuth offset = Azimuth::of_ring_node(delta);
            const Azimuth plus = Azimuth::sum(anchor, offset);
            const Azimuth minus = Azimuth::sum(anchor, offset.mirrored());
            const auto& solved_plus =
                axisymmetric ? shared : linearise(g, solve(g, airfoil, plus), at_plus);
            if (delta == 0.0 || delta == pi) // the pair is one azimuth, counted twice
                return 2.0 * derivatives_at(x, solved_plus, {plus});
            if (fixed_nodes && !axisymmetric)
                return derivatives_at(x, solved_plus, {plus}) +
                       derivatives_at(x, linearise(g, solve(g, airfoil, minus), at_minus), {minus});
            return derivatives_at(x, solved_plus, {plus, minus});
        };
    };
    const auto total = integrate_over_disk(ring_pair, x_hub, options.integration, report);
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

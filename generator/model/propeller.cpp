#include "propeller.hpp"

#include "azimuth.hpp"
#include "inflow_field.hpp"
#include "theodorsen.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>

namespace propload {

namespace {

constexpr double pi = std::numbers::pi;

// Elemental coefficients per dx dgamma, x = r/R, at the azimuth with sine s and cosine c (eqs.
// 2.53-2.55 with |u|, corrected signs of dFz and dMz, see propeller.hpp):
// dCT = 4 x |u| lambda_a F / pi, dCQ = 4 x^2 |u| lambda_r F / pi.
LoadVector<double> elemental_loads(const SectionGeometry& g, const SectionEquations& eq, double s,
                                   double c) {
    const double x = g.radius_ratio;
    const double momentum = 4.0 * x * eq.momentum_sign * eq.u * eq.tip_loss.factor / pi;
    const double dct = momentum * eq.lambda_a;
    const double dcq = momentum * x * eq.lambda_r;
    return {dct, dcq / x * s, -dcq / x * c, -dcq, dct * x * s, -dct * x * c};
}

bool axisymmetric(const OperatingPoint& op) {
    return op.alpha_rad == 0.0 && op.beta_rad == 0.0;
}

} // namespace

Propeller::Propeller(std::string name, BladeGeometry geometry, AirfoilSet airfoils)
    : name_(std::move(name)), geometry_(std::move(geometry)), airfoils_(std::move(airfoils)) {}

// Delta_gamma = arg(i k/2 + C(k)) (eq. 2.81) with k = c / (2 lambda_p R) (eq. 2.82). arg < 0 is a
// lag: the load built by the inflow at gamma acts at gamma - Delta_gamma, later in the sense of
// rotation (eq. 2.83 with the thesis's gamma, which runs against the rotation; README).
double Propeller::phase_lag_rad(const SectionGeometry& g, const SectionEquations& eq) {
    if (eq.lambda_p_sq <= 0.0) return 0.0;
    const double k = g.chord_over_tip / (2.0 * std::sqrt(eq.lambda_p_sq));
    return -std::arg(oscillating_normal_force_factor(k));
}

double Propeller::pitch_for_beta75(double beta75_rad) const {
    return beta75_rad - geometry_.twist_at(0.75 * geometry_.tip_radius_m);
}

SectionGeometry Propeller::section_geometry(double radius_ratio, double pitch_rad) const {
    const double R = geometry_.tip_radius_m;
    const double r = radius_ratio * R;
    return {radius_ratio, geometry_.chord_at(r) / R, geometry_.twist_at(r) + pitch_rad,
            geometry_.solidity_at(r), geometry_.blade_count * (R - r) / (2.0 * r)};
}

SectionInflow Propeller::inflow(const OperatingPoint& op, double radius_ratio, double gamma_rad) {
    return InflowField(op).at(radius_ratio, std::sin(gamma_rad), std::cos(gamma_rad));
}

double Propeller::cross_flow_azimuth(const OperatingPoint& op) {
    return InflowField(op).cross_flow_azimuth();
}

SteadyResult Propeller::steady(const OperatingPoint& op, const SteadyOptions& options,
                               std::vector<SectionRecord>* sections) const {
    SteadyResult result;
    IntegrationReport report;
    const double R = geometry_.tip_radius_m;
    const double x_hub = geometry_.hub_radius_m / R;

    const bool need_lag = options.phase_lag || sections != nullptr;
    const InflowField inflow_field(op);
    // The loads of one solved section at the azimuths in `azimuths` (one, or the pair
    // gamma_c +- delta that see the same flow).
    const auto loads_at = [&](const SectionGeometry& g, const AirfoilSet::AtRadius& airfoil,
                              std::initializer_list<Azimuth> azimuths) {
        const Azimuth& first = *azimuths.begin();
        const auto solution = solve_section(
            g, airfoil, inflow_field.at(g.radius_ratio, first.sin, first.cos), options.root_search);
        result.counts.add(solution.status);
        const double lag = need_lag ? phase_lag_rad(g, solution.equations) : 0.0;
        const Azimuth lag_turn = options.phase_lag ? Azimuth::of(lag) : Azimuth::zero();
        LoadVector<double> sum{};
        for (const Azimuth& azimuth : azimuths) {
            if (sections) {
                const auto& e = solution.equations;
                sections->push_back({g.radius_ratio * R, azimuth.gamma, e.lambda_a, e.lambda_r,
                                     e.phi, e.alpha_b, e.tip_loss.factor, e.ct, e.cq, lag,
                                     solution.status});
            }
            const Azimuth acting = Azimuth::sum(azimuth, lag_turn);
            sum = sum + elemental_loads(g, solution.equations, acting.sin, acting.cos);
        }
        return sum;
    };

    if (axisymmetric(op)) {
        // All azimuths see the same flow: the ring integral is 2 pi times the thrust and torque
        // terms, and the in-plane terms integrate to zero exactly.
        const auto ring = [&](double x) {
            const auto e =
                loads_at(section_geometry(x, op.pitch_rad), airfoil_at(x), {Azimuth::zero()});
            return LoadVector<double>{2.0 * pi * e[0], 0.0, 0.0, 2.0 * pi * e[3], 0.0, 0.0};
        };
        result.coefficients = integrate_over_radius(ring, x_hub, options.integration, report);
    } else {
        const Azimuth cross_flow = Azimuth::of(inflow_field.cross_flow_azimuth());
        // A fixed rule keeps its nodes at gamma = 2 pi k / N whatever the flow direction (so that
        // finite differences across operating points see the same nodes), and then the two
        // azimuths of a pair need a solve each.
        const bool fixed_nodes = options.integration.fixed_azimuth_points > 0;
        const Azimuth anchor = fixed_nodes ? Azimuth::zero() : cross_flow;
        const auto ring_pair = [&](double x) {
            return
                [&, g = section_geometry(x, op.pitch_rad), airfoil = airfoil_at(x)](double delta) {
                    const Azimuth offset = Azimuth::of_ring_node(delta);
                    const Azimuth plus = Azimuth::sum(anchor, offset);
                    if (delta == 0.0 || delta == pi) // the pair is one azimuth, counted twice
                        return 2.0 * loads_at(g, airfoil, {plus});
                    const Azimuth minus = Azimuth::sum(anchor, offset.mirrored());
                    if (fixed_nodes)
                        return loads_at(g, airfoil, {plus}) + loads_at(g, airfoil, {minus});
                    return loads_at(g, airfoil, {plus, minus});
                };
        };
        result.coefficients = integrate_over_disk(ring_pair, x_hub, options.integration, report);
    }
    result.integration_converged = report.converged;

    if (options.count_multiple_solutions) {
        // Area-weighted census on a fixed grid of annulus midpoints.
        constexpr int radial = 24, azimuthal = 36;
        const int azimuths = axisymmetric(op) ? 1 : azimuthal;
        double area = 0.0, multiple = 0.0;
        for (int i = 0; i < radial; ++i) {
            const double x = x_hub + (1.0 - x_hub) * (i + 0.5) / radial;
            const auto g = section_geometry(x, op.pitch_rad);
            const auto airfoil = airfoil_at(x);
            for (int k = 0; k < azimuths; ++k) {
                const double gamma = 2.0 * pi * k / azimuths;
                area += x;
                if (count_section_solutions(g, airfoil, inflow(op, x, gamma)) > 1) multiple += x;
            }
        }
        result.multiple_solutions_fraction = multiple / area;
    }

    result.ct = naca_thrust_coefficient(result.coefficients);
    result.cp = naca_power_coefficient(result.coefficients);
    result.efficiency = propulsive_efficiency(op.advance_ratio, result.ct, result.cp);
    return result;
}

double naca_thrust_coefficient(const LoadVector<double>& c) {
    return pi * pi * pi / 8.0 * c[0];
}
double naca_power_coefficient(const LoadVector<double>& c) {
    return -pi * pi * pi * pi / 8.0 * c[3];
}
double propulsive_efficiency(double advance_ratio, double ct, double cp) {
    return cp > 0.0 ? advance_ratio * ct / cp : 0.0;
}

} // namespace propload

#include "section_equations.hpp"

#include <cmath>
#include <numbers>

namespace propload {

namespace {

// ct, cq, the momentum sign and the residuals of eq with lambda_a, lambda_r, u, w, lambda_p^2,
// phi, alpha_b, the airfoil coefficients and the tip loss filled in.
SectionEquations completed(SectionEquations eq, const SectionGeometry& geometry, double sin_phi,
                           double cos_phi) {
    const double cl = eq.airfoil.lift, cd = eq.airfoil.drag;
    eq.ct = cl * cos_phi - cd * sin_phi; // eq. 2.61
    eq.cq = cl * sin_phi + cd * cos_phi; // eq. 2.62
    eq.momentum_sign = eq.u >= 0.0 ? 1.0 : -1.0;
    const double blade = 0.5 * geometry.solidity * eq.lambda_p_sq;
    const double momentum = 2.0 * eq.momentum_sign * eq.u * eq.tip_loss.factor;
    eq.f1 = blade * eq.ct - momentum * eq.lambda_a; // eq. 2.50
    eq.f2 = blade * eq.cq - momentum * eq.lambda_r; // eq. 2.51
    return eq;
}

} // namespace

SectionEquations evaluate_section_equations(const SectionGeometry& geometry,
                                            const AirfoilSet::AtRadius& airfoil,
                                            SectionInflow inflow, double lambda_a,
                                            double lambda_r) {
    SectionEquations eq{};
    eq.lambda_a = lambda_a;
    eq.lambda_r = lambda_r;
    eq.u = inflow.axial + lambda_a;
    eq.w = inflow.tangential - lambda_r;
    eq.lambda_p_sq = eq.u * eq.u + eq.w * eq.w; // eq. 2.49
    eq.phi = std::atan2(eq.u, eq.w);            // eq. 2.52
    eq.alpha_b = geometry.theta_rad - eq.phi;   // eq. 2.2
    eq.airfoil = airfoil.at(eq.alpha_b);
    // sin and cos of phi = atan2(u, w) without evaluating them
    const double lambda_p = std::sqrt(eq.lambda_p_sq);
    const double sin_phi = lambda_p > 0.0 ? eq.u / lambda_p : 0.0;
    const double cos_phi = lambda_p > 0.0 ? eq.w / lambda_p : 1.0;
    eq.tip_loss = prandtl_tip_loss(geometry.tip_loss_exponent_scale, sin_phi, cos_phi);
    return completed(eq, geometry, sin_phi, cos_phi);
}

SectionEquations section_equations_at(const SectionGeometry& geometry, SectionInflow inflow,
                                      const InflowAngleState& state) {
    SectionEquations eq{};
    eq.lambda_a = state.lambda_p * state.sin_phi - inflow.axial;
    eq.lambda_r = inflow.tangential - state.lambda_p * state.cos_phi;
    eq.u = inflow.axial + eq.lambda_a;
    eq.w = inflow.tangential - eq.lambda_r;
    eq.lambda_p_sq = eq.u * eq.u + eq.w * eq.w; // eq. 2.49
    // eq. 2.52 in the range of atan2(u, w), (-pi, pi]: the scan may have stepped past pi
    constexpr double pi = std::numbers::pi;
    const bool inside = state.phi > -pi && state.phi <= pi;
    const double phi = inside ? state.phi : std::remainder(state.phi, 2.0 * pi);
    eq.phi = phi == -pi ? pi : phi;
    eq.alpha_b = geometry.theta_rad - eq.phi; // eq. 2.2
    eq.airfoil = state.airfoil;
    eq.tip_loss = state.tip_loss;
    return completed(eq, geometry, state.sin_phi, state.cos_phi);
}

AffineResidualPartials affine_residual_partials(const SectionEquations& eq,
                                                const SectionGeometry& geometry) {
    const double cos_theta = std::cos(geometry.theta_rad), sin_theta = std::sin(geometry.theta_rad);
    // Slopes of the normal- and axial-force coefficients in alpha_b (eqs. 2.65, 2.66, 2.74):
    // cZ' = (cL' + cD) cos alpha_b + (cD' - cL) sin alpha_b,
    // cX' = (cD' - cL) cos alpha_b - (cL' + cD) sin alpha_b, alpha_b = theta - phi (eq. 2.2).
    const double lambda_p = std::sqrt(eq.lambda_p_sq);
    const double sin_phi = lambda_p > 0.0 ? eq.u / lambda_p : 0.0;
    const double cos_phi = lambda_p > 0.0 ? eq.w / lambda_p : 1.0;
    const double sin_ab = sin_theta * cos_phi - cos_theta * sin_phi;
    const double cos_ab = cos_theta * cos_phi + sin_theta * sin_phi;
    const double cl = eq.airfoil.lift, cd = eq.airfoil.drag;
    const double dcl = eq.airfoil.lift_slope, dcd = eq.airfoil.drag_slope;
    const double normal_slope = (dcl + cd) * cos_ab + (dcd - cl) * sin_ab;
    const double axial_slope = (dcd - cl) * cos_ab - (dcl + cd) * sin_ab;
    // d ct / d phi = -d ct / d alpha_b (eq. 2.75) with ct = cZ cos theta - cX sin theta (eq. 2.63),
    // cZ' times the factor f: axial_slope sin theta - f normal_slope cos theta
    const double dct_dphi = axial_slope * sin_theta,
                 dct_dphi_per_factor = -normal_slope * cos_theta;
    // d cq / d phi, cq = cZ sin theta + cX cos theta (eq. 2.64): the same with
    // -axial_slope cos theta - f normal_slope sin theta
    const double dcq_dphi = -axial_slope * cos_theta,
                 dcq_dphi_per_factor = -normal_slope * sin_theta;
    const double sigma = geometry.solidity;
    const double m = eq.momentum_sign;
    const double F = eq.tip_loss.factor;

    // d u / d q and d w / d q for q = lambda_a, lambda_r, lambda_x, lambda_t
    constexpr std::array<double, 4> du{1.0, 0.0, 1.0, 0.0};
    constexpr std::array<double, 4> dw{0.0, -1.0, 0.0, 1.0};
    AffineResidualPartials out{};
    for (std::size_t q = 0; q < 4; ++q) {
        const double dphi = (eq.w * du[q] - eq.u * dw[q]) / eq.lambda_p_sq;
        const double dlambda_p_sq = 2.0 * eq.u * du[q] + 2.0 * eq.w * dw[q];
        const double dF = eq.tip_loss.slope * dphi;
        const double dmomentum = 2.0 * m * (du[q] * F + eq.u * dF); // d(2 |u| F)/dq
        const double momentum = 2.0 * m * eq.u * F;
        const double own_a = q == 0 ? 1.0 : 0.0, own_r = q == 1 ? 1.0 : 0.0;
        const double blade = 0.5 * sigma * eq.lambda_p_sq * dphi;
        out.base[0][q] = 0.5 * sigma * dlambda_p_sq * eq.ct + blade * dct_dphi -
                         (dmomentum * eq.lambda_a + momentum * own_a);
        out.base[1][q] = 0.5 * sigma * dlambda_p_sq * eq.cq + blade * dcq_dphi -
                         (dmomentum * eq.lambda_r + momentum * own_r);
        out.per_factor[0][q] = blade * dct_dphi_per_factor;
        out.per_factor[1][q] = blade * dcq_dphi_per_factor;
    }
    return out;
}

} // namespace propload

#pragma once
// The non-dimensional BEM equations of one blade section (thesis eqs. 2.45-2.52, appendix A) and
// their partial derivatives, shared by the Newton solver (appendix A) and the linearised unsteady
// model (appendices B and C).
//
// Unknowns: induced velocities lambda_a (axial, increases the flow through the disk) and
// lambda_r (rotational, reduces the tangential flow), both over omega R. Inflow: lambda_x
// (eq. 2.45) and lambda_t (eq. 2.46). With u = lambda_x + lambda_a, w = lambda_t - lambda_r:
//   lambda_p^2 = u^2 + w^2                                     (eq. 2.49)
//   phi = atan2(u, w), alpha_b = theta - phi                   (eqs. 2.52, 2.2; atan2, note 2)
//   ct = cL cos phi - cD sin phi, cq = cL sin phi + cD cos phi (eqs. 2.61, 2.62)
//   f1 = sigma/2 lambda_p^2 ct - 2 |u| lambda_a F              (eq. 2.50 with appendix A's |u|)
//   f2 = sigma/2 lambda_p^2 cq - 2 |u| lambda_r F              (eq. 2.51 with appendix A's |u|)
// |u| is used everywhere (momentum terms, loads, derivatives), so the momentum thrust keeps its
// sign when the flow through the disk reverses (reading note 3).
#include "airfoil_set.hpp"
#include "tip_loss.hpp"

#include <array>

namespace propload {

struct SectionGeometry {
    double radius_ratio;            // x = r / R
    double chord_over_tip;          // c / R
    double theta_rad;               // local blade angle, twist + pitch
    double solidity;                // sigma = c Nb / (2 pi r)
    double tip_loss_exponent_scale; // Nb (R - r) / (2 r): f = this / |sin phi| (eq. 2.33)
};

struct SectionInflow {
    double axial;      // lambda_x, eq. 2.45
    double tangential; // lambda_t, eq. 2.46
};

struct SectionEquations {
    double lambda_a, lambda_r;
    double u, w, lambda_p_sq, phi, alpha_b;
    SectionCoefficients airfoil;
    double ct, cq;
    TipLoss tip_loss;
    double momentum_sign; // sign(u), +1 at u = 0
    double f1, f2;
};

SectionEquations evaluate_section_equations(const SectionGeometry& geometry,
                                            const AirfoilSet::AtRadius& airfoil,
                                            SectionInflow inflow, double lambda_a, double lambda_r);

// The same at the state of inflow angle phi and speed lambda_p (lambda_a = lambda_p sin phi -
// lambda_x, lambda_r = lambda_t - lambda_p cos phi), whose airfoil coefficients (at alpha_b =
// theta - phi) and tip loss are known: what the section solver has at its root.
struct InflowAngleState {
    double phi, sin_phi, cos_phi, lambda_p;
    SectionCoefficients airfoil;
    TipLoss tip_loss;
};
SectionEquations section_equations_at(const SectionGeometry& geometry, SectionInflow inflow,
                                      const InflowAngleState& state);

// The partial derivatives of (f1, f2) with respect to q = (lambda_a, lambda_r, lambda_x,
// lambda_t), with the normal-force slope cZ' multiplied by a factor f wherever it enters (1 for
// the steady Jacobian; i k/2 + C(k) for the oscillating section, eq. 2.74, applied to the whole
// of cZ', drag terms included, as the thesis prints it). They are affine in f:
// d(f) = base + f per_factor, both real; [equation][q], q = 0 lambda_a, 1 lambda_r,
// 2 lambda_x, 3 lambda_t.
struct AffineResidualPartials {
    std::array<std::array<double, 4>, 2> base, per_factor;
};
AffineResidualPartials affine_residual_partials(const SectionEquations& eq,
                                                const SectionGeometry& geometry);

} // namespace propload

#pragma once
// The unsteady propeller model (thesis sec. 2.5, appendices B and C): complex, frequency-
// dependent derivatives of the six coefficients with respect to the inflow angle alpha or the
// sideslip beta, from the BEM equations linearised about the converged steady solution of every
// section.
//
// Per section: d/d(theta) of f1 = f2 = 0 (eqs. 2.56-2.60) gives the complex 2x2 system
//   J(k) [d lambda_a, d lambda_r]^T = -(df/d lambda_x) d lambda_x - (df/d lambda_t) d lambda_t,
// J(k) the Jacobian of appendix A with the normal-force slope cZ' multiplied by i k/2 + C(k)
// (eq. 2.74), here applied to the whole of cZ' as printed (reading note 9); theta = alpha:
// d lambda_x = -lambda cos(beta) sin(alpha), d lambda_t = -lambda cos(beta) cos(alpha) cos(gamma)
// (appendix B); theta = beta: d lambda_x = -lambda sin(beta) cos(alpha),
// d lambda_t = lambda (cos(beta) sin(gamma) + sin(beta) sin(alpha) cos(gamma)) (appendix C).
// The elemental coefficients dCT = 4 x |u| lambda_a F / pi, dCQ = 4 x^2 |u| lambda_r F / pi are
// differentiated as eqs. 2.67-2.68 (with |u|, and d lambda_r/d alpha where 2.68 prints
// d lambda_r / d lambda_a, reading note 7) and projected as the steady loads (eq. 2.69), then
// integrated over the disk (eqs. 2.70-2.71) with the steady model's adaptive rules.
//
// Frequency: freq = f / n, the excitation frequency over the rotational frequency (1 = once per
// revolution). The reduced frequency of a section (eq. 2.79) is then
//   k = omega_exc c / (2 V_p) = freq * c / (2 lambda_p R),
// and the thesis's normalised frequency (eq. 2.80) is fn = f / (omega R) = freq / (2 pi R), in
// 1/m: k = pi c fn / lambda_p.
#include "propeller.hpp"

#include <complex>
#include <span>
#include <vector>

namespace propload {

enum class InflowAngle { alpha, beta };

struct UnsteadyResult {
    std::vector<double> frequencies;                           // freq = f / n
    std::vector<LoadVector<std::complex<double>>> derivatives; // per frequency, per radian
    SolveCounts counts;
    bool integration_converged = true;
    // Never with a value that is not finite.
    bool converged() const {
        if (counts.failed != 0 || !integration_converged) return false;
        for (const auto& d : derivatives) {
            if (!all_finite(d)) return false;
        }
        return true;
    }
};

// All frequencies of one operating point share its steady section solutions and one set of
// integration nodes. Preconditions: freq >= 0 and finite (checked by the CLI).
UnsteadyResult unsteady_derivatives(const Propeller& propeller, const OperatingPoint& op,
                                    InflowAngle wrt, std::span<const double> frequencies,
                                    const SteadyOptions& options = {});

// The derivatives with respect to several angles (alpha and beta, say) in one integration: one
// set of nodes, one steady solution and one linearisation per section serve all of them, and the
// tolerance applies to the largest of all. One result per angle, in order; the solve counts are
// those of the whole integration.
std::vector<UnsteadyResult> unsteady_derivatives(const Propeller& propeller,
                                                 const OperatingPoint& op,
                                                 std::span<const InflowAngle> angles,
                                                 std::span<const double> frequencies,
                                                 const SteadyOptions& options = {});

// The linear approximation of eqs. 2.72-2.73: the coefficients at theta0 + delta from the steady
// value and the quasi-steady (freq -> 0, real) derivative: C(theta0) + Re(dC/dtheta) delta.
LoadVector<double> linear_approximation(const LoadVector<double>& steady,
                                        const LoadVector<std::complex<double>>& derivative,
                                        double delta_rad);

} // namespace propload

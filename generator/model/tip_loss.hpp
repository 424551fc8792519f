#pragma once
// Prandtl's tip-loss factor F = 2/pi arccos(exp(-f)), f = Nb (R - r) / (2 r |sin phi|) (eqs.
// 2.32-2.33 with |sin phi|, reading note 1), and dF/dphi, the section solver's most frequent
// evaluation (several per section solve).

namespace propload {

struct TipLoss {
    double factor;
    double slope; // dF/dphi = -(2/pi) e^-f f cos(phi) / (sin(phi) sqrt(1 - e^-2f)); appendix A
                  // prints it with the opposite sign (reading note 4)
};
TipLoss prandtl_tip_loss(double exponent_scale, double phi);
// The same from sin(phi) and cos(phi), for callers that have them.
TipLoss prandtl_tip_loss(double exponent_scale, double sin_phi, double cos_phi);

// Bounds of F's derivatives in u = |sin phi|, with f = exponent_scale / u = c / u, for the
// section solver's bounds of its residual over a scan step (scripts/tip_loss_bounds.py finds the
// greatest values, which it rounds up here):
// - |u dF/du| = (2/pi) f e^-f / sqrt(1 - e^-2f) <= tip_loss_log_slope_bound (greatest at
//   f = 0.797; dF/du <= 0);
// - |2 dF/du + u d2F/du2| = |d2F/df2| f^2 / u = |d2F/df2| f^3 / c, at most
//   tip_loss_curvature_per_u / u (greatest at f = 1.86) and tip_loss_curvature_per_c / c (at
//   f = 2.98), with d2F/df2 = -(2/pi) e^2f / (e^2f - 1)^(3/2).
inline constexpr double tip_loss_log_slope_bound = 0.25616;
inline constexpr double tip_loss_curvature_per_u = 0.35572;
inline constexpr double tip_loss_curvature_per_c = 0.85905;

} // namespace propload

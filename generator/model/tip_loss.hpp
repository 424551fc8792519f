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

} // namespace propload

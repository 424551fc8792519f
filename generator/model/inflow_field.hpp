#pragma once
// The undisturbed inflow over the disk at one operating point (thesis eqs. 2.44-2.46), with the
// sines and cosines of the operating point's angles taken once:
//   lambda_x = lambda cos(beta) cos(alpha)                                      (eq. 2.45)
//   lambda_t = x + lambda (sin(beta) sin(gamma) - cos(beta) sin(alpha) cos(gamma)) (eq. 2.46)
// with lambda = J / pi (eq. 2.44). The azimuth comes as its sine and cosine, so that a caller
// stepping through azimuths by angle addition needs no trigonometry per section.
#include "operating_point.hpp"
#include "section_equations.hpp"

#include <cmath>
#include <numbers>

namespace propload {

class InflowField {
  public:
    explicit InflowField(const OperatingPoint& op) {
        const double lambda = op.advance_ratio / std::numbers::pi; // eq. 2.44
        const double cb = std::cos(op.beta_rad), sb = std::sin(op.beta_rad);
        axial_ = lambda * cb * std::cos(op.alpha_rad);
        sin_gamma_part_ = lambda * sb;
        cos_gamma_part_ = -lambda * cb * std::sin(op.alpha_rad);
    }

    SectionInflow at(double radius_ratio, double sin_gamma, double cos_gamma) const {
        return {axial_, radius_ratio + sin_gamma_part_ * sin_gamma + cos_gamma_part_ * cos_gamma};
    }

    // The azimuth gamma_c of the largest tangential inflow deficit: lambda_t = x + lambda_c
    // cos(gamma - gamma_c), so the azimuths gamma_c +- delta see the same flow.
    double cross_flow_azimuth() const { return std::atan2(sin_gamma_part_, cos_gamma_part_); }

  private:
    double axial_, sin_gamma_part_, cos_gamma_part_;
};

} // namespace propload

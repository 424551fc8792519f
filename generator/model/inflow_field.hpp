#pragma once
// The undisturbed inflow over the disk at one operating point (thesis eqs. 2.44-2.46), with the
// sines and cosines of the operating point's angles taken once:
//   lambda_x = lambda cos(beta) cos(alpha)                                      (eq. 2.45)
//   lambda_t = x + lambda (sin(beta) sin(gamma) - cos(beta) sin(alpha) cos(gamma)) (eq. 2.46)
// with lambda = J / pi (eq. 2.44), and their derivatives with respect to alpha and to beta
// (appendices B and C). The azimuth comes as its sine and cosine, so that a caller stepping
// through azimuths by angle addition needs no trigonometry per section.
#include "operating_point.hpp"
#include "section_equations.hpp"

#include <cmath>
#include <numbers>

namespace propload {

class InflowField {
  public:
    explicit InflowField(const OperatingPoint& op)
        : lambda_(op.advance_ratio / std::numbers::pi), // eq. 2.44
          ca_(std::cos(op.alpha_rad)), sa_(std::sin(op.alpha_rad)), cb_(std::cos(op.beta_rad)),
          sb_(std::sin(op.beta_rad)) {}

    SectionInflow at(double radius_ratio, double sin_gamma, double cos_gamma) const {
        return {lambda_ * cb_ * ca_,                                                 // eq. 2.45
                radius_ratio + lambda_ * (sb_ * sin_gamma - cb_ * sa_ * cos_gamma)}; // eq. 2.46
    }

    // d lambda_x / d alpha, d lambda_t / d alpha (appendix B)
    SectionInflow derivative_wrt_alpha(double /*sin_gamma*/, double cos_gamma) const {
        return {-lambda_ * cb_ * sa_, -lambda_ * cb_ * ca_ * cos_gamma};
    }
    // d lambda_x / d beta, d lambda_t / d beta (appendix C)
    SectionInflow derivative_wrt_beta(double sin_gamma, double cos_gamma) const {
        return {-lambda_ * sb_ * ca_, lambda_ * (cb_ * sin_gamma + sb_ * sa_ * cos_gamma)};
    }

    // The azimuth gamma_c of the largest tangential inflow deficit: lambda_t = x + lambda_c
    // cos(gamma - gamma_c), so the azimuths gamma_c +- delta see the same flow.
    double cross_flow_azimuth() const { return std::atan2(sb_, -cb_ * sa_); }

  private:
    double lambda_, ca_, sa_, cb_, sb_;
};

} // namespace propload

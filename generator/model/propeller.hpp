#pragma once
// A propeller (blade geometry and airfoil set) and its steady loads at an operating point:
// the six coefficients on the propeller axis (thesis eqs. 2.53-2.55, integrated as 2.40-2.41),
// optionally with the steady phase lag of sec. 2.6 (eq. 2.83).
//
// Axes (README, "Axes and signs"): x along the propeller axis, forward (thrust positive);
// the relative wind is (-V cos(beta) cos(alpha), V sin(beta), V cos(beta) sin(alpha)) (eqs.
// 2.9-2.12); the blade at azimuth gamma sits at r (0, cos gamma, sin gamma) and moves towards
// increasing gamma, i.e. it turns positively about +x, which is what eq. 2.13 implies. Forces
// and moments about the hub centre in that right-handed frame follow from r x dF:
//   dFx = dT, dFy = dQ/r sin gamma, dFz = -dQ/r cos gamma,
//   dMx = -dQ, dMy = dT r sin gamma, dMz = -dT r cos gamma.
// Eq. 2.42 prints dFz and dMz with a plus sign, which no right-handed frame reconciles with
// eq. 2.13 (reading note 11); the README gives the derivation.
#include "airfoil_set.hpp"
#include "blade_geometry.hpp"
#include "disk_integration.hpp"
#include "load_vector.hpp"
#include "operating_point.hpp"
#include "section_solver.hpp"

#include <optional>
#include <string>
#include <vector>

namespace propload {

struct SteadyOptions {
    IntegrationSettings integration;
    bool phase_lag = false;                    // sec. 2.6, eq. 2.83
    bool count_multiple_solutions = false;     // fill SteadyResult::multiple_solutions_fraction
    RootSearch root_search = RootSearch::scan; // solve_section's, at every section
};

// One solved section, as the thesis SectionValues (r, lambda_a, lambda_r, phi, alpha_b, F, ct, cq).
struct SectionRecord {
    double r_m, gamma_rad;
    double lambda_a, lambda_r, phi_rad, alpha_b_rad, tip_loss, ct, cq;
    double phase_lag_rad; // steady phase lag of the in-plane loads, -arg(i k/2 + C(k)) (sec. 2.6)
    SectionStatus status;
};

struct SolveCounts {
    long sections = 0; // section solves
    long newton = 0;   // solved by Newton inside the bracket
    long fallback = 0; // bisection steps were needed inside the bracket
    long failed = 0;   // no valid solution

    void add(SectionStatus status) {
        ++sections;
        if (status == SectionStatus::newton)
            ++newton;
        else if (status == SectionStatus::fallback)
            ++fallback;
        else if (status == SectionStatus::failed)
            ++failed;
    }
};

struct SteadyResult {
    LoadVector<double> coefficients{};           // CFx CFy CFz CMx CMy CMz, thesis normalisation
    double ct = 0.0, cp = 0.0, efficiency = 0.0; // NACA: T/(rho n^2 D^4), P/(rho n^3 D^5), J CT/CP
    SolveCounts counts;
    bool integration_converged = true;
    // Of the disk area; only with count_multiple_solutions.
    std::optional<double> multiple_solutions_fraction;
    // Never with a value that is not finite.
    bool converged() const {
        return counts.failed == 0 && integration_converged && all_finite(coefficients);
    }
};

class Propeller {
  public:
    Propeller(std::string name, BladeGeometry geometry, AirfoilSet airfoils);

    SteadyResult steady(const OperatingPoint& op, const SteadyOptions& options = {},
                        std::vector<SectionRecord>* sections = nullptr) const;

    // Blade pitch that gives the local blade angle beta75_rad at r = 0.75 R.
    double pitch_for_beta75(double beta75_rad) const;

    const std::string& name() const { return name_; }
    const BladeGeometry& geometry() const { return geometry_; }
    const AirfoilSet& airfoils() const { return airfoils_; }

    // The blended polar of the section at x = r/R.
    AirfoilSet::AtRadius airfoil_at(double radius_ratio) const {
        return airfoils_.at_radius(geometry_.ndr_of_radius(radius_ratio * geometry_.tip_radius_m));
    }
    // Section geometry and inflow at x = r/R and azimuth gamma (eqs. 2.45, 2.46).
    SectionGeometry section_geometry(double radius_ratio, double pitch_rad) const;
    static SectionInflow inflow(const OperatingPoint& op, double radius_ratio, double gamma_rad);
    // The azimuth gamma_c of the largest tangential inflow deficit: eq. 2.46 reads
    // lambda_t = x + lambda_c cos(gamma - gamma_c), so the azimuths gamma_c +- delta see the same
    // flow and share one section solution.
    static double cross_flow_azimuth(const OperatingPoint& op);

    // Steady phase lag (sec. 2.6) of a solved section: -arg(i k/2 + C(k)) with k = c/(2 lambda_p R)
    // (eqs. 2.81-2.82); positive for a lag in the sense of rotation.
    static double phase_lag_rad(const SectionGeometry& geometry, const SectionEquations& solution);

  private:
    std::string name_;
    BladeGeometry geometry_;
    AirfoilSet airfoils_;
};

// Thesis normalisation to the NACA one, with J = pi lambda (reading notes):
// CT = (pi^3 / 8) CFx, CP = -(pi^4 / 8) CMx.
double naca_thrust_coefficient(const LoadVector<double>& c);
double naca_power_coefficient(const LoadVector<double>& c);
// eta = J CT / CP where CP > 0, else 0.
double propulsive_efficiency(double advance_ratio, double ct, double cp);

} // namespace propload

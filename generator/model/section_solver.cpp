#include "section_solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

namespace propload {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double scan_step = pi / 180.0;
constexpr double trivial_tolerance = 1e-12; // eq. 3.2 on lambda_p^2
constexpr double newton_converged_step = 1e-9;
// What a certified step of the scan keeps of s R / V at least: far above the round-off of R.
constexpr double certified_slack = 1e-9;

// The one-unknown residual in phi and what follows from it.
class PhiResidual {
  public:
    PhiResidual(const SectionGeometry& g, const AirfoilSet::AtRadius& a, SectionInflow in)
        : geometry_(g), airfoil_(a), inflow_(in) {
        // Inflows are bounded (J <= 20): no overflow for std::hypot to guard against.
        const double speed = std::sqrt(in.axial * in.axial + in.tangential * in.tangential);
        sin_phi0_ = speed > 0.0 ? in.axial / speed : 0.0;
        cos_phi0_ = speed > 0.0 ? in.tangential / speed : 1.0;
    }

    struct Value {
        double residual;        // R(phi) = lambda_x B - lambda_t A
        double slope;           // dR/dphi
        double alignment;       // lambda_x A + lambda_t B, > 0 for a valid solution
        InflowAngleState state; // lambda_p = |sin phi| F (lambda_x A + lambda_t B) / (A^2 + B^2)
    };
    Value operator()(double phi) const { return (*this)(phi, std::sin(phi), std::cos(phi)); }
    // At phi with its sine and cosine given (the scan and the root refinement step them).
    Value operator()(double phi, double s, double c) const {
        return (*this)(phi, s, c, airfoil_at(phi));
    }
    // The same with the airfoil coefficients at phi given.
    Value operator()(double phi, double s, double c, const SectionCoefficients& coeff) const {
        const double abs_s = std::abs(s), sign_s = s < 0.0 ? -1.0 : 1.0;
        const auto tip = prandtl_tip_loss(geometry_.tip_loss_exponent_scale, s, c);
        const double F = tip.factor;
        const double quarter_sigma = this->quarter_sigma();
        const auto [A, B] = force_terms(s, c, F, {coeff.lift, coeff.drag});
        // d/dphi, with d alpha_b = -d phi: d cL = -cL' d phi, d cD = -cD' d phi
        const double dct =
            -coeff.lift_slope * c - coeff.lift * s + coeff.drag_slope * s - coeff.drag * c;
        const double dcq =
            -coeff.lift_slope * s + coeff.lift * c - coeff.drag_slope * c - coeff.drag * s;
        const double dA = 2.0 * abs_s * c * F + abs_s * s * tip.slope - quarter_sigma * dct;
        const double dB =
            sign_s * (c * c - s * s) * F + abs_s * c * tip.slope + quarter_sigma * dcq;
        const double alignment = inflow_.axial * A + inflow_.tangential * B;
        const double norm = A * A + B * B;
        const double lambda_p = norm > 0.0 ? abs_s * F * alignment / norm : 0.0;
        return {inflow_.axial * B - inflow_.tangential * A,
                inflow_.axial * dB - inflow_.tangential * dA,
                alignment,
                {phi, s, c, lambda_p, coeff, tip}};
    }

    SectionCoefficients airfoil_at(double phi) const {
        return airfoil_.at(geometry_.theta_rad - phi); // eq. 2.2
    }
    LiftDrag lift_drag_at(double phi) const {
        return airfoil_.lift_drag_at(geometry_.theta_rad - phi);
    }

    // R alone (the scan's value), from cL and cD at phi.
    double residual_only(double s, double c, LiftDrag coeff) const {
        const double F = prandtl_tip_loss(geometry_.tip_loss_exponent_scale, s, c).factor;
        const auto [A, B] = force_terms(s, c, F, coeff);
        return inflow_.axial * B - inflow_.tangential * A;
    }

    // With d = phi - phi0 (lambda_x = V sin phi0, lambda_t = V cos phi0) the residual reads
    //   R = V (T1 - F T2),  T1 = sigma/4 (cL cos d - cD sin d),  T2 = |sin phi| sin d,
    // linear in the tip-loss factor F, which lies in [0, 1]. Where T1 and T1 - T2 have the same
    // sign, so has R whatever F: the scan, which needs only the sign, then takes it from the polar
    // alone, without the tip loss (all of its steps but those next to a root). The margin keeps
    // away from signs that round-off in R could turn. Returns +1 or -1, or 0 where F decides.
    // At phi = phi0 + d, given sin phi, sin d and cos d.
    double sign_without_tip_loss(double s, double sin_d, double cos_d, LiftDrag coeff) const {
        const double quarter_sigma = this->quarter_sigma();
        const double t1 = quarter_sigma * (coeff.lift * cos_d - coeff.drag * sin_d);
        const double t2 = std::abs(s) * sin_d;
        const double margin =
            1e-12 * (std::abs(s) + quarter_sigma * (std::abs(coeff.lift) + std::abs(coeff.drag)));
        if (std::min(t1, t1 - t2) > margin) return 1.0;
        if (std::max(t1, t1 - t2) < -margin) return -1.0;
        return 0.0;
    }

    // sin and cos of phi0 = atan2(lambda_x, lambda_t)
    double sin_phi0() const { return sin_phi0_; }
    double cos_phi0() const { return cos_phi0_; }
    double quarter_sigma() const { return 0.25 * geometry_.solidity; }

    bool valid(const Value& v) const {
        return v.alignment > 0.0 && v.state.lambda_p * v.state.lambda_p > trivial_tolerance;
    }

    // The section's state at a root of R.
    SectionEquations state(const Value& at_root) const {
        return section_equations_at(geometry_, inflow_, at_root.state);
    }

  private:
    // A = |sin phi| sin phi F - sigma ct / 4, B = |sin phi| cos phi F + sigma cq / 4
    std::pair<double, double> force_terms(double s, double c, double F, LiftDrag coeff) const {
        const double abs_s = std::abs(s), quarter_sigma = this->quarter_sigma();
        const double ct = coeff.lift * c - coeff.drag * s;
        const double cq = coeff.lift * s + coeff.drag * c;
        return {abs_s * s * F - quarter_sigma * ct, abs_s * c * F + quarter_sigma * cq};
    }

    const SectionGeometry& geometry_;
    const AirfoilSet::AtRadius& airfoil_;
    SectionInflow inflow_;
    double sin_phi0_, cos_phi0_; // of phi0 = atan2(lambda_x, lambda_t)
};

struct Bracket {
    double lo, hi;
    double residual_lo, residual_hi;
};

// sin and cos of a + d from those of a, for |d| within a scan step (1 deg): the Taylor series of
// sin d and cos d to d^7 and d^8 (the first terms left out are 2e-20 of sin d and 7e-25 of cos d
// at 1 deg, below round-off).
struct SinCos {
    double sin, cos;
};
SinCos rotated(SinCos a, double d) {
    const double d2 = d * d;
    const double sin_d = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
    const double cos_d = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0 * (1.0 - d2 / 56.0)));
    return {a.sin * cos_d + a.cos * sin_d, a.cos * cos_d - a.sin * sin_d};
}

struct Root {
    PhiResidual::Value at_root; // R and the state at the root
    bool newton;                // every step was a Newton step inside the bracket
};

// Newton's method on R(phi) inside a bracket, safeguarded: a step that would leave the bracket is
// replaced by bisection (as in Numerical Recipes' rtsafe), so the root is found whatever the
// shape of R; the bracket shrinks around it at every step. Every iterate lies in the bracket, a
// scan step wide: its sine and cosine follow from those of the bracket's lower end, at_lo
// (rotated).
Root refine_root(const PhiResidual& residual, Bracket b, SinCos at_lo) {
    const double anchor = b.lo;
    const auto residual_at = [&](double phi) {
        const SinCos sc = rotated(at_lo, phi - anchor);
        return residual(phi, sc.sin, sc.cos);
    };
    if (b.residual_lo == 0.0) return {residual_at(b.lo), true};
    if (b.residual_hi == 0.0) return {residual_at(b.hi), true};
    const bool positive_at_hi = b.residual_hi > 0.0;
    double phi = b.hi - b.residual_hi * (b.hi - b.lo) / (b.residual_hi - b.residual_lo);
    bool newton_only = true;
    for (int i = 0; i < 100; ++i) {
        const auto v = residual_at(phi);
        if (v.residual == 0.0) return {v, newton_only};
        ((v.residual > 0.0) == positive_at_hi ? b.hi : b.lo) = phi;
        const double newton = v.slope != 0.0 ? phi - v.residual / v.slope : b.lo - 1.0;
        // Newton converges quadratically: after a step of 1e-9 the root is within ~1e-18 of the
        // new iterate. Iterating further chases round-off: an iterate an ulp past the root
        // becomes a bracket end, the next step lands on it, and dozens of bisections followed.
        if (std::abs(newton - phi) <= newton_converged_step)
            return {residual_at(std::clamp(newton, b.lo, b.hi)), newton_only};
        if (newton > b.lo && newton < b.hi) {
            phi = newton;
            continue;
        }
        newton_only = false;
        phi = 0.5 * (b.lo + b.hi);
        if (b.hi - b.lo <= 1e-15) return {residual_at(phi), newton_only};
    }
    return {residual_at(0.5 * (b.lo + b.hi)), false};
}

bool sign_change(double a, double b) {
    return (a <= 0.0 && b >= 0.0) || (a >= 0.0 && b <= 0.0);
}

// The scan's points: k scan steps on either side of phi0, k < scan_steps (half the circle).
constexpr int scan_steps = 181;
// Steps certified on either side of phi0: cos d >= 1/2.
constexpr double max_certified = pi / 3.0;
// Kept from a run's or a cell's ends, so that a scan angle rounded past a knot is still inside.
constexpr double knot_margin = 1e-12;

// sin and cos of k scan steps, k < scan_steps.
const std::array<SinCos, scan_steps>& scan_offsets() {
    static const auto offsets = [] {
        std::array<SinCos, scan_steps> table;
        for (int k = 0; k < scan_steps; ++k)
            table[k] = {std::sin(k * scan_step), std::cos(k * scan_step)};
        return table;
    }();
    return offsets;
}

// The scan steps on the side of phi0 where sin d has cL's sign (the side that carries the root)
// over which R keeps cL's sign: with s that sign, s R / V = s T1 - F s T2 (PhiResidual::
// sign_without_tip_loss) is at least sigma/4 (|cL| cos d - cD |sin d|) - |sin phi| |sin d|, and
// |sin phi| <= |sin phi0| + |sin d|. The least |cL| and the greatest cD over the angles of attack
// the steps reach come from the polar's cells (Polar::visit_cells_from), visited from alpha0
// outwards. Every point of those steps has R of the sign at phi0, so the scan finds no sign
// change there and needs neither polar nor R.
int loaded_side_steps(const PhiResidual& residual, const AirfoilSet::AtRadius& airfoil,
                      double alpha0, double sign) {
    const auto& offsets = scan_offsets();
    const double abs_sin_phi0 = std::abs(residual.sin_phi0());
    const double quarter_sigma = residual.quarter_sigma();
    const double direction = -sign; // alpha_b = theta - phi falls where d has cL's sign
    double lift_low = std::numeric_limits<double>::infinity(), drag_high = 0.0;
    int steps = 0;
    airfoil.visit_cells_from(alpha0, direction, [&](const PolarCellBounds& cell) {
        lift_low = std::min(lift_low, sign > 0.0 ? cell.lift_low : -cell.lift_high);
        drag_high = std::max(drag_high, cell.drag_high);
        if (!(lift_low > lift_sign_margin) || cell.drag_low < 0.0) return false;
        const double reach =
            std::min(direction > 0.0 ? cell.high_rad - alpha0 : alpha0 - cell.low_rad,
                     max_certified) -
            knot_margin;
        for (int k = steps + 1; k * scan_step <= reach; ++k) {
            const auto [sin_d, cos_d] = offsets[k];
            const double slack = quarter_sigma * (lift_low * cos_d - drag_high * sin_d) -
                                 (abs_sin_phi0 + sin_d) * sin_d;
            if (!(slack > certified_slack)) return false;
            steps = k;
        }
        return reach < max_certified;
    });
    return steps;
}

} // namespace

SectionSolution solve_section(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
                              SectionInflow inflow) {
    const PhiResidual residual(geometry, airfoil, inflow);
    // No flow, or so little that every root would be trivial (lambda_p^2 below the tolerance of
    // eq. 3.2 needs an inflow as small): where the retreating blade of a disk edgewise to the flow
    // moves with the cross-flow, x = lambda.
    const double speed_sq = inflow.axial * inflow.axial + inflow.tangential * inflow.tangential;
    const bool no_flow = speed_sq <= trivial_tolerance;
    if (no_flow || geometry.tip_loss_exponent_scale <= 0.0) {
        return {
            evaluate_section_equations(geometry, airfoil, inflow, -inflow.axial, inflow.tangential),
            SectionStatus::no_flow};
    }
    const double phi0 = std::atan2(inflow.axial, inflow.tangential);
    const double sin_phi0 = residual.sin_phi0(), cos_phi0 = residual.cos_phi0();
    // The scan point k steps from phi0 on a side: phi = phi0 + d, d = +-k scan_step, its sine and
    // cosine by angle addition from those of d (also those of a bracket's lower end, from which
    // the root's refinement rotates its own).
    const auto& offsets = scan_offsets();
    struct ScanPoint {
        double phi, sin_d, cos_d, sin, cos;
    };
    const auto point_at = [&](int k, double direction) {
        const double sin_d = direction * offsets[k].sin, cos_d = offsets[k].cos;
        return ScanPoint{phi0 + direction * k * scan_step, sin_d, cos_d,
                         sin_phi0 * cos_d + cos_phi0 * sin_d, cos_phi0 * cos_d - sin_phi0 * sin_d};
    };
    // R at a scan point, or only its sign (PhiResidual::sign_without_tip_loss)
    const auto scanned = [&](const ScanPoint& p, const LiftDrag& coeff) {
        const double sign = residual.sign_without_tip_loss(p.sin, p.sin_d, p.cos_d, coeff);
        return std::pair{sign != 0.0 ? sign : residual.residual_only(p.sin, p.cos, coeff),
                         sign != 0.0};
    };
    const auto [at_phi0, phi0_is_sign] = scanned(point_at(0, 1.0), residual.lift_drag_at(phi0));
    // R or its sign at the last scan point of each side
    double previous[2] = {at_phi0, at_phi0};
    bool previous_is_sign[2] = {phi0_is_sign, phi0_is_sign};
    // With d = phi - phi0, R = V (T1 - F T2) (PhiResidual::sign_without_tip_loss). On the side
    // where sin d has the sign opposite to cL's, T1 and -F T2 both have cL's sign while cL keeps
    // it, cD >= 0 and cos d > 0: that side has no root while the angle of attack
    // alpha_b = theta - phi stays in the polar's run of cL's sign (LiftSignRun). On the other
    // side the first steps are certified from the polar's cell bounds (loaded_side_steps). The
    // scan evaluates neither the polar nor R at those steps: R there has its sign at phi0.
    const double alpha0 = geometry.theta_rad - phi0;
    const LiftSignRun run = airfoil.lift_sign_run(alpha0); // eq. 2.2
    const int quiet_side = run.sign > 0.0 ? 1 : 0; // cL > 0: the side d < 0, where alpha_b grows
    const double quiet_extent = run.sign > 0.0 ? run.high_rad - alpha0 : alpha0 - run.low_rad;
    int certified[2] = {0, 0};
    if (run.sign != 0.0) {
        certified[quiet_side] = static_cast<int>(
            std::max(0.0, std::min(quiet_extent, max_certified) - knot_margin) / scan_step);
        certified[1 - quiet_side] = loaded_side_steps(residual, airfoil, alpha0, run.sign);
    }
    // A side's last certified point has R of cL's sign: only that sign is known there.
    for (int side = 0; side < 2; ++side) {
        if (certified[side] == 0) continue;
        previous[side] = run.sign;
        previous_is_sign[side] = true;
    }
    // Empty at the start of every step (a step that finds a root returns). Declared out of the
    // loop: constructed in it, the empty optional's storage was cleared at every step (GCC: a
    // string instruction of 15 words; the generator's grid was 6 % slower, its roots lying 11
    // steps from phi0 on average at large cross-flow).
    std::optional<Root> found;
    for (int k = 1; k < scan_steps; ++k) {
        for (int side = 0; side < 2; ++side) {
            if (k <= certified[side]) continue;
            const double direction = side == 0 ? 1.0 : -1.0;
            const ScanPoint b = point_at(k, direction);
            const auto coeff_b = residual.lift_drag_at(b.phi);
            auto [rb, b_is_sign] = scanned(b, coeff_b);
            double ra = previous[side];
            const bool a_is_sign = previous_is_sign[side];
            previous[side] = rb;
            previous_is_sign[side] = b_is_sign;
            if (!sign_change(ra, rb)) continue;
            // The bracket's ends with their values, for the first secant step.
            const ScanPoint a = point_at(k - 1, direction);
            if (a_is_sign) ra = residual.residual_only(a.sin, a.cos, residual.lift_drag_at(a.phi));
            if (b_is_sign) rb = residual.residual_only(b.sin, b.cos, coeff_b);
            const Root root = a.phi < b.phi
                                  ? refine_root(residual, {a.phi, b.phi, ra, rb}, {a.sin, a.cos})
                                  : refine_root(residual, {b.phi, a.phi, rb, ra}, {b.sin, b.cos});
            if (!residual.valid(root.at_root)) continue;
            const double phi = root.at_root.state.phi;
            if (!found || std::abs(phi - phi0) < std::abs(found->at_root.state.phi - phi0))
                found = root;
        }
        if (found) {
            return {residual.state(found->at_root),
                    found->newton ? SectionStatus::newton : SectionStatus::fallback};
        }
    }
    return {evaluate_section_equations(geometry, airfoil, inflow, 0.0, 0.0), SectionStatus::failed};
}

int count_section_solutions(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
                            SectionInflow inflow) {
    if ((inflow.axial == 0.0 && inflow.tangential == 0.0) ||
        geometry.tip_loss_exponent_scale <= 0.0)
        return 1;
    const PhiResidual residual(geometry, airfoil, inflow);
    int count = 0;
    double a = -pi, ra = residual(a).residual;
    for (int k = 1; k <= 360; ++k) {
        const double b = -pi + k * scan_step;
        const double rb = residual(b).residual;
        if (sign_change(ra, rb) && rb != 0.0) {
            const auto root = refine_root(residual, {a, b, ra, rb}, {std::sin(a), std::cos(a)});
            if (residual.valid(root.at_root)) ++count;
        }
        a = b;
        ra = rb;
    }
    return count;
}

} // namespace propload

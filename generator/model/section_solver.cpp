#include "section_solver.hpp"

#include "interval.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <tuple>
#include <utility>

namespace propload {

namespace {

constexpr double pi = std::numbers::pi;
constexpr double scan_step = pi / 180.0;
constexpr double trivial_tolerance = 1e-12; // eq. 3.2 on lambda_p^2
constexpr double newton_converged_step = 1e-9;
// What a certified step of the scan keeps of s R / V at least: far above the round-off of R.
constexpr double certified_slack = 1e-9;

// A point of the scan, phi = phi0 + d, with the sines and cosines of d and of phi.
struct ScanPoint {
    double phi, d, sin_d, cos_d, sin, cos;
};

// The ranges of sin and cos over an interval shorter than pi, from their values at its lower end
// and at its upper end: an extreme of sin inside it lies where cos changes sign, one of cos
// where sin does.
struct TrigRanges {
    Interval sin, cos;
};
TrigRanges trig_ranges(double sin_low, double cos_low, double sin_high, double cos_high) {
    TrigRanges r{{std::min(sin_low, sin_high), std::max(sin_low, sin_high)},
                 {std::min(cos_low, cos_high), std::max(cos_low, cos_high)}};
    if (cos_low > 0.0 && cos_high < 0.0) r.sin.high = 1.0;
    if (cos_low < 0.0 && cos_high > 0.0) r.sin.low = -1.0;
    if (sin_low < 0.0 && sin_high > 0.0) r.cos.high = 1.0;
    if (sin_low > 0.0 && sin_high < 0.0) r.cos.low = -1.0;
    return r;
}
double largest_magnitude(Interval r) {
    return std::max(-r.low, r.high);
}

// The one-unknown residual in phi and what follows from it.
class PhiResidual {
  public:
    PhiResidual(const SectionGeometry& g, const AirfoilSet::AtRadius& a, SectionInflow in)
        : geometry_(g), airfoil_(a), inflow_(in) {
        // Inflows are bounded (J <= 20): no overflow for std::hypot to guard against.
        speed_ = std::sqrt(in.axial * in.axial + in.tangential * in.tangential);
        sin_phi0_ = speed_ > 0.0 ? in.axial / speed_ : 0.0;
        cos_phi0_ = speed_ > 0.0 ? in.tangential / speed_ : 1.0;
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
    // The same at a scan point.
    double residual_only(const ScanPoint& p) const {
        return residual_only(p.sin, p.cos, lift_drag_at(p.phi));
    }

    // With d = phi - phi0 (lambda_x = V sin phi0, lambda_t = V cos phi0) the residual reads
    //   R = V (T1 - F T2),  T1 = sigma/4 (cL cos d - cD sin d),  T2 = |sin phi| sin d,
    // linear in the tip-loss factor F, which lies in [0, 1]. Where T1 and T1 - T2 have the same
    // sign, so has R whatever F: the scan, which needs only the sign, then takes it from the polar
    // alone, without the tip loss (all of its steps but those next to a root), and |R / V| is at
    // least the lesser of |T1| and |T1 - T2|. The margin keeps away from signs that round-off in
    // R could turn. The sign is +1 or -1, or 0 where F decides. At phi = phi0 + d, given sin phi,
    // sin d and cos d.
    struct SignWithoutTipLoss {
        double sign, t1, t2;
        double least_per_speed() const { return std::min(std::abs(t1), std::abs(t1 - t2)); }
    };
    SignWithoutTipLoss sign_without_tip_loss(double s, double sin_d, double cos_d,
                                             LiftDrag coeff) const {
        const double quarter_sigma = this->quarter_sigma();
        const double t1 = quarter_sigma * (coeff.lift * cos_d - coeff.drag * sin_d);
        const double t2 = std::abs(s) * sin_d;
        const double margin =
            1e-12 * (std::abs(s) + quarter_sigma * (std::abs(coeff.lift) + std::abs(coeff.drag)));
        if (std::min(t1, t1 - t2) > margin) return {1.0, t1, t2};
        if (std::max(t1, t1 - t2) < -margin) return {-1.0, t1, t2};
        return {0.0, t1, t2};
    }

    // Between the scan points a and b (one side of phi0, under a step apart): the angles of
    // attack there (eq. 2.2), and the ranges of sin and cos of d and of phi, and of |sin phi|.
    struct Span {
        double alpha_low, alpha_high;
        TrigRanges of_d, of_phi;
        Interval abs_sin_phi;
    };
    Span span_of(const ScanPoint& a, const ScanPoint& b) const {
        const ScanPoint& low = a.phi < b.phi ? a : b;
        const ScanPoint& high = a.phi < b.phi ? b : a;
        const auto of_phi = trig_ranges(low.sin, low.cos, high.sin, high.cos);
        const Interval s = of_phi.sin;
        return {geometry_.theta_rad - high.phi, geometry_.theta_rad - low.phi,
                trig_ranges(low.sin_d, low.cos_d, high.sin_d, high.cos_d), of_phi,
                s.low >= 0.0    ? s
                : s.high <= 0.0 ? Interval{-s.high, -s.low}
                                : Interval{0.0, largest_magnitude(s)}};
    }

    // The ranges of F and of u dF/du over u = |sin phi| in abs_sin (eqs. 2.32-2.33): F falls as u
    // grows; u F_u = -(2/pi) h(f), f = c / u, h(f) = f e^-f / sqrt(1 - e^-2f), which rises to its
    // greatest value near f = 0.797 (tip_loss_log_slope_bound) and falls beyond. From dF/dphi at
    // sin phi = u, cos phi = 1, which is F_u.
    struct TipLossRanges {
        Interval factor, log_slope;
    };
    TipLossRanges tip_loss_over(Interval abs_sin) const {
        const double c = geometry_.tip_loss_exponent_scale;
        if (!(abs_sin.low > 0.0)) return {{0.0, 1.0}, {-tip_loss_log_slope_bound, 0.0}};
        const auto at_low = prandtl_tip_loss(c, abs_sin.low, 1.0);
        const auto at_high = prandtl_tip_loss(c, abs_sin.high, 1.0);
        const double log_slope_low = abs_sin.low * at_low.slope;
        const double log_slope_high = abs_sin.high * at_high.slope;
        // f = 0.7968 (scripts/tip_loss_bounds.py), held in [0.796, 0.797]
        const bool holds_greatest = c / abs_sin.high <= 0.797 && 0.796 <= c / abs_sin.low;
        return {
            {at_high.factor, at_low.factor},
            {holds_greatest ? -tip_loss_log_slope_bound : std::min(log_slope_low, log_slope_high),
             std::max(log_slope_low, log_slope_high)}};
    }

    // The range of d(R / V)/d phi over a span (span_of), where the airfoil has ranges there. With u
    // = |sin phi| and d(cL)/d phi = -cL' (eq. 2.2):
    //   d T1 / d phi = sigma/4 (-cL' cos d - cL sin d + cD' sin d - cD cos d),
    //   d (F T2) / d phi = (u F_u) u' sin d + F (u' sin d + u cos d),  u' = sgn(sin phi) cos phi,
    // with the ranges of u F_u and F from tip_loss_over.
    std::optional<Interval> slope_over(const Span& span) const {
        const auto polar = airfoil_.ranges_over(span.alpha_low, span.alpha_high);
        if (!polar) return {};
        const Interval sin_d = span.of_d.sin, cos_d = span.of_d.cos;
        const Interval t1 =
            quarter_sigma() * (polar->drag_slope * sin_d - polar->lift_slope * cos_d -
                               polar->lift * sin_d - polar->drag * cos_d);
        const Interval cos_phi = span.of_phi.cos, sin_phi = span.of_phi.sin;
        const double cos_phi_max = largest_magnitude(cos_phi);
        const Interval u_slope = sin_phi.low >= 0.0    ? cos_phi
                                 : sin_phi.high <= 0.0 ? -1.0 * cos_phi
                                                       : Interval{-cos_phi_max, cos_phi_max};
        const auto tip_loss = tip_loss_over(span.abs_sin_phi);
        const Interval t2 = tip_loss.log_slope * u_slope * sin_d +
                            tip_loss.factor * (u_slope * sin_d + span.abs_sin_phi * cos_d);
        return t1 - t2;
    }

    // A bound of |d2(R / V)/d phi2| over a span (span_of), from the airfoil's greatest
    // magnitudes over the cells there (AirfoilSet::AtRadius::curvature_coefficient_over), where
    // sin phi keeps its sign (|sin phi| is smooth) and the airfoil has them. From
    //   d2 T1 / d phi2 = sigma/4 (cL'' cos d + 2 cL' sin d - cL cos d - cD'' sin d - 2 cD' cos d
    //                    + cD sin d),
    // and with P = F u, u = |sin phi|, F T2 = P sin d:
    //   (F T2)'' = P'' sin d + 2 P' cos d - P sin d,  P' = (u F_u + F) u',
    //   P'' = (2 F_u + u F_uu) u'^2 - (u F_u + F) u,
    //   2 F_u + u F_uu = G2(f) f^2 / u = G2(f) f^3 / c,
    // G2 = d2F/df2 (f = c / u, eq. 2.33), u F_u + F in [-tip_loss_log_slope_bound, 1], and
    // |G2| f^3 / c and |G2| f^2 / u bounded (tip_loss.hpp).
    std::optional<double> curvature_bound(const Span& span) const {
        if (!(span.abs_sin_phi.low > 0.0)) return {};
        const auto polar = airfoil_.curvature_coefficient_over(span.alpha_low, span.alpha_high);
        if (!polar) return {};
        const double sin_d = largest_magnitude(span.of_d.sin);
        const double cos_d = largest_magnitude(span.of_d.cos);
        const double u = span.abs_sin_phi.high;
        const double tip = std::min(tip_loss_curvature_per_c / geometry_.tip_loss_exponent_scale,
                                    tip_loss_curvature_per_u / span.abs_sin_phi.low);
        return quarter_sigma() * *polar + (tip + 2.0 * u) * sin_d + 2.0 * cos_d;
    }

    // R / V from R.
    double per_speed(double r) const { return r / speed_; }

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
    double speed_;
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
// The scan steps that one bound of R's curvature covers (solve_section).
constexpr int curvature_cover_steps = 8;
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

// R / V at a scan point.
double per_speed_at(const PhiResidual& residual, const ScanPoint& p) {
    return residual.per_speed(residual.residual_only(p));
}

// Whether R keeps the sign `sign` between near and far, given R / V there (of that sign): where
// its ends exceed what its curvature lets it lose between them (R / V >= its linear
// interpolation - M (phi - a)(b - phi) / 2 >= the lesser end - M h^2 / 8,
// PhiResidual::curvature_bound); where it is monotone there (PhiResidual::slope_over); or
// where they exceed what its slope lets it lose, s R(phi) >= max(s R(a) - G (phi - a),
// s R(b) - G (b - phi)) >= (s R(a) + s R(b) - G h) / 2. Also where the airfoil has no ranges
// there: such steps are taken as the scan always took them.
bool keeps_sign(const PhiResidual& residual, const ScanPoint& near, const ScanPoint& far,
                double sign, double at_near, double at_far) {
    const double h = std::abs(far.d - near.d);
    const double lesser = std::min(sign * at_near, sign * at_far);
    const auto span = residual.span_of(near, far);
    const auto curvature = residual.curvature_bound(span);
    if (curvature && lesser > *curvature * h * h / 8.0 + certified_slack) return true;
    const auto slope = residual.slope_over(span);
    if (!slope || slope->low > 0.0 || slope->high < 0.0) return true;
    return sign * (at_near + at_far) - largest_magnitude(*slope) * h > 2.0 * certified_slack;
}

// Where two roots lie within one scan step, R has one sign at both of the step's ends and the
// scan would pass them by (a pair 0.4 deg apart near static thrust: which root a section took
// then depended on where the scan's points fell, and the integrals over the blade on the scan's
// alignment). A step where R is not shown to keep its sign (keeps_sign) is halved, down to 1/64
// of a step, until each part keeps it or its ends change sign. Returns the ends of the part
// nearest phi0 that changes sign, or none. R / V has the sign `sign` at near and far, and the
// values at_near and at_far.
constexpr int hidden_root_depth = 6;
std::optional<std::pair<ScanPoint, ScanPoint>>
hidden_sign_change(const PhiResidual& residual, const ScanPoint& near, const ScanPoint& far,
                   double sign, double at_near, double at_far, int depth = 0) {
    if (keeps_sign(residual, near, far, sign, at_near, at_far) || depth == hidden_root_depth)
        return {};
    const double half = 0.5 * (far.d - near.d);
    const SinCos sin_cos = rotated({near.sin, near.cos}, half);
    const SinCos sin_cos_d = rotated({near.sin_d, near.cos_d}, half);
    const ScanPoint mid{near.phi + half, near.d + half, sin_cos_d.sin,
                        sin_cos_d.cos,   sin_cos.sin,   sin_cos.cos};
    const double at_mid = per_speed_at(residual, mid);
    if (sign_change(sign, at_mid)) return std::pair{near, mid};
    if (auto found = hidden_sign_change(residual, near, mid, sign, at_near, at_mid, depth + 1))
        return found;
    return hidden_sign_change(residual, mid, far, sign, at_mid, at_far, depth + 1);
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

// solve_section, compiled for each RootSearch: the default scan computes none of what the search
// for root pairs needs.
template <RootSearch search>
SectionSolution solve(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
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
    const auto point_at = [&](int k, double direction) {
        const double d = direction * k * scan_step;
        const double sin_d = direction * offsets[k].sin, cos_d = offsets[k].cos;
        return ScanPoint{phi0 + d,
                         d,
                         sin_d,
                         cos_d,
                         sin_phi0 * cos_d + cos_phi0 * sin_d,
                         cos_phi0 * cos_d - sin_phi0 * sin_d};
    };
    // What the scan knows at a point: R, or only its sign (PhiResidual::sign_without_tip_loss),
    // and a lower bound of |R / V| (NaN: not known).
    struct Scanned {
        double value;
        bool is_sign;
        double least_per_speed;
    };
    const auto scanned = [&](const ScanPoint& p, const LiftDrag& coeff) {
        const auto without = residual.sign_without_tip_loss(p.sin, p.sin_d, p.cos_d, coeff);
        if constexpr (search == RootSearch::scan) {
            if (without.sign != 0.0) return Scanned{without.sign, true, 0.0};
            return Scanned{residual.residual_only(p.sin, p.cos, coeff), false, 0.0};
        }
        if (without.sign != 0.0) return Scanned{without.sign, true, without.least_per_speed()};
        const double r = residual.residual_only(p.sin, p.cos, coeff);
        return Scanned{r, false, residual.per_speed(std::abs(r))};
    };
    // Per side: what is known at the last scan point, the steps certified from phi0, and a bound of
    // R's curvature (PhiResidual::curvature_bound, NaN: none) over the steps up to curvature_end,
    // taken curvature_cover_steps at a time, so that one bound serves the side's steps before the
    // root.
    struct Side {
        Scanned last;
        int certified = 0;
        double curvature = 0.0;
        int curvature_end = 0;
    };
    const Scanned at_phi0 = scanned(point_at(0, 1.0), residual.lift_drag_at(phi0));
    Side sides[2] = {{at_phi0}, {at_phi0}};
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
    if (run.sign != 0.0) {
        sides[quiet_side].certified = static_cast<int>(
            std::max(0.0, std::min(quiet_extent, max_certified) - knot_margin) / scan_step);
        sides[1 - quiet_side].certified = loaded_side_steps(residual, airfoil, alpha0, run.sign);
    }
    // A side's last certified point has R of cL's sign: only that sign is known there.
    for (int side = 0; side < 2; ++side) {
        Side& on = sides[side];
        if (on.certified == 0) continue;
        on.last = {run.sign, true, std::numeric_limits<double>::quiet_NaN()};
    }
    // Empty at the start of every step (a step that finds a root returns). Declared out of the
    // loop: constructed in it, the empty optional's storage was cleared at every step (GCC: a
    // string instruction of 15 words; the generator's grid was 6 % slower, its roots lying 11
    // steps from phi0 on average at large cross-flow).
    std::optional<Root> found;
    for (int k = 1; k < scan_steps; ++k) {
        for (int side = 0; side < 2; ++side) {
            Side& on = sides[side];
            if (k <= on.certified) continue;
            const double direction = side == 0 ? 1.0 : -1.0;
            const ScanPoint b = point_at(k, direction);
            const auto coeff_b = residual.lift_drag_at(b.phi);
            Scanned at_a = on.last;
            const Scanned at_b = scanned(b, coeff_b);
            on.last = at_b;
            // The bracket's ends with their values, for the first secant step (the point before
            // b only where it is needed).
            ScanPoint a{}, c = b;
            const auto point_a = [&] { return a = point_at(k - 1, direction); };
            double ra = at_a.value, rb = at_b.value;
            if (sign_change(ra, rb)) {
                point_a();
                if (at_a.is_sign) ra = residual.residual_only(a);
                if (at_b.is_sign) rb = residual.residual_only(b.sin, b.cos, coeff_b);
            } else {
                if constexpr (search == RootSearch::scan) continue;
                // R keeps its sign over the step where its ends' magnitudes exceed what its
                // curvature lets it lose between them: R / V >= its linear interpolation -
                // M (phi - a)(b - phi) / 2 >= the lesser end - M h^2 / 8.
                if (std::isnan(at_a.least_per_speed))
                    at_a = scanned(point_a(), residual.lift_drag_at(a.phi));
                if (k > on.curvature_end) {
                    on.curvature_end = std::min(k - 1 + curvature_cover_steps, scan_steps - 1);
                    on.curvature =
                        residual
                            .curvature_bound(residual.span_of(
                                point_at(k - 1, direction), point_at(on.curvature_end, direction)))
                            .value_or(std::numeric_limits<double>::quiet_NaN());
                }
                if (std::min(at_a.least_per_speed, at_b.least_per_speed) >
                    on.curvature * scan_step * scan_step / 8.0 + certified_slack)
                    continue;
                point_a();
                const auto per_speed = [&](const Scanned& at, const ScanPoint& p) {
                    return at.is_sign ? per_speed_at(residual, p) : residual.per_speed(at.value);
                };
                const auto hidden = hidden_sign_change(residual, a, b, rb > 0.0 ? 1.0 : -1.0,
                                                       per_speed(at_a, a), per_speed(at_b, b));
                if (!hidden) continue;
                std::tie(a, c) = *hidden;
                ra = residual.residual_only(a);
                rb = residual.residual_only(c);
            }
            const Root root = a.phi < c.phi
                                  ? refine_root(residual, {a.phi, c.phi, ra, rb}, {a.sin, a.cos})
                                  : refine_root(residual, {c.phi, a.phi, rb, ra}, {c.sin, c.cos});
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

} // namespace

SectionSolution solve_section(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
                              SectionInflow inflow, RootSearch search) {
    return search == RootSearch::scan ? solve<RootSearch::scan>(geometry, airfoil, inflow)
                                      : solve<RootSearch::resolve_pairs>(geometry, airfoil, inflow);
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

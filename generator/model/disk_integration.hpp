#pragma once
// Integration rules for the elemental coefficients over the disk (thesis eqs. 2.40-2.41,
// 2.70-2.71, sec. 3.2).
//
// Over the radius, after the tip substitution (detail::TipSubstitution), one of
// - Clenshaw-Curtis with nested doubling (the default): the error of the finer rule is estimated
//   from the change between levels and the observed rate of convergence;
// - adaptive Simpson (Algorithm 2), as the thesis does, for reference.
// Over the azimuth, on the folded ring (the integrand pairs the azimuths gamma_c +- delta that
// see the same flow, so one section solve serves two azimuths; delta in [0, pi]):
// - the trapezoidal rule with doubling, which converges geometrically for a smooth periodic
//   integrand, handed to adaptive Simpson where it does not converge (a section changing
//   solution branch, deep stall), so that only such rings are refined locally; Simpson starts
//   from the trapezoid's nodes, which are its first three levels;
// - or adaptive Simpson throughout (the thesis's eqs. 3.10-3.11 with r and gamma exchanged).
//
// Error control: adaptive Simpson (Algorithm 2) checks each component j against tol * |f_j|_1,
// |f_j|_1 the integral of |f_j|, so that the tolerance is relative to each component's own
// magnitude and a component that is zero by symmetry cannot force endless refinement. The
// Clenshaw-Curtis path holds every component within tol * S, S the largest component of the disk
// integral (disk_scale, integrate_over_disk).
#include "clenshaw_curtis.hpp"
#include "load_vector.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <type_traits>
#include <vector>

namespace propload {

enum class RadialRule { clenshaw_curtis, adaptive_simpson };
enum class AzimuthRule { periodic_trapezoid, adaptive_simpson };

struct IntegrationSettings {
    double tolerance = 1e-5;
    RadialRule radial_rule = RadialRule::clenshaw_curtis;
    AzimuthRule azimuth_rule = AzimuthRule::periodic_trapezoid;
    int fixed_radial_panels = 0; // > 0: composite Simpson with this many panels, no adaptation
    // > 0: trapezoid with this many points (rounded up to even) at gamma = 2 pi k / N, the same
    // nodes whatever the flow direction (for finite differences across operating points).
    int fixed_azimuth_points = 0;
};

struct IntegrationReport {
    bool converged = true; // false when a depth or point limit was reached
};

namespace detail {

inline constexpr int initial_panels = 16;
// Refinement stops at depth 20 (panels of 2^-20 of the starting ones): a jump in the integrand
// (a section changing solution branch) cannot be resolved by any depth, and the error estimates
// of the panels left at this depth are summed; the integral counts as converged when that sum
// is within the tolerance.
inline constexpr int max_depth = 20;
// The trapezoidal rule converges geometrically only for a smooth integrand; beyond this many
// points on the whole ring (half of them on the folded one) the ring is handed to adaptive
// Simpson, which isolates a jump.
inline constexpr int max_azimuth_points = 128;
inline constexpr int first_folded_intervals = 4; // 8 azimuths on the whole ring, 5 solves
// The reserve of a ring handed to adaptive Simpson, for its jumps (SimpsonControl::reserve), as
// a fraction of its tolerance: without it, each jump was refined to the depth limit.
inline constexpr double jump_reserve = 0.25;

// The error of the finer of two successive levels of a doubled rule, estimated from the changes
// d_L (between this level and the one before) and d_{L-1}: d_L r / (1 - r) with r = d_L / d_{L-1}
// held in [1/16, 1/2], and never below d_{L-1} / 16; before two changes are known, d_L itself.
// The integrands are piecewise cubic in the angle of attack (the polars and blade tables are
// cubic splines with knots every degree or so) and have kinks where a section stalls, so the
// rules converge at fourth order at best, often slower and irregularly: a change much smaller
// than a sixteenth of the one before is two levels erring alike, not convergence.
class DoublingErrorEstimate {
  public:
    double operator()(double change) {
        const double previous = previous_change_;
        previous_change_ = change;
        if (previous == 0.0) return change;
        const double ratio = std::clamp(change / previous, 1.0 / 16.0, 0.5);
        return std::max(change * ratio / (1.0 - ratio), previous / 16.0);
    }

  private:
    double previous_change_ = 0.0;
};

// The largest relative change max_j |fine_j - coarse_j| / scale_j.
template <class Vec, class Magnitudes>
double relative_change(const Vec& coarse, const Vec& fine, const Magnitudes& scale) {
    double change = 0.0;
    for (std::size_t j = 0; j < coarse.size(); ++j)
        change = std::max(change, magnitude_of(fine[j] - coarse[j]) / scale[j]);
    return change;
}

// The largest change max_j |fine_j - coarse_j| over one scale.
template <class Vec>
double relative_change(const Vec& coarse, const Vec& fine, double scale) {
    double change = 0.0;
    for (std::size_t j = 0; j < coarse.size(); ++j)
        change = std::max(change, magnitude_of(fine[j] - coarse[j]));
    return change / scale;
}

template <class Magnitudes>
double largest_of(const Magnitudes& m) {
    return std::max(*std::max_element(m.begin(), m.end()), 1e-300);
}

// The scale of the Clenshaw-Curtis path's tolerance: the largest component of the integral,
// not below this fraction of the largest integral of |f_j| (near the windmill state thrust and
// torque are differences of inboard and outboard loading, and are held to their own small
// values down to that floor).
inline constexpr double net_scale_floor = 1e-2;

template <class Vec, class Magnitudes>
double disk_scale(const Vec& integral, const Magnitudes& l1) {
    return std::max(largest_of(magnitude(integral)), net_scale_floor * largest_of(l1));
}

// A component whose magnitude is below 1e-8 of the largest one is zero by symmetry or negligible:
// its error is measured against that floor, so that round-off cannot drive the refinement.
template <class Magnitudes>
Magnitudes with_floor(Magnitudes l1) {
    const double largest = *std::max_element(l1.begin(), l1.end());
    for (auto& v : l1)
        v = std::max({v, 1e-8 * largest, 1e-300});
    return l1;
}

// Whether the finer estimate left + right (summed as operator+ does) is within the tolerance of
// coarse, without forming the sum: a panel that is refined further never needs it.
template <class Vec, class Magnitudes>
bool accepted(const Vec& coarse, const Vec& left, const Vec& right, double budget_fraction,
              const Magnitudes& l1, double tolerance, double divisor) {
    for (std::size_t j = 0; j < coarse.size(); ++j) {
        const double allowed = tolerance * budget_fraction * l1[j];
        auto fine = left[j];
        fine += right[j];
        if (magnitude_of(fine - coarse[j]) / divisor > allowed) return false;
    }
    return true;
}

// What adaptive Simpson (Algorithm 2) keeps over one interval.
template <class Magnitudes>
struct SimpsonControl {
    double length;         // of the interval
    Magnitudes l1;         // the integral of each |f_j|, which errors are measured against
    double tolerance;      // eq. 3.9: a panel of width h may err by tolerance * h / length * l1_j
    Magnitudes unresolved; // error estimates of the panels left at the depth limit
    // What is left of a reserve for the panels that no depth resolves at their share of the
    // tolerance (a jump: its panel's error halves with its width, and so does its share): a
    // panel whose halves' error bound (spent_from_reserve) is no more than half the reserve left,
    // in every component, is accepted and spends it. The reserve is carved out of the
    // tolerance: the panels' shares are of the rest. Zero: no reserve (the thesis's Algorithm 2).
    Magnitudes reserve;
};

template <class Vec, class Magnitudes, class F>
Vec simpson_refine(F& f, double a, double b, const Vec& fa, const Vec& fm, const Vec& fb,
                   const Vec& whole, int depth, SimpsonControl<Magnitudes>& control);

// Whether the halves' error bound, twice their change from the panel (a jump inside the panel
// leaves up to that), is at most half the reserve left in every component; if so, spends it.
template <class Vec, class Magnitudes>
bool spent_from_reserve(const Vec& whole, const Vec& halves, Magnitudes& reserve) {
    for (std::size_t j = 0; j < whole.size(); ++j) {
        if (!(2.0 * magnitude_of(halves[j] - whole[j]) <= 0.5 * reserve[j])) return false;
    }
    for (std::size_t j = 0; j < whole.size(); ++j)
        reserve[j] -= 2.0 * magnitude_of(halves[j] - whole[j]);
    return true;
}

// One panel [a, b] of Algorithm 2 whose value `whole` (eq. 3.5) and f at its quarter points, fl
// and fr, are known: accepted as the sum of its halves (eq. 3.9), else each half refined.
template <class Vec, class Magnitudes, class F>
Vec simpson_halves(F& f, double a, double b, const Vec& fa, const Vec& fl, const Vec& fm,
                   const Vec& fr, const Vec& fb, const Vec& whole, int depth,
                   SimpsonControl<Magnitudes>& control) {
    const double m = 0.5 * (a + b), h = b - a;
    const auto left = simpson_panel(h / 12.0, fa, fl, fm); // eq. 3.5 on each half
    const auto right = simpson_panel(h / 12.0, fm, fr, fb);
    if (accepted(whole, left, right, h / control.length, control.l1, control.tolerance,
                 15.0)) // eq. 3.9
        return left + right;
    if (depth >= max_depth) {
        const auto sum = left + right;
        for (std::size_t j = 0; j < sum.size(); ++j)
            control.unresolved[j] += magnitude_of(sum[j] - whole[j]) / 15.0;
        return sum;
    }
    if (const auto sum = left + right; spent_from_reserve(whole, sum, control.reserve)) return sum;
    return simpson_refine(f, a, m, fa, fl, fm, left, depth + 1, control) +
           simpson_refine(f, m, b, fm, fr, fb, right, depth + 1, control);
}

// The same panel with f at its quarter points still to evaluate.
template <class Vec, class Magnitudes, class F>
Vec simpson_refine(F& f, double a, double b, const Vec& fa, const Vec& fm, const Vec& fb,
                   const Vec& whole, int depth, SimpsonControl<Magnitudes>& control) {
    const double m = 0.5 * (a + b);
    const auto fl = f(0.5 * (a + m));
    const auto fr = f(0.5 * (m + b));
    return simpson_halves(f, a, b, fa, fl, fm, fr, fb, whole, depth, control);
}

// Composite Simpson's integral of each |f_j| from 2 P + 1 equally spaced nodes (P panels of
// width h): the magnitudes Algorithm 2 measures errors against.
template <class Vec>
auto simpson_magnitudes(const std::vector<Vec>& nodes, double h) {
    auto l1 = magnitude(zero_like(nodes[0]));
    for (std::size_t p = 0; 2 * p + 2 < nodes.size(); ++p) {
        add_magnitude(l1, h / 6.0, nodes[2 * p]);
        add_magnitude(l1, 4.0 * h / 6.0, nodes[2 * p + 1]);
        add_magnitude(l1, h / 6.0, nodes[2 * p + 2]);
    }
    return l1;
}

// The control of an interval of this length, nodes 2 P + 1 equally spaced ones (P panels of
// width h), and a reserve of this fraction of the tolerance (SimpsonControl::reserve).
template <class Vec>
auto simpson_control(const std::vector<Vec>& nodes, double h, double length, double tolerance,
                     double reserve_fraction) {
    const auto l1 = with_floor(simpson_magnitudes(nodes, h));
    auto unresolved = l1, reserve = l1;
    for (std::size_t j = 0; j < l1.size(); ++j) {
        unresolved[j] = 0.0;
        reserve[j] = reserve_fraction * tolerance * l1[j];
    }
    return SimpsonControl<std::decay_t<decltype(l1)>>{
        length, l1, (1.0 - reserve_fraction) * tolerance, unresolved, reserve};
}

// A component whose error left unresolved at the depth limit exceeds its tolerance.
template <class Magnitudes>
void report_unresolved(const SimpsonControl<Magnitudes>& control, IntegrationReport& report) {
    for (std::size_t j = 0; j < control.unresolved.size(); ++j) {
        if (control.unresolved[j] > control.tolerance * control.l1[j]) report.converged = false;
    }
}

// Simpson over [a, b] of f from its values at 2 P + 1 equally spaced nodes (P panels): the
// composite rule when `adapt` is false, else adaptive refinement of every panel (Algorithm 2).
template <class F, class Vec>
Vec simpson_from_nodes(F& f, double a, double b, const std::vector<Vec>& nodes, double tolerance,
                       bool adapt, IntegrationReport& report) {
    const int panels = static_cast<int>(nodes.size() / 2);
    const double h = (b - a) / panels;
    std::vector<Vec> panel_sums(panels);
    Vec total = zero_like(nodes[0]);
    for (int p = 0; p < panels; ++p) {
        panel_sums[p] = simpson_panel(h / 6.0, nodes[2 * p], nodes[2 * p + 1], nodes[2 * p + 2]);
        total += panel_sums[p];
    }
    if (!adapt) return total;
    auto control = simpson_control(nodes, h, b - a, tolerance, 0.0);
    total = zero_like(total);
    for (int p = 0; p < panels; ++p) {
        total += simpson_refine(f, a + p * h, a + (p + 1) * h, nodes[2 * p], nodes[2 * p + 1],
                                nodes[2 * p + 2], panel_sums[p], 1, control);
    }
    report_unresolved(control, report);
    return total;
}

// Algorithm 2 over [a, b] from f at 4 Q + 1 equally spaced nodes: Q panels whose halves'
// midpoints are among the nodes, so that a panel accepted at its halves needs no new value (a
// ring's trapezoid hands over its 65 nodes as 16 such panels; started from their 32 panels,
// Algorithm 2 evaluated f at 64 more points on every ring handed over).
template <class F, class Vec>
Vec simpson_from_nested_nodes(F& f, double a, double b, const std::vector<Vec>& nodes,
                              double tolerance, IntegrationReport& report) {
    assert(nodes.size() % 4 == 1);
    const int panels = static_cast<int>(nodes.size() / 4);
    const double width = (b - a) / panels;
    auto control = simpson_control(nodes, 0.5 * width, b - a, tolerance, jump_reserve);
    Vec total = zero_like(nodes[0]);
    for (int q = 0; q < panels; ++q) {
        const Vec* v = &nodes[4 * q];
        const auto whole = simpson_panel(width / 6.0, v[0], v[2], v[4]);
        total += simpson_halves(f, a + q * width, a + (q + 1) * width, v[0], v[1], v[2], v[3], v[4],
                                whole, 0, control);
    }
    report_unresolved(control, report);
    return total;
}

} // namespace detail

// Adaptive (or, with fixed_panels > 0, composite) Simpson over [a, b] of f: double -> Vec, Vec a
// std::array or std::vector of components.
template <class F>
auto integrate_simpson(F&& f, double a, double b, double tolerance, int fixed_panels,
                       IntegrationReport& report) {
    using Vec = std::decay_t<decltype(f(a))>;
    const int panels = fixed_panels > 0 ? fixed_panels : detail::initial_panels;
    const double h = (b - a) / panels;
    std::vector<Vec> nodes(2 * panels + 1);
    for (int i = 0; i <= 2 * panels; ++i)
        nodes[i] = f(a + 0.5 * h * i);
    return detail::simpson_from_nodes(f, a, b, nodes, tolerance, fixed_panels == 0, report);
}

// Clenshaw-Curtis over [0, 1] of f: double -> Vec, doubling the intervals until the estimated
// error (DoublingErrorEstimate) of every component is within tolerance * scale (scale <= 0: the
// current level's disk_scale). Past the last level the interval is handed to adaptive Simpson.
// first_level: f at the first rule's nodes, when the caller has them.
template <class F, class Vec = std::decay_t<std::invoke_result_t<F&, double>>>
Vec integrate_clenshaw_curtis(F&& f, double tolerance, IntegrationReport& report,
                              double scale = 0.0, std::vector<Vec> first_level = {}) {
    std::vector<Vec> values = std::move(first_level);
    if (values.empty()) {
        for (const double t : clenshaw_curtis_rule(0).nodes)
            values.push_back(f(t));
    }
    const auto weighted = [&](const ClenshawCurtisRule& rule) {
        auto sum = zero_like(values[0]);
        auto l1 = magnitude(sum);
        for (std::size_t i = 0; i < values.size(); ++i) {
            add_scaled(sum, rule.weights[i], values[i]);
            add_magnitude(l1, rule.weights[i], values[i]);
        }
        return std::pair{sum, detail::disk_scale(sum, l1)};
    };
    auto previous = weighted(clenshaw_curtis_rule(0)).first;
    detail::DoublingErrorEstimate error_of;
    for (int level = 1; level < clenshaw_curtis_levels; ++level) {
        const auto& rule = clenshaw_curtis_rule(level);
        std::vector<Vec> finer(rule.nodes.size());
        for (std::size_t i = 0; i < finer.size(); ++i)
            finer[i] = i % 2 == 0 ? std::move(values[i / 2]) : f(rule.nodes[i]);
        values = std::move(finer);
        const auto [sum, l1] = weighted(rule);
        const double change = detail::relative_change(previous, sum, scale > 0.0 ? scale : l1);
        // Two levels at least: the 9- and 17-node rules can agree by accident.
        if (error_of(change) <= tolerance && level >= 2) return sum;
        previous = sum;
    }
    return integrate_simpson(f, 0.0, 1.0, tolerance, 0, report);
}

namespace detail {

// One ring's folded trapezoid, kept between passes: integrate_over_disk doubles it when the
// ring's own error estimate asks for it, and again when the disk's total does. pair(delta) =
// f(gamma_c + delta) + f(gamma_c - delta), delta in [0, pi] (integrate_ring).
template <class Pair>
class RingTrapezoid {
  public:
    using Vec = std::decay_t<std::invoke_result_t<Pair&, double>>;

    explicit RingTrapezoid(Pair pair) : pair_(std::move(pair)) {
        const int n = first_folded_intervals;
        for (int k = 0; k <= n; ++k)
            values_.push_back(pair_(pi * k / n));
        sum_ = 0.5 * (values_[0] + values_[n]);
        for (int k = 1; k < n; ++k)
            sum_ += values_[k];
        integral_ = (pi / n) * sum_;
        coarser_ = integral_;
    }

    const Vec& integral() const { return integral_; }
    // The integral one doubling before; the integral itself before the first doubling and once
    // the ring is handed to adaptive Simpson, whose own control holds its error.
    const Vec& coarser() const { return coarser_; }
    int doublings() const { return doublings_; }
    bool refinable() const { return !final_; }
    // Of the last doubling (DoublingErrorEstimate); infinite before the first.
    double error_estimate() const { return estimate_; }

    // Doubles the azimuths. Errors are relative to scale (> 0), else to the ring's integral of
    // each |f_j| (as Algorithm 2). At max_azimuth_points the ring is final: if its estimate still
    // exceeds `allowance` it is handed to adaptive Simpson at `tolerance`, which starts from the
    // trapezoid's nodes (its first three levels: n / 4 panels and their halves, no new solve
    // where a panel is accepted at its halves, simpson_from_nested_nodes) and refines only where
    // the trapezoid did not converge (a section changing solution branch, deep stall), with a
    // reserve of a quarter of the tolerance for the jumps (jump_reserve).
    void refine(double allowance, double tolerance, double scale, IntegrationReport& report) {
        const int n = static_cast<int>(values_.size()) - 1;
        std::vector<Vec> finer;
        finer.reserve(2 * n + 1);
        for (int k = 0; k < n; ++k) {
            finer.push_back(std::move(values_[k]));
            finer.push_back(pair_(pi * (k + 0.5) / n));
            sum_ += finer.back();
        }
        finer.push_back(std::move(values_[n]));
        values_ = std::move(finer);
        coarser_ = std::move(integral_);
        integral_ = (pi / (2 * n)) * sum_;
        ++doublings_;
        const double change = scale > 0.0
                                  ? relative_change(coarser_, integral_, scale)
                                  : relative_change(coarser_, integral_, with_floor(magnitudes()));
        estimate_ = error_of_(change);
        if (4 * n < max_azimuth_points) return;
        final_ = true;
        if (estimate_ <= allowance) return;
        integral_ = simpson_from_nested_nodes(pair_, 0.0, pi, values_, tolerance, report);
        coarser_ = integral_;
    }

  private:
    static constexpr double pi = std::numbers::pi;

    // The trapezoid of each |f_j| (the magnitudes Algorithm 2 measures errors against): only
    // without a scale, so the default path spends no square root of a complex component on it.
    auto magnitudes() const {
        const std::size_t n = values_.size() - 1;
        auto sum = 0.5 * (magnitude(values_[0]) + magnitude(values_[n]));
        for (std::size_t k = 1; k < n; ++k)
            add_magnitude(sum, 1.0, values_[k]);
        return (pi / static_cast<double>(n)) * sum;
    }

    Pair pair_;
    std::vector<Vec> values_; // at delta = pi k / n
    Vec sum_, integral_, coarser_;
    DoublingErrorEstimate error_of_;
    double estimate_ = std::numeric_limits<double>::infinity();
    int doublings_ = 0;
    bool final_ = false;
};

// The tip substitution x = 1 - (1 - x_hub)(1 - t)^2, t in [0, 1]: the loading falls to zero at
// the tip like sqrt(1 - x) (F ~ sqrt(f), eq. 2.32), and is smooth in t there.
struct TipSubstitution {
    double x_hub;
    double x(double t) const { return 1.0 - (1.0 - x_hub) * (1.0 - t) * (1.0 - t); }
    double jacobian(double t) const { return 2.0 * (1.0 - x_hub) * (1.0 - t); }
};

} // namespace detail

// The integral over one ring, gamma in [0, 2 pi), of a periodic f whose azimuths gamma_c + delta
// and gamma_c - delta see the same flow, given as the folded integrand
// pair(delta) = f(gamma_c + delta) + f(gamma_c - delta), delta in [0, pi]:
// int_0^2pi f dgamma = int_0^pi pair ddelta. pair is even and 2 pi-periodic, so the trapezoidal
// rule on [0, pi] (end points halved) is the periodic trapezoidal rule of f at half the cost.
// The error of every component is held within tolerance * scale (scale <= 0: each component
// relative to the ring's integral of its |f_j|, as Algorithm 2 does).
template <class Pair>
auto integrate_ring(Pair&& pair, const IntegrationSettings& settings, IntegrationReport& report,
                    double scale = 0.0) {
    constexpr double pi = std::numbers::pi;
    const double tolerance = settings.tolerance;
    if (settings.fixed_azimuth_points > 0) {
        const int n = (settings.fixed_azimuth_points + 1) / 2;
        auto sum = 0.5 * (pair(0.0) + pair(pi));
        for (int k = 1; k < n; ++k)
            sum += pair(pi * k / n);
        return (pi / n) * sum;
    }
    if (settings.azimuth_rule == AzimuthRule::adaptive_simpson)
        return integrate_simpson(pair, 0.0, pi, tolerance, 0, report);
    detail::RingTrapezoid ring([&pair](double delta) { return pair(delta); });
    do
        ring.refine(tolerance, tolerance, scale, report);
    while (ring.refinable() && ring.error_estimate() > tolerance);
    return ring.integral();
}

// The integral over the blade, x = r/R in [x_hub, 1], of ring_integral(x), for rings that are one
// section (axial flow), after the tip substitution (detail::TipSubstitution).
template <class RingIntegral>
auto integrate_over_radius(RingIntegral&& ring_integral, double x_hub,
                           const IntegrationSettings& settings, IntegrationReport& report) {
    const detail::TipSubstitution tip{x_hub};
    const auto over_t = [&](double t) { return tip.jacobian(t) * ring_integral(tip.x(t)); };
    if (settings.radial_rule != RadialRule::clenshaw_curtis || settings.fixed_radial_panels > 0)
        return integrate_simpson(over_t, 0.0, 1.0, settings.tolerance, settings.fixed_radial_panels,
                                 report);
    return integrate_clenshaw_curtis(over_t, settings.tolerance, report);
}

// The integral over the disk, x = r/R in [x_hub, 1] (tip substitution) and gamma, of the rings
// ring_pair(x), each a folded integrand pair(delta) whose integral integrate_ring takes.
//
// Clenshaw-Curtis path: the error of every component is held within tol * S, S the largest
// component of the integral (disk_scale). A pilot pass (the first radial rule, with rings of 8
// azimuths) measures S first; every ring and the radial rule then get the same absolute
// allowance, tol * S, so that the rings near the hub, which carry little of the load, are
// resolved only as far as the total needs. The pilot's rings are the first level of the same
// rings' trapezoids, continued from there.
template <class RingPair>
auto integrate_over_disk(RingPair&& ring_pair, double x_hub, const IntegrationSettings& settings,
                         IntegrationReport& report) {
    const detail::TipSubstitution tip{x_hub};
    const double tolerance = settings.tolerance;
    const auto by_rings = [&](double scale) {
        return [&, scale](double t) {
            return tip.jacobian(t) * integrate_ring(ring_pair(tip.x(t)), settings, report, scale);
        };
    };
    if (settings.radial_rule != RadialRule::clenshaw_curtis || settings.fixed_radial_panels > 0)
        return integrate_simpson(by_rings(0.0), 0.0, 1.0, tolerance, settings.fixed_radial_panels,
                                 report);
    if (settings.azimuth_rule != AzimuthRule::periodic_trapezoid ||
        settings.fixed_azimuth_points > 0)
        return integrate_clenshaw_curtis(by_rings(0.0), tolerance, report);

    using Ring = detail::RingTrapezoid<std::decay_t<decltype(ring_pair(0.0))>>;
    const auto& pilot = clenshaw_curtis_rule(0);
    std::vector<Ring> pilot_rings;
    for (const double t : pilot.nodes)
        pilot_rings.emplace_back(ring_pair(tip.x(t)));
    auto integral = zero_like(pilot_rings[0].integral());
    auto magnitudes = magnitude(integral);
    for (std::size_t i = 0; i < pilot.nodes.size(); ++i) {
        const double w = pilot.weights[i] * tip.jacobian(pilot.nodes[i]);
        add_scaled(integral, w, pilot_rings[i].integral());
        add_magnitude(magnitudes, w, pilot_rings[i].integral());
    }
    const double scale = detail::disk_scale(integral, magnitudes);
    const double ring_scale = scale / (1.0 - x_hub);
    std::vector<typename Ring::Vec> first_level;
    for (std::size_t i = 0; i < pilot.nodes.size(); ++i) {
        Ring ring = std::move(pilot_rings[i]); // its nodes freed once it is done
        do
            ring.refine(tolerance, tolerance, ring_scale, report);
        while (ring.refinable() && ring.error_estimate() > tolerance);
        first_level.push_back(tip.jacobian(pilot.nodes[i]) * ring.integral());
    }
    return integrate_clenshaw_curtis(by_rings(ring_scale), tolerance, report, scale,
                                     std::move(first_level));
}

} // namespace propload

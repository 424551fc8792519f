#include "cross_flow_tables.hpp"

#include "../model/stall.hpp"

#include <algorithm>
#include <cmath>

namespace propload {

OperatingPoint reference_operating_point(double j_axial, double pitch_rad, double j_cross) {
    return {std::hypot(j_axial, j_cross), pitch_rad, std::atan2(j_cross, j_axial), 0.0};
}

ReferenceSample reference_sample(const Propeller& propeller, const SteadyOptions& options,
                                 double j_axial, double pitch_rad, double j_cross) {
    const OperatingPoint op = reference_operating_point(j_axial, pitch_rad, j_cross);
    const auto r = propeller.steady(op, options);
    ReferenceSample s;
    std::copy(r.coefficients.begin(), r.coefficients.end(), s.coefficients.begin());
    s.converged = r.converged();
    s.stalled = ring_stalled_at_075R(propeller, op);
    return s;
}

std::array<double, 6> component_ranges(const std::vector<double>& values,
                                       bool in_plane_pairs_turn) {
    std::array<double, 6> low, high, range{};
    low.fill(1e300);
    high.fill(-1e300);
    double in_plane[2] = {0.0, 0.0};
    for (std::size_t p = 0; p + 6 <= values.size(); p += 6) {
        for (std::size_t c = 0; c < 6; ++c) {
            low[c] = std::min(low[c], values[p + c]);
            high[c] = std::max(high[c], values[p + c]);
        }
        for (std::size_t pair = 0; pair < 2; ++pair)
            in_plane[pair] = std::max(
                in_plane[pair], std::hypot(values[p + 3 * pair + 1], values[p + 3 * pair + 2]));
    }
    for (std::size_t c = 0; c < 6; ++c)
        range[c] = in_plane_pairs_turn && c % 3 != 0 ? 2.0 * in_plane[c / 3]
                                                     : std::max(high[c] - low[c], 0.0);
    const double largest = *std::max_element(range.begin(), range.end());
    for (auto& r : range)
        r = std::max(r, 1e-6 * largest);
    return range;
}

void AchievedError::add(int regime, const std::array<double, 6>& errors) {
    ++samples[regime];
    for (std::size_t c = 0; c < 6; ++c) {
        max[regime][c] = std::max(max[regime][c], errors[c]);
        rms[regime][c] += errors[c] * errors[c];
    }
}

void AchievedError::finish() {
    for (int regime = 0; regime < 2; ++regime) {
        for (auto& r : rms[regime])
            r = samples[regime] ? std::sqrt(r / samples[regime]) : 0.0;
    }
}

namespace {
constexpr bool odd_in_beta[6] = {false, true, false, false, true, false}; // CFy, CMy
}

void zero_steady_by_mirror_symmetry(std::vector<double>& steady) {
    for (std::size_t i = 0; i < steady.size(); ++i) {
        if (odd_in_beta[i % 6]) steady[i] = 0.0;
    }
}

void zero_derivatives_by_mirror_symmetry(std::vector<std::complex<double>>& d_alpha,
                                         std::vector<std::complex<double>>& d_beta) {
    for (std::size_t i = 0; i < d_alpha.size(); ++i) {
        if (odd_in_beta[i % 6])
            d_alpha[i] = 0.0;
        else
            d_beta[i] = 0.0;
    }
}

std::array<double, 6> unsteady_scales(const std::vector<std::complex<double>>& d_alpha,
                                      const std::vector<std::complex<double>>& d_beta) {
    std::array<double, 6> scale{};
    for (const auto* d : {&d_alpha, &d_beta})
        for (std::size_t i = 0; i < d->size(); ++i)
            scale[i % 6] = std::max(scale[i % 6], std::abs((*d)[i]));
    for (const std::size_t pair : {1, 4})
        scale[pair] = scale[pair + 1] = std::max(scale[pair], scale[pair + 1]);
    const double largest = *std::max_element(scale.begin(), scale.end());
    for (auto& s : scale)
        s = std::max({s, 1e-6 * largest, 1e-300});
    return scale;
}

} // namespace propload

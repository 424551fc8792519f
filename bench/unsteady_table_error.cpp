#include "unsteady_table_error.hpp"

#include "cross_flow_direction.hpp"
#include "model/unsteady.hpp"
#include "table/parallel_for.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

namespace propload::bench {

namespace {

using Derivatives = std::array<std::array<std::complex<double>, 6>, 2>; // [alpha, beta][component]

struct Sample {
    OperatingPoint op;
    double freq;
};

std::vector<double> axis_of(const propload_rt_table* t, int table, int axis) {
    std::vector<double> b(propload_rt_axis(t, table, axis, nullptr, 0));
    propload_rt_axis(t, table, axis, b.data(), b.size());
    return b;
}

} // namespace

UnsteadyTableError unsteady_table_error(const Propeller& propeller, const propload_rt_table* table,
                                        int points, double tolerance) {
    UnsteadyTableError result;
    std::vector<double> axes[4];
    for (int a = 0; a < 4; ++a)
        axes[a] = axis_of(table, 1, a);
    if (propload_rt_format_version(table) != 2 || axes[3].empty() || points <= 0) return result;
    std::mt19937_64 rng(99);
    const auto uniform_in = [&](const std::vector<double>& b) {
        return std::uniform_real_distribution<double>(b.front(), b.back())(rng);
    };
    std::vector<Sample> samples;
    for (int k = 0; k < points; ++k) {
        const double ja = uniform_in(axes[0]), pitch = uniform_in(axes[1]),
                     jc = uniform_in(axes[2]), freq = uniform_in(axes[3]);
        const double psi = std::uniform_real_distribution<double>(0.0, 2.0 * std::numbers::pi)(rng);
        samples.push_back({in_cross_flow_direction(ja, pitch, jc, psi), freq});
    }
    SteadyOptions options;
    options.integration.tolerance = tolerance;
    std::vector<Derivatives> direct(samples.size());
    constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
    parallel_for(
        samples.size(), static_cast<int>(std::thread::hardware_concurrency()), [&](std::size_t s) {
            const double freq[1] = {samples[s].freq};
            const auto r = unsteady_derivatives(propeller, samples[s].op, both, freq, options);
            for (int d = 0; d < 2; ++d)
                std::copy(r[d].derivatives[0].begin(), r[d].derivatives[0].end(),
                          direct[s][d].begin());
        });
    std::array<double, 6> scale{};
    for (const auto& d : direct)
        for (const auto& per_angle : d)
            for (int c = 0; c < 6; ++c)
                scale[c] = std::max(scale[c], std::abs(per_angle[c]));
    for (const int pair : {1, 4})
        scale[pair] = scale[pair + 1] = std::max({scale[pair], scale[pair + 1], 1e-300});
    std::array<double, 6> squares{}, largest{};
    for (std::size_t s = 0; s < samples.size(); ++s) {
        double re[2][6], im[2][6];
        const auto& op = samples[s].op;
        propload_rt_unsteady_derivatives(table, op.advance_ratio, op.pitch_rad, op.alpha_rad,
                                         op.beta_rad, samples[s].freq, re[0], im[0], re[1], im[1]);
        for (int d = 0; d < 2; ++d)
            for (int c = 0; c < 6; ++c) {
                const double e =
                    std::abs(std::complex<double>(re[d][c], im[d][c]) - direct[s][d][c]) / scale[c];
                squares[c] += e * e;
                largest[c] = std::max(largest[c], e);
            }
    }
    result.points = points;
    for (int c = 0; c < 6; ++c) {
        result.worst_rms = std::max(result.worst_rms, std::sqrt(squares[c] / (2.0 * points)));
        result.worst_max = std::max(result.worst_max, largest[c]);
    }
    return result;
}

} // namespace propload::bench

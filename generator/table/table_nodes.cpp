#include "table_nodes.hpp"

#include "../io/input_error.hpp"
#include "../model/unsteady.hpp"
#include "lookup_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace propload {

namespace {

// The nodes of `nodes` that `held` says the store lacks, each once, in order.
template <class Held>
std::vector<NodeKey> missing_from(const std::vector<NodeKey>& nodes, Held&& held) {
    std::vector<NodeKey> missing;
    for (const auto& n : nodes) {
        if (!held(n)) missing.push_back(n);
    }
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
    return missing;
}

} // namespace

void require_finite(bool finite, const NodeKey& node) {
    if (finite) return;
    char point[160];
    std::snprintf(point, sizeof point, "J_axial %g, pitch %g deg, J_cross %g", node[0],
                  node[1] * 180.0 / 3.14159265358979323846, node[2]);
    throw InputError(std::string("the model gives a value that is not finite at ") + point +
                     ": the grid reaches beyond the range of the model");
}

std::vector<NodeKey> grid_nodes(const std::array<std::vector<double>, 3>& axes) {
    std::vector<NodeKey> nodes;
    nodes.reserve(axes[0].size() * axes[1].size() * axes[2].size());
    for (const double a : axes[0])
        for (const double p : axes[1])
            for (const double c : axes[2])
                nodes.push_back({a, p, c});
    return nodes;
}

void evaluate_steady_nodes(const Propeller& propeller, const SteadyOptions& options,
                           const std::vector<NodeKey>& nodes, ProgressLog& store,
                           const Workers& workers) {
    const auto missing =
        missing_from(nodes, [&](const NodeKey& n) { return store.steady().count(n) != 0; });
    // A sample travels as 8 doubles: the six coefficients, converged, stalled.
    workers.run(
        missing.size(), 8,
        [&](std::size_t k, double* out) {
            const auto s =
                reference_sample(propeller, options, missing[k][0], missing[k][1], missing[k][2]);
            std::copy(s.coefficients.begin(), s.coefficients.end(), out);
            out[6] = s.converged ? 1.0 : 0.0;
            out[7] = s.stalled ? 1.0 : 0.0;
        },
        [&](std::size_t k, const double* in) {
            ReferenceSample s;
            std::copy(in, in + 6, s.coefficients.begin());
            s.converged = in[6] != 0.0;
            s.stalled = in[7] != 0.0;
            store.append(missing[k], s);
        });
}

void evaluate_unsteady_nodes(const Propeller& propeller, const SteadyOptions& options,
                             const std::vector<double>& freq, const std::vector<NodeKey>& nodes,
                             ProgressLog& store, const Workers& workers) {
    const std::size_t nf = freq.size();
    const auto missing = missing_from(nodes, [&](const NodeKey& n) {
        const auto kept = store.unsteady().find(n);
        return kept != store.unsteady().end() && kept->second.status.size() == nf;
    });
    // A node travels as 25 nf doubles: d_alpha and d_beta (re, im of 6 per frequency), status.
    workers.run(
        missing.size(), 25 * nf,
        [&](std::size_t k, double* out) {
            const auto [ja, p, jc] = missing[k];
            const OperatingPoint op = reference_operating_point(ja, p, jc);
            constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
            const auto derivatives = unsteady_derivatives(propeller, op, both, freq, options);
            const auto &a = derivatives[0], &b = derivatives[1];
            for (std::size_t f = 0; f < nf; ++f) {
                require_finite(all_finite(a.derivatives[f]) && all_finite(b.derivatives[f]),
                               missing[k]);
                for (std::size_t c = 0; c < 6; ++c) {
                    const std::size_t at = 2 * (6 * f + c);
                    out[at] = a.derivatives[f][c].real();
                    out[at + 1] = a.derivatives[f][c].imag();
                    out[12 * nf + at] = b.derivatives[f][c].real();
                    out[12 * nf + at + 1] = b.derivatives[f][c].imag();
                }
                out[24 * nf + f] = a.converged() && b.converged() ? rt::converged : rt::flagged;
            }
        },
        [&](std::size_t k, const double* in) {
            UnsteadyNode node;
            for (std::size_t i = 0; i < 6 * nf; ++i) {
                node.d_alpha.emplace_back(in[2 * i], in[2 * i + 1]);
                node.d_beta.emplace_back(in[12 * nf + 2 * i], in[12 * nf + 2 * i + 1]);
            }
            for (std::size_t f = 0; f < nf; ++f)
                node.status.push_back(static_cast<std::uint8_t>(in[24 * nf + f]));
            store.append(missing[k], node);
        });
}

} // namespace propload

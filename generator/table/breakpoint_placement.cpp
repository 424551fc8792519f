#include "breakpoint_placement.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace propload {

void evaluate_nodes(const Propeller& propeller, const SteadyOptions& options,
                    const std::vector<NodeKey>& nodes, ProgressLog& store, const Workers& workers) {
    std::vector<NodeKey> missing;
    for (const auto& n : nodes) {
        if (!store.steady().count(n)) missing.push_back(n);
    }
    std::sort(missing.begin(), missing.end());
    missing.erase(std::unique(missing.begin(), missing.end()), missing.end());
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

namespace {

std::size_t points_of(const std::array<std::vector<double>, 3>& axes) {
    return axes[0].size() * axes[1].size() * axes[2].size();
}

NodeKey node_on_line(std::size_t axis, double along, const std::pair<double, double>& line) {
    NodeKey k{};
    const std::size_t b = (axis + 1) % 3, c = (axis + 2) % 3;
    k[axis] = along;
    k[b] = line.first;
    k[c] = line.second;
    return k;
}

} // namespace

Placement place_breakpoints(const Propeller& propeller, const SteadyOptions& options,
                            const std::array<std::vector<double>, 3>& start, double target_error,
                            std::size_t max_points, ProgressLog& store, const Workers& workers) {
    Placement result;
    const auto& samples = store.steady();
    result.axes = start;
    std::vector<NodeKey> grid;
    for (const double a : start[0])
        for (const double p : start[1])
            for (const double c : start[2])
                grid.push_back({a, p, c});
    evaluate_nodes(propeller, options, grid, store, workers);
    std::vector<double> values;
    for (const auto& n : grid)
        values.insert(values.end(), samples.at(n).coefficients.begin(),
                      samples.at(n).coefficients.end());
    const auto range = component_ranges(values);

    for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::size_t b = (axis + 1) % 3, c = (axis + 2) % 3;
        std::vector<std::pair<double, double>> lines;
        for (const double vb : start[b])
            for (const double vc : start[c])
                lines.emplace_back(vb, vc);
        const double smallest = (start[axis].back() - start[axis].front()) / 256.0;
        std::vector<std::pair<double, double>> queue;
        for (std::size_t i = 0; i + 1 < start[axis].size(); ++i)
            queue.emplace_back(start[axis][i], start[axis][i + 1]);
        while (!queue.empty() && !result.budget_reached) {
            std::vector<NodeKey> midpoints;
            for (const auto& [lo, hi] : queue)
                for (const auto& line : lines)
                    midpoints.push_back(node_on_line(axis, 0.5 * (lo + hi), line));
            evaluate_nodes(propeller, options, midpoints, store, workers);
            std::vector<std::pair<double, double>> next;
            for (const auto& [lo, hi] : queue) {
                const double mid = 0.5 * (lo + hi);
                double error = 0.0;
                for (const auto& line : lines) {
                    const auto& f0 = samples.at(node_on_line(axis, lo, line));
                    const auto& f1 = samples.at(node_on_line(axis, hi, line));
                    const auto& fm = samples.at(node_on_line(axis, mid, line));
                    const double weight = f0.stalled || f1.stalled || fm.stalled ? 0.1 : 1.0;
                    for (std::size_t k = 0; k < 6; ++k) {
                        const double e = std::abs(fm.coefficients[k] -
                                                  0.5 * (f0.coefficients[k] + f1.coefficients[k]));
                        error = std::max(error, weight * e / range[k]);
                    }
                }
                if (!(error > 0.5 * target_error) || hi - lo < 2.0 * smallest) continue;
                if (points_of(result.axes) / result.axes[axis].size() *
                        (result.axes[axis].size() + 1) >
                    max_points) { // the table with one more breakpoint on this axis
                    result.budget_reached = true;
                    break;
                }
                result.axes[axis].push_back(mid);
                next.emplace_back(lo, mid);
                next.emplace_back(mid, hi);
            }
            std::sort(result.axes[axis].begin(), result.axes[axis].end());
            queue = std::move(next);
        }
    }
    return result;
}

} // namespace propload

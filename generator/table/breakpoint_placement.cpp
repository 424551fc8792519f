#include "breakpoint_placement.hpp"

#include "../model/stall.hpp"
#include "table_nodes.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

namespace propload {

namespace {

std::size_t nodes_of(const GridAxes& axes) {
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

constexpr double stalled_weight = 0.1;

} // namespace

Placement place_breakpoints(const PlacementModel& model, const GridAxes& start, double target_error,
                            std::size_t max_nodes) {
    Placement result;
    result.axes = start;
    struct AxisInterval {
        std::size_t axis;
        double low, high;
    };
    std::array<std::vector<std::pair<double, double>>, 3> lines; // per axis: the other two
    std::vector<AxisInterval> queue;
    for (std::size_t axis = 0; axis < 3; ++axis) {
        for (const double vb : start[(axis + 1) % 3])
            for (const double vc : start[(axis + 2) % 3])
                lines[axis].emplace_back(vb, vc);
        for (std::size_t i = 0; i + 1 < start[axis].size(); ++i)
            queue.push_back({axis, start[axis][i], start[axis][i + 1]});
    }
    // Rounds of one halving: every queued interval of the three axes is measured in one batch,
    // and the worst are halved first, so that a budget too small for every interval goes to
    // the largest errors whichever their axis.
    while (!queue.empty() && !result.budget_reached) {
        std::vector<NodeKey> midpoints;
        for (const auto& q : queue)
            for (const auto& line : lines[q.axis])
                midpoints.push_back(node_on_line(q.axis, 0.5 * (q.low + q.high), line));
        model.evaluate(midpoints);
        std::vector<std::pair<double, AxisInterval>> over_target;
        for (const auto& q : queue) {
            const double mid = 0.5 * (q.low + q.high);
            double error = 0.0;
            for (const auto& line : lines[q.axis])
                error = std::max(error, model.interval_error(node_on_line(q.axis, q.low, line),
                                                             node_on_line(q.axis, q.high, line),
                                                             node_on_line(q.axis, mid, line)));
            const double smallest = (start[q.axis].back() - start[q.axis].front()) / 256.0;
            if (error > 0.5 * target_error && q.high - q.low >= 2.0 * smallest)
                over_target.push_back({error, q});
        }
        std::stable_sort(over_target.begin(), over_target.end(),
                         [](const auto& a, const auto& b) { return a.first > b.first; });
        queue.clear();
        for (const auto& [error, q] : over_target) {
            auto& axis = result.axes[q.axis];
            if (nodes_of(result.axes) / axis.size() * (axis.size() + 1) > max_nodes) {
                result.budget_reached = true; // the grid with one more breakpoint on this axis
                break;
            }
            const double mid = 0.5 * (q.low + q.high);
            axis.push_back(mid);
            queue.push_back({q.axis, q.low, mid});
            queue.push_back({q.axis, mid, q.high});
        }
        for (auto& axis : result.axes)
            std::sort(axis.begin(), axis.end());
    }
    return result;
}

PlacementModel steady_placement_model(const Propeller& propeller, const SteadyOptions& options,
                                      const GridAxes& start, ProgressLog& store,
                                      const Workers& workers) {
    PlacementModel model;
    model.evaluate = [&propeller, options, &store, &workers](const std::vector<NodeKey>& nodes) {
        evaluate_steady_nodes(propeller, options, nodes, store, workers);
    };
    const auto grid = grid_nodes(start);
    model.evaluate(grid);
    std::vector<double> values;
    for (const auto& n : grid)
        values.insert(values.end(), store.steady().at(n).coefficients.begin(),
                      store.steady().at(n).coefficients.end());
    model.interval_error = [range = component_ranges(values),
                            &store](const NodeKey& low, const NodeKey& high, const NodeKey& mid) {
        const auto& f0 = store.steady().at(low);
        const auto& f1 = store.steady().at(high);
        const auto& fm = store.steady().at(mid);
        const double weight = f0.stalled || f1.stalled || fm.stalled ? stalled_weight : 1.0;
        double error = 0.0;
        for (std::size_t k = 0; k < 6; ++k) {
            const double e =
                std::abs(fm.coefficients[k] - 0.5 * (f0.coefficients[k] + f1.coefficients[k]));
            error = std::max(error, weight * e / range[k]);
        }
        return error;
    };
    return model;
}

PlacementModel unsteady_placement_model(const Propeller& propeller, const SteadyOptions& options,
                                        const std::vector<double>& freq, const GridAxes& start,
                                        ProgressLog& store, const Workers& workers) {
    PlacementModel model;
    model.evaluate = [&propeller, options, freq, &store,
                      &workers](const std::vector<NodeKey>& nodes) {
        evaluate_unsteady_nodes(propeller, options, freq, nodes, store, workers);
    };
    const auto grid = grid_nodes(start);
    model.evaluate(grid);
    std::vector<std::complex<double>> d_alpha, d_beta;
    for (const auto& n : grid) {
        const UnsteadyNode& node = store.unsteady().at(n);
        d_alpha.insert(d_alpha.end(), node.d_alpha.begin(), node.d_alpha.end());
        d_beta.insert(d_beta.end(), node.d_beta.begin(), node.d_beta.end());
    }
    const auto scale = unsteady_scales(d_alpha, d_beta);
    // Whether the ring at 0.75 R stalls, once per node.
    auto stalled = std::make_shared<std::map<NodeKey, bool>>();
    const auto stalled_at = [&propeller, stalled](const NodeKey& n) {
        const auto [kept, added] = stalled->try_emplace(n, false);
        if (added)
            kept->second =
                ring_stalled_at_075R(propeller, reference_operating_point(n[0], n[1], n[2]));
        return kept->second;
    };
    model.interval_error = [scale, stalled_at, &store](const NodeKey& low, const NodeKey& high,
                                                       const NodeKey& mid) {
        const UnsteadyNode &f0 = store.unsteady().at(low), &f1 = store.unsteady().at(high),
                           &fm = store.unsteady().at(mid);
        const double weight =
            stalled_at(low) || stalled_at(high) || stalled_at(mid) ? stalled_weight : 1.0;
        double error = 0.0;
        const auto add = [&](const auto& v0, const auto& v1, const auto& vm) {
            for (std::size_t i = 0; i < vm.size(); ++i)
                error = std::max(error,
                                 weight * std::abs(vm[i] - 0.5 * (v0[i] + v1[i])) / scale[i % 6]);
        };
        add(f0.d_alpha, f1.d_alpha, fm.d_alpha);
        add(f0.d_beta, f1.d_beta, fm.d_beta);
        return error;
    };
    return model;
}

} // namespace propload

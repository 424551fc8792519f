#pragma once
// Error-controlled breakpoints for a steady table of format version 2 (propload generate
// --target-error E, grid option targetError): non-uniform axes on which multilinear
// interpolation meets E of each component's range.
//
// Per axis, the interpolation error of each interval is measured against the model at its
// midpoint, on every line of the axis through the nodes of the given (starting) grid in the
// other two axes: |f(mid) - (f(lo) + f(hi)) / 2| over the component's range (component_ranges of
// the starting grid). An interval whose error exceeds E / 2 (the errors of the three axes add
// in a cell) is halved, and its halves are measured in turn, down to 1/256 of the axis's span;
// where the section at 0.75 R stalls at either end or the midpoint, the error counts a tenth (the
// loads have kinks there that no spacing resolves; stalled flow is held to 10 E). Placement
// stops when every interval meets its target or the table would exceed max_points.
//
// Every evaluation is kept in the store (and its log), and the table's fill takes the midpoints
// that became nodes from there.
// The error achieved is measured afterwards on fresh random points (cross_flow_generator).
#include "cross_flow_tables.hpp"
#include "progress_log.hpp"
#include "workers.hpp"

#include <array>
#include <map>
#include <vector>

namespace propload {

struct Placement {
    std::array<std::vector<double>, 3> axes;
    bool budget_reached = false;
};

Placement place_breakpoints(const Propeller& propeller, const SteadyOptions& options,
                            const std::array<std::vector<double>, 3>& start, double target_error,
                            std::size_t max_points, ProgressLog& store, const Workers& workers);

// Evaluates the nodes not yet in the store, by the workers, and keeps them there.
void evaluate_nodes(const Propeller& propeller, const SteadyOptions& options,
                    const std::vector<NodeKey>& nodes, ProgressLog& store, const Workers& workers);

} // namespace propload

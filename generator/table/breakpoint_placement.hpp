#pragma once
// Error-controlled breakpoints for the tables of format version 2 (propload generate
// --target-error E and --unsteady-target-error E, grid options targetError and
// unsteadyTargetError): non-uniform axes over (J_axial, pitch, J_cross) on which multilinear
// interpolation meets E of each component's scale.
//
// Per axis, the interpolation error of each interval is measured against the model at its
// midpoint, on every line of the axis through the nodes of the given (starting) grid in the
// other two axes: |f(mid) - (f(lo) + f(hi)) / 2| over the component's scale (that of the
// starting grid). An interval whose error exceeds E / 2 (the errors of the three axes add in a
// cell) is halved, and its halves are measured in turn, down to 1/256 of the axis's span; where
// the ring at 0.75 R stalls at either end or the midpoint (ring_stalled_at_075R), the error
// counts a tenth (the loads have kinks there that no spacing resolves: stalled flow is held to
// 10 E). The halvings go in rounds over the three axes at once, the worst intervals first, so
// that a budget too small for every interval goes to the largest errors. Placement stops when
// every interval meets its target or the grid would exceed its budget of nodes.
//
// Every evaluation is kept in the store (and its log), and the table's fill takes the midpoints
// that became nodes from there. The error achieved is measured afterwards on fresh random points
// (cross_flow_generator).
#include "progress_log.hpp"
#include "workers.hpp"

#include <array>
#include <functional>
#include <vector>

namespace propload {

using GridAxes = std::array<std::vector<double>, 3>; // (J_axial, pitch, J_cross)

// A table's model as the placement sees it.
struct PlacementModel {
    // Evaluates the nodes the store does not hold yet.
    std::function<void(const std::vector<NodeKey>&)> evaluate;
    // The interval [low, high]'s error: the model at mid against the mean of its ends, the
    // largest over the components, each relative to its scale, a tenth in stalled flow.
    std::function<double(const NodeKey& low, const NodeKey& high, const NodeKey& mid)>
        interval_error;
};

struct Placement {
    GridAxes axes;
    bool budget_reached = false;
};

Placement place_breakpoints(const PlacementModel& model, const GridAxes& start, double target_error,
                            std::size_t max_nodes);

// The steady table's model (6 components, each over its range, component_ranges); evaluates the
// starting grid to know the ranges.
PlacementModel steady_placement_model(const Propeller& propeller, const SteadyOptions& options,
                                      const GridAxes& start, ProgressLog& store,
                                      const Workers& workers);

// The unsteady tables' model: d/dalpha and d/dbeta at every frequency of freq, the complex
// modulus of each error over the component's largest modulus on the starting grid (both
// derivatives and every frequency; the in-plane pairs pooled, as they turn into each other with
// the direction of the cross-flow); evaluates the starting grid to know them.
PlacementModel unsteady_placement_model(const Propeller& propeller, const SteadyOptions& options,
                                        const std::vector<double>& freq, const GridAxes& start,
                                        ProgressLog& store, const Workers& workers);

} // namespace propload

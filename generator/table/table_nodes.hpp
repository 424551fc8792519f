#pragma once
// The model at nodes of a table of format version 2, in the reference frame: computed by the
// workers for the nodes the store does not hold yet, and kept there (and in its log).
#include "progress_log.hpp"
#include "workers.hpp"

#include <array>
#include <vector>

namespace propload {

// The nodes of the grid over (J_axial, pitch, J_cross), in the tables' order (J_cross fastest).
std::vector<NodeKey> grid_nodes(const std::array<std::vector<double>, 3>& axes);

// Throws InputError naming the node unless finite: a table holds no value that is not finite.
void require_finite(bool finite, const NodeKey& node);

// The steady coefficients (reference_sample).
void evaluate_steady_nodes(const Propeller& propeller, const SteadyOptions& options,
                           const std::vector<NodeKey>& nodes, ProgressLog& store,
                           const Workers& workers);

// Both unsteady derivatives at every frequency of freq, from one integration per node
// (unsteady_derivatives); a node the store holds for another count of frequencies is recomputed.
void evaluate_unsteady_nodes(const Propeller& propeller, const SteadyOptions& options,
                             const std::vector<double>& freq, const std::vector<NodeKey>& nodes,
                             ProgressLog& store, const Workers& workers);

} // namespace propload

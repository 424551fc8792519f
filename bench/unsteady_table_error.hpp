#pragma once
// The error of a format 2 table's unsteady derivatives against direct evaluation
// (unsteady_derivatives, both angles in one integration) at random points of the derivative
// tables' domain: (J_axial, pitch, J_cross, freq) uniform in the box of their axes, the
// cross-flow in a random direction of the disk plane, so that both derivatives are looked up at
// beta != 0 through the rotation and the chain rule. Errors of d/dalpha and d/dbeta together,
// complex moduli, relative to the largest modulus of each component over the samples (the
// in-plane pairs y, z pooled, since the direction turns them into each other).
#include "model/propeller.hpp"
#include "propload/runtime.h"

namespace propload::bench {

struct UnsteadyTableError {
    int points = 0;         // 0: the table has no derivative tables, or is of format 1
    double worst_rms = 0.0; // over the six components
    double worst_max = 0.0;
};

UnsteadyTableError unsteady_table_error(const Propeller& propeller, const propload_rt_table* table,
                                        int points, double tolerance);

} // namespace propload::bench

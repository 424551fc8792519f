#pragma once
// Where the blade is stalled: the section at r = 0.75 R (blade azimuth 0) beyond the angle of
// maximum lift of its polar, as the thesis marks it in fig. 4.2. Used to separate attached-flow
// points from stalled ones in validation and in the table-error figures.
#include "propeller.hpp"

namespace propload {

// The angle of maximum cL of the blended polar at ndr, searched over [0, 30] deg in 0.25 deg steps.
double angle_of_maximum_lift(const AirfoilSet::AtRadius& airfoil);

bool stalled_at_075R(const Propeller& propeller, const OperatingPoint& op);

// The angle of minimum cL, searched over [-30, 0] deg likewise.
double angle_of_minimum_lift(const AirfoilSet::AtRadius& airfoil);

// Stall anywhere on the ring r = 0.75 R of an inclined disk: the section at the two azimuths
// where the cross-flow adds to or takes from the tangential speed most (gamma_c, gamma_c + pi)
// beyond the angle of maximum lift, or below that of minimum lift (windmilling). Separates
// attached from stalled points in the table-error figures of format version 2.
bool ring_stalled_at_075R(const Propeller& propeller, const OperatingPoint& op);

} // namespace propload

#pragma once
// Grid specs: which operating points a table holds (XML, schemas/grid.xsd):
//   <TableGrid name="...">
//     <Axis name="J"><Range start="0" stop="2" step="0.1"/></Axis>
//     <Axis name="pitch_deg"><Values>10 20 30</Values></Axis>
//     <Axis name="alpha_deg"><Range .../><Values>...</Values></Axis>   (pieces in order)
//     <Axis name="beta_deg">...</Axis>        (steady tables)
//     <Axis name="freq">...</Axis>            (unsteady tables; f/n)
//     <Options tolerance="1e-4" phaseLag="false" tables="steady unsteady"/>
//   (unsteadyTolerance="T": the integration tolerance of the derivatives, default tolerance)
//   </TableGrid>
// An axis is the concatenation of its pieces, which must increase strictly (a range starting at
// the previous piece's last value shares that point). Angles in degrees in the file, radians in
// the spec.
//
// A grid with the axes J_axial, pitch_deg, J_cross (and freq) makes a table of format version 2
// (every inflow direction from the rotor's symmetry, schemas/table-v2.md); one with J,
// pitch_deg, alpha_deg (beta_deg, freq) a table of version 1, as before. Version 2 options:
//   targetError="E"  place the steady table's breakpoints until the interpolation error is at
//                    most E of each component's range (0: the axes as given); the axes given
//                    are the start, and the unsteady tables keep them
//   maxPoints="N"    budget of steady points for the placement (default 200000)
//   unsteadyTargetError="E"  the same for the unsteady tables' axes (J_axial, pitch, J_cross;
//                    freq stays as given), each component relative to its largest modulus (0:
//                    the grid's axes as given)
//   unsteadyMaxPoints="N"    budget of points of each unsteady table, freq included (default
//                    200000)
#include <string>
#include <vector>

namespace propload {

struct GridSpec {
    std::string path, xml, name;
    int format_version = 1;
    std::vector<double> advance_ratio, pitch_rad, alpha_rad, beta_rad, freq;
    std::vector<double> j_axial, j_cross; // version 2, with pitch_rad and freq
    double target_error = 0.0;
    std::size_t max_points = 200000;
    double unsteady_target_error = 0.0;
    std::size_t unsteady_max_points = 200000;
    double tolerance = 1e-4;
    double unsteady_tolerance = 1e-4; // option unsteadyTolerance; tolerance when not given
    bool phase_lag = false;
    bool steady = true, unsteady = false;
};

GridSpec read_grid_spec(const std::string& path); // throws InputError naming file, line, axis

} // namespace propload

#pragma once
// `propload export --format jsbsim`: a table as two JSBSim files (README, "Using propload in
// JSBSim"):
//  - NAME.xml, a <propeller> (FGPropeller): diameter, numblades, ixx, minpitch/maxpitch (blade
//    angle at 0.75 R, deg), C_THRUST and C_POWER over J (rows) and blade angle (columns) from
//    the table's axial slice (alpha = beta = 0), NACA normalisation;
//  - NAME_inclined_flow.xml, an <external_reactions> section adding what FGPropeller lacks: the
//    in-plane forces and the pitching and yawing moments of inclined flow, as functions of
//    JSBSim's properties, for a propeller whose axis is the body x axis, turning as JSBSim's
//    sense 1 (clockwise seen from behind, as propload's) or -1 (its mirror image).
#include <array>
#include <string>

namespace propload {

struct JsbsimExportSettings {
    std::string name;                       // file stem and propeller name
    double ixx_kgm2 = 1.0;                  // rotational inertia (not in the table)
    std::array<double, 3> hub_location_m{}; // JSBSim structural frame: x aft, y right, z up
    int engine = 0;                         // JSBSim engine index of the propeller
    int sense = 1;                          // JSBSim's <sense>: 1 or -1
};

struct JsbsimExportFiles {
    std::string propeller, inclined_flow; // paths written
};

// Throws InputError naming the file when the table lacks a steady table, an axial slice (0
// inside the alpha and beta axes) or positive alpha breakpoints, or its case cannot be read.
JsbsimExportFiles export_jsbsim(const std::string& table_path, const std::string& out_dir,
                                const JsbsimExportSettings& settings);

} // namespace propload

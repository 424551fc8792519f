#pragma once
// Section polars from XFOIL (Debian's xfoil 6.99), driven in batch with its graphics off (PLOP,
// G F: no X display needed) and its floating-point traps off (xfoil_no_fpe_traps.c, preloaded;
// Debian's build traps, and dies with SIGFPE on CPUs with AVX-512). The sweep runs from 0 deg up to the largest angle and from 0 deg down to
// the smallest, as XFOIL converges best from attached flow. Angles where XFOIL did not converge
// are reported: inside the converged range they are filled by linear interpolation between the
// converged neighbours (the one gap rule, recorded in the polar's header); beyond it the polar
// ends at the last converged angle.
#include "../model/polar.hpp"

#include <string>
#include <vector>

namespace propload {

struct XfoilRequest {
    std::string naca;             // e.g. "4412", or empty when coordinates are given
    std::string coordinates_path; // Selig or Lednicer .dat file (x y rows, optional name line)
    double reynolds = 1e6;
    double mach = 0.0;
    double ncrit = 9.0;
    double alpha_min_deg = -15.0, alpha_max_deg = 20.0, alpha_step_deg = 0.5;
    int iterations = 300;
};

struct XfoilPolar {
    PolarTable table; // converged points plus filled gaps, radians
    std::vector<double> unconverged_deg;
    std::vector<double> filled_deg; // the unconverged angles filled by interpolation
    std::string airfoil_name;
    std::vector<std::string> header; // provenance lines for the polar file
};

// Throws InputError: xfoil missing (naming the Debian packages), unreadable
// coordinates, or XFOIL converging at fewer than 4 angles.
XfoilPolar run_xfoil(const XfoilRequest& request, const std::string& program_version,
                     const std::string& date);

} // namespace propload

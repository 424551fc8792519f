#pragma once
// The options shared by the commands that evaluate a propeller: the case file, the operating
// point (degrees on the command line, radians inside) and the evaluation settings.
#include "../io/case_file.hpp"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace propload {

struct PointArguments {
    std::string case_path;
    std::string advance_ratio = "";
    std::string pitch_deg, beta75_deg;
    std::string alpha_deg = "0", beta_deg = "0";
    double tolerance = 1e-5;
    std::string quadrature = "clenshaw-curtis";
    std::string azimuth_rule; // empty: the quadrature's own
    bool phase_lag = false;
    bool resolve_root_pairs = false;
    bool json = false;
    bool strict_geometry = false;
};

// Adds --case --J --pitch-deg --beta75-deg --alpha-deg --beta-deg --tol --quadrature
// --azimuth-rule --phase-lag --resolve-root-pairs --json --strict-geometry.
void add_point_options(boost::program_options::options_description& options, PointArguments& args);

// Parses argv after the command name; prints help and returns false on --help.
bool parse_command_line(
    int argc, char** argv, const boost::program_options::options_description& options,
    const std::string& usage,
    const boost::program_options::positional_options_description* positional = nullptr);

SteadyOptions steady_options(const PointArguments& args);

// read_case_file, its warnings (an extended blade table) printed to standard error.
CaseFile read_case_file_warning(const std::string& path, bool strict_geometry);
// Adds --strict-geometry.
void add_strict_geometry_option(boost::program_options::options_description& options,
                                bool& strict_geometry);

// Values of one operating-point field: a single value or a START:STOP:STEP range (degrees for
// angles, converted to radians).
struct PointAxes {
    std::vector<double> advance_ratio, pitch_rad, alpha_rad, beta_rad;
    bool pitch_from_beta75 = false; // pitch_rad holds beta75 values until resolved per propeller
};
PointAxes point_axes(const PointArguments& args, bool ranges_allowed);
double resolve_pitch(const Propeller& propeller, const PointAxes& axes, double value);
// The operating point of commands that take single values (axes from point_axes(args, false)).
OperatingPoint single_point(const Propeller& propeller, const PointAxes& axes);

} // namespace propload

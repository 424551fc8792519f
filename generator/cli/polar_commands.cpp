// propload polar extend: the wide-angle extension of a polar, as an explicit, recorded step.
#include "../io/input_error.hpp"
#include "../io/polar_file.hpp"
#include "../model/angle.hpp"
#include "../polar/polar_extension.hpp"
#include "../polar/xfoil_polar.hpp"
#include "commands.hpp"
#include "point_options.hpp"
#include "provenance.hpp"
#include "value_range.hpp"

#include <boost/optional.hpp>

#include <cmath>
#include <iostream>
#include <numbers>

namespace po = boost::program_options;

namespace propload {

namespace {

int run_polar_extend(int argc, char** argv) {
    std::string input, output, method = "viterna";
    boost::optional<double> aspect_ratio, max_drag; // given or not: 0 is a value, and refused
    double step_deg = 1.0;
    po::options_description options("propload polar extend");
    options.add_options()("input", po::value(&input)->required(),
                          "polar to extend (alpha_deg cL cD, or a CSV export with a header)")(
        "output", po::value(&output)->required(), "polar file to write, covering [-180, 180] deg")(
        "method", po::value(&method)->default_value("viterna"),
        "viterna or flat-plate")("aspect-ratio", po::value(&aspect_ratio),
                                 "blade aspect ratio AR: cD_max = 1.11 + 0.018 AR")(
        "cd-max", po::value(&max_drag),
        "flat-plate drag coefficient at 90 deg (instead of --aspect-ratio)")(
        "step-deg", po::value(&step_deg)->default_value(1.0), "spacing of the added points, deg");
    po::positional_options_description positional;
    positional.add("input", 1).add("output", 1);
    if (!parse_command_line(argc, argv, options,
                            "usage: propload polar extend IN OUT [--method viterna|flat-plate] "
                            "[--aspect-ratio X | --cd-max X]",
                            &positional)) {
        return exit_ok;
    }
    ExtensionSettings settings;
    if (method == "viterna")
        settings.method = ExtensionMethod::viterna;
    else if (method == "flat-plate")
        settings.method = ExtensionMethod::flat_plate;
    else
        throw InputError("--method must be 'viterna' or 'flat-plate', not '" + method + "'");
    if (aspect_ratio && max_drag) throw InputError("give --aspect-ratio or --cd-max, not both");
    if (aspect_ratio) {
        if (!(*aspect_ratio > 0.0 && std::isfinite(*aspect_ratio)))
            throw InputError("--aspect-ratio must be positive");
        settings.max_drag = max_drag_from_aspect_ratio(*aspect_ratio);
    }
    if (max_drag) {
        if (!(*max_drag > 0.0 && std::isfinite(*max_drag)))
            throw InputError("--cd-max must be positive");
        settings.max_drag = *max_drag;
    }
    if (!(step_deg >= 0.05 && step_deg <= 10.0))
        throw InputError("--step-deg must lie in [0.05, 10]");
    settings.step_rad = step_deg * deg;

    PolarFile polar = read_polar_file(input, PolarCoverage::any);
    const double first = polar.table.alpha_rad.front() / deg,
                 last = polar.table.alpha_rad.back() / deg;
    if (first <= -90.0 || last >= 90.0) {
        throw InputError(input + ": polar covers [" + std::to_string(first) + ", " +
                         std::to_string(last) +
                         "] deg; extend expects a polar inside (-90, 90) deg");
    }
    polar.table = extend_polar(polar.table, settings);
    if (polar.merged_duplicate_rows > 0) {
        polar.comments.push_back(" " + std::to_string(polar.merged_duplicate_rows) +
                                 " identical repeated row(s) of " + input + " merged");
        std::cerr << input << ": merged " << polar.merged_duplicate_rows
                  << " identical repeated row(s)\n";
    }
    polar.comments.push_back(" extended by " + program_version() + " on " + iso8601_now() +
                             " from " + input + " (data range [" + std::to_string(first) + ", " +
                             std::to_string(last) + "] deg kept unchanged): " + describe(settings));
    write_polar_file(output, polar);
    std::cerr << "wrote " << output << ": " << polar.table.alpha_rad.size()
              << " points over [-180, 180] deg, " << describe(settings) << '\n';
    return exit_ok;
}

int run_polar_xfoil(int argc, char** argv) {
    XfoilRequest request;
    std::string alpha = "-15:20:0.5", output;
    po::options_description options("propload polar xfoil");
    options.add_options()("naca", po::value(&request.naca),
                          "NACA 4- or 5-digit designation, e.g. 4412")(
        "coords", po::value(&request.coordinates_path),
        "airfoil coordinates file (.dat, x y rows)")("re", po::value(&request.reynolds)->required(),
                                                     "Reynolds number")(
        "mach", po::value(&request.mach)->default_value(0.0), "Mach number")(
        "ncrit", po::value(&request.ncrit)->default_value(9.0), "e^N transition criterion")(
        "alpha", po::value(&alpha)->default_value("-15:20:0.5"), "angles START:STOP:STEP, deg")(
        "iter", po::value(&request.iterations)->default_value(300),
        "XFOIL viscous iterations per angle")("output,o", po::value(&output)->required(),
                                              "polar file to write");
    if (!parse_command_line(
            argc, argv, options,
            "usage: propload polar xfoil (--naca 4412 | --coords FILE.dat) --re X [--mach X] "
            "[--ncrit 9] --alpha -15:20:0.5 -o OUT.polar")) {
        return exit_ok;
    }
    if (request.naca.empty() == request.coordinates_path.empty())
        throw InputError("give exactly one of --naca and --coords");
    if (!request.naca.empty() &&
        (request.naca.size() < 4 || request.naca.size() > 5 ||
         request.naca.find_first_not_of("0123456789") != std::string::npos)) {
        throw InputError("--naca: '" + request.naca + "' is not a 4- or 5-digit NACA designation");
    }
    const auto angles = parse_value_range(alpha, "alpha");
    if (angles.size() < 4)
        throw InputError("--alpha: give a range START:STOP:STEP with at least 4 angles");
    request.alpha_min_deg = angles.front();
    request.alpha_max_deg = angles.back();
    request.alpha_step_deg = angles[1] - angles[0];
    if (request.iterations < 10 || request.iterations > 2000)
        throw InputError("--iter must lie in [10, 2000]");
    const auto result = run_xfoil(request, program_version(), iso8601_now());
    PolarFile polar{result.table, result.header};
    write_polar_file(output, polar);
    std::cerr << "wrote " << output << ": " << result.table.alpha_rad.size()
              << " points; not converged: " << result.unconverged_deg.size() << " angle(s), "
              << result.filled_deg.size() << " filled by linear interpolation\n";
    return exit_ok;
}

} // namespace

int run_polar(int argc, char** argv) {
    const std::string sub = argc > 1 ? argv[1] : "";
    if (sub == "extend") return run_polar_extend(argc - 1, argv + 1);
    if (sub == "xfoil") return run_polar_xfoil(argc - 1, argv + 1);
    std::cout << "usage: propload polar xfoil|extend [options]   (--help for each)\n";
    return sub == "--help" || sub == "-h" ? exit_ok : exit_bad_input;
}

} // namespace propload

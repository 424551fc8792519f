#include "point_options.hpp"
#include "../model/angle.hpp"

#include "../io/input_error.hpp"
#include "value_range.hpp"

#include <iostream>
#include <numbers>

namespace po = boost::program_options;

namespace propload {

namespace {

std::vector<double> values(const std::string& text, const std::string& option, bool ranges_allowed,
                           double scale) {
    auto v = parse_value_range(text, option);
    if (!ranges_allowed && v.size() != 1)
        throw InputError("--" + option + ": a single value is expected here");
    for (auto& x : v)
        x *= scale;
    return v;
}
} // namespace

void add_point_options(po::options_description& options, PointArguments& args) {
    options.add_options()("case", po::value(&args.case_path)->required(),
                          "propeller case file (XML)")(
        "J", po::value(&args.advance_ratio)->required(), "advance ratio J = V/(nD)")(
        "pitch-deg", po::value(&args.pitch_deg), "blade pitch added to the twist, deg")(
        "beta75-deg", po::value(&args.beta75_deg),
        "blade angle at r/R = 0.75, deg (instead of --pitch-deg)")(
        "alpha-deg", po::value(&args.alpha_deg)->default_value("0"), "inflow angle alpha, deg")(
        "beta-deg", po::value(&args.beta_deg)->default_value("0"),
        "sideslip beta, deg")("tol", po::value(&args.tolerance)->default_value(1e-5),
                              "integration tolerance, relative per component")(
        "quadrature", po::value(&args.quadrature)->default_value("clenshaw-curtis"),
        "clenshaw-curtis (in r; periodic trapezoid in gamma) or adaptive-simpson (in r and "
        "gamma, as the thesis)")(
        "azimuth-rule", po::value(&args.azimuth_rule),
        "override the rule in gamma: periodic (trapezoid) or simpson (adaptive)")(
        "phase-lag", po::bool_switch(&args.phase_lag),
        "apply the steady phase lag of the in-plane loads (sec. 2.6)")(
        "resolve-root-pairs", po::bool_switch(&args.resolve_root_pairs),
        "find two solutions of a section within one 1 deg scan step (README, \"Section solver\")")(
        "json", po::bool_switch(&args.json), "print one JSON object");
    add_strict_geometry_option(options, args.strict_geometry);
}

void add_strict_geometry_option(po::options_description& options, bool& strict_geometry) {
    options.add_options()("strict-geometry", po::bool_switch(&strict_geometry),
                          "refuse blade tables that stop short of the hub or the tip (instead "
                          "of extending them)");
}

bool parse_command_line(int argc, char** argv, const po::options_description& options,
                        const std::string& usage,
                        const po::positional_options_description* positional) {
    po::options_description all(options);
    all.add_options()("help,h", "show this help");
    po::variables_map vm;
    try {
        po::command_line_parser parser(argc, argv);
        parser.options(all);
        if (positional) parser.positional(*positional);
        po::store(parser.run(), vm);
        if (vm.count("help")) {
            std::cout << usage << "\n\n" << all << '\n';
            return false;
        }
        po::notify(vm);
    } catch (const po::error& e) {
        throw InputError(std::string(e.what()) + " (see --help)");
    }
    return true;
}

SteadyOptions steady_options(const PointArguments& args) {
    SteadyOptions options;
    if (!(args.tolerance >= min_tolerance && args.tolerance < max_tolerance))
        throw InputError("--tol must lie in [1e-7, 0.1)");
    options.integration.tolerance = args.tolerance;
    if (args.quadrature == "clenshaw-curtis") {
        options.integration.radial_rule = RadialRule::clenshaw_curtis;
        options.integration.azimuth_rule = AzimuthRule::periodic_trapezoid;
    } else if (args.quadrature == "adaptive-simpson") {
        options.integration.radial_rule = RadialRule::adaptive_simpson;
        options.integration.azimuth_rule = AzimuthRule::adaptive_simpson;
    } else {
        throw InputError("--quadrature must be 'clenshaw-curtis' or 'adaptive-simpson', not '" +
                         args.quadrature + "'");
    }
    if (args.azimuth_rule == "periodic")
        options.integration.azimuth_rule = AzimuthRule::periodic_trapezoid;
    else if (args.azimuth_rule == "simpson")
        options.integration.azimuth_rule = AzimuthRule::adaptive_simpson;
    else if (!args.azimuth_rule.empty())
        throw InputError("--azimuth-rule must be 'periodic' or 'simpson', not '" +
                         args.azimuth_rule + "'");
    options.phase_lag = args.phase_lag;
    if (args.resolve_root_pairs) options.root_search = RootSearch::resolve_pairs;
    return options;
}

CaseFile read_case_file_warning(const std::string& path, bool strict_geometry) {
    auto case_file = read_case_file(path, strict_geometry);
    for (const auto& w : case_file.warnings)
        std::cerr << "propload: warning: " << w << '\n';
    return case_file;
}

PointAxes point_axes(const PointArguments& args, bool ranges_allowed) {
    if (args.pitch_deg.empty() == args.beta75_deg.empty()) {
        throw InputError("give exactly one of --pitch-deg and --beta75-deg");
    }
    PointAxes axes;
    axes.advance_ratio = values(args.advance_ratio, "J", ranges_allowed, 1.0);
    for (const double J : axes.advance_ratio) {
        if (J < 0.0) throw InputError("--J must not be negative");
        if (J > max_advance_ratio) throw InputError("--J must not exceed 20");
    }
    axes.pitch_from_beta75 = !args.beta75_deg.empty();
    axes.pitch_rad = axes.pitch_from_beta75
                         ? values(args.beta75_deg, "beta75-deg", ranges_allowed, deg)
                         : values(args.pitch_deg, "pitch-deg", ranges_allowed, deg);
    axes.alpha_rad = values(args.alpha_deg, "alpha-deg", ranges_allowed, deg);
    axes.beta_rad = values(args.beta_deg, "beta-deg", ranges_allowed, deg);
    for (const double a : axes.alpha_rad) {
        if (std::abs(a) > 0.5 * std::numbers::pi + 1e-12)
            throw InputError("--alpha-deg must lie in [-90, 90]");
    }
    for (const double b : axes.beta_rad) {
        if (std::abs(b) > 0.5 * std::numbers::pi + 1e-12)
            throw InputError("--beta-deg must lie in [-90, 90]");
    }
    return axes;
}

double resolve_pitch(const Propeller& propeller, const PointAxes& axes, double value) {
    return axes.pitch_from_beta75 ? propeller.pitch_for_beta75(value) : value;
}

OperatingPoint single_point(const Propeller& propeller, const PointAxes& axes) {
    return {axes.advance_ratio[0], resolve_pitch(propeller, axes, axes.pitch_rad[0]),
            axes.alpha_rad[0], axes.beta_rad[0]};
}

} // namespace propload

// propload eval, sweep and best-pitch: the steady model from the command line.
#include "../io/input_error.hpp"
#include "../model/angle.hpp"
#include "../model/best_pitch.hpp"
#include "../model/stall.hpp"
#include "commands.hpp"
#include "point_options.hpp"
#include "steady_output.hpp"

#include <iostream>
#include <numbers>

namespace po = boost::program_options;

namespace propload {

int run_eval(int argc, char** argv) {
    PointArguments args;
    std::string sections_path;
    po::options_description options("propload eval");
    add_point_options(options, args);
    bool census = false;
    options.add_options()("sections", po::value(&sections_path),
                          "write the solved sections to this CSV file")(
        "census", po::bool_switch(&census),
        "count the disk area where a section admits several solutions (24 x 36 sections, 360 "
        "residuals each)");
    if (!parse_command_line(argc, argv, options,
                            "usage: propload eval --case FILE --J X (--pitch-deg X | --beta75-deg "
                            "X) [--alpha-deg X] "
                            "[--beta-deg X] [--json] [--sections OUT.csv] [--census]")) {
        return exit_ok;
    }
    const auto axes = point_axes(args, false);
    auto options_steady = steady_options(args);
    options_steady.count_multiple_solutions = census;
    const auto case_file = read_case_file_warning(args.case_path, args.strict_geometry);
    const auto& propeller = case_file.propeller;
    const OperatingPoint op = single_point(propeller, axes);
    std::vector<SectionRecord> sections;
    const auto result =
        propeller.steady(op, options_steady, sections_path.empty() ? nullptr : &sections);
    if (!sections_path.empty()) write_sections_csv(sections_path, sections);
    const auto label = point_label(propeller, op);
    if (args.json) {
        auto json = steady_json(label, result);
        json.boolean("stalled_075R", stalled_at_075R(propeller, op));
        std::cout << json.str() << '\n';
    } else {
        std::cout << steady_text(propeller.name(), label, result);
    }
    return result.converged() ? exit_ok : exit_unconverged;
}

int run_sweep(int argc, char** argv) {
    PointArguments args;
    po::options_description options("propload sweep");
    add_point_options(options, args);
    if (!parse_command_line(
            argc, argv, options,
            "usage: propload sweep --case FILE --J X|START:STOP:STEP (--pitch-deg ... | "
            "--beta75-deg ...) "
            "[--alpha-deg ...] [--beta-deg ...]\nAny of the four may be a range; prints CSV.")) {
        return exit_ok;
    }
    const auto axes = point_axes(args, true);
    const auto options_steady = steady_options(args);
    const auto case_file = read_case_file_warning(args.case_path, args.strict_geometry);
    const auto& propeller = case_file.propeller;
    bool all_converged = true;
    std::cout << steady_csv_header() << ",stalled_075R\n";
    for (const double J : axes.advance_ratio) {
        for (const double pitch : axes.pitch_rad) {
            for (const double alpha : axes.alpha_rad) {
                for (const double beta : axes.beta_rad) {
                    const OperatingPoint op{J, resolve_pitch(propeller, axes, pitch), alpha, beta};
                    const auto result = propeller.steady(op, options_steady);
                    all_converged = all_converged && result.converged();
                    std::cout << steady_csv_row(point_label(propeller, op), result) << ','
                              << (stalled_at_075R(propeller, op) ? 1 : 0) << '\n';
                }
            }
        }
    }
    return all_converged ? exit_ok : exit_unconverged;
}

int run_best_pitch(int argc, char** argv) {
    PointArguments args;
    double min_deg = -10.0, max_deg = 60.0;
    po::options_description options("propload best-pitch");
    options.add_options()("case", po::value(&args.case_path)->required(),
                          "propeller case file (XML)")(
        "J", po::value(&args.advance_ratio)->required(), "advance ratio J = V/(nD)")(
        "pitch-min-deg", po::value(&min_deg)->default_value(-10.0), "lowest pitch searched, deg")(
        "pitch-max-deg", po::value(&max_deg)->default_value(60.0), "highest pitch searched, deg")(
        "tol", po::value(&args.tolerance)->default_value(1e-5),
        "integration tolerance")("json", po::bool_switch(&args.json), "print one JSON object");
    if (!parse_command_line(
            argc, argv, options,
            "usage: propload best-pitch --case FILE --J X [--pitch-min-deg X] [--pitch-max-deg X]\n"
            "The blade pitch of maximum efficiency in axial flow at J.")) {
        return exit_ok;
    }
    args.pitch_deg = "0";
    const auto axes = point_axes(args, false);
    if (!(max_deg > min_deg)) throw InputError("--pitch-max-deg must exceed --pitch-min-deg");
    const auto case_file = read_case_file_warning(args.case_path, args.strict_geometry);
    const auto& propeller = case_file.propeller;
    const auto best = best_pitch(propeller, OperatingPoint{axes.advance_ratio[0], 0.0, 0.0, 0.0},
                                 min_deg * deg, max_deg * deg, steady_options(args));
    const auto label =
        point_label(propeller, OperatingPoint{axes.advance_ratio[0], best.pitch_rad, 0.0, 0.0});
    if (args.json)
        std::cout << steady_json(label, best.result).str() << '\n';
    else
        std::cout << steady_text(propeller.name(), label, best.result);
    return best.result.converged() ? exit_ok : exit_unconverged;
}

} // namespace propload

// propload generate, inspect and export: the offline tables.
#include "../io/input_error.hpp"
#include "../io/text_file.hpp"
#include "../table/cross_flow_generator.hpp"
#include "../table/grid_spec.hpp"
#include "../table/jsbsim_export.hpp"
#include "../table/table_generator.hpp"
#include "../table/table_inspector.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "point_options.hpp"
#include "propload/runtime.h"
#include "provenance.hpp"
#include "rt_binary.hpp"
#include "sha256.hpp"
#include "table_file.hpp"
#include "table_limits.hpp"
#include "table_probe.hpp"
#include "value_range.hpp"
#ifdef PROPLOAD_WITH_MPI
#include "../table/mpi_context.hpp"
#endif

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

namespace po = boost::program_options;

namespace propload {

namespace {

std::string options_json(const GridSpec& grid) {
    JsonObject o;
    o.number("tolerance", grid.tolerance).boolean("phase_lag", grid.phase_lag);
    if (grid.format_version == 2 && grid.target_error > 0.0)
        o.integer("max_points", static_cast<long>(grid.max_points));
    if (grid.unsteady_tolerance != grid.tolerance)
        o.number("unsteady_tolerance", grid.unsteady_tolerance);
    if (grid.format_version == 2) o.number("target_error", grid.target_error);
    if (grid.unsteady_target_error > 0.0)
        o.number("unsteady_target_error", grid.unsteady_target_error)
            .integer("unsteady_max_points", static_cast<long>(grid.unsteady_max_points));
    o.boolean("steady", grid.steady).boolean("unsteady", grid.unsteady);
    return o.str();
}

void print_estimate(const char* name, const ErrorEstimate& e) {
    std::fprintf(
        stderr,
        "  %-20s interpolation error at %d cell centres, relative to each component's range:\n",
        name, e.samples);
    std::fprintf(stderr, "  %-20s", "  max");
    for (const double v : e.relative_max)
        std::fprintf(stderr, " %9.2e", v);
    std::fprintf(stderr, "\n  %-20s", "  rms");
    for (const double v : e.relative_rms)
        std::fprintf(stderr, " %9.2e", v);
    std::fprintf(stderr, "   (CFx CFy CFz CMx CMy CMz)\n");
}

} // namespace

void print_components(const char* what, const std::array<double, 6>& v) {
    std::fprintf(stderr, "    %-14s", what);
    for (const double x : v)
        std::fprintf(stderr, " %9.2e", x);
    std::fprintf(stderr, "\n");
}

void print_cross_flow_report(const std::string& output, const GridSpec& grid,
                             const GenerateReport& r) {
    std::fprintf(stderr,
                 "%s: format version 2, %ld steady and %ld unsteady points in %.2f s (steady "
                 "%.2f s, unsteady %.2f s), %ld flagged\n",
                 output.c_str(), r.steady_points, r.unsteady_points, r.seconds, r.steady_seconds,
                 r.unsteady_seconds, r.flagged_points);
    if (r.resumed_evaluations > 0)
        std::fprintf(stderr, "  %ld model evaluations taken from %s.progress (--resume)\n",
                     r.resumed_evaluations, output.c_str());
    if (grid.target_error > 0.0)
        std::fprintf(stderr,
                     "  breakpoints placed for a target error of %g: %ld model evaluations%s\n",
                     grid.target_error, r.placement_evaluations,
                     r.budget_reached ? " (stopped at maxPoints: the target may be missed)" : "");
    if (grid.unsteady && grid.unsteady_target_error > 0.0)
        std::fprintf(stderr,
                     "  unsteady breakpoints placed for a target error of %g: %ld unsteady nodes "
                     "computed%s\n",
                     grid.unsteady_target_error, r.unsteady_placement_evaluations,
                     r.unsteady_budget_reached
                         ? " (stopped at unsteadyMaxPoints: the target may be missed)"
                         : "");
    const auto print_achieved = [](const AchievedError& e) {
        for (int regime = 0; regime < 2; ++regime) {
            std::fprintf(stderr, "  %s, %d points\n", regime == 0 ? "attached" : "stalled",
                         e.samples[regime]);
            print_components("rms", e.rms[regime]);
            print_components("max", e.max[regime]);
        }
    };
    if (grid.steady) {
        std::fprintf(stderr, "  achieved error at random points, relative to each component's "
                             "range (CFx CFy CFz CMx CMy CMz):\n");
        print_achieved(r.achieved);
    }
    if (grid.unsteady) {
        for (int d = 0; d < 2; ++d) {
            std::fprintf(stderr,
                         "  unsteady d/d%s: achieved error at random points, relative to each "
                         "component's largest modulus (CFx CFy CFz CMx CMy CMz):\n",
                         d == 0 ? "alpha" : "beta");
            print_achieved(r.achieved_unsteady[d]);
        }
    }
}

namespace {

// --[unsteady-]target-error and --[unsteady-]max-points, when given, checked and put in place of
// the grid's targetError and maxPoints (or their unsteady twins).
void override_placement(const GridSpec& grid, const std::string& grid_path,
                        const std::string& prefix, const std::optional<double>& target,
                        const std::optional<long>& points, long min_points, double& grid_target,
                        std::size_t& grid_points) {
    if (!target && !points) return;
    const std::string target_flag = "--" + prefix + "target-error",
                      points_flag = "--" + prefix + "max-points";
    if (grid.format_version != 2)
        throw InputError(grid_path + ": " + target_flag + " and " + points_flag +
                         " need a grid of format version 2 (axes J_axial, pitch_deg, J_cross)");
    if (target) {
        if (!(*target == 0.0 || (*target >= 1e-5 && *target <= 0.5)))
            throw InputError(target_flag + " must be 0 (axes as given) or lie in [1e-5, 0.5]");
        grid_target = *target;
    }
    if (points) {
        if (*points < min_points || static_cast<std::size_t>(*points) > rt::max_table_points)
            throw InputError(points_flag + " must lie in [" + std::to_string(min_points) +
                             ", 10^7]");
        grid_points = static_cast<std::size_t>(*points);
    }
}

} // namespace

int run_generate(int argc, char** argv) {
    std::string case_path, grid_path, output;
    GenerateSettings settings;
    bool quiet = false, strict_geometry = false;
    std::optional<double> target_error, unsteady_target_error; // given on the command line
    std::optional<long> max_points, unsteady_max_points;
    po::options_description options("propload generate");
    options.add_options()("case", po::value(&case_path)->required(), "propeller case file (XML)")(
        "grid", po::value(&grid_path)->required(), "grid spec (XML, schemas/grid.xsd)")(
        "output,o", po::value(&output)->required(), "HDF5 table to write")(
        "threads", po::value(&settings.threads)->default_value(0), "worker threads (0: all cores)")(
        "resume", po::bool_switch(&settings.resume),
        "compute only the rows missing from an interrupted OUT (format version 1 grids)")(
        "quiet", po::bool_switch(&quiet), "no progress or summary")(
        "target-error", po::value<double>()->notifier([&](double v) { target_error = v; }),
        "place the steady breakpoints until the interpolation error is at most this fraction of "
        "each component's range (format version 2 grids; overrides the grid's targetError)")(
        "max-points", po::value<long>()->notifier([&](long v) { max_points = v; }),
        "budget of steady points for --target-error (overrides the grid's maxPoints)")(
        "error-points", po::value(&settings.achieved_error_points)->default_value(2000),
        "random points at which the achieved error is measured (format version 2)")(
        "unsteady-target-error",
        po::value<double>()->notifier([&](double v) { unsteady_target_error = v; }),
        "place the unsteady tables' breakpoints until the interpolation error is at most this "
        "fraction of each component's largest modulus (format version 2 grids; overrides the "
        "grid's unsteadyTargetError)")(
        "unsteady-max-points",
        po::value<long>()->notifier([&](long v) { unsteady_max_points = v; }),
        "budget of points of each unsteady table for --unsteady-target-error (overrides the "
        "grid's unsteadyMaxPoints)")(
        "unsteady-error-points", po::value(&settings.unsteady_error_points)->default_value(200),
        "random points at which the unsteady tables' error is measured (format version 2)");
    add_strict_geometry_option(options, strict_geometry);
    if (!parse_command_line(argc, argv, options,
                            "usage: propload generate --case FILE --grid FILE -o OUT.h5 [--threads "
                            "N] [--resume] [--quiet] [--target-error E] [--max-points N] "
                            "[--unsteady-target-error E] [--unsteady-max-points N]")) {
        return exit_ok;
    }
    if (settings.threads < 0 || settings.threads > 1024)
        throw InputError("--threads must lie in [0, 1024]");
    settings.progress = !quiet;
    const auto case_file = read_case_file_warning(case_path, strict_geometry);
    auto grid = read_grid_spec(grid_path);
    override_placement(grid, grid_path, "", target_error, max_points, 8, grid.target_error,
                       grid.max_points);
    override_placement(grid, grid_path, "unsteady-", unsteady_target_error, unsteady_max_points, 16,
                       grid.unsteady_target_error, grid.unsteady_max_points);
    if (grid.unsteady && grid.unsteady_target_error > 0.0 &&
        grid.j_axial.size() * grid.pitch_rad.size() * grid.j_cross.size() * grid.freq.size() >
            grid.unsteady_max_points)
        throw InputError("--unsteady-max-points is below the points of the grid's axes");
    if (settings.achieved_error_points < 0 || settings.achieved_error_points > 1000000)
        throw InputError("--error-points must lie in [0, 1000000]");
    if (settings.unsteady_error_points < 0 || settings.unsteady_error_points > 100000)
        throw InputError("--unsteady-error-points must lie in [0, 100000]");
    TableProvenance p;
    p.program_version = program_version();
    p.creation_time = iso8601_now();
    p.case_name = case_file.propeller.name();
    p.case_path = case_path;
    p.case_xml = case_file.xml;
    p.case_sha256 = rt::sha256_hex(case_file.xml);
    p.grid_path = grid_path;
    p.grid_xml = grid.xml;
    p.grid_sha256 = rt::sha256_hex(grid.xml);
    p.options_json = options_json(grid);
    p.blade_angle_075_at_zero_pitch_rad = -case_file.propeller.pitch_for_beta75(0.0);

    const TableWriter::Parallel* parallel = nullptr;
    bool report_here = !quiet;
#ifdef PROPLOAD_WITH_MPI
    MpiSession mpi(argc, argv);
    TableWriter::Parallel context = mpi.context();
    if (context.size > 1) {
        parallel = &context;
        p.creation_time = mpi.broadcast(p.creation_time);
        report_here = report_here && context.rank == 0;
        settings.progress = settings.progress && context.rank == 0;
        settings.threads = 1;
    }
#endif
    if (grid.format_version == 2) {
        const auto report =
            generate_cross_flow_table(case_file.propeller, grid, output, p, settings, parallel);
        if (report_here) print_cross_flow_report(output, grid, report);
        return report.flagged_points == 0 ? exit_ok : exit_unconverged;
    }
    const auto report = generate_table(case_file.propeller, grid, output, p, settings, parallel);
    if (report_here) {
        const int threads = settings.threads > 0
                                ? settings.threads
                                : static_cast<int>(std::thread::hardware_concurrency());
        std::fprintf(stderr,
                     "%s: %ld of %ld rows computed in %.2f s (%d thread(s)); %ld steady and %ld "
                     "unsteady points, %ld flagged\n",
                     output.c_str(), report.rows_computed, report.rows_total, report.seconds,
                     threads, report.steady_points, report.unsteady_points, report.flagged_points);
        if (report.steady_points > 0) {
            std::fprintf(stderr, "  steady: %.1f points/s per core\n",
                         static_cast<double>(report.steady_points) / report.steady_seconds);
        }
        if (report.unsteady_points > 0) {
            std::fprintf(stderr,
                         "  unsteady: %.1f points/s per core (all frequencies of a row share one "
                         "steady solution)\n",
                         static_cast<double>(report.unsteady_points) / report.unsteady_seconds);
        }
        if (grid.steady) print_estimate("steady", report.steady_error);
        if (grid.unsteady) {
            print_estimate("d_alpha", report.d_alpha_error);
            print_estimate("d_beta", report.d_beta_error);
        }
    }
    return report.flagged_points == 0 ? exit_ok : exit_unconverged;
}

int run_inspect(int argc, char** argv) {
    std::string path;
    bool check = false, json = false;
    po::options_description options("propload inspect");
    options.add_options()("file", po::value(&path)->required(), "table file (HDF5)")(
        "check", po::bool_switch(&check),
        "validate against table format version 1; exit 2 when it fails")(
        "json", po::bool_switch(&json), "print one JSON object");
    po::positional_options_description positional;
    positional.add("file", 1);
    if (!parse_command_line(argc, argv, options,
                            "usage: propload inspect FILE.h5 [--check] [--json]", &positional)) {
        return exit_ok;
    }
    probe_table_file(path);
    const auto problem = check ? check_table(path) : std::string();
    const auto s = summarise_table(path);
    if (json) {
        JsonObject o;
        o.text("schema", s.schema)
            .integer("schema_version", s.schema_version)
            .integer("complete", s.complete);
        o.text("program_version", s.program_version)
            .text("creation_time", s.creation_time)
            .text("case_name", s.case_name);
        o.text("case_sha256", s.case_sha256)
            .text("grid_sha256", s.grid_sha256)
            .text("options", s.options);
        for (const auto& a : s.axes) {
            o.integer("axis_" + a.name + "_size", static_cast<long>(a.values.size()));
            if (!a.values.empty())
                o.number("axis_" + a.name + "_min", a.values.front())
                    .number("axis_" + a.name + "_max", a.values.back());
        }
        for (const auto& d : s.datasets) {
            o.integer(d.name + ":converged", d.converged).integer(d.name + ":flagged", d.flagged);
            o.integer(d.name + ":not_computed", d.not_computed);
            for (std::size_t j = 0; j < d.error_relative_max.size(); ++j) {
                o.number(d.name + ":error_relative_max_" + std::to_string(j),
                         d.error_relative_max[j]);
            }
            for (int regime = 0; regime < 2; ++regime) {
                const std::string flow = regime == 0 ? "attached" : "stalled";
                if (d.achieved_rms[regime].empty()) continue;
                o.integer(d.name + ":achieved_samples_" + flow, d.achieved_samples[regime]);
                for (std::size_t j = 0; j < d.achieved_rms[regime].size(); ++j) {
                    o.number(d.name + ":achieved_rms_" + flow + "_" + std::to_string(j),
                             d.achieved_rms[regime][j]);
                    o.number(d.name + ":achieved_max_" + flow + "_" + std::to_string(j),
                             d.achieved_max[regime][j]);
                }
            }
        }
        if (check) o.boolean("valid", problem.empty()).text("problem", problem);
        std::cout << o.str() << '\n';
    } else {
        std::printf("%s\n  schema %s version %lld, complete %lld\n  made by %s on %s\n  case %s "
                    "(sha256 %s)\n  options %s\n",
                    path.c_str(), s.schema.c_str(), s.schema_version, s.complete,
                    s.program_version.c_str(), s.creation_time.c_str(), s.case_name.c_str(),
                    s.case_sha256.substr(0, 16).c_str(), s.options.c_str());
        for (const auto& a : s.axes) {
            std::printf("  axis %-17s %5zu points  [%g, %g] %s\n", a.name.c_str(), a.values.size(),
                        a.values.empty() ? 0.0 : a.values.front(),
                        a.values.empty() ? 0.0 : a.values.back(), a.units.c_str());
        }
        for (const auto& d : s.datasets) {
            std::printf("  %-22s converged %lld, flagged %lld, not computed %lld\n", d.name.c_str(),
                        d.converged, d.flagged, d.not_computed);
            if (!d.error_relative_max.empty()) {
                std::printf("  %-22s interpolation error (relative max, %d samples):", "",
                            d.error_samples);
                for (const double v : d.error_relative_max)
                    std::printf(" %.2e", v);
                std::printf("\n");
            }
            for (int regime = 0; regime < 2; ++regime) {
                if (d.achieved_rms[regime].empty()) continue;
                std::printf("  %-22s achieved error, %s flow, %d random points (relative to each "
                            "component's %s; target %g)\n",
                            "", regime == 0 ? "attached" : "stalled", d.achieved_samples[regime],
                            d.name.rfind("/unsteady", 0) == 0 ? "largest modulus" : "range",
                            d.target_error);
                for (const auto* kind : {&d.achieved_rms[regime], &d.achieved_max[regime]}) {
                    std::printf("  %-22s   %s", "",
                                kind == &d.achieved_rms[regime] ? "rms" : "max");
                    for (const double v : *kind)
                        std::printf(" %.2e", v);
                    std::printf("\n");
                }
            }
        }
        if (check)
            std::printf("  check: %s\n",
                        problem.empty() ? (s.schema_version == 2 ? "valid table, format version 2"
                                                                 : "valid table, format version 1")
                                        : problem.c_str());
    }
    if (check && !problem.empty()) {
        std::cerr << "propload inspect: " << problem << '\n';
        return exit_bad_input;
    }
    return exit_ok;
}

int run_lookup(int argc, char** argv) {
    PointArguments args;
    std::string table_path;
    po::options_description options("propload lookup");
    add_point_options(options, args);
    options.add_options()("table", po::value(&table_path)->required(),
                          "table file (HDF5 or rt-binary)");
    if (!parse_command_line(argc, argv, options,
                            "usage: propload lookup --table T.h5 --case FILE --J X (--pitch-deg X "
                            "| --beta75-deg X) "
                            "[--alpha-deg X] [--beta-deg X]\nThe runtime's table lookup next to "
                            "the direct evaluation.")) {
        return exit_ok;
    }
    const auto axes = point_axes(args, false);
    const auto case_file = read_case_file_warning(args.case_path, args.strict_geometry);
    const auto& propeller = case_file.propeller;
    const OperatingPoint op = single_point(propeller, axes);
    propload_rt_table* table = nullptr;
    char err[512];
    probe_table_file(table_path);
    if (propload_rt_open(table_path.c_str(), &table, err, sizeof err) != 0) throw InputError(err);
    double looked_up[6];
    const unsigned flags = propload_rt_steady(table, op.advance_ratio, op.pitch_rad, op.alpha_rad,
                                              op.beta_rad, looked_up);
    propload_rt_close(table);
    const auto direct = propeller.steady(op, steady_options(args));
    if (args.json) {
        JsonObject o;
        for (std::size_t j = 0; j < 6; ++j) {
            o.number(std::string(load_component_names[j]) + "_table", looked_up[j]);
            o.number(std::string(load_component_names[j]) + "_direct", direct.coefficients[j]);
        }
        o.integer("flags", flags);
        o.number("J", op.advance_ratio).number("pitch_rad", op.pitch_rad);
        o.number("alpha_rad", op.alpha_rad).number("beta_rad", op.beta_rad);
        std::cout << o.str() << '\n';
    } else {
        std::printf("J %.4f  pitch %.3f deg  alpha %.3f deg  beta %.3f deg  (lookup flags %u)\n",
                    op.advance_ratio, op.pitch_rad * 180.0 / 3.14159265358979323846,
                    op.alpha_rad * 180.0 / 3.14159265358979323846,
                    op.beta_rad * 180.0 / 3.14159265358979323846, flags);
        std::printf("       %15s %15s %12s\n", "table", "direct", "difference");
        for (std::size_t j = 0; j < 6; ++j) {
            std::printf("%-6s %15.8e %15.8e %12.3e\n", load_component_names[j], looked_up[j],
                        direct.coefficients[j], looked_up[j] - direct.coefficients[j]);
        }
    }
    return flags == 0 ? exit_ok : exit_unconverged;
}

int run_export(int argc, char** argv) {
    std::string input, output, format = "rt-binary", hub_location_text = "0,0,0";
    JsbsimExportSettings jsbsim;
    po::options_description options("propload export");
    options.add_options()("input", po::value(&input)->required(),
                          "HDF5 table")("output", po::value(&output)->required(),
                                        "file to write (rt-binary) or directory (jsbsim)")(
        "format", po::value(&format)->default_value("rt-binary"),
        "rt-binary (the runtime's flat form) or jsbsim (a JSBSim propeller and its inclined-flow "
        "external reactions)")("name", po::value(&jsbsim.name),
                               "jsbsim: file stem and propeller name (default: the table's stem)")(
        "ixx-kgm2", po::value(&jsbsim.ixx_kgm2)->default_value(1.0),
        "jsbsim: the propeller's rotational inertia, kg m^2 (not in the table)")(
        "hub-location-m", po::value(&hub_location_text)->default_value("0,0,0"),
        "jsbsim: hub centre X,Y,Z in JSBSim's structural frame (x aft, y right, z up), m")(
        "engine", po::value(&jsbsim.engine)->default_value(0), "jsbsim: JSBSim engine index")(
        "sense", po::value(&jsbsim.sense)->default_value(1),
        "jsbsim: JSBSim's sense of rotation, 1 (clockwise seen from behind, as the table) or -1");
    po::positional_options_description positional;
    positional.add("input", 1).add("output", 1);
    if (!parse_command_line(argc, argv, options,
                            "usage: propload export --format rt-binary IN.h5 OUT.bin\n"
                            "       propload export --format jsbsim IN.h5 OUT_DIR [--name NAME] "
                            "[--ixx-kgm2 X] [--hub-location-m X,Y,Z] [--engine N] [--sense 1|-1]",
                            &positional)) {
        return exit_ok;
    }
    if (format == "jsbsim") {
        if (jsbsim.name.empty()) jsbsim.name = std::filesystem::path(input).stem().string();
        if (!(jsbsim.ixx_kgm2 > 0.0)) throw InputError("--ixx-kgm2 must be positive");
        if (jsbsim.engine < 0) throw InputError("--engine must not be negative");
        if (jsbsim.sense != 1 && jsbsim.sense != -1) throw InputError("--sense must be 1 or -1");
        const auto hub = parse_number_list(hub_location_text, "hub-location-m");
        if (hub.size() != 3) throw InputError("--hub-location-m: three numbers X,Y,Z expected");
        std::copy(hub.begin(), hub.end(), jsbsim.hub_location_m.begin());
        probe_table_file(input);
        const auto files = export_jsbsim(input, output, jsbsim);
        std::cerr << "wrote " << files.propeller << " and " << files.inclined_flow << '\n';
        return exit_ok;
    }
    if (format != "rt-binary")
        throw InputError("--format must be rt-binary or jsbsim, not '" + format + "'");
    probe_table_file(input);
    rt::TableSet set;
    if (const auto problem = rt::load_table_file(input, set); !problem.empty())
        throw InputError(problem);
    const auto bytes = rt::to_rt_binary(set);
    write_text_file_atomically(output, std::string(bytes.begin(), bytes.end()));
    std::cerr << "wrote " << output << " (" << bytes.size() << " bytes)\n";
    return exit_ok;
}

} // namespace propload

// propload unsteady: the complex derivatives of the six coefficients with respect to alpha or
// beta at one frequency (JSON or text) or over a range of frequencies (CSV).
#include "../io/input_error.hpp"
#include "../model/angle.hpp"
#include "../model/unsteady.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "point_options.hpp"
#include "steady_output.hpp"
#include "value_range.hpp"

#include <cstdio>
#include <iostream>
#include <numbers>

namespace po = boost::program_options;

namespace propload {

int run_unsteady(int argc, char** argv) {
    PointArguments args;
    std::string freq_text, wrt_text;
    std::string delta_text;
    po::options_description options("propload unsteady");
    add_point_options(options, args);
    options.add_options()("freq", po::value(&freq_text)->required(),
                          "excitation frequency over rotational frequency f/n, or START:STOP:STEP")(
        "wrt", po::value(&wrt_text)->required(), "derivative with respect to: alpha or beta")(
        "delta-deg", po::value(&delta_text),
        "also print the linear approximation (eqs. 2.72-2.73) at the angle + this many deg "
        "(quasi-steady part)");
    if (!parse_command_line(
            argc, argv, options,
            "usage: propload unsteady --case FILE --J X (--pitch-deg X | --beta75-deg X) "
            "[--alpha-deg X] "
            "[--beta-deg X] --freq X|START:STOP:STEP --wrt alpha|beta [--json]\n"
            "Complex derivatives of CFx..CMz per radian; freq = f/n (1 = once per revolution).")) {
        return exit_ok;
    }
    InflowAngle wrt;
    if (wrt_text == "alpha")
        wrt = InflowAngle::alpha;
    else if (wrt_text == "beta")
        wrt = InflowAngle::beta;
    else
        throw InputError("--wrt must be 'alpha' or 'beta', not '" + wrt_text + "'");
    const auto frequencies = parse_value_range(freq_text, "freq");
    for (const double f : frequencies) {
        if (f < 0.0) throw InputError("--freq must not be negative");
        if (f > max_frequency_ratio) throw InputError("--freq (f/n) must not exceed 100");
    }
    const auto axes = point_axes(args, false);
    const auto steady_opts = steady_options(args);
    const auto case_file = read_case_file_warning(args.case_path, args.strict_geometry);
    const auto& propeller = case_file.propeller;
    const OperatingPoint op = single_point(propeller, axes);
    const auto result = unsteady_derivatives(propeller, op, wrt, frequencies, steady_opts);
    const bool single = frequencies.size() == 1 && freq_text.find(':') == std::string::npos;

    if (single && args.json) {
        JsonObject json;
        for (std::size_t j = 0; j < load_component_count; ++j) {
            json.complex_pair(load_component_names[j], result.derivatives[0][j]);
        }
        json.boolean("converged", result.converged())
            .text("wrt", wrt_text)
            .number("freq", frequencies[0]);
        const auto label = point_label(propeller, op);
        json.number("J", label.advance_ratio)
            .number("pitch_deg", label.pitch_rad / deg)
            .number("beta75_deg", label.beta75_rad / deg)
            .number("alpha_deg", label.alpha_rad / deg)
            .number("beta_deg", label.beta_rad / deg)
            .integer("section_solves", result.counts.sections)
            .integer("failed_sections", result.counts.failed);
        std::cout << json.str() << '\n';
    } else if (single) {
        std::printf("propeller %s\nd/d%s per radian at freq = f/n = %g\n", propeller.name().c_str(),
                    wrt_text.c_str(), frequencies[0]);
        for (std::size_t j = 0; j < load_component_count; ++j) {
            const auto v = result.derivatives[0][j];
            std::printf("%-4s % .8e %+.8e i   |%.6e|  phase % .3f deg\n", load_component_names[j],
                        v.real(), v.imag(), std::abs(v), std::arg(v) / deg);
        }
        std::printf("converged %s (%ld section solves, %ld failed)\n",
                    result.converged() ? "yes" : "NO", result.counts.sections,
                    result.counts.failed);
    } else {
        std::cout << "freq";
        for (const auto* name : load_component_names)
            std::cout << ',' << name << "_re," << name << "_im";
        std::cout << ",converged\n";
        for (std::size_t f = 0; f < frequencies.size(); ++f) {
            std::cout << json_number(frequencies[f]);
            for (const auto& v : result.derivatives[f])
                std::cout << ',' << json_number(v.real()) << ',' << json_number(v.imag());
            std::cout << ',' << (result.converged() ? 1 : 0) << '\n';
        }
    }
    if (!delta_text.empty()) {
        const double delta = parse_finite(delta_text, "delta-deg") * deg;
        const auto steady = propeller.steady(op, steady_opts);
        const auto quasi_steady =
            unsteady_derivatives(propeller, op, wrt, std::vector<double>{0.0}, steady_opts);
        const auto approx =
            linear_approximation(steady.coefficients, quasi_steady.derivatives[0], delta);
        std::printf("linear approximation at %s + %g deg:", wrt_text.c_str(), delta / deg);
        for (std::size_t j = 0; j < load_component_count; ++j)
            std::printf(" %s %.8e", load_component_names[j], approx[j]);
        std::printf("\n");
    }
    return result.converged() ? exit_ok : exit_unconverged;
}

} // namespace propload

#include "cross_flow_generator.hpp"

#include "../io/input_error.hpp"
#include "../model/stall.hpp"
#include "../model/unsteady.hpp"
#include "breakpoint_placement.hpp"
#include "cross_flow_writer.hpp"
#include "lookup_table.hpp"
#include "progress_log.hpp"
#include "sha256.hpp"
#include "table_nodes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

namespace propload {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

void fill_steady(const Propeller& propeller, const SteadyOptions& options, CrossFlowTables& t,
                 ProgressLog& store, const Workers& workers) {
    const auto nodes = grid_nodes({t.j_axial, t.pitch_rad, t.j_cross});
    evaluate_steady_nodes(propeller, options, nodes, store, workers);
    for (const auto& n : nodes) {
        const auto& s = store.steady().at(n);
        require_finite(std::all_of(s.coefficients.begin(), s.coefficients.end(),
                                   [](double v) { return std::isfinite(v); }),
                       n);
        t.steady.insert(t.steady.end(), s.coefficients.begin(), s.coefficients.end());
        t.steady_status.push_back(s.converged ? rt::converged : rt::flagged);
    }
    if (!options.phase_lag) zero_steady_by_mirror_symmetry(t.steady);
    t.component_range = component_ranges(t.steady);
}

void fill_unsteady(const Propeller& propeller, const SteadyOptions& options, CrossFlowTables& t,
                   ProgressLog& store, const Workers& workers) {
    const auto nodes = grid_nodes({t.unsteady_j_axial, t.unsteady_pitch_rad, t.unsteady_j_cross});
    evaluate_unsteady_nodes(propeller, options, t.freq, nodes, store, workers);
    t.d_alpha.clear();
    t.d_beta.clear();
    t.unsteady_status.clear();
    for (const auto& n : nodes) {
        const UnsteadyNode& node = store.unsteady().at(n);
        t.d_alpha.insert(t.d_alpha.end(), node.d_alpha.begin(), node.d_alpha.end());
        t.d_beta.insert(t.d_beta.end(), node.d_beta.begin(), node.d_beta.end());
        t.unsteady_status.insert(t.unsteady_status.end(), node.status.begin(), node.status.end());
    }
    if (!options.phase_lag) zero_derivatives_by_mirror_symmetry(t.d_alpha, t.d_beta);
}

// The steady table against the model at `points` random points of its box (seeded, so the same
// grid gives the same points; a point on a node has probability zero).
AchievedError measure_achieved_error(const Propeller& propeller, const SteadyOptions& options,
                                     const CrossFlowTables& t, int points, ProgressLog& store,
                                     const Workers& workers) {
    rt::LookupTable table;
    table.dimensions = 3;
    table.axes[0] = rt::GridAxis(t.j_axial);
    table.axes[1] = rt::GridAxis(t.pitch_rad);
    table.axes[2] = rt::GridAxis(t.j_cross);
    table.components = 6;
    table.values = t.steady;
    table.status = t.steady_status;
    std::mt19937_64 random(20261215);
    const auto uniform = [&](const std::vector<double>& axis) {
        return std::uniform_real_distribution<double>(axis.front(), axis.back())(random);
    };
    std::vector<NodeKey> where(static_cast<std::size_t>(std::max(points, 0)));
    for (auto& w : where)
        w = {uniform(t.j_axial), uniform(t.pitch_rad), uniform(t.j_cross)};
    evaluate_steady_nodes(propeller, options, where, store, workers);
    AchievedError e;
    for (std::size_t k = 0; k < where.size(); ++k) {
        const ReferenceSample& direct = store.steady().at(where[k]);
        double interpolated[6];
        table.evaluate(where[k].data(), interpolated, false, nullptr);
        std::array<double, 6> errors;
        for (std::size_t c = 0; c < 6; ++c)
            errors[c] = std::abs(interpolated[c] - direct.coefficients[c]) / t.component_range[c];
        e.add(direct.stalled ? 1 : 0, errors);
    }
    e.finish();
    return e;
}

// The derivative tables against the model at `points` random points of their box, (J_axial,
// pitch, J_cross) and freq, each point at its own frequency (seeded; not kept in the store, whose
// unsteady nodes hold the table's frequencies): the complex modulus of each error over the
// component's scale (t.unsteady_scale), d_alpha and d_beta apart.
std::array<AchievedError, 2> measure_unsteady_error(const Propeller& propeller,
                                                    const SteadyOptions& options,
                                                    const CrossFlowTables& t, int points,
                                                    const Workers& workers) {
    std::array<rt::LookupTable, 2> tables;
    for (int d = 0; d < 2; ++d) {
        rt::LookupTable& table = tables[d];
        table.dimensions = 4;
        table.axes[0] = rt::GridAxis(t.unsteady_j_axial);
        table.axes[1] = rt::GridAxis(t.unsteady_pitch_rad);
        table.axes[2] = rt::GridAxis(t.unsteady_j_cross);
        table.axes[3] = rt::GridAxis(t.freq);
        table.components = 12; // re, im of each of 6, as std::complex lays them out
        const auto& values = d == 0 ? t.d_alpha : t.d_beta;
        for (const auto& v : values) {
            table.values.push_back(v.real());
            table.values.push_back(v.imag());
        }
        table.status = t.unsteady_status;
    }
    std::mt19937_64 random(20261218);
    const auto uniform = [&](const std::vector<double>& axis) {
        return std::uniform_real_distribution<double>(axis.front(), axis.back())(random);
    };
    std::vector<std::array<double, 4>> where(static_cast<std::size_t>(std::max(points, 0)));
    for (auto& w : where)
        w = {uniform(t.unsteady_j_axial), uniform(t.unsteady_pitch_rad),
             uniform(t.unsteady_j_cross), uniform(t.freq)};
    // A point travels as 25 doubles: d_alpha and d_beta (re, im of 6), stalled.
    std::vector<std::array<double, 25>> direct(where.size());
    workers.run(
        where.size(), 25,
        [&](std::size_t k, double* out) {
            const auto& [ja, p, jc, f] = where[k];
            const OperatingPoint op = reference_operating_point(ja, p, jc);
            constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
            const double freq[1] = {f};
            const auto r = unsteady_derivatives(propeller, op, both, freq, options);
            for (int d = 0; d < 2; ++d)
                for (std::size_t c = 0; c < 6; ++c) {
                    out[12 * d + 2 * c] = r[d].derivatives[0][c].real();
                    out[12 * d + 2 * c + 1] = r[d].derivatives[0][c].imag();
                }
            out[24] = ring_stalled_at_075R(propeller, op) ? 1.0 : 0.0;
        },
        [&](std::size_t k, const double* in) { std::copy(in, in + 25, direct[k].begin()); });
    std::array<AchievedError, 2> e; // summed in the order of the points: the same on every run
    for (std::size_t k = 0; k < where.size(); ++k) {
        const auto& in = direct[k];
        for (int d = 0; d < 2; ++d) {
            double interpolated[12];
            tables[d].evaluate(where[k].data(), interpolated, false, nullptr);
            std::array<double, 6> errors;
            for (std::size_t c = 0; c < 6; ++c)
                errors[c] = std::abs(std::complex<double>(interpolated[2 * c] - in[12 * d + 2 * c],
                                                          interpolated[2 * c + 1] -
                                                              in[12 * d + 2 * c + 1])) /
                            t.unsteady_scale[c];
            e[d].add(in[24] != 0.0 ? 1 : 0, errors);
        }
    }
    for (auto& per_derivative : e)
        per_derivative.finish();
    return e;
}

// The phases of a generation, every evaluation kept in store.
void generate_into(const Propeller& propeller, const GridSpec& grid, const std::string& output,
                   const TableProvenance& provenance, const GenerateSettings& settings,
                   const Workers& workers, const SteadyOptions& options, ProgressLog& store,
                   GenerateReport& report) {
    const auto start = Clock::now();
    const auto say = [&](const char* what) {
        if (settings.progress) std::fprintf(stderr, "  %s (%.1f s)\n", what, seconds_since(start));
    };
    CrossFlowTables t;
    t.target_error = grid.target_error;

    if (grid.steady) {
        const auto steady_start = Clock::now();
        Placement placement;
        placement.axes = {grid.j_axial, grid.pitch_rad, grid.j_cross};
        if (grid.target_error > 0.0) {
            say("placing breakpoints");
            const auto model =
                steady_placement_model(propeller, options, placement.axes, store, workers);
            placement =
                place_breakpoints(model, placement.axes, grid.target_error, grid.max_points);
            report.placement_evaluations = static_cast<long>(store.steady().size());
            report.budget_reached = placement.budget_reached;
        }
        t.j_axial = placement.axes[0];
        t.pitch_rad = placement.axes[1];
        t.j_cross = placement.axes[2];
        say("filling the steady table");
        fill_steady(propeller, options, t, store, workers);
        report.steady_points = static_cast<long>(t.steady_status.size());
        report.flagged_points += std::count(t.steady_status.begin(), t.steady_status.end(),
                                            static_cast<std::uint8_t>(rt::flagged));
        say("measuring the achieved error");
        t.achieved = measure_achieved_error(propeller, options, t, settings.achieved_error_points,
                                            store, workers);
        report.achieved = t.achieved;
        report.steady_seconds = seconds_since(steady_start);
    }
    if (grid.unsteady) {
        const auto unsteady_start = Clock::now();
        SteadyOptions unsteady_options = options;
        unsteady_options.integration.tolerance = grid.unsteady_tolerance;
        t.freq = grid.freq;
        t.unsteady_target_error = grid.unsteady_target_error;
        Placement placement;
        placement.axes = {grid.j_axial, grid.pitch_rad, grid.j_cross};
        if (grid.unsteady_target_error > 0.0) {
            say("placing the unsteady breakpoints");
            const std::size_t before = store.unsteady().size();
            const auto model = unsteady_placement_model(propeller, unsteady_options, t.freq,
                                                        placement.axes, store, workers);
            placement = place_breakpoints(model, placement.axes, grid.unsteady_target_error,
                                          grid.unsteady_max_points / t.freq.size());
            report.unsteady_placement_evaluations =
                static_cast<long>(store.unsteady().size() - before);
            report.unsteady_budget_reached = placement.budget_reached;
        }
        t.unsteady_j_axial = placement.axes[0];
        t.unsteady_pitch_rad = placement.axes[1];
        t.unsteady_j_cross = placement.axes[2];
        say("filling the unsteady tables");
        fill_unsteady(propeller, unsteady_options, t, store, workers);
        t.unsteady_scale = unsteady_scales(t.d_alpha, t.d_beta);
        report.unsteady_points = static_cast<long>(t.unsteady_status.size());
        report.flagged_points += std::count(t.unsteady_status.begin(), t.unsteady_status.end(),
                                            static_cast<std::uint8_t>(rt::flagged));
        say("measuring the unsteady tables' error");
        t.achieved_unsteady = measure_unsteady_error(propeller, unsteady_options, t,
                                                     settings.unsteady_error_points, workers);
        report.achieved_unsteady = t.achieved_unsteady;
        report.unsteady_seconds = seconds_since(unsteady_start);
    }
    // Rank 0 writes; every rank learns whether it could.
    std::string failure;
    if (workers.writes_files()) {
        try {
            write_cross_flow_table(output, grid, provenance, t);
        } catch (const InputError& e) {
            failure = e.what();
        }
    }
    if (!workers.all(failure.empty()))
        throw InputError(failure.empty() ? output + ": rank 0 could not write the table" : failure);
}

} // namespace

GenerateReport generate_cross_flow_table(const Propeller& propeller, const GridSpec& grid,
                                         const std::string& output,
                                         const TableProvenance& provenance,
                                         const GenerateSettings& settings,
                                         const TableWriter::Parallel* parallel) {
    const auto start = Clock::now();
    const int threads = settings.threads > 0
                            ? settings.threads
                            : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    SteadyOptions options;
    options.integration.tolerance = grid.tolerance;
    options.phase_lag = grid.phase_lag;
    GenerateReport report;
    // Every model evaluation goes to OUT.progress as it is made: --resume takes them back.
    const std::string identity =
        rt::sha256_hex(provenance.case_xml + '\n' + provenance.grid_xml + '\n' +
                       provenance.options_json + '\n' + std::to_string(grid.max_points));
    const Workers workers(threads, parallel);
    ProgressLog store(output + ".progress", identity, settings.resume, workers.writes_files());
    report.resumed_evaluations = static_cast<long>(store.records_read());
    try {
        generate_into(propeller, grid, output, provenance, settings, workers, options, store,
                      report);
    } catch (const InputError& e) {
        throw InputError(std::string(e.what()) +
                         "; the model evaluations made so far are kept in " + output +
                         ".progress: rerun with --resume");
    }
    store.remove();
    report.seconds = seconds_since(start);
    return report;
}

} // namespace propload

#include "cross_flow_generator.hpp"

#include "../io/input_error.hpp"
#include "../model/unsteady.hpp"
#include "breakpoint_placement.hpp"
#include "cross_flow_writer.hpp"
#include "lookup_table.hpp"
#include "progress_log.hpp"
#include "sha256.hpp"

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

void require_finite(bool finite, double j_axial, double pitch_rad, double j_cross) {
    if (finite) return;
    char point[160];
    std::snprintf(point, sizeof point, "J_axial %g, pitch %g deg, J_cross %g", j_axial,
                  pitch_rad * 180.0 / 3.14159265358979323846, j_cross);
    throw InputError(std::string("the model gives a value that is not finite at ") + point +
                     ": the grid reaches beyond the range of the model");
}

void fill_steady(const Propeller& propeller, const SteadyOptions& options, CrossFlowTables& t,
                 ProgressLog& store, const Workers& workers) {
    std::vector<NodeKey> nodes;
    for (const double a : t.j_axial)
        for (const double p : t.pitch_rad)
            for (const double c : t.j_cross)
                nodes.push_back({a, p, c});
    evaluate_nodes(propeller, options, nodes, store, workers);
    for (const auto& n : nodes) {
        const auto& s = store.steady().at(n);
        require_finite(std::all_of(s.coefficients.begin(), s.coefficients.end(),
                                   [](double v) { return std::isfinite(v); }),
                       n[0], n[1], n[2]);
        t.steady.insert(t.steady.end(), s.coefficients.begin(), s.coefficients.end());
        t.steady_status.push_back(s.converged ? rt::converged : rt::flagged);
    }
    t.component_range = component_ranges(t.steady);
}

void fill_unsteady(const Propeller& propeller, const SteadyOptions& options, CrossFlowTables& t,
                   ProgressLog& store, const Workers& workers) {
    const std::size_t np = t.unsteady_pitch_rad.size(), nc = t.unsteady_j_cross.size(),
                      nf = t.freq.size();
    const std::size_t nodes = t.unsteady_j_axial.size() * np * nc;
    const auto key_of = [&](std::size_t k) {
        return NodeKey{t.unsteady_j_axial[k / (np * nc)], t.unsteady_pitch_rad[(k / nc) % np],
                       t.unsteady_j_cross[k % nc]};
    };
    std::vector<NodeKey> missing; // not in the progress log of an interrupted run
    for (std::size_t k = 0; k < nodes; ++k) {
        const auto kept = store.unsteady().find(key_of(k));
        if (kept == store.unsteady().end() || kept->second.status.size() != nf)
            missing.push_back(key_of(k));
    }
    // A node travels as 25 nf doubles: d_alpha and d_beta (re, im of 6 per frequency), status.
    workers.run(
        missing.size(), 25 * nf,
        [&](std::size_t k, double* out) {
            const auto [ja, p, jc] = missing[k];
            const OperatingPoint op = reference_operating_point(ja, p, jc);
            constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
            const auto derivatives = unsteady_derivatives(propeller, op, both, t.freq, options);
            const auto &a = derivatives[0], &b = derivatives[1];
            for (std::size_t f = 0; f < nf; ++f) {
                require_finite(all_finite(a.derivatives[f]) && all_finite(b.derivatives[f]), ja, p,
                               jc);
                for (std::size_t c = 0; c < 6; ++c) {
                    const std::size_t at = 2 * (6 * f + c);
                    out[at] = a.derivatives[f][c].real();
                    out[at + 1] = a.derivatives[f][c].imag();
                    out[12 * nf + at] = b.derivatives[f][c].real();
                    out[12 * nf + at + 1] = b.derivatives[f][c].imag();
                }
                out[24 * nf + f] = a.converged() && b.converged() ? rt::converged : rt::flagged;
            }
        },
        [&](std::size_t k, const double* in) {
            UnsteadyNode node;
            for (std::size_t i = 0; i < 6 * nf; ++i) {
                node.d_alpha.emplace_back(in[2 * i], in[2 * i + 1]);
                node.d_beta.emplace_back(in[12 * nf + 2 * i], in[12 * nf + 2 * i + 1]);
            }
            for (std::size_t f = 0; f < nf; ++f)
                node.status.push_back(static_cast<std::uint8_t>(in[24 * nf + f]));
            store.append(missing[k], node);
        });
    t.d_alpha.assign(nodes * nf * 6, {});
    t.d_beta.assign(nodes * nf * 6, {});
    t.unsteady_status.assign(nodes * nf, rt::not_computed);
    for (std::size_t k = 0; k < nodes; ++k) {
        const UnsteadyNode& node = store.unsteady().at(key_of(k));
        std::copy(node.d_alpha.begin(), node.d_alpha.end(),
                  t.d_alpha.begin() + static_cast<long>(k * nf * 6));
        std::copy(node.d_beta.begin(), node.d_beta.end(),
                  t.d_beta.begin() + static_cast<long>(k * nf * 6));
        std::copy(node.status.begin(), node.status.end(),
                  t.unsteady_status.begin() + static_cast<long>(k * nf));
    }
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
    evaluate_nodes(propeller, options, where, store, workers);
    AchievedError e;
    for (std::size_t k = 0; k < where.size(); ++k) {
        const ReferenceSample& direct = store.steady().at(where[k]);
        double interpolated[6];
        table.evaluate(where[k].data(), interpolated, false, nullptr);
        const int regime = direct.stalled ? 1 : 0;
        ++e.samples[regime];
        for (std::size_t c = 0; c < 6; ++c) {
            const double d =
                std::abs(interpolated[c] - direct.coefficients[c]) / t.component_range[c];
            e.max[regime][c] = std::max(e.max[regime][c], d);
            e.rms[regime][c] += d * d;
        }
    }
    for (int regime = 0; regime < 2; ++regime) {
        for (auto& r : e.rms[regime])
            r = e.samples[regime] ? std::sqrt(r / e.samples[regime]) : 0.0;
    }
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
            placement = place_breakpoints(propeller, options, placement.axes, grid.target_error,
                                          grid.max_points, store, workers);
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
        say("filling the unsteady tables");
        t.unsteady_j_axial = grid.j_axial;
        t.unsteady_pitch_rad = grid.pitch_rad;
        t.unsteady_j_cross = grid.j_cross;
        t.freq = grid.freq;
        SteadyOptions unsteady_options = options;
        unsteady_options.integration.tolerance = grid.unsteady_tolerance;
        fill_unsteady(propeller, unsteady_options, t, store, workers);
        report.unsteady_points = static_cast<long>(t.unsteady_status.size());
        report.flagged_points += std::count(t.unsteady_status.begin(), t.unsteady_status.end(),
                                            static_cast<std::uint8_t>(rt::flagged));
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

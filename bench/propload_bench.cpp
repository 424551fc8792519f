// propload_bench: table lookup against direct model evaluation, speed and error side by side.
// A small harness: each measurement is repeated (after a warm-up) and the median is reported.
//
// usage: propload_bench --case CASE.xml --table TABLE.h5 [--grid GRID.xml] [--json] [--points N]
//        [--sample-table OTHER.h5]   (draw the random points of the error from OTHER's domain, so
//                                     that two tables are compared at the same points)
#include "cross_flow_direction.hpp"
#include "io/case_file.hpp"
#include "model/stall.hpp"
#include "model/unsteady.hpp"
#include "propload/runtime.h"
#include "table/cross_flow_generator.hpp"
#include "table/cross_flow_tables.hpp"
#include "table/grid_spec.hpp"
#include "table/parallel_for.hpp"
#include "table/table_generator.hpp"
#include "thread_cpu_time.hpp"
#include "unsteady_table_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <thread>
#include <vector>

using namespace propload;
using propload::bench::thread_cpu_seconds;

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// Median over repetitions of (thread CPU time of one call of f) / per, in seconds, after one
// warm-up call.
double time_median(int repetitions, double per, const std::function<void()>& f) {
    f();
    std::vector<double> t;
    for (int r = 0; r < repetitions; ++r) {
        const double start = thread_cpu_seconds();
        f();
        t.push_back((thread_cpu_seconds() - start) / per);
    }
    return median(t);
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
    }
    return "unknown";
}

struct Axes {
    std::vector<double> a[4];
};

Axes steady_axes(const propload_rt_table* t) {
    Axes axes;
    for (int k = 0; k < 4; ++k) {
        axes.a[k].resize(propload_rt_axis(t, 0, k, nullptr, 0));
        propload_rt_axis(t, 0, k, axes.a[k].data(), axes.a[k].size());
    }
    return axes;
}

// Random operating points (J, pitch, alpha, beta) of a table's domain: the box of its axes for
// version 1; for version 2 the box of (J_axial, pitch, J_cross) with the cross-flow in a random
// direction of the disk plane, i.e. every inflow direction up to the largest incidence.
std::vector<OperatingPoint> random_points(const propload_rt_table* t, int count,
                                          std::uint64_t seed) {
    const Axes axes = steady_axes(t);
    std::mt19937_64 rng(seed);
    const auto uniform_in = [&](const std::vector<double>& b) {
        return b.size() == 1 ? b[0]
                             : std::uniform_real_distribution<double>(b.front(), b.back())(rng);
    };
    std::vector<OperatingPoint> points;
    for (int k = 0; k < count; ++k) {
        if (propload_rt_format_version(t) == 1) {
            points.push_back({uniform_in(axes.a[0]), uniform_in(axes.a[1]), uniform_in(axes.a[2]),
                              uniform_in(axes.a[3])});
            continue;
        }
        const double ja = uniform_in(axes.a[0]), pitch = uniform_in(axes.a[1]),
                     jc = uniform_in(axes.a[2]);
        const double psi = std::uniform_real_distribution<double>(0.0, 2.0 * M_PI)(rng);
        points.push_back(bench::in_cross_flow_direction(ja, pitch, jc, psi));
    }
    return points;
}

// The values at the table's nodes, 6 per node (format 2: in the reference frame).
std::vector<double> node_values(const propload_rt_table* t) {
    const Axes axes = steady_axes(t);
    const bool v2 = propload_rt_format_version(t) == 2;
    const std::vector<double> single{0.0};
    std::vector<double> values;
    for (const double j : axes.a[0])
        for (const double p : axes.a[1])
            for (const double a : axes.a[2])
                for (const double b : v2 ? single : axes.a[3]) {
                    double c[6];
                    if (v2)
                        propload_rt_steady_velocity(t, p, j, 0.0, a, 1.0, 1.0, c);
                    else
                        propload_rt_steady(t, j, p, a, b, c);
                    values.insert(values.end(), c, c + 6);
                }
    return values;
}

// The direct model's times, in seconds: steady axial and at alpha 10 deg at tolerance 1e-5 (the
// default), the unsteady derivatives at alpha 10 deg, and the section solves of each.
struct DirectTimings {
    double axial, inclined, unsteady, unsteady_both, per_added_frequency;
    double unsteady_both_1e4, per_added_frequency_1e4; // both derivatives at tolerance 1e-4
    long sections_inclined, sections_unsteady_1e4;
};

DirectTimings time_direct(const Propeller& prop, double advance_ratio, double pitch_rad) {
    DirectTimings t{};
    volatile double sink = 0.0;
    const SteadyOptions defaults;
    const OperatingPoint axial{advance_ratio, pitch_rad, 0.0, 0.0};
    const OperatingPoint inclined{advance_ratio, pitch_rad, 10.0 * M_PI / 180.0, 0.0};
    t.axial =
        time_median(21, 1, [&] { sink = sink + prop.steady(axial, defaults).coefficients[0]; });
    t.inclined =
        time_median(7, 1, [&] { sink = sink + prop.steady(inclined, defaults).coefficients[0]; });
    const double one_freq[1] = {1.0};
    t.unsteady = time_median(7, 1, [&] {
        sink = sink + unsteady_derivatives(prop, inclined, InflowAngle::alpha, one_freq, defaults)
                          .derivatives[0][2]
                          .real();
    });
    // Both derivatives in one integration (#12's measure), and what each added frequency costs.
    constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
    const double seven_freq[7] = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5, 3.0};
    const auto both_at = [&](std::span<const double> frequencies, const SteadyOptions& options,
                             int repetitions) {
        return time_median(repetitions, 1, [&] {
            sink = sink + unsteady_derivatives(prop, inclined, both, frequencies, options)[0]
                              .derivatives[0][2]
                              .real();
        });
    };
    t.unsteady_both = both_at(one_freq, defaults, 7);
    t.per_added_frequency = (both_at(seven_freq, defaults, 5) - t.unsteady_both) / 6.0;
    // The same at tolerance 1e-4, the accuracy the faster-direct-evaluation issue asks of the
    // unsteady derivatives (and the default grid's unsteadyTolerance is looser still).
    SteadyOptions unsteady_accuracy;
    unsteady_accuracy.integration.tolerance = 1e-4;
    t.unsteady_both_1e4 = both_at(one_freq, unsteady_accuracy, 5);
    t.per_added_frequency_1e4 =
        (both_at(seven_freq, unsteady_accuracy, 5) - t.unsteady_both_1e4) / 6.0;
    t.sections_inclined = prop.steady(inclined, defaults).counts.sections;
    t.sections_unsteady_1e4 =
        unsteady_derivatives(prop, inclined, both, one_freq, unsteady_accuracy)[0].counts.sections;
    return t;
}

// The direct model's figures on the smooth-polar case, as JSON keys (after the others) or text.
void print_smooth_polar(const DirectTimings& t, const std::string& path, bool json) {
    const char* format =
        json ? ", \"smooth_polar_case\": \"%s\", \"smooth_polar_direct_steady_axial_us\": %.1f, "
               "\"smooth_polar_direct_steady_inclined_us\": %.1f, "
               "\"smooth_polar_sections_per_inclined_evaluation\": %ld, "
               "\"smooth_polar_direct_unsteady_both_tol_1e4_us\": %.1f, "
               "\"smooth_polar_direct_unsteady_per_added_frequency_tol_1e4_us\": %.1f, "
               "\"smooth_polar_sections_per_unsteady_evaluation_tol_1e4\": %ld"
             : "the same propeller with a smooth polar (%s):\n"
               "  direct steady, axial %.1f us; alpha 10 deg %.1f us (%ld section solves)\n"
               "  both unsteady derivatives, tolerance 1e-4: %.1f us; each added frequency "
               "%.1f us (%ld section solves)\n";
    std::printf(format, path.c_str(), t.axial * 1e6, t.inclined * 1e6, t.sections_inclined,
                t.unsteady_both_1e4 * 1e6, t.per_added_frequency_1e4 * 1e6,
                t.sections_unsteady_1e4);
}

} // namespace

int main(int argc, char** argv) {
    std::string case_path, table_path, grid_path, sample_path, smooth_path;
    bool json = false;
    int points = 2000;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto next = [&] { return i + 1 < argc ? std::string(argv[++i]) : std::string(); };
        if (a == "--case")
            case_path = next();
        else if (a == "--table")
            table_path = next();
        else if (a == "--grid")
            grid_path = next();
        else if (a == "--json")
            json = true;
        else if (a == "--sample-table")
            sample_path = next();
        else if (a == "--points")
            points = std::stoi(next());
        else if (a == "--smooth-case")
            smooth_path = next();
        else {
            std::fprintf(stderr, "usage: propload_bench --case CASE.xml --table TABLE.h5 [--grid "
                                 "GRID.xml] [--json] [--points N] [--sample-table OTHER.h5] "
                                 "[--smooth-case CASE.xml]\n");
            return 2;
        }
    }
    if (case_path.empty() || table_path.empty()) {
        std::fprintf(stderr, "propload_bench: --case and --table are required\n");
        return 2;
    }
    const auto case_file = read_case_file(case_path);
    const Propeller& prop = case_file.propeller;
    propload_rt_table* table = nullptr;
    char err[512];
    if (propload_rt_open(table_path.c_str(), &table, err, sizeof err) != 0) {
        std::fprintf(stderr, "propload_bench: %s\n", err);
        return 2;
    }
    const Axes axes = steady_axes(table);
    const bool v2 = propload_rt_format_version(table) == 2;
    propload_rt_table* sample_table = table;
    if (!sample_path.empty() &&
        propload_rt_open(sample_path.c_str(), &sample_table, err, sizeof err) != 0) {
        std::fprintf(stderr, "propload_bench: %s\n", err);
        return 2;
    }

    // 1. Steady lookup at random points: the velocity-vector entry (n D = 50: n 25 rev/s, D 2 m)
    // and the angles entry.
    constexpr int lookups = 200000;
    constexpr double n_rev = 25.0, diameter = 2.0, nd = n_rev * diameter;
    const auto where = random_points(table, lookups, 2026);
    std::vector<double> J(lookups), P(lookups), A(lookups), B(lookups), U(lookups), V(lookups),
        W(lookups), N(lookups, n_rev), out(6 * lookups);
    for (int k = 0; k < lookups; ++k) {
        J[k] = where[k].advance_ratio;
        P[k] = where[k].pitch_rad;
        A[k] = where[k].alpha_rad;
        B[k] = where[k].beta_rad;
        const double cb = std::cos(B[k]);
        U[k] = nd * J[k] * cb * std::cos(A[k]);
        V[k] = nd * J[k] * std::sin(B[k]);
        W[k] = nd * J[k] * cb * std::sin(A[k]);
    }
    volatile double sink = 0.0;
    const double steady_lookup = time_median(9, lookups, [&] {
        double c[6];
        for (int k = 0; k < lookups; ++k) {
            propload_rt_steady_velocity(table, P[k], U[k], V[k], W[k], n_rev, diameter, c);
            sink = sink + c[0];
        }
    });
    const double steady_lookup_angles = time_median(9, lookups, [&] {
        double c[6];
        for (int k = 0; k < lookups; ++k) {
            propload_rt_steady(table, J[k], P[k], A[k], B[k], c);
            sink = sink + c[0];
        }
    });
    // 2. With the hint, along a smooth trajectory (1 kHz samples of a slow manoeuvre).
    std::vector<double> tp(lookups), tu(lookups), tv(lookups), tw(lookups);
    const auto mid_of = [&](int axis) {
        return 0.5 * (axes.a[axis].front() + axes.a[axis].back());
    };
    const auto half_of = [&](int axis) {
        return 0.5 * (axes.a[axis].back() - axes.a[axis].front());
    };
    for (int k = 0; k < lookups; ++k) {
        const double s = k * 1e-3;
        const double j = mid_of(0) + 0.8 * half_of(0) * std::sin(0.05 * s);
        const double a =
            v2 ? 0.5 * std::sin(0.7 * s) : mid_of(2) + 0.9 * half_of(2) * std::sin(0.7 * s);
        const double b =
            v2 ? 0.3 * std::sin(0.3 * s) : mid_of(3) + 0.9 * half_of(3) * std::sin(0.3 * s);
        tp[k] = mid_of(1) + 0.5 * half_of(1) * std::sin(0.02 * s);
        tu[k] = nd * j * std::cos(b) * std::cos(a);
        tv[k] = nd * j * std::sin(b);
        tw[k] = nd * j * std::cos(b) * std::sin(a);
    }
    const double hinted = time_median(9, lookups, [&] {
        propload_rt_hint hint{};
        double c[6];
        for (int k = 0; k < lookups; ++k) {
            propload_rt_steady_velocity_hinted(table, &hint, tp[k], tu[k], tv[k], tw[k], n_rev,
                                               diameter, c);
            sink = sink + c[0];
        }
    });
    // 3. Batch throughput (velocity entry).
    const double batch = time_median(9, lookups, [&] {
        propload_rt_steady_velocity_batch(table, lookups, P.data(), U.data(), V.data(), W.data(),
                                          N.data(), diameter, out.data(), nullptr);
    });
    // 4. Unsteady lookup: one derivative (one table) at beta = 0, and both at any (alpha, beta).
    double unsteady_lookup = 0.0, unsteady_both = 0.0;
    const std::size_t nfreq = propload_rt_axis(table, 1, 3, nullptr, 0);
    if (nfreq > 0) {
        std::vector<double> f(nfreq);
        propload_rt_axis(table, 1, 3, f.data(), nfreq);
        std::mt19937_64 rng(7);
        std::vector<double> F(lookups);
        for (auto& v : F)
            v = std::uniform_real_distribution<double>(f.front(), f.back())(rng);
        unsteady_lookup = time_median(9, lookups, [&] {
            double re[6], im[6];
            for (int k = 0; k < lookups; ++k) {
                propload_rt_unsteady(table, PROPLOAD_RT_WRT_ALPHA, J[k], P[k], A[k], F[k], re, im);
                sink = sink + re[0];
            }
        });
        if (v2)
            unsteady_both = time_median(9, lookups, [&] {
                double ar[6], ai[6], br[6], bi[6];
                for (int k = 0; k < lookups; ++k) {
                    propload_rt_unsteady_derivatives(table, J[k], P[k], A[k], B[k], F[k], ar, ai,
                                                     br, bi);
                    sink = sink + ar[0] + br[0];
                }
            });
    }
    // 5. Direct evaluation at the middle of the table's axes; and on the same propeller with a
    // smooth polar (--smooth-case), which shows what the integrands' smoothness costs.
    const DirectTimings timed = time_direct(prop, mid_of(0), mid_of(1));
    std::optional<DirectTimings> smooth;
    if (!smooth_path.empty())
        smooth = time_direct(read_case_file(smooth_path).propeller, mid_of(0), mid_of(1));

    // 6. Table error against direct evaluation at random points of the domain (of the table, or
    // of --sample-table), with the table's own tolerance, relative to each component's range.
    // The generator's convention (the in-plane pairs of format 2 turn through every direction).
    const auto range = component_ranges(node_values(table), v2);
    SteadyOptions table_options;
    if (!grid_path.empty())
        table_options.integration.tolerance = read_grid_spec(grid_path).tolerance;
    struct Errors {
        double max[6] = {}, sq[6] = {};
        int n = 0;
    } attached_errors, stalled_errors;
    const std::vector<OperatingPoint> samples = random_points(sample_table, points, 4242);
    std::vector<std::array<double, 6>> direct(samples.size());
    std::vector<char> is_attached(samples.size());
    parallel_for(samples.size(), static_cast<int>(std::thread::hardware_concurrency()),
                 [&](std::size_t s) {
                     const auto c = prop.steady(samples[s], table_options).coefficients;
                     std::copy(c.begin(), c.end(), direct[s].begin());
                     is_attached[s] = !ring_stalled_at_075R(prop, samples[s]);
                 });
    for (std::size_t s = 0; s < samples.size(); ++s) {
        double c[6];
        propload_rt_steady(table, samples[s].advance_ratio, samples[s].pitch_rad,
                           samples[s].alpha_rad, samples[s].beta_rad, c);
        auto& e = is_attached[s] ? attached_errors : stalled_errors;
        ++e.n;
        for (int k = 0; k < 6; ++k) {
            const double d = std::abs(c[k] - direct[s][k]) / range[k];
            e.max[k] = std::max(e.max[k], d);
            e.sq[k] += d * d;
        }
    }
    const auto rms = [](const Errors& e, int k) { return e.n ? std::sqrt(e.sq[k] / e.n) : 0.0; };
    double attached_rms_worst = 0.0, attached_max_worst = 0.0, stalled_rms_worst = 0.0;
    for (int k = 0; k < 6; ++k) {
        attached_rms_worst = std::max(attached_rms_worst, rms(attached_errors, k));
        attached_max_worst = std::max(attached_max_worst, attached_errors.max[k]);
        stalled_rms_worst = std::max(stalled_rms_worst, rms(stalled_errors, k));
    }
    std::size_t table_points = 1;
    for (int k = 0; k < (v2 ? 3 : 4); ++k)
        table_points *= axes.a[k].size();
    const auto table_bytes = static_cast<long long>(std::filesystem::file_size(table_path));

    // 7. The derivative tables' error against direct evaluation (format 2), at the grid's
    // unsteady tolerance, at a tenth as many points (each direct point costs 5-50 ms).
    const double unsteady_tolerance =
        grid_path.empty() ? 1e-4 : read_grid_spec(grid_path).unsteady_tolerance;
    const auto unsteady_error =
        bench::unsteady_table_error(prop, table, std::max(1, points / 10), unsteady_tolerance);

    // 8. Generator scaling: points per second with 1 and 2 threads on a small grid.
    double generate_1 = 0.0, generate_2 = 0.0;
    if (!grid_path.empty()) {
        GridSpec small = read_grid_spec(grid_path);
        auto& first = small.format_version == 2 ? small.j_axial : small.advance_ratio;
        first.resize(std::min<std::size_t>(first.size(), 4));
        small.unsteady = false;
        small.target_error = 0.0;
        const double npoints = static_cast<double>(
            small.format_version == 2
                ? small.j_axial.size() * small.pitch_rad.size() * small.j_cross.size()
                : row_count(small) * small.beta_rad.size());
        for (const int threads : {1, 2}) {
            GenerateSettings s;
            s.threads = threads;
            s.progress = false;
            s.error_samples = 0;
            s.achieved_error_points = 0;
            TableProvenance p;
            const auto r =
                small.format_version == 2
                    ? generate_cross_flow_table(prop, small, "/tmp/propload_bench_scaling.h5", p, s)
                    : generate_table(prop, small, "/tmp/propload_bench_scaling.h5", p, s);
            (threads == 1 ? generate_1 : generate_2) = npoints / r.seconds;
        }
    }
    if (sample_table != table) propload_rt_close(sample_table);
    propload_rt_close(table);

    const double speedup = timed.inclined / steady_lookup;
    if (json) {
        std::printf(
            "{\"steady_lookup_ns\": %.2f, \"steady_lookup_angles_ns\": %.2f, "
            "\"steady_lookup_hint_ns\": %.2f, \"unsteady_lookup_ns\": %.2f, "
            "\"unsteady_lookup_both_ns\": %.2f, \"table_format_version\": %d, "
            "\"table_rel_rms_error_random\": %.4g, \"table_rel_max_error_random\": %.4g, "
            "\"table_points\": %zu, \"table_bytes\": %lld, "
            "\"batch_lookups_per_s\": %.4g, \"direct_steady_axial_us\": %.1f, "
            "\"direct_steady_inclined_us\": %.1f, "
            "\"direct_unsteady_us\": %.1f, \"direct_unsteady_both_us\": %.1f, "
            "\"direct_unsteady_per_added_frequency_us\": %.1f, "
            "\"direct_unsteady_both_tol_1e4_us\": %.1f, "
            "\"direct_unsteady_per_added_frequency_tol_1e4_us\": %.1f, \"speedup_steady\": %.4g, "
            "\"table_rel_rms_error\": "
            "%.4g, "
            "\"table_rel_max_error\": %.4g, \"table_rel_rms_error_stalled\": %.4g, "
            "\"attached_points\": %d, "
            "\"stalled_points\": %d, \"sections_per_inclined_evaluation\": %ld, "
            "\"generate_points_per_s_1_thread\": %.2f, "
            "\"generate_points_per_s_2_threads\": %.2f, "
            "\"unsteady_table_rel_rms_error_random\": %.4g, "
            "\"unsteady_table_rel_max_error_random\": %.4g, \"unsteady_table_error_points\": %d, "
            "\"machine\": \"%s, %u cores\", \"runtime_instruction_set\": \"%s\", \"table\": "
            "\"%s\", \"case\": \"%s\", \"sections_per_unsteady_evaluation_tol_1e4\": %ld",
            steady_lookup * 1e9, steady_lookup_angles * 1e9, hinted * 1e9, unsteady_lookup * 1e9,
            unsteady_both * 1e9, v2 ? 2 : 1, attached_rms_worst, attached_max_worst, table_points,
            table_bytes, 1.0 / batch, timed.axial * 1e6, timed.inclined * 1e6, timed.unsteady * 1e6,
            timed.unsteady_both * 1e6, timed.per_added_frequency * 1e6,
            timed.unsteady_both_1e4 * 1e6, timed.per_added_frequency_1e4 * 1e6, speedup,
            attached_rms_worst, attached_max_worst, stalled_rms_worst, attached_errors.n,
            stalled_errors.n, timed.sections_inclined, generate_1, generate_2,
            unsteady_error.worst_rms, unsteady_error.worst_max, unsteady_error.points,
            cpu_model().c_str(), std::thread::hardware_concurrency(), propload_rt_instruction_set(),
            table_path.c_str(), case_path.c_str(), timed.sections_unsteady_1e4);
        if (smooth) print_smooth_polar(*smooth, smooth_path, true);
        std::printf("}\n");
    } else {
        std::printf("machine: %s, %u cores; lookups run with %s\ntable: %s\n", cpu_model().c_str(),
                    std::thread::hardware_concurrency(), propload_rt_instruction_set(),
                    table_path.c_str());
        std::printf("table: format version %d, %zu steady points, %lld bytes\n", v2 ? 2 : 1,
                    table_points, table_bytes);
        std::printf("steady lookup, velocity, random   %10.1f ns (median)\n", steady_lookup * 1e9);
        std::printf("steady lookup, angles, random     %10.1f ns\n", steady_lookup_angles * 1e9);
        std::printf("steady lookup, hint, trajectory   %10.1f ns\n", hinted * 1e9);
        std::printf("batch throughput                  %10.3g lookups/s\n", 1.0 / batch);
        std::printf("unsteady lookup, one derivative   %10.1f ns\n", unsteady_lookup * 1e9);
        std::printf("unsteady lookup, both, any a, b   %10.1f ns\n", unsteady_both * 1e9);
        std::printf("direct steady, axial              %10.1f us\n", timed.axial * 1e6);
        std::printf("direct steady, alpha 10 deg       %10.1f us (%ld section solves)\n",
                    timed.inclined * 1e6, timed.sections_inclined);
        std::printf("direct unsteady, alpha 10 deg     %10.1f us\n", timed.unsteady * 1e6);
        std::printf("  both derivatives, one frequency %10.1f us; each added frequency %.1f us\n",
                    timed.unsteady_both * 1e6, timed.per_added_frequency * 1e6);
        std::printf(
            "  the same at tolerance 1e-4      %10.1f us; each added frequency %.1f us (%ld "
            "section solves)\n",
            timed.unsteady_both_1e4 * 1e6, timed.per_added_frequency_1e4 * 1e6,
            timed.sections_unsteady_1e4);
        if (smooth) print_smooth_polar(*smooth, smooth_path, false);
        std::printf("speed-up (direct inclined/lookup) %10.3g\n", speedup);
        std::printf("table error vs direct, relative to each component's range (CFx CFy CFz CMx "
                    "CMy CMz):\n");
        for (const auto* e : {&attached_errors, &stalled_errors}) {
            std::printf("  %-8s %3d points  rms", e == &attached_errors ? "attached" : "stalled",
                        e->n);
            for (int k = 0; k < 6; ++k)
                std::printf(" %8.2e", rms(*e, k));
            std::printf("\n                      max");
            for (int k = 0; k < 6; ++k)
                std::printf(" %8.2e", e->max[k]);
            std::printf("\n");
        }
        if (unsteady_error.points > 0)
            std::printf("unsteady tables vs direct (d/dalpha, d/dbeta at any direction), relative "
                        "to each component's largest: %d points, worst rms %.2e, max %.2e\n",
                        unsteady_error.points, unsteady_error.worst_rms, unsteady_error.worst_max);
        std::printf("generator: %.1f points/s with 1 thread, %.1f with 2\n", generate_1,
                    generate_2);
    }
    return sink == 12345.678 ? 1 : 0;
}

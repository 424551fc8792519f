// propload_bench: table lookup against direct model evaluation, speed and error side by side.
// A small harness: each measurement is repeated (after a warm-up) and the median is reported.
//
// usage: propload_bench --case CASE.xml --table TABLE.h5 [--grid GRID.xml] [--json] [--points N]
#include "io/case_file.hpp"
#include "model/stall.hpp"
#include "model/unsteady.hpp"
#include "propload/runtime.h"
#include "table/grid_spec.hpp"
#include "table/table_generator.hpp"
#include "thread_cpu_time.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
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

} // namespace

int main(int argc, char** argv) {
    std::string case_path, table_path, grid_path;
    bool json = false;
    int points = 200;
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
        else if (a == "--points")
            points = std::stoi(next());
        else {
            std::fprintf(stderr, "usage: propload_bench --case CASE.xml --table TABLE.h5 [--grid "
                                 "GRID.xml] [--json] [--points N]\n");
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
    std::mt19937_64 rng(2026);
    const auto uniform_in = [&](const std::vector<double>& b) {
        return b.size() == 1 ? b[0]
                             : std::uniform_real_distribution<double>(b.front(), b.back())(rng);
    };

    // 1. Steady lookup at random points.
    constexpr int lookups = 200000;
    std::vector<double> J(lookups), P(lookups), A(lookups), B(lookups), out(6 * lookups);
    for (int k = 0; k < lookups; ++k) {
        J[k] = uniform_in(axes.a[0]);
        P[k] = uniform_in(axes.a[1]);
        A[k] = uniform_in(axes.a[2]);
        B[k] = uniform_in(axes.a[3]);
    }
    volatile double sink = 0.0;
    const double steady_lookup = time_median(9, lookups, [&] {
        double c[6];
        for (int k = 0; k < lookups; ++k) {
            propload_rt_steady(table, J[k], P[k], A[k], B[k], c);
            sink = sink + c[0];
        }
    });
    // 2. With the hint, along a smooth trajectory (1 kHz samples of a slow manoeuvre).
    std::vector<double> tj(lookups), tp(lookups), ta(lookups), tb(lookups);
    for (int k = 0; k < lookups; ++k) {
        const double s = k * 1e-3;
        const auto mid = [&](int axis, double amplitude, double w) {
            const auto& b = axes.a[axis];
            return 0.5 * (b.front() + b.back()) +
                   amplitude * 0.5 * (b.back() - b.front()) * std::sin(w * s);
        };
        tj[k] = mid(0, 0.8, 0.05);
        tp[k] = mid(1, 0.5, 0.02);
        ta[k] = mid(2, 0.9, 0.7);
        tb[k] = mid(3, 0.9, 0.3);
    }
    const double hinted = time_median(9, lookups, [&] {
        propload_rt_hint hint{};
        double c[6];
        for (int k = 0; k < lookups; ++k) {
            propload_rt_steady_hinted(table, &hint, tj[k], tp[k], ta[k], tb[k], c);
            sink = sink + c[0];
        }
    });
    // 3. Batch throughput.
    const double batch = time_median(9, lookups, [&] {
        propload_rt_steady_batch(table, lookups, J.data(), P.data(), A.data(), B.data(), out.data(),
                                 nullptr);
    });
    // 4. Unsteady lookup.
    double unsteady_lookup = 0.0;
    const std::size_t nfreq = propload_rt_axis(table, 1, 3, nullptr, 0);
    if (nfreq > 0) {
        std::vector<double> f(nfreq);
        propload_rt_axis(table, 1, 3, f.data(), nfreq);
        std::vector<double> F(lookups);
        for (auto& v : F)
            v = uniform_in(f);
        unsteady_lookup = time_median(9, lookups, [&] {
            double re[6], im[6];
            for (int k = 0; k < lookups; ++k) {
                propload_rt_unsteady(table, PROPLOAD_RT_WRT_ALPHA, J[k], P[k], A[k], F[k], re, im);
                sink = sink + re[0];
            }
        });
    }
    // 5. Direct evaluation at the default tolerance (1e-5), axial and inclined; unsteady.
    const SteadyOptions defaults;
    const auto mid = [&](int axis) { return 0.5 * (axes.a[axis].front() + axes.a[axis].back()); };
    const OperatingPoint axial{mid(0), mid(1), 0.0, 0.0};
    const OperatingPoint inclined{mid(0), mid(1), 10.0 * M_PI / 180.0, 0.0};
    const double direct_axial =
        time_median(21, 1, [&] { sink = sink + prop.steady(axial, defaults).coefficients[0]; });
    const double direct_inclined =
        time_median(7, 1, [&] { sink = sink + prop.steady(inclined, defaults).coefficients[0]; });
    const double one_freq[1] = {1.0};
    const double direct_unsteady = time_median(7, 1, [&] {
        sink = sink + unsteady_derivatives(prop, inclined, InflowAngle::alpha, one_freq, defaults)
                          .derivatives[0][2]
                          .real();
    });
    const long sections_inclined = prop.steady(inclined, defaults).counts.sections;

    // 6. Table error against direct evaluation at random points inside the domain, with the
    // table's own tolerance, relative to each component's range in the table.
    double low[6], high[6];
    std::fill(low, low + 6, 1e300);
    std::fill(high, high + 6, -1e300);
    for (const double j : axes.a[0])
        for (const double p : axes.a[1])
            for (const double a : axes.a[2])
                for (const double b : axes.a[3]) {
                    double c[6];
                    propload_rt_steady(table, j, p, a, b, c);
                    for (int k = 0; k < 6; ++k) {
                        low[k] = std::min(low[k], c[k]);
                        high[k] = std::max(high[k], c[k]);
                    }
                }
    SteadyOptions table_options;
    if (!grid_path.empty())
        table_options.integration.tolerance = read_grid_spec(grid_path).tolerance;
    struct Errors {
        double max[6] = {}, sq[6] = {};
        int n = 0;
    } attached_errors, stalled_errors;
    std::vector<OperatingPoint> samples;
    for (int k = 0; k < points; ++k)
        samples.push_back({uniform_in(axes.a[0]), uniform_in(axes.a[1]), uniform_in(axes.a[2]),
                           uniform_in(axes.a[3])});
    std::vector<std::array<double, 6>> direct(samples.size());
    std::vector<char> is_attached(samples.size());
    {
        std::atomic<std::size_t> next{0};
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t) {
            pool.emplace_back([&] {
                for (std::size_t s; (s = next++) < samples.size();) {
                    const auto c = prop.steady(samples[s], table_options).coefficients;
                    std::copy(c.begin(), c.end(), direct[s].begin());
                    is_attached[s] = !stalled_at_075R(prop, samples[s]);
                }
            });
        }
        for (auto& t : pool)
            t.join();
    }
    const double largest_range = [&] {
        double r = 0.0;
        for (int k = 0; k < 6; ++k)
            r = std::max(r, high[k] - low[k]);
        return r;
    }();
    for (std::size_t s = 0; s < samples.size(); ++s) {
        double c[6];
        propload_rt_steady(table, samples[s].advance_ratio, samples[s].pitch_rad,
                           samples[s].alpha_rad, samples[s].beta_rad, c);
        auto& e = is_attached[s] ? attached_errors : stalled_errors;
        ++e.n;
        for (int k = 0; k < 6; ++k) {
            const double range = std::max(high[k] - low[k], 1e-6 * largest_range);
            const double d = std::abs(c[k] - direct[s][k]) / range;
            e.max[k] = std::max(e.max[k], d);
            e.sq[k] += d * d;
        }
    }
    const auto rms = [](const Errors& e, int k) { return e.n ? std::sqrt(e.sq[k] / e.n) : 0.0; };
    double attached_rms_worst = 0.0, attached_max_worst = 0.0;
    for (int k = 0; k < 6; ++k) {
        attached_rms_worst = std::max(attached_rms_worst, rms(attached_errors, k));
        attached_max_worst = std::max(attached_max_worst, attached_errors.max[k]);
    }

    // 7. Generator scaling: points per second with 1 and 2 threads on a small grid.
    double generate_1 = 0.0, generate_2 = 0.0;
    if (!grid_path.empty()) {
        GridSpec small = read_grid_spec(grid_path);
        small.advance_ratio.resize(std::min<std::size_t>(small.advance_ratio.size(), 4));
        small.unsteady = false;
        const double npoints = static_cast<double>(row_count(small) * small.beta_rad.size());
        for (const int threads : {1, 2}) {
            GenerateSettings s;
            s.threads = threads;
            s.progress = false;
            s.error_samples = 0;
            TableProvenance p;
            const auto r = generate_table(prop, small, "/tmp/propload_bench_scaling.h5", p, s);
            (threads == 1 ? generate_1 : generate_2) = npoints / r.seconds;
        }
    }
    propload_rt_close(table);

    const double speedup = direct_inclined / steady_lookup;
    if (json) {
        std::printf(
            "{\"steady_lookup_ns\": %.2f, \"steady_lookup_hint_ns\": %.2f, \"unsteady_lookup_ns\": "
            "%.2f, "
            "\"batch_lookups_per_s\": %.4g, \"direct_steady_axial_us\": %.1f, "
            "\"direct_steady_inclined_us\": %.1f, "
            "\"direct_unsteady_us\": %.1f, \"speedup_steady\": %.4g, \"table_rel_rms_error\": "
            "%.4g, "
            "\"table_rel_max_error\": %.4g, \"table_rel_rms_error_stalled\": %.4g, "
            "\"attached_points\": %d, "
            "\"stalled_points\": %d, \"sections_per_inclined_evaluation\": %ld, "
            "\"generate_points_per_s_1_thread\": %.2f, "
            "\"generate_points_per_s_2_threads\": %.2f, \"machine\": \"%s, %u cores\", \"table\": "
            "\"%s\", \"case\": \"%s\"}\n",
            steady_lookup * 1e9, hinted * 1e9, unsteady_lookup * 1e9, 1.0 / batch,
            direct_axial * 1e6, direct_inclined * 1e6, direct_unsteady * 1e6, speedup,
            attached_rms_worst, attached_max_worst,
            [&] {
                double w = 0;
                for (int k = 0; k < 6; ++k)
                    w = std::max(w, rms(stalled_errors, k));
                return w;
            }(),
            attached_errors.n, stalled_errors.n, sections_inclined, generate_1, generate_2,
            cpu_model().c_str(), std::thread::hardware_concurrency(), table_path.c_str(),
            case_path.c_str());
    } else {
        std::printf("machine: %s, %u cores\ntable: %s\n", cpu_model().c_str(),
                    std::thread::hardware_concurrency(), table_path.c_str());
        std::printf("steady lookup, random points      %10.1f ns (median)\n", steady_lookup * 1e9);
        std::printf("steady lookup, hint, trajectory   %10.1f ns\n", hinted * 1e9);
        std::printf("batch throughput                  %10.3g lookups/s\n", 1.0 / batch);
        std::printf("unsteady lookup                   %10.1f ns\n", unsteady_lookup * 1e9);
        std::printf("direct steady, axial              %10.1f us\n", direct_axial * 1e6);
        std::printf("direct steady, alpha 10 deg       %10.1f us (%ld section solves)\n",
                    direct_inclined * 1e6, sections_inclined);
        std::printf("direct unsteady, alpha 10 deg     %10.1f us\n", direct_unsteady * 1e6);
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
        std::printf("generator: %.1f points/s with 1 thread, %.1f with 2\n", generate_1,
                    generate_2);
    }
    return sink == 12345.678 ? 1 : 0;
}

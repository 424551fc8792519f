// propload_model_accuracy: the direct model's accuracy and cost at random operating points of
// every bundled case, against the converged reference (the thesis's adaptive Simpson in r and
// gamma at tolerance 1e-9). Per case and tolerance: the worst error of any component relative to
// the largest component, the mean section solves and the mean CPU time per evaluation, for
// axial and inclined points (attached and stalled alike).
// usage: propload_model_accuracy SOURCE_DIR [--points N] [--case NAME] [--case-file CASE.xml]
//        [--resolve-root-pairs] [--json] [--verbose]
// --resolve-root-pairs solves every section, the reference's too, with RootSearch::resolve_pairs.
// --case-file measures that case alone (e.g. bench/smooth_polar/case.xml); --verbose lists the
// points where the error exceeds the tolerance.
#include "io/case_file.hpp"
#include "model/stall.hpp"
#include "model/unsteady.hpp"
#include "thread_cpu_time.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace propload;
using propload::bench::thread_cpu_seconds;

namespace {

constexpr double deg = 3.14159265358979323846 / 180.0;
const double tolerances[] = {1e-3, 1e-4, 1e-5};

struct PointResult {
    double error[3];
    double seconds[3];
    long solves[3];
    bool stalled;
};

double worst_error(const LoadVector<double>& value, const LoadVector<double>& exact) {
    double largest = 0.0, worst = 0.0;
    for (const double c : exact)
        largest = std::max(largest, std::abs(c));
    for (std::size_t j = 0; j < exact.size(); ++j)
        worst = std::max(worst, std::abs(value[j] - exact[j]) / largest);
    return worst;
}

PointResult measure(const Propeller& p, const OperatingPoint& op, RootSearch root_search) {
    SteadyOptions reference;
    reference.root_search = root_search;
    reference.integration.tolerance = 1e-9;
    reference.integration.radial_rule = RadialRule::adaptive_simpson;
    reference.integration.azimuth_rule = AzimuthRule::adaptive_simpson;
    const auto exact = p.steady(op, reference).coefficients;
    PointResult r{};
    r.stalled = stalled_at_075R(p, op);
    for (int t = 0; t < 3; ++t) {
        SteadyOptions o;
        o.integration.tolerance = tolerances[t];
        o.root_search = root_search;
        SteadyResult result;
        int repetitions = 0;
        const double start = thread_cpu_seconds();
        do {
            result = p.steady(op, o);
            ++repetitions;
        } while (thread_cpu_seconds() - start < 0.02);
        r.seconds[t] = (thread_cpu_seconds() - start) / repetitions;
        r.error[t] = worst_error(result.coefficients, exact);
        r.solves[t] = result.counts.sections;
    }
    return r;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr,
                     "usage: propload_model_accuracy SOURCE_DIR [--points N] [--case NAME] "
                     "[--case-file CASE.xml] [--resolve-root-pairs] [--json] [--verbose]\n");
        return 2;
    }
    const std::string source = argv[1];
    int points = 100;
    RootSearch root_search = RootSearch::scan;
    bool json = false, verbose = false;
    std::string only, case_file_path;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--verbose") verbose = true;
        if (a == "--resolve-root-pairs") root_search = RootSearch::resolve_pairs;
        if (a == "--case" && i + 1 < argc) only = argv[++i];
        if (a == "--case-file" && i + 1 < argc) case_file_path = argv[++i];
        if (a == "--points" && i + 1 < argc)
            points = std::max(1, std::atoi(argv[++i]));
        else if (a == "--json")
            json = true;
    }
    struct NamedCase {
        std::string name, path;
    };
    std::vector<NamedCase> cases;
    for (const char* name : {"thesis_listing31", "navy5868-9", "beaver", "apc10x7sf", "apce10x5",
                             "nr640_3blade", "nr640_2blade"})
        cases.push_back({name, source + "/cases/" + name + "/case.xml"});
    if (!case_file_path.empty()) cases = {{case_file_path, case_file_path}};
    if (json) std::printf("{\"tolerances\": [1e-3, 1e-4, 1e-5], \"cases\": {");
    for (std::size_t c = 0; c < cases.size(); ++c) {
        if (!only.empty() && only != cases[c].name) continue;
        const auto case_file = read_case_file(cases[c].path);
        const Propeller& p = case_file.propeller;
        std::mt19937_64 rng(2026 + c);
        const auto uniform = [&](double a, double b) {
            return std::uniform_real_distribution<double>(a, b)(rng);
        };
        std::vector<OperatingPoint> ops;
        for (int k = 0; k < points; ++k) {
            const bool axial = k % 2 == 0;
            const double beta75 = uniform(10.0, 45.0) * deg;
            ops.push_back({uniform(0.0, 2.0), p.pitch_for_beta75(beta75),
                           axial ? 0.0 : uniform(-30.0, 30.0) * deg,
                           axial ? 0.0 : uniform(-30.0, 30.0) * deg});
        }
        std::vector<PointResult> results(ops.size());
        std::atomic<std::size_t> next{0};
        std::vector<std::thread> pool;
        for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t) {
            pool.emplace_back([&] {
                for (std::size_t i; (i = next++) < ops.size();)
                    results[i] = measure(p, ops[i], root_search);
            });
        }
        for (auto& t : pool)
            t.join();
        for (std::size_t i = 0; verbose && i < ops.size(); ++i) {
            for (int t = 0; t < 3; ++t) {
                if (results[i].error[t] <= tolerances[t]) continue;
                std::printf("  %s J %.4f pitch %.3f deg alpha %.3f deg beta %.3f deg%s: tol %g "
                            "error %.2e\n",
                            cases[c].name.c_str(), ops[i].advance_ratio, ops[i].pitch_rad / deg,
                            ops[i].alpha_rad / deg, ops[i].beta_rad / deg,
                            results[i].stalled ? " (stalled)" : "", tolerances[t],
                            results[i].error[t]);
            }
        }
        if (json) std::printf("%s\"%s\": {", c ? ", " : "", cases[c].name.c_str());
        for (const bool axial : {true, false}) {
            double worst[3] = {}, seconds[3] = {}, solves[3] = {};
            int n = 0, stalled = 0;
            for (std::size_t i = 0; i < ops.size(); ++i) {
                if ((ops[i].alpha_rad == 0.0 && ops[i].beta_rad == 0.0) != axial) continue;
                ++n;
                stalled += results[i].stalled;
                for (int t = 0; t < 3; ++t) {
                    worst[t] = std::max(worst[t], results[i].error[t]);
                    seconds[t] += results[i].seconds[t];
                    solves[t] += static_cast<double>(results[i].solves[t]);
                }
            }
            const char* kind = axial ? "axial" : "inclined";
            if (json) {
                std::printf("%s\"%s\": {\"points\": %d, \"stalled\": %d", axial ? "" : ", ", kind,
                            n, stalled);
                for (int t = 0; t < 3; ++t)
                    std::printf(", \"tol_%g\": {\"worst_error\": %.3e, \"mean_ms\": %.4f, "
                                "\"mean_solves\": %.0f}",
                                tolerances[t], worst[t], 1e3 * seconds[t] / n, solves[t] / n);
                std::printf("}");
            } else {
                std::printf("%-17s %-8s %3d points (%2d stalled)", cases[c].name.c_str(), kind, n,
                            stalled);
                for (int t = 0; t < 3; ++t)
                    std::printf(" | tol %g: err %.1e, %.3f ms, %5.0f solves", tolerances[t],
                                worst[t], 1e3 * seconds[t] / n, solves[t] / n);
                std::printf("\n");
            }
        }
        if (json) std::printf("}");
        std::fflush(stdout);
    }
    if (json) std::printf("}}\n");
}

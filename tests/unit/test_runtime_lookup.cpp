// The runtime's lookups through its C ABI, on synthetic tables: exact for multilinear functions,
// bit for bit at nodes, equal to an independent reference at random points, clamping,
// extrapolation and flags, NaN, malformed rt-binary data refused, concurrency.
#include "grid_axis.hpp"
#include "propload/runtime.h"
#include "rt_binary.hpp"
#include "wind_frame.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

using namespace propload;

namespace {

const std::vector<std::vector<double>> axes = {{0.0, 0.3, 0.5, 1.1, 2.0}, // J, non-uniform
                                               {0.1, 0.2, 0.3, 0.4},      // pitch, uniform
                                               {-0.2, 0.0, 0.05, 0.3},    // alpha, non-uniform
                                               {-0.1, 0.0, 0.1}};         // beta, uniform

// A multilinear function per component: multilinear interpolation reproduces it exactly.
double multilinear(int c, double J, double p, double a, double b) {
    return (1.0 + c) * (0.3 + J) * (1.0 - 2.0 * p + 0.5 * c) * (0.2 + a) + 0.1 * c * b * J -
           0.05 * a * b * p;
}

rt::TableSet synthetic_table() {
    rt::LookupTable t;
    for (std::size_t a = 0; a < 4; ++a)
        t.axes[a] = rt::GridAxis(axes[a]);
    t.components = 6;
    for (const double J : axes[0])
        for (const double p : axes[1])
            for (const double a : axes[2])
                for (const double b : axes[3]) {
                    for (int c = 0; c < 6; ++c)
                        t.values.push_back(multilinear(c, J, p, a, b));
                    t.status.push_back(rt::converged);
                }
    rt::TableSet set;
    set.tables[0] = std::move(t);
    return set;
}

struct Table {
    propload_rt_table* t = nullptr;
    explicit Table(unsigned options = PROPLOAD_RT_CLAMP) {
        const auto bytes = rt::to_rt_binary(synthetic_table());
        char err[256];
        BOOST_REQUIRE_EQUAL(
            propload_rt_open_memory(bytes.data(), bytes.size(), options, &t, err, sizeof err), 0);
    }
    ~Table() { propload_rt_close(t); }
};

// Independent reference: linear interpolation along one axis at a time (recursively), with
// std::lower_bound and clamping, on the same node values.
double reference(const rt::LookupTable& table, int c, const double x[4]) {
    std::vector<double> cube(table.values.size() / 6);
    for (std::size_t i = 0; i < cube.size(); ++i)
        cube[i] = table.values[i * 6 + c];
    std::vector<std::size_t> sizes{axes[0].size(), axes[1].size(), axes[2].size(), axes[3].size()};
    for (int axis = 3; axis >= 0; --axis) {
        const auto& b = axes[axis];
        const double v = std::clamp(x[axis], b.front(), b.back());
        std::size_t hi = std::lower_bound(b.begin(), b.end(), v) - b.begin();
        hi = std::clamp<std::size_t>(hi, 1, b.size() - 1);
        const double w = (v - b[hi - 1]) / (b[hi] - b[hi - 1]);
        std::vector<double> reduced(cube.size() / sizes[axis]);
        for (std::size_t outer = 0; outer < reduced.size(); ++outer) {
            reduced[outer] =
                (1 - w) * cube[outer * sizes[axis] + hi - 1] + w * cube[outer * sizes[axis] + hi];
        }
        cube = reduced;
    }
    return cube[0];
}

} // namespace

BOOST_AUTO_TEST_CASE(reproduces_multilinear_functions_and_agrees_with_reference) {
    Table table;
    const auto set = synthetic_table();
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 2000; ++k) {
        double x[4];
        for (int a = 0; a < 4; ++a)
            x[a] = axes[a].front() + u(rng) * (axes[a].back() - axes[a].front());
        double c[6];
        BOOST_TEST(propload_rt_steady(table.t, x[0], x[1], x[2], x[3], c) == 0u);
        for (int j = 0; j < 6; ++j) {
            BOOST_TEST(std::abs(c[j] - multilinear(j, x[0], x[1], x[2], x[3])) <= 1e-12);
            BOOST_TEST(std::abs(c[j] - reference(*set.get(rt::TableKind::steady), j, x)) <= 1e-12);
        }
    }
}

BOOST_AUTO_TEST_CASE(nodes_are_returned_bit_for_bit) {
    Table table;
    const auto set = synthetic_table();
    const auto& values = set.get(rt::TableKind::steady)->values;
    std::size_t point = 0;
    for (const double J : axes[0])
        for (const double p : axes[1])
            for (const double a : axes[2])
                for (const double b : axes[3]) {
                    double c[6];
                    propload_rt_steady(table.t, J, p, a, b, c);
                    BOOST_TEST(std::memcmp(c, &values[point * 6], sizeof c) == 0);
                    ++point;
                }
}

BOOST_AUTO_TEST_CASE(clamping_extrapolation_and_flags) {
    Table clamped, extrapolated(PROPLOAD_RT_EXTRAPOLATE);
    double c[6], e[6], edge[6];
    // J below its range, alpha above.
    const unsigned flags = propload_rt_steady(clamped.t, -0.5, 0.25, 0.6, 0.0, c);
    BOOST_TEST(flags ==
               (PROPLOAD_RT_BELOW(PROPLOAD_RT_AXIS_J) | PROPLOAD_RT_ABOVE(PROPLOAD_RT_AXIS_ALPHA)));
    propload_rt_steady(clamped.t, 0.0, 0.25, 0.3, 0.0, edge);
    for (int j = 0; j < 6; ++j)
        BOOST_TEST(c[j] == edge[j]);
    const unsigned eflags = propload_rt_steady(extrapolated.t, -0.5, 0.25, 0.6, 0.0, e);
    BOOST_TEST(eflags == flags);
    for (int j = 0; j < 6; ++j)
        BOOST_TEST(std::abs(e[j] - multilinear(j, -0.5, 0.25, 0.6, 0.0)) <= 1e-12);
    BOOST_TEST(
        propload_rt_steady(clamped.t, 1.0, 0.5, 0.0, -0.2, c) ==
        (PROPLOAD_RT_ABOVE(PROPLOAD_RT_AXIS_PITCH) | PROPLOAD_RT_BELOW(PROPLOAD_RT_AXIS_BETA)));
}

BOOST_AUTO_TEST_CASE(nan_in_gives_nan_out_flagged) {
    Table table;
    double c[6];
    const unsigned flags = propload_rt_steady(table.t, 0.5, std::nan(""), 0.0, 0.0, c);
    BOOST_TEST(flags == PROPLOAD_RT_NAN(PROPLOAD_RT_AXIS_PITCH));
    for (const double v : c)
        BOOST_TEST(std::isnan(v));
}

// The instruction set named is one the CPU has, by its own flags in /proc/cpuinfo (where there
// is one): "avx2" only on a CPU that lists avx2.
BOOST_AUTO_TEST_CASE(instruction_set_is_one_the_cpu_has) {
    const std::string named = propload_rt_instruction_set();
    BOOST_TEST((named == "avx2" || named == "baseline"));
    std::ifstream cpuinfo("/proc/cpuinfo");
    std::string line;
    while (std::getline(cpuinfo, line)) {
        if (line.rfind("flags", 0) != 0) continue;
        const bool listed = (line + " ").find(" avx2 ") != std::string::npos;
        BOOST_TEST_MESSAGE("lookups run with " << named << "; the CPU lists avx2: " << listed);
        if (!listed) BOOST_TEST(named == "baseline");
        break;
    }
}

BOOST_AUTO_TEST_CASE(hints_batch_axes_and_dimensional_helpers) {
    Table table;
    propload_rt_hint hint{};
    std::vector<double> J, p, a, b;
    for (int k = 0; k < 500; ++k) {
        J.push_back(0.1 + 1.8 * k / 500.0);
        p.push_back(0.25 + 0.1 * std::sin(k * 0.01));
        a.push_back(-0.1 + 0.3 * k / 500.0);
        b.push_back(0.05 * std::cos(k * 0.03));
    }
    std::vector<double> batch(6 * J.size());
    std::vector<unsigned> flags(J.size());
    BOOST_TEST(propload_rt_steady_batch(table.t, J.size(), J.data(), p.data(), a.data(), b.data(),
                                        batch.data(), flags.data()) == 0u);
    for (std::size_t k = 0; k < J.size(); ++k) {
        double plain[6], hinted[6];
        propload_rt_steady(table.t, J[k], p[k], a[k], b[k], plain);
        propload_rt_steady_hinted(table.t, &hint, J[k], p[k], a[k], b[k], hinted);
        BOOST_TEST(std::memcmp(plain, hinted, sizeof plain) == 0);
        BOOST_TEST(std::memcmp(plain, &batch[6 * k], sizeof plain) == 0);
    }
    double values[8];
    BOOST_TEST(propload_rt_axis(table.t, 0, PROPLOAD_RT_AXIS_J, values, 8) == 5u);
    BOOST_TEST(values[3] == 1.1);
    BOOST_TEST(propload_rt_axis(table.t, 1, 0, nullptr, 0) == 0u); // no unsteady table
    double re[6], im[6];
    BOOST_TEST((propload_rt_unsteady(table.t, PROPLOAD_RT_WRT_ALPHA, 0.5, 0.2, 0.0, 1.0, re, im) &
                PROPLOAD_RT_NO_TABLE) != 0u);
    BOOST_TEST(std::isnan(re[0]));
    // F = CF rho (omega R)^2 pi R^2 / 2: CFx = 1, rho = 1.2, n = 10 rev/s, D = 2 m.
    const double coeff[6] = {1, 0, 0, 1, 0, 0};
    double loads[6];
    propload_rt_dimensional(coeff, 1.2, 10.0, 2.0, loads);
    const double expected = 0.5 * 1.2 * std::pow(2 * M_PI * 10.0 * 1.0, 2) * M_PI;
    BOOST_TEST(loads[0] == expected, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(loads[3] == expected * 1.0, boost::test_tools::tolerance(1e-14));
    BOOST_TEST(propload_rt_advance_ratio(40.0, 10.0, 2.0) == 2.0);
}

BOOST_AUTO_TEST_CASE(malformed_rt_binary_is_refused) {
    auto bytes = rt::to_rt_binary(synthetic_table());
    propload_rt_table* t = nullptr;
    char err[256];
    // Truncated.
    BOOST_TEST(propload_rt_open_memory(bytes.data(), bytes.size() - 9, 0, &t, err, sizeof err) !=
               0);
    BOOST_TEST(std::string(err).find("truncated") != std::string::npos);
    // One flipped byte in the values.
    auto flipped = bytes;
    flipped[flipped.size() / 2] ^= 0x10;
    BOOST_TEST(propload_rt_open_memory(flipped.data(), flipped.size(), 0, &t, err, sizeof err) !=
               0);
    BOOST_TEST(std::string(err).find("checksum") != std::string::npos);
    // Foreign data.
    const char foreign[] = "this is not a table at all, just some bytes";
    BOOST_TEST(propload_rt_open_memory(foreign, sizeof foreign, 0, &t, err, sizeof err) != 0);
    BOOST_TEST(std::string(err).find("magic") != std::string::npos);
    BOOST_TEST(propload_rt_open("/nonexistent/table.bin", &t, err, sizeof err) != 0);
    BOOST_TEST(std::string(err).find("cannot open") != std::string::npos);
    BOOST_TEST(t == nullptr);
    // Null arguments never crash.
    BOOST_TEST(propload_rt_open(nullptr, &t, err, sizeof err) != 0);
    double c[6];
    BOOST_TEST((propload_rt_steady(nullptr, 0, 0, 0, 0, c) & PROPLOAD_RT_NO_TABLE) != 0u);
    propload_rt_close(nullptr);
}

BOOST_AUTO_TEST_CASE(concurrent_lookups_agree) {
    Table table;
    constexpr int n = 20000;
    std::vector<std::array<double, 4>> points(n);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.1, 1.1);
    for (auto& x : points) {
        for (int a = 0; a < 4; ++a)
            x[a] = axes[a].front() + u(rng) * (axes[a].back() - axes[a].front());
    }
    std::vector<double> serial(6 * n);
    for (int k = 0; k < n; ++k)
        propload_rt_steady(table.t, points[k][0], points[k][1], points[k][2], points[k][3],
                           &serial[6 * k]);
    std::vector<std::vector<double>> results(4, std::vector<double>(6 * n));
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t) {
        threads.emplace_back([&, t] {
            propload_rt_hint hint{};
            for (int k = 0; k < n; ++k) {
                propload_rt_steady_hinted(table.t, &hint, points[k][0], points[k][1], points[k][2],
                                          points[k][3], &results[t][6 * k]);
            }
        });
    }
    for (auto& th : threads)
        th.join();
    for (const auto& r : results)
        BOOST_TEST(std::memcmp(r.data(), serial.data(), serial.size() * sizeof(double)) == 0);
}

BOOST_AUTO_TEST_CASE(bounded_work_per_axis) {
    // Uniform and graded axes by their index maps (one comparison), an axis whose map would be
    // too large by bisection (at most ceil(log2 n)), for queries inside, outside, and at
    // breakpoints.
    std::vector<double> uniform, graded, bisected{0.0};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> decades(-7.0, 0.0);
    for (int i = 0; i < 1000; ++i) {
        uniform.push_back(-1.0 + 0.01 * i);
        graded.push_back(std::pow(1.0 + i, 1.5));
        bisected.push_back(bisected.back() + std::pow(10.0, decades(rng)));
    }
    const rt::GridAxis u(uniform), g(graded), s(bisected);
    BOOST_TEST(u.uniform());
    BOOST_TEST(!g.uniform());
    BOOST_TEST((u.index_mapped() && g.index_mapped() && !s.index_mapped()));
    const unsigned bound = static_cast<unsigned>(std::ceil(std::log2(1001.0)));
    std::uniform_real_distribution<double> d(-0.2, 1.2);
    for (int k = 0; k < 10000; ++k) {
        const double t = d(rng);
        const double xu = uniform.front() + t * (uniform.back() - uniform.front());
        const double xg = graded.front() + t * (graded.back() - graded.front());
        const double xs = bisected.front() + t * (bisected.back() - bisected.front());
        BOOST_TEST(u.comparisons_to_locate(xu) == 1u);
        BOOST_TEST(g.comparisons_to_locate(xg) == 1u);
        BOOST_TEST(s.comparisons_to_locate(xs) <= bound);
        // The cell found holds the query (inside the axis).
        const auto cu = u.locate(xu, false, nullptr), cg = g.locate(xg, false, nullptr),
                   cs = s.locate(xs, false, nullptr);
        if (t > 0.0 && t < 1.0) {
            BOOST_TEST((uniform[cu.index] <= xu && xu <= uniform[cu.index + 1]));
            BOOST_TEST((graded[cg.index] <= xg && xg <= graded[cg.index + 1]));
            BOOST_TEST((bisected[cs.index] <= xs && xs <= bisected[cs.index + 1]));
        }
    }
    for (std::size_t i = 0; i < graded.size(); ++i) {
        BOOST_TEST(s.comparisons_to_locate(bisected[i]) <= bound);
        BOOST_TEST(u.locate(uniform[i], false, nullptr).fraction ==
                   (i + 1 == uniform.size() ? 1.0 : 0.0));
    }
}

BOOST_AUTO_TEST_CASE(index_map_finds_the_cell_holding_the_query_beside_every_breakpoint) {
    // The cell must satisfy b[i] <= x < b[i+1] (the last cell holds the last breakpoint) at each
    // breakpoint, at the doubles next to it on either side (where round-off in the bucket's
    // arithmetic could put x one bucket off), and at random points; a stale hint changes
    // nothing. Axes: uniform with steps that are not binary fractions, geometric (all of them
    // index-mapped), and random widths over six decades (too many buckets: bisection).
    std::mt19937 rng(11);
    std::vector<std::vector<double>> cases;
    for (const double step : {0.1, 0.7, 1.0 / 3.0}) {
        std::vector<double> b;
        for (int i = 0; i < 200; ++i)
            b.push_back(-3.0 + step * i);
        cases.push_back(b);
    }
    std::vector<double> geometric{1.0};
    for (int i = 0; i < 60; ++i)
        geometric.push_back(geometric.back() * 1.05);
    cases.push_back(geometric);
    std::vector<double> random{0.0};
    std::uniform_real_distribution<double> decades(-6.0, 0.0);
    for (int i = 0; i < 300; ++i)
        random.push_back(random.back() + std::pow(10.0, decades(rng)));
    cases.push_back(random);
    for (const auto& b : cases) {
        BOOST_REQUIRE(rt::axis_problem(b).empty());
        const rt::GridAxis axis(b);
        BOOST_TEST(axis.index_mapped() == (&b != &cases.back()));
        std::vector<double> queries;
        for (const double x : b) {
            queries.push_back(x);
            queries.push_back(std::nextafter(x, -INFINITY));
            queries.push_back(std::nextafter(x, INFINITY));
        }
        std::uniform_real_distribution<double> anywhere(b.front(), b.back());
        for (int k = 0; k < 2000; ++k)
            queries.push_back(anywhere(rng));
        std::uniform_int_distribution<unsigned> any_cell(0, 2 * static_cast<unsigned>(b.size()));
        for (const double x : queries) {
            if (x < b.front() || x > b.back()) continue;
            const auto cell = axis.locate(x, false, nullptr);
            const std::size_t i = cell.index;
            BOOST_TEST_REQUIRE(i + 1 < b.size());
            const bool holds = b[i] <= x && (x < b[i + 1] || (i + 2 == b.size() && x == b[i + 1]));
            BOOST_TEST(holds, "x = " << x << " located in [" << b[i] << ", " << b[i + 1] << ")");
            BOOST_TEST(cell.flags == 0u);
            if (x == b[i]) BOOST_TEST(cell.fraction == 0.0);
            if (x == b.back()) BOOST_TEST(cell.fraction == 1.0);
            unsigned hint = any_cell(rng);
            const auto hinted = axis.locate(x, false, &hint);
            BOOST_TEST(hinted.index == cell.index);
            BOOST_TEST(hinted.fraction == cell.fraction);
            BOOST_TEST(hint == cell.index);
        }
    }
}

namespace {

// A format 2 table set: the steady table over (J_axial, pitch, J_cross), the derivative tables
// over (J_axial, pitch, J_cross, freq), values a multilinear function of the coordinates; the
// d_beta table's J_axial axis ends at j_axial_end_beta. With `zero`, the components that the
// mirror symmetry of the reference frame makes zero hold it (as the generator writes them).
rt::TableSet cross_flow_set(double j_axial_end_beta, std::optional<double> zero = std::nullopt) {
    rt::TableSet set;
    set.frame = rt::TableFrame::cross_flow;
    for (unsigned k = 0; k < rt::table_kind_count; ++k) {
        rt::LookupTable t;
        t.dimensions = k == 0 ? 3 : 4;
        const std::vector<std::vector<double>> b = {
            {-1.0, 0.0, 0.7, k == 2 ? j_axial_end_beta : 2.0},
            {0.1, 0.3, 0.4},
            {0.0, 0.5, 1.5, 3.0},
            {0.0, 1.0, 2.5}};
        for (std::size_t a = 0; a < t.dimensions; ++a)
            t.axes[a] = rt::GridAxis(b[a]);
        t.components = k == 0 ? 6 : 12;
        t.status.assign(t.point_count(), rt::converged);
        for (const double ja : b[0])
            for (const double p : b[1])
                for (const double jc : b[2])
                    for (const double f : k == 0 ? std::vector<double>{0.0} : b[3])
                        for (std::size_t c = 0; c < t.components; ++c) {
                            const std::size_t component = k == 0 ? c : c / 2;
                            const bool odd = component == 1 || component == 4; // CFy, CMy
                            t.values.push_back(
                                zero && odd == (k != 2)
                                    ? *zero
                                    : multilinear(static_cast<int>(c % 6), ja, p, jc, f));
                        }
        set.tables[k] = std::move(t);
    }
    return set;
}

propload_rt_table* opened(const rt::TableSet& set) {
    const auto bytes = rt::to_rt_binary(set);
    propload_rt_table* table = nullptr;
    char err[256];
    BOOST_REQUIRE_EQUAL(
        propload_rt_open_memory(bytes.data(), bytes.size(), PROPLOAD_RT_CLAMP, &table, err, 256),
        0);
    return table;
}

propload_rt_table* cross_flow_table(double j_axial_end_beta) {
    return opened(cross_flow_set(j_axial_end_beta));
}

} // namespace

BOOST_AUTO_TEST_CASE(velocity_entry_depends_on_the_velocity_over_n_d_only) {
    // J_axial = u/(nD), J_cross = |(v, w)|/|nD| and the direction of (v, w)/(nD): scaling the
    // velocity and n together changes nothing, down to cross-flows whose squares underflow and
    // up to ones whose squares overflow; a negative n D is the velocity reversed.
    propload_rt_table* t = cross_flow_table(2.0);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> any(-1.0, 1.0);
    for (int k = 0; k < 500; ++k) {
        const double u = 1.0 + any(rng), v = 1.2 * any(rng), w = 1.2 * any(rng),
                     p = 0.25 + 0.1 * any(rng);
        double c[6];
        const unsigned flags = propload_rt_steady_velocity(t, p, u, v, w, 1.0, 1.0, c);
        for (const double s : {1e-200, 1e-160, 1e160, 1e200}) {
            double scaled[6];
            BOOST_TEST(propload_rt_steady_velocity(t, p, s * u, s * v, s * w, s, 1.0, scaled) ==
                       flags);
            for (int j = 0; j < 6; ++j)
                BOOST_TEST(std::abs(scaled[j] - c[j]) <= 1e-12 * (1.0 + std::abs(c[j])));
        }
        double negative[6], reversed[6];
        const unsigned f1 = propload_rt_steady_velocity(t, p, u, v, w, -1.0, 1.0, negative);
        const unsigned f2 = propload_rt_steady_velocity(t, p, -u, -v, -w, 1.0, 1.0, reversed);
        BOOST_TEST(f1 == f2);
        BOOST_TEST(std::memcmp(negative, reversed, sizeof negative) == 0);
    }
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(angle_chain_without_sideslip) {
    // At beta = 0 (the version 1 entry point, taken without the square root and the divisions)
    // the cross-flow runs along +-z and theta = |alpha|: d theta/d alpha = d psi/d beta =
    // sign(alpha), the cross terms vanish; the wind is the one wind_of_angles gives, and a
    // sideslip of 1e-9 of alpha changes the chain by about that much.
    for (const double alpha : {-1.3, -0.4, -1e-6, 1e-6, 0.2, 0.9, 2.5}) {
        for (const double J : {0.0, 0.7, 2.4}) {
            const auto chain = rt::angle_chain(J, alpha, 0.0);
            const double sign = alpha > 0.0 ? 1.0 : -1.0;
            BOOST_TEST(std::abs(chain.alpha_theta - sign) <= 1e-15);
            BOOST_TEST(std::abs(chain.beta_psi - sign) <= 1e-15);
            BOOST_TEST(chain.alpha_psi == 0.0);
            BOOST_TEST(chain.beta_theta == 0.0);
            BOOST_TEST(chain.wind.ey == 0.0);
            BOOST_TEST(chain.wind.ez == sign);
            const auto wind = rt::wind_of_angles(J, alpha, 0.0);
            BOOST_TEST(std::abs(chain.wind.j_axial - wind.j_axial) <= 1e-15);
            BOOST_TEST(std::abs(chain.wind.j_cross - wind.j_cross) <= 1e-15);
            if (J > 0.0) BOOST_TEST(chain.wind.ez == wind.ez);
            const auto near = rt::angle_chain(J, alpha, 1e-9 * std::abs(alpha));
            BOOST_TEST(std::abs(near.alpha_theta - chain.alpha_theta) <= 1e-8);
            BOOST_TEST(std::abs(near.alpha_psi - chain.alpha_psi) <= 1e-8);
            BOOST_TEST(std::abs(near.beta_theta - chain.beta_theta) <= 1e-8);
            BOOST_TEST(std::abs(near.beta_psi - chain.beta_psi) <= 1e-8);
            BOOST_TEST(std::abs(near.wind.ez - chain.wind.ez) <= 1e-8);
        }
    }
    const auto head_on = rt::angle_chain(1.0, 0.0, 0.0); // no cross-flow: the reference frame
    BOOST_TEST(head_on.wind.ez == 1.0);
    BOOST_TEST(head_on.wind.j_cross == 0.0);
}

BOOST_AUTO_TEST_CASE(unsteady_nan_in_keeps_the_range_flags_of_both_derivative_tables) {
    // d_beta's J_axial axis ends at 1.8, d_alpha's at 2: at J_axial 1.9 and a NaN pitch both
    // derivatives are NaN, flagged NaN in pitch and above in J_axial (from d_beta); with a
    // finite pitch only d/dbeta's table is above its range.
    for (const double end : {1.8, 2.0}) {
        propload_rt_table* t = cross_flow_table(end);
        double ar[6], ai[6], br[6], bi[6];
        const double J = 1.9 / std::cos(0.3), alpha = 0.3, beta = 0.0;
        const unsigned above = end < 1.9 ? PROPLOAD_RT_ABOVE(0) : 0u;
        BOOST_TEST(propload_rt_unsteady_derivatives(t, J, std::nan(""), alpha, 0.2, 1.0, ar, ai, br,
                                                    bi) == (above | PROPLOAD_RT_NAN(1)));
        for (int j = 0; j < 6; ++j)
            BOOST_TEST(
                (std::isnan(ar[j]) && std::isnan(ai[j]) && std::isnan(br[j]) && std::isnan(bi[j])));
        // beta = 0: d/dbeta at beta = 0 weighs d_beta's table alone, d/dalpha d_alpha's.
        BOOST_TEST(propload_rt_unsteady_derivatives(t, J, 0.2, alpha, beta, 1.0, ar, ai, br, bi) ==
                   above);
        propload_rt_close(t);
    }
}

BOOST_AUTO_TEST_CASE(components_zero_everywhere_are_not_stored_and_come_back_zero) {
    // Stored as +0.0 at every point, the mirror-symmetric components are dropped at load (4 of 6
    // steady, 8 and 4 of 12 unsteady); as -0.0 (not +0.0 bit for bit) they are kept. Both tables
    // then answer the same at random points in any direction, and the dropped components exactly
    // zero in the reference frame; rt-binary written from the compacted table holds every value.
    const auto plus = cross_flow_set(2.0, 0.0), minus = cross_flow_set(2.0, -0.0);
    rt::TableSet loaded;
    const auto bytes = rt::to_rt_binary(plus);
    BOOST_REQUIRE_EQUAL(rt::from_rt_binary(bytes.data(), bytes.size(), loaded), "");
    BOOST_TEST(loaded.get(rt::TableKind::steady)->stored_components == 4u);
    BOOST_TEST(loaded.get(rt::TableKind::d_alpha)->stored_components == 8u);
    BOOST_TEST(loaded.get(rt::TableKind::d_beta)->stored_components == 4u);
    BOOST_TEST(rt::to_rt_binary(loaded) == bytes); // every component written back, as it was
    rt::TableSet kept;
    const auto kept_bytes = rt::to_rt_binary(minus);
    BOOST_REQUIRE_EQUAL(rt::from_rt_binary(kept_bytes.data(), kept_bytes.size(), kept), "");
    BOOST_TEST(kept.get(rt::TableKind::steady)->stored_components == 6u);
    BOOST_TEST(kept.get(rt::TableKind::d_beta)->stored_components == 12u);
    propload_rt_table *dropped = opened(plus), *full = opened(minus);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 300; ++k) {
        const double J = 2.0 * u(rng), pitch = 0.1 + 0.3 * u(rng), alpha = 3.0 * u(rng) - 1.5,
                     beta = 2.0 * u(rng) - 1.0, freq = 2.5 * u(rng);
        double a[6], b[6];
        BOOST_TEST(propload_rt_steady(dropped, J, pitch, alpha, beta, a) ==
                   propload_rt_steady(full, J, pitch, alpha, beta, b));
        for (int j = 0; j < 6; ++j)
            BOOST_TEST(a[j] == b[j]);
        double d[2][4][6];
        BOOST_TEST(propload_rt_unsteady_derivatives(dropped, J, pitch, alpha, beta, freq, d[0][0],
                                                    d[0][1], d[0][2], d[0][3]) ==
                   propload_rt_unsteady_derivatives(full, J, pitch, alpha, beta, freq, d[1][0],
                                                    d[1][1], d[1][2], d[1][3]));
        for (int q = 0; q < 4; ++q)
            for (int j = 0; j < 6; ++j)
                BOOST_TEST(d[0][q][j] == d[1][q][j]);
        // In the reference frame (beta = 0, alpha >= 0) the dropped components are zero.
        BOOST_TEST(propload_rt_steady(dropped, J, pitch, std::abs(alpha), 0.0, a) ==
                   propload_rt_steady(full, J, pitch, std::abs(alpha), 0.0, b));
        BOOST_TEST(a[1] == 0.0);
        BOOST_TEST(a[4] == 0.0);
    }
    propload_rt_close(dropped);
    propload_rt_close(full);
}

BOOST_AUTO_TEST_CASE(hinted_lookups_on_an_axis_of_one_breakpoint) {
    // A table with a single pitch (fixed pitch) or a single beta: a hint, zero or garbage, changes
    // nothing (the hinted cell of such an axis holds no query: GridAxis::locate_in_hinted_cell).
    for (const auto frame : {rt::TableFrame::angles, rt::TableFrame::cross_flow}) {
        const bool v2 = frame == rt::TableFrame::cross_flow;
        const std::vector<std::vector<double>> b =
            v2 ? std::vector<std::vector<double>>{{0.0, 0.5, 1.0}, {0.3}, {0.0, 0.5, 1.5}}
               : std::vector<std::vector<double>>{axes[0], {0.3}, axes[2], {0.0}};
        rt::LookupTable t;
        t.dimensions = b.size();
        for (std::size_t a = 0; a < b.size(); ++a)
            t.axes[a] = rt::GridAxis(b[a]);
        t.components = 6;
        t.status.assign(t.point_count(), rt::converged);
        for (const double j : b[0])
            for (const double a : b[2])
                for (int c = 0; c < 6; ++c)
                    t.values.push_back(v2 && (c == 1 || c == 4) ? 0.0
                                                                : multilinear(c, j, 0.3, a, 0.0));
        rt::TableSet set;
        set.frame = frame;
        set.tables[0] = std::move(t);
        propload_rt_table* table = opened(set);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> any(-0.1, 1.2);
        propload_rt_hint zero{}, chained{}, garbage;
        for (int k = 0; k < 200; ++k) {
            const double J = any(rng), alpha = 0.3 * any(rng), u = any(rng), v = any(rng),
                         w = any(rng), pitch = k % 2 ? 0.3 : any(rng);
            std::memset(&garbage, 0xff - k, sizeof garbage);
            double plain[6], velocity[6];
            const unsigned flags = propload_rt_steady(table, J, pitch, alpha, 0.0, plain);
            const unsigned velocity_flags =
                propload_rt_steady_velocity(table, pitch, u, v, w, 1.0, 1.0, velocity);
            for (propload_rt_hint* hint : {&zero, &chained, &garbage}) {
                double hinted[6], hinted_velocity[6];
                BOOST_TEST(propload_rt_steady_hinted(table, hint, J, pitch, alpha, 0.0, hinted) ==
                           flags);
                BOOST_TEST(propload_rt_steady_velocity_hinted(table, hint, pitch, u, v, w, 1.0, 1.0,
                                                              hinted_velocity) == velocity_flags);
                BOOST_TEST(std::memcmp(hinted, plain, sizeof plain) == 0);
                BOOST_TEST(std::memcmp(hinted_velocity, velocity, sizeof velocity) == 0);
            }
            zero = {};
        }
        propload_rt_close(table);
    }
}

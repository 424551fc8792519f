// Tables of format version 2: the rotor's symmetry turned into lookups at any inflow direction.
// At the table's nodes interpolation is exact, so a lookup at a node's (J, theta) with the
// cross-flow in a random direction of the disk plane must give the direct model at that (alpha,
// beta): an independent check of the rotation, of the angle and velocity conversions, and of the
// chain rule of the unsteady derivatives, over the whole sphere of directions covered (alpha of
// both signs, combined with beta). Also: rt-binary version 2 agrees with HDF5; the breakpoint
// placement meets its target at fresh points; grid specs that mix versions are refused.
#include "io/input_error.hpp"
#include "model/unsteady.hpp"
#include "propload/runtime.h"
#include "rt_binary.hpp"
#include "table/cross_flow_generator.hpp"
#include "table/grid_spec.hpp"
#include "table_file.hpp"
#include "test_support.hpp"
#include "wind_frame.hpp"

#include <boost/test/unit_test.hpp>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

using namespace propload;

namespace {

const auto work = std::filesystem::temp_directory_path() / "propload_test_cross_flow";

std::string generated(const GridSpec& grid, const std::string& name, int error_points = 0,
                      int unsteady_error_points = 0) {
    std::filesystem::create_directories(work);
    const auto path = (work / name).string();
    TableProvenance p;
    p.program_version = "test";
    GenerateSettings s;
    s.progress = false;
    s.achieved_error_points = error_points;
    s.unsteady_error_points = unsteady_error_points;
    generate_cross_flow_table(test::bundled_case("thesis_listing31"), grid, path, p, s);
    return path;
}

const std::string& small_table() {
    static const std::string path = generated(
        read_grid_spec(test::source_path("tests/data/cross_flow_small.grid.xml")), "small.h5");
    return path;
}

struct Direction {
    double J, pitch, alpha, beta;
};

// A node (J_axial, pitch, J_cross) with the cross-flow turned by psi: J, alpha, beta.
Direction direction_of(double ja, double pitch, double jc, double psi) {
    const double v = jc * std::cos(psi), w = jc * std::sin(psi), J = std::hypot(ja, jc);
    return {J, pitch, std::atan2(w, ja), J > 0.0 ? std::asin(v / J) : 0.0};
}

double largest(const LoadVector<double>& c) {
    double m = 0.0;
    for (const double v : c)
        m = std::max(m, std::abs(v));
    return m;
}

} // namespace

BOOST_AUTO_TEST_CASE(lookup_at_nodes_in_any_direction_is_the_direct_model) {
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(small_table().c_str(), &t, err, sizeof err) == 0, err);
    BOOST_TEST(propload_rt_format_version(t) == 2);
    const Propeller& prop = test::bundled_case("thesis_listing31");
    SteadyOptions options;
    options.integration.tolerance = 1e-4;
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> turn(-M_PI, M_PI);
    const double ja[3] = {0.4, 0.8, 1.2}, jc[3] = {0.4, 0.8, 1.0}, pitch = 30 * test::deg;
    int negative_alpha = 0, combined = 0;
    for (const double a : ja) {
        for (const double c : jc) {
            for (int k = 0; k < 3; ++k) {
                const auto d = direction_of(a, pitch, c, turn(rng));
                negative_alpha += d.alpha < 0.0;
                combined += std::abs(d.alpha) > 0.05 && std::abs(d.beta) > 0.05;
                const auto direct =
                    prop.steady({d.J, d.pitch, d.alpha, d.beta}, options).coefficients;
                double by_angles[6], by_velocity[6];
                BOOST_TEST(propload_rt_steady(t, d.J, d.pitch, d.alpha, d.beta, by_angles) == 0u);
                // The same point from the velocity through the air in body axes, n D = 50.
                const double V = 50.0 * d.J, cb = std::cos(d.beta);
                BOOST_TEST(propload_rt_steady_velocity(
                               t, pitch, V * cb * std::cos(d.alpha), V * std::sin(d.beta),
                               V * cb * std::sin(d.alpha), 25.0, 2.0, by_velocity) == 0u);
                for (int j = 0; j < 6; ++j) {
                    BOOST_TEST(std::abs(by_angles[j] - direct[j]) < 2e-4 * largest(direct),
                               "component " << j << " at J " << d.J << " alpha " << d.alpha
                                            << " beta " << d.beta << ": " << by_angles[j] << " vs "
                                            << direct[j]);
                    BOOST_TEST(std::abs(by_velocity[j] - by_angles[j]) < 1e-12 * largest(direct));
                }
            }
        }
    }
    BOOST_TEST(negative_alpha > 3);
    BOOST_TEST(combined > 3);
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(unsteady_derivatives_at_any_alpha_and_beta_are_the_direct_model) {
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(small_table().c_str(), &t, err, sizeof err) == 0, err);
    const Propeller& prop = test::bundled_case("thesis_listing31");
    SteadyOptions options;
    options.integration.tolerance = 1e-3;
    const double psi[4] = {0.7, 2.1, -1.2, -2.8}; // both signs of alpha and of beta
    const double freq[1] = {1.0};
    for (const double turn : psi) {
        const auto d = direction_of(0.8, 20 * test::deg, 0.8, turn);
        double ar[6], ai[6], br[6], bi[6];
        BOOST_TEST(propload_rt_unsteady_derivatives(t, d.J, d.pitch, d.alpha, d.beta, 1.0, ar, ai,
                                                    br, bi) == 0u);
        for (const auto wrt : {InflowAngle::alpha, InflowAngle::beta}) {
            const auto direct =
                unsteady_derivatives(prop, {d.J, d.pitch, d.alpha, d.beta}, wrt, freq, options)
                    .derivatives[0];
            double scale = 0.0;
            for (const auto& v : direct)
                scale = std::max(scale, std::abs(v));
            const double* re = wrt == InflowAngle::alpha ? ar : br;
            const double* im = wrt == InflowAngle::alpha ? ai : bi;
            for (int j = 0; j < 6; ++j) {
                BOOST_TEST(std::abs(std::complex<double>(re[j], im[j]) - direct[j]) < 1e-2 * scale,
                           "d/d" << (wrt == InflowAngle::alpha ? "alpha" : "beta") << " component "
                                 << j << " at alpha " << d.alpha << " beta " << d.beta << ": ("
                                 << re[j] << ", " << im[j] << ") vs " << direct[j]);
            }
        }
    }
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(rt_binary_version_2_gives_the_hdf5_answers) {
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(small_table(), set), "");
    const auto bytes = rt::to_rt_binary(set);
    propload_rt_table *h = nullptr, *b = nullptr;
    char err[512];
    BOOST_REQUIRE(propload_rt_open(small_table().c_str(), &h, err, sizeof err) == 0);
    BOOST_REQUIRE_MESSAGE(
        propload_rt_open_memory(bytes.data(), bytes.size(), 0, &b, err, sizeof err) == 0, err);
    BOOST_TEST(propload_rt_format_version(b) == 2);
    for (double alpha = -1.2; alpha < 1.2; alpha += 0.3) {
        double ch[6], cb[6];
        propload_rt_steady(h, 1.1, 0.4, alpha, 0.2, ch);
        propload_rt_steady(b, 1.1, 0.4, alpha, 0.2, cb);
        for (int j = 0; j < 6; ++j)
            BOOST_TEST(ch[j] == cb[j]);
    }
    propload_rt_close(h);
    propload_rt_close(b);
}

BOOST_AUTO_TEST_CASE(outside_the_directions_covered_is_flagged) {
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE(propload_rt_open(small_table().c_str(), &t, err, sizeof err) == 0);
    double c[6];
    // theta > 90 deg: reverse axial flow, below J_axial = 0.
    BOOST_TEST((propload_rt_steady(t, 1.0, 0.4, 2.0, 0.0, c) & PROPLOAD_RT_BELOW(0)) != 0u);
    // J_cross 1.5 beyond the axis's 1.2.
    BOOST_TEST((propload_rt_steady(t, 1.5, 0.4, 1.5707963, 0.0, c) & PROPLOAD_RT_ABOVE(2)) != 0u);
    BOOST_TEST(propload_rt_steady_velocity(t, 0.4, 1.0, 0.0, 0.0, 0.0, 2.0, c) ==
               (PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(2)));
    BOOST_TEST(std::isnan(c[0]));
    // Infinite or huge inputs are clamped, never NaN (found by fuzz_lookup: J = inf gave the
    // cross-flow the direction inf / inf).
    for (const double J : {std::numeric_limits<double>::infinity(), 1e300}) {
        const unsigned flags = propload_rt_steady(t, J, 0.4, -1e270, -4e156, c);
        BOOST_TEST((flags & (PROPLOAD_RT_ABOVE(0) | PROPLOAD_RT_BELOW(0))) != 0u);
        for (const double v : c)
            BOOST_TEST(std::isfinite(v));
    }
    for (const double big : {std::numeric_limits<double>::infinity(), 1e200}) {
        BOOST_TEST((propload_rt_steady_velocity(t, 0.4, 1.0, big, -big, 1.0, 1.0, c) &
                    PROPLOAD_RT_ABOVE(2)) != 0u);
        for (const double v : c)
            BOOST_TEST(std::isfinite(v));
    }
    char text[200];
    propload_rt_table_flag_text(t, PROPLOAD_RT_ABOVE(2), 0, text, sizeof text);
    BOOST_TEST(std::string(text) == "J_cross above the table's range");
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(placed_breakpoints_meet_their_target_at_fresh_points) {
    auto grid = read_grid_spec(test::source_path("tests/data/cross_flow_small.grid.xml"));
    grid.unsteady = false;
    grid.pitch_rad = {20 * test::deg, 25 * test::deg, 30 * test::deg};
    grid.target_error = 0.01;
    const auto path = generated(grid, "placed.h5", 300);
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(path, set), "");
    const auto& axes = set.get(rt::TableKind::steady)->axes;
    BOOST_TEST(axes[0].size() > 5u); // refined beyond the 5 given
    BOOST_TEST(!axes[0].uniform());
    BOOST_TEST(axes[0].index_mapped());
    // The achieved error is measured at fresh random points: read it back with the inspector's
    // attributes through propload inspect is tested in the CLI; here, against the model directly.
    const Propeller& prop = test::bundled_case("thesis_listing31");
    SteadyOptions options;
    options.integration.tolerance = 1e-4;
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE(propload_rt_open(path.c_str(), &t, err, sizeof err) == 0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0, range = 0.0;
    for (int k = 0; k < 40; ++k) {
        const double ja = 1.6 * u(rng), jc = 1.2 * u(rng), pitch = (20 + 10 * u(rng)) * test::deg;
        const auto op = reference_operating_point(ja, pitch, jc);
        const auto direct = prop.steady(op, options).coefficients;
        double c[6];
        propload_rt_steady(t, op.advance_ratio, pitch, op.alpha_rad, 0.0, c);
        worst = std::max(worst, std::abs(c[0] - direct[0]));
        range = std::max(range, std::abs(direct[0]));
    }
    // CFx within the target of its scale (its range over the box is about its magnitude).
    BOOST_TEST(worst < 0.01 * 2.0 * range);
    propload_rt_close(t);
}

// The worst error of both derivatives at random points of the small grid's box with the
// cross-flow in a random direction, against the direct model, over each component's largest
// modulus at those points (the in-plane pairs pooled).
double unsteady_error_at_random_points(const std::string& path, int points) {
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(path.c_str(), &t, err, sizeof err) == 0, err);
    const Propeller& prop = test::bundled_case("thesis_listing31");
    SteadyOptions options;
    options.integration.tolerance = 1e-3; // the grid's unsteadyTolerance
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::array<std::complex<double>, 6>> direct, looked_up;
    for (int k = 0; k < points; ++k) {
        const auto d = direction_of(1.6 * u(rng), (20 + 10 * u(rng)) * test::deg, 1.2 * u(rng),
                                    6.283 * u(rng));
        const double freq[1] = {u(rng)};
        constexpr InflowAngle both[2] = {InflowAngle::alpha, InflowAngle::beta};
        const auto r =
            unsteady_derivatives(prop, {d.J, d.pitch, d.alpha, d.beta}, both, freq, options);
        double re[2][6], im[2][6];
        BOOST_TEST(propload_rt_unsteady_derivatives(t, d.J, d.pitch, d.alpha, d.beta, freq[0],
                                                    re[0], im[0], re[1], im[1]) == 0u);
        for (int w = 0; w < 2; ++w) {
            direct.emplace_back();
            looked_up.emplace_back();
            for (int j = 0; j < 6; ++j) {
                direct.back()[j] = r[w].derivatives[0][j];
                looked_up.back()[j] = {re[w][j], im[w][j]};
            }
        }
    }
    propload_rt_close(t);
    std::array<double, 6> scale{};
    for (const auto& d : direct)
        for (int j = 0; j < 6; ++j)
            scale[j] = std::max(scale[j], std::abs(d[j]));
    for (const int pair : {1, 4})
        scale[pair] = scale[pair + 1] = std::max(scale[pair], scale[pair + 1]);
    double worst = 0.0;
    for (std::size_t k = 0; k < direct.size(); ++k)
        for (int j = 0; j < 6; ++j)
            worst = std::max(worst, std::abs(looked_up[k][j] - direct[k][j]) / scale[j]);
    return worst;
}

BOOST_AUTO_TEST_CASE(placed_unsteady_breakpoints_meet_their_target_at_fresh_points) {
    auto grid = read_grid_spec(test::source_path("tests/data/cross_flow_small.grid.xml"));
    grid.steady = false;
    const double target = 0.03;
    grid.unsteady_target_error = target;
    const auto path = generated(grid, "placed_unsteady.h5", 0, 20);
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(path, set), "");
    const auto& axes = set.get(rt::TableKind::d_alpha)->axes;
    BOOST_TEST(axes[0].size() + axes[1].size() + axes[2].size() > 12u); // beyond the 5 + 2 + 5
    BOOST_TEST(axes[3].size() == 2u);                                   // freq as given
    const double given = unsteady_error_at_random_points(small_table(), 30);
    const double placed = unsteady_error_at_random_points(path, 30);
    BOOST_TEST_MESSAGE("unsteady error at random points: axes as given "
                       << given << ", placed for " << target << ": " << placed);
    // Within twice the target (its scale is the largest modulus over the whole grid, this test's
    // the largest at the points; the three axes' errors add in a cell), where the axes given
    // are not: the test can fail.
    BOOST_TEST(given > 2.0 * target);
    BOOST_TEST(placed < 2.0 * target);
}

BOOST_AUTO_TEST_CASE(mirror_symmetric_components_are_exact_zeros_without_phase_lag) {
    // The reference frame is a mirror plane: the generator stores CFy and CMy (steady, d/dalpha)
    // and the other four of d/dbeta as exact zeros, which the runtime drops. With phase lag the
    // steady loads lose the mirror (CFy != 0 in the reference frame) and every component is
    // kept.
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(small_table(), set), "");
    BOOST_TEST(set.get(rt::TableKind::steady)->stored_components == 4u);
    BOOST_TEST(set.get(rt::TableKind::d_alpha)->stored_components == 8u);
    BOOST_TEST(set.get(rt::TableKind::d_beta)->stored_components == 4u);
    auto grid = read_grid_spec(test::source_path("tests/data/cross_flow_small.grid.xml"));
    grid.unsteady = false;
    grid.phase_lag = true;
    grid.j_axial = {0.4, 0.8};
    grid.pitch_rad = {25 * test::deg};
    grid.j_cross = {0.4, 0.8};
    rt::TableSet lagged;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(generated(grid, "phase_lag.h5"), lagged), "");
    const auto& steady = *lagged.get(rt::TableKind::steady);
    BOOST_TEST(steady.stored_components == 6u);
    BOOST_TEST(!steady.stores_mirror_plane_components);
    BOOST_TEST(set.get(rt::TableKind::steady)->stores_mirror_plane_components);
    BOOST_TEST(std::abs(steady.value(3, 1)) > 1e-6); // CFy at J_axial 0.8, J_cross 0.8
}

BOOST_AUTO_TEST_CASE(velocity_lookup_turns_the_four_stored_components_as_the_general_rotation) {
    // The steady table stores CFx CFz CMx CMz, and the velocity lookup turns those four straight
    // into the wind's frame. Against the general path at random points of the table, every
    // direction of the cross-flow: all six components from LookupTable::evaluate (CFy and CMy
    // as zeros), turned by rotate_from_reference. Equal bit for bit but the sign of a zero. The
    // same from each entry of the velocity: plain, hinted (the cell the hint names, and another
    // one), and batched, whose common cases take separate paths (c_api.cpp).
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(small_table(), set), "");
    const auto& steady = *set.get(rt::TableKind::steady);
    BOOST_REQUIRE(steady.stores_mirror_plane_components);
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(small_table().c_str(), &t, err, sizeof err) == 0, err);
    std::mt19937_64 rng(5);
    const auto within = [&](const rt::GridAxis& axis) {
        const auto& b = axis.breakpoints();
        return std::uniform_real_distribution<double>(b.front(), b.back())(rng);
    };
    std::uniform_real_distribution<double> turn(-M_PI, M_PI);
    constexpr double n = 25.0, diameter = 2.0;
    propload_rt_hint hint{};
    for (int k = 0; k < 500; ++k) {
        const double j_axial = within(steady.axes[0]), pitch = within(steady.axes[1]);
        // Every 25th point in axial flow (v = w = 0, of either sign).
        const double j_cross = k % 25 == 0 ? 0.0 : within(steady.axes[2]), psi = turn(rng);
        const double u = n * diameter * j_axial, v = n * diameter * j_cross * std::cos(psi),
                     w = n * diameter * j_cross * std::sin(psi);
        double fused[6];
        const unsigned flags = propload_rt_steady_velocity(t, pitch, u, v, w, n, diameter, fused);
        const auto wind = rt::wind_of_velocity(u, v, w, 1.0 / (n * diameter));
        const double x[3] = {wind.j_axial, pitch, wind.j_cross};
        double reference[6], general[6];
        BOOST_TEST(steady.evaluate(x, reference, false, nullptr) == flags);
        rt::rotate_from_reference(reference, wind, general);
        double moved[6], held[6], batch[6];
        unsigned batch_flags = 0;
        BOOST_TEST(propload_rt_steady_velocity_hinted(t, &hint, pitch, u, v, w, n, diameter,
                                                      moved) == flags); // another cell's hint
        BOOST_TEST(propload_rt_steady_velocity_hinted(t, &hint, pitch, u, v, w, n, diameter,
                                                      held) == flags); // this cell's
        propload_rt_steady_velocity_batch(t, 1, &pitch, &u, &v, &w, &n, diameter, batch,
                                          &batch_flags);
        BOOST_TEST(batch_flags == flags);
        for (int c = 0; c < 6; ++c) {
            BOOST_TEST(fused[c] == general[c], "component " << c << " point " << k);
            BOOST_TEST(moved[c] == general[c], "component " << c << " point " << k);
            BOOST_TEST(held[c] == general[c], "component " << c << " point " << k);
            BOOST_TEST(batch[c] == general[c], "component " << c << " point " << k);
        }
    }
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(one_derivative_is_the_lookup_of_both_without_sideslip) {
    // propload_rt_unsteady answers its common case (a query inside the table, in a clean cell)
    // on a path of its own (c_api.cpp); propload_rt_unsteady_derivatives at beta = 0 takes the
    // general one, whose results the direct model checks (above). Equal bit for bit, flags too,
    // at random points inside the table and beyond its ends.
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(small_table().c_str(), &t, err, sizeof err) == 0, err);
    const auto range = [&](int table, int axis) {
        std::vector<double> b(propload_rt_axis(t, table, axis, nullptr, 0));
        propload_rt_axis(t, table, axis, b.data(), b.size());
        const double margin = 0.1 * (b.back() - b.front());
        return std::uniform_real_distribution<double>(b.front() - margin, b.back() + margin);
    };
    auto j_axial = range(1, 0), pitch = range(1, 1), j_cross = range(1, 2), freq = range(1, 3);
    std::mt19937_64 rng(17);
    int inside = 0;
    for (int k = 0; k < 400; ++k) {
        const double ja = j_axial(rng), jc = j_cross(rng) * (k % 2 ? 1.0 : -1.0);
        const double J = std::hypot(ja, jc), alpha = std::atan2(jc, ja), p = pitch(rng),
                     f = freq(rng);
        double both[4][6], one[2][6];
        const unsigned general = propload_rt_unsteady_derivatives(t, J, p, alpha, 0.0, f, both[0],
                                                                  both[1], both[2], both[3]);
        inside += general == 0u;
        for (const int wrt : {PROPLOAD_RT_WRT_ALPHA, PROPLOAD_RT_WRT_BETA}) {
            const int first = wrt == PROPLOAD_RT_WRT_ALPHA ? 0 : 2;
            const unsigned flags = propload_rt_unsteady(t, wrt, J, p, alpha, f, one[0], one[1]);
            if (general == 0u) BOOST_TEST(flags == 0u);
            for (int part = 0; part < 2; ++part)
                for (int c = 0; c < 6; ++c)
                    BOOST_TEST(std::bit_cast<std::uint64_t>(one[part][c]) ==
                                   std::bit_cast<std::uint64_t>(both[first + part][c]),
                               "wrt " << wrt << " part " << part << " component " << c << " point "
                                      << k << ": " << one[part][c] << " vs "
                                      << both[first + part][c]);
        }
    }
    BOOST_TEST(inside > 100);
    BOOST_TEST(inside < 400);
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(grid_specs_of_two_versions_do_not_mix) {
    const auto dir = work / "grids";
    std::filesystem::create_directories(dir);
    const auto write = [&](const std::string& name, const std::string& axes) {
        const auto p = (dir / name).string();
        std::ofstream(p) << "<TableGrid>" << axes << "<Axis name=\"pitch_deg\"><Values>20</Values>"
                         << "</Axis></TableGrid>\n";
        return p;
    };
    const auto mixed = write("mixed.xml", "<Axis name=\"J\"><Values>1</Values></Axis><Axis "
                                          "name=\"J_axial\"><Values>1</Values></Axis><Axis "
                                          "name=\"J_cross\"><Values>0</Values></Axis>");
    BOOST_CHECK_EXCEPTION(read_grid_spec(mixed), InputError, [](const InputError& e) {
        return std::string(e.what()).find("do not go with J") != std::string::npos;
    });
    const auto negative = write("negative.xml", "<Axis name=\"J_axial\"><Values>-1 1</Values>"
                                                "</Axis><Axis name=\"J_cross\"><Values>0</Values>"
                                                "</Axis>");
    BOOST_CHECK_EXCEPTION(read_grid_spec(negative), InputError, [](const InputError& e) {
        return std::string(e.what()).find("must not be negative") != std::string::npos;
    });
}

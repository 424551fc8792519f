// Azimuth::of_ring_node (azimuth.hpp): at the nodes detail::RingTrapezoid places, pi k / n with n
// a power of two, and anywhere else, the same sine and cosine as std::sin and std::cos, bit for
// bit; and angle addition against them.
#include "model/azimuth.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace propload;

namespace {

constexpr double pi = std::numbers::pi;

// Against libm at run time: through a volatile, so that the compiler cannot evaluate a constant
// angle's sine itself (correctly rounded, where libm may differ by an ulp).
void check_equal_to_libm(double gamma) {
    const Azimuth a = Azimuth::of_ring_node(gamma);
    volatile double opaque = gamma;
    const double at_run_time = opaque;
    BOOST_TEST(a.gamma == gamma);
    BOOST_TEST(a.sin == std::sin(at_run_time));
    BOOST_TEST(a.cos == std::cos(at_run_time));
}

} // namespace

BOOST_AUTO_TEST_CASE(ring_nodes_as_the_trapezoid_places_them) {
    // Beyond the table's divisions (n = 512, 1024) the nodes between its entries fall back.
    for (int n = 1; n <= 1024; n *= 2) {
        for (int k = 0; k <= n; ++k) {
            check_equal_to_libm(pi * k / n);
            if (k < n) check_equal_to_libm(pi * (k + 0.5) / n); // the doubling's new nodes
        }
    }
}

BOOST_AUTO_TEST_CASE(other_angles_fall_back) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> angle(-4.0 * pi, 4.0 * pi);
    for (int i = 0; i < 2000; ++i)
        check_equal_to_libm(angle(rng));
    // Next to a node, and past either end of [0, pi].
    check_equal_to_libm(std::nextafter(pi / 4.0, 1.0));
    check_equal_to_libm(std::nextafter(pi, 4.0));
    check_equal_to_libm(-0.0);
    check_equal_to_libm(1e-300);
    const Azimuth nan = Azimuth::of_ring_node(std::numeric_limits<double>::quiet_NaN());
    BOOST_TEST(std::isnan(nan.sin));
    BOOST_TEST(std::isnan(nan.cos));
}

BOOST_AUTO_TEST_CASE(angle_addition) {
    const Azimuth a = Azimuth::of(0.7), b = Azimuth::of_ring_node(pi * 3.0 / 8.0);
    const Azimuth sum = Azimuth::sum(a, b), mirrored = Azimuth::sum(a, b.mirrored());
    BOOST_TEST(sum.sin == std::sin(0.7 + pi * 3.0 / 8.0), boost::test_tools::tolerance(1e-15));
    BOOST_TEST(sum.cos == std::cos(0.7 + pi * 3.0 / 8.0), boost::test_tools::tolerance(1e-15));
    BOOST_TEST(mirrored.sin == std::sin(0.7 - pi * 3.0 / 8.0), boost::test_tools::tolerance(1e-14));
    BOOST_TEST(mirrored.cos == std::cos(0.7 - pi * 3.0 / 8.0), boost::test_tools::tolerance(1e-15));
}

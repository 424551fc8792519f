// Interval arithmetic (interval.hpp): each operation's result holds the operation's value at
// every pair of points drawn from its operands, ends included, and is reached there (the ends of
// a sum, difference or product of intervals are values the operation takes at their ends).
#include "model/interval.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <functional>
#include <random>

using propload::Interval;

namespace {

Interval random_interval(std::mt19937& random) {
    std::uniform_real_distribution<double> end(-3.0, 3.0);
    const double a = end(random), b = end(random);
    return {std::min(a, b), std::max(a, b)};
}

// The least and greatest of op(x, y) over x in a, y in b, sampled on a grid with the ends.
Interval sampled(Interval a, Interval b, const std::function<double(double, double)>& op) {
    Interval range{1e300, -1e300};
    for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
            const double v =
                op(a.low + (a.high - a.low) * i / 20.0, b.low + (b.high - b.low) * j / 20.0);
            range = {std::min(range.low, v), std::max(range.high, v)};
        }
    }
    return range;
}

} // namespace

BOOST_AUTO_TEST_CASE(results_hold_every_value_and_are_reached) {
    std::mt19937 random(3);
    for (int k = 0; k < 2000; ++k) {
        const Interval a = random_interval(random), b = random_interval(random);
        const double w = std::uniform_real_distribution<double>(-2.0, 2.0)(random);
        const auto check = [](Interval result, Interval values) {
            BOOST_TEST(result.low <= values.low + 1e-12);
            BOOST_TEST(result.high >= values.high - 1e-12);
            BOOST_TEST(result.low >= values.low - 1e-12);
            BOOST_TEST(result.high <= values.high + 1e-12);
        };
        check(a + b, sampled(a, b, std::plus<>()));
        check(a - b, sampled(a, b, std::minus<>()));
        check(a * b, sampled(a, b, std::multiplies<>()));
        check(w * a, sampled(a, {0.0, 0.0}, [w](double x, double) { return w * x; }));
        check(propload::hull(a, b), {std::min(a.low, b.low), std::max(a.high, b.high)});
    }
}

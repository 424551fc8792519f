// A result with a value that is not finite never counts as converged (issue 13: eval --J 1e308
// gave CFx -inf with "converged": true), steady or unsteady, whatever the solve counts say.
#include "model/propeller.hpp"
#include "model/unsteady.hpp"

#include <boost/test/unit_test.hpp>

#include <limits>

using namespace propload;

BOOST_AUTO_TEST_CASE(steady_result_with_inf_or_nan_is_not_converged) {
    SteadyResult r;
    BOOST_TEST(r.converged()); // all zero, nothing failed
    for (const double bad :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
        for (std::size_t j = 0; j < 6; ++j) {
            SteadyResult damaged;
            damaged.coefficients[j] = bad;
            BOOST_TEST(!damaged.converged());
        }
    }
}

BOOST_AUTO_TEST_CASE(unsteady_result_with_a_non_finite_part_is_not_converged) {
    UnsteadyResult r;
    r.frequencies = {0.0, 1.0};
    r.derivatives.resize(2);
    BOOST_TEST(r.converged());
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.derivatives[1][4] = {0.0, nan}; // imaginary part only
    BOOST_TEST(!r.converged());
    r.derivatives[1][4] = {std::numeric_limits<double>::infinity(), 0.0};
    BOOST_TEST(!r.converged());
}

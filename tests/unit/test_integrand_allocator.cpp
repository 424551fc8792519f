// The integrators' allocator: a freed block of the size last freed is handed out again (but
// under AddressSanitizer, which must see every allocation), a block of another size never is,
// and vectors using it hold, copy and combine their values as with the standard allocator.
#include "model/integrand_allocator.hpp"
#include "model/load_vector.hpp"

#include <boost/test/unit_test.hpp>

#include <complex>
#include <vector>

using namespace propload;

BOOST_AUTO_TEST_CASE(freed_blocks_of_one_size_are_reused) {
    IntegrandAllocator<double> allocator;
    double* first = allocator.allocate(100);
    allocator.deallocate(first, 100);
    double* again = allocator.allocate(100);
    if (detail::keep_freed_blocks)
        BOOST_TEST(again == first);
    else
        BOOST_TEST_MESSAGE("AddressSanitizer: blocks are not kept");
    double* other = allocator.allocate(101);
    allocator.deallocate(again, 100);
    allocator.deallocate(other, 101); // the cache now keeps blocks of 101 only
    double* fresh = allocator.allocate(100); // another size: never the kept block of 101
    BOOST_TEST(fresh != other);
    allocator.deallocate(fresh, 100);
}

BOOST_AUTO_TEST_CASE(vectors_with_it_behave_as_standard_ones) {
    using Complex = std::complex<double>;
    std::vector<Complex, IntegrandAllocator<Complex>> a(50), b(50);
    std::vector<Complex> sa(50), sb(50);
    for (std::size_t j = 0; j < a.size(); ++j) {
        a[j] = sa[j] = Complex(0.1 * static_cast<double>(j), -1.0 / (1.0 + static_cast<double>(j)));
        b[j] = sb[j] = Complex(std::sqrt(static_cast<double>(j)), 0.25);
    }
    for (int round = 0; round < 3; ++round) { // through the kept blocks too
        const auto sum = 0.5 * (a + b);
        const auto reference = 0.5 * (sa + sb);
        const auto panel = simpson_panel(0.1, a, b, sum);
        const auto reference_panel = simpson_panel(0.1, sa, sb, reference);
        for (std::size_t j = 0; j < a.size(); ++j) {
            BOOST_TEST(sum[j] == reference[j]);
            BOOST_TEST(panel[j] == reference_panel[j]);
        }
        a = sum;
        sa = reference;
    }
}

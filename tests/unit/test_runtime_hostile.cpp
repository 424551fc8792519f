// The runtime's loaders on hostile rt-binary data, written here byte by byte from the layout in
// rt_binary.hpp (not with to_rt_binary): point counts that wrap, sizes that would allocate far
// more than the file holds, degenerate axes, values that are not finite, points not computed.
// Each must be refused with a message, quickly, and without touching memory it does not own.
#include "propload/runtime.h"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace {

class Bytes {
  public:
    template <class T>
    Bytes& put(T v) {
        const auto* p = reinterpret_cast<const unsigned char*>(&v);
        data.insert(data.end(), p, p + sizeof v);
        return *this;
    }
    // Header, then one table header; the caller appends the rest and calls finish().
    static Bytes table(std::uint32_t kind, std::uint32_t components,
                       const std::uint32_t (&sizes)[4]) {
        Bytes b;
        const char magic[8] = {'P', 'L', 'R', 'T', 'B', 'I', 'N', '\0'};
        b.data.assign(magic, magic + 8);
        b.put<std::uint32_t>(1).put<std::uint32_t>(0x01020304).put<std::uint64_t>(0);
        b.put<std::uint32_t>(1).put<std::uint32_t>(0);
        b.put(kind).put(components);
        for (const auto s : sizes)
            b.put(s);
        return b.put<std::uint32_t>(0);
    }
    std::vector<unsigned char> finish() {
        const std::uint64_t total = data.size() + 8;
        std::memcpy(data.data() + 16, &total, 8);
        std::uint64_t h = 1469598103934665603ull; // FNV-1a 64
        for (const unsigned char c : data) {
            h ^= c;
            h *= 1099511628211ull;
        }
        put(h);
        return data;
    }
    std::vector<unsigned char> data;
};

// A steady table over the given axis breakpoints, every point with status and values.
std::vector<unsigned char> steady(const std::vector<std::vector<double>>& axes, std::uint8_t status,
                                  double value) {
    const std::uint32_t sizes[4] = {
        static_cast<std::uint32_t>(axes[0].size()), static_cast<std::uint32_t>(axes[1].size()),
        static_cast<std::uint32_t>(axes[2].size()), static_cast<std::uint32_t>(axes[3].size())};
    Bytes b = Bytes::table(0, 6, sizes);
    for (const auto& a : axes)
        for (const double x : a)
            b.put(x);
    const std::size_t points = sizes[0] * sizes[1] * sizes[2] * sizes[3];
    for (std::size_t p = 0; p < points; ++p)
        b.put(status);
    while (b.data.size() % 8)
        b.put<std::uint8_t>(0);
    for (std::size_t i = 0; i < points * 6; ++i)
        b.put(value);
    return b.finish();
}

std::string refusal(const std::vector<unsigned char>& bytes) {
    propload_rt_table* t = nullptr;
    char err[512] = "";
    const int code = propload_rt_open_memory(bytes.data(), bytes.size(), 0, &t, err, sizeof err);
    propload_rt_close(t);
    return code == 2 ? std::string(err) : "accepted (code " + std::to_string(code) + ")";
}

const std::vector<double> two = {0.0, 1.0};

} // namespace

BOOST_AUTO_TEST_CASE(a_good_table_is_accepted) {
    // The generator of the hostile inputs is right: the same layout with sound contents opens.
    const auto bytes = steady({two, two, two, two}, 1, 0.5);
    propload_rt_table* t = nullptr;
    char err[256] = "";
    BOOST_REQUIRE_MESSAGE(
        propload_rt_open_memory(bytes.data(), bytes.size(), 0, &t, err, sizeof err) == 0, err);
    double c[6];
    BOOST_TEST(propload_rt_steady(t, 0.5, 0.5, 0.5, 0.5, c) == 0u);
    BOOST_TEST(c[0] == 0.5);
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(point_count_that_wraps_to_zero_is_refused) {
    // Four axes of 65536 points: 2^64 points, 0 in 64-bit arithmetic.
    const std::uint32_t sizes[4] = {65536, 65536, 65536, 65536};
    Bytes b = Bytes::table(0, 6, sizes);
    for (int a = 0; a < 4; ++a)
        for (int i = 0; i < 65536; ++i)
            b.put(static_cast<double>(i));
    const auto problem = refusal(b.finish());
    BOOST_TEST(problem.find("too large") != std::string::npos, problem);
}

BOOST_AUTO_TEST_CASE(sizes_beyond_the_file_allocate_nothing) {
    // 8 KB that declare 1e7 points (480 MB of values): refused before any allocation.
    const std::uint32_t sizes[4] = {100, 100, 100, 10};
    Bytes b = Bytes::table(0, 6, sizes);
    while (b.data.size() < 8192)
        b.put(static_cast<double>(b.data.size()));
    const auto problem = refusal(b.finish());
    BOOST_TEST(problem.find("truncated") != std::string::npos, problem);
    // An axis longer than the limit.
    const std::uint32_t long_axis[4] = {200000, 1, 1, 1};
    BOOST_TEST(refusal(Bytes::table(0, 6, long_axis).finish()).find("bad axis size") !=
               std::string::npos);
}

BOOST_AUTO_TEST_CASE(degenerate_axis_spacing_is_refused) {
    // Subnormal spacing: 1/width overflows, and a lookup at a breakpoint would compute NaN and
    // cast it to unsigned.
    const double tiny = std::numeric_limits<double>::denorm_min();
    for (const auto& axis : std::vector<std::vector<double>>{
             {0.0, tiny, 2 * tiny}, {1.0, std::nextafter(1.0, 2.0)}, {-1e308, 1e308}}) {
        const auto problem = refusal(steady({axis, two, two, two}, 1, 0.5));
        BOOST_TEST(problem.find("axis 0") != std::string::npos, problem);
    }
}

BOOST_AUTO_TEST_CASE(values_not_finite_and_points_not_computed_are_refused) {
    for (const double bad :
         {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::quiet_NaN()}) {
        const auto problem = refusal(steady({two, two, two, two}, 1, bad));
        BOOST_TEST(problem.find("not finite") != std::string::npos, problem);
    }
    const auto problem = refusal(steady({two, two, two, two}, 0, 0.5));
    BOOST_TEST(problem.find("not computed") != std::string::npos, problem);
}

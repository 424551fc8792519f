// The runtime on real tables made by the generator: the HDF5 form and the rt-binary form give
// the same answers bit for bit; no heap allocation after open (a counting operator new); no
// file access in a lookup (the file can be deleted after open); incomplete, foreign and
// damaged files refused with a message.
#include "io/case_file.hpp"
#include "propload/runtime.h"
#include "rt_binary.hpp"
#include "table/cross_flow_generator.hpp"
#include "table/grid_spec.hpp"
#include "table/table_generator.hpp"
#include "table_file.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

namespace {
std::atomic<long> allocations{0};
}

// The counting replacements of the global operator new and delete: every allocation, through
// malloc. GCC cannot see that they pair up, hence the pragma.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"

void* operator new(std::size_t size) {
    ++allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
    return operator new(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    ++allocations;
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
    return operator new(size, tag);
}
void operator delete(void* p) noexcept {
    std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
    std::free(p);
}
void operator delete[](void* p) noexcept {
    std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    std::free(p);
}

using namespace propload;

namespace {

const std::filesystem::path work =
    std::filesystem::temp_directory_path() / "propload_test_runtime_tables";

std::string generated_table(const GridSpec& grid, const std::string& name) {
    std::filesystem::create_directories(work);
    const auto path = (work / name).string();
    TableProvenance p;
    p.case_sha256 = "test";
    GenerateSettings s;
    s.progress = false;
    s.error_samples = 4;
    generate_table(test::bundled_case("thesis_listing31"), grid, path, p, s);
    return path;
}

std::string small_table() {
    static const std::string path = generated_table(
        read_grid_spec(test::source_path("tables/thesis_listing31_small.grid.xml")), "small.h5");
    return path;
}

} // namespace

BOOST_AUTO_TEST_CASE(hdf5_and_rt_binary_agree) {
    rt::TableSet set;
    BOOST_REQUIRE_EQUAL(rt::load_table_file(small_table(), set), "");
    const auto bytes = rt::to_rt_binary(set);
    const auto bin = (work / "small.bin").string();
    std::ofstream(bin, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<long>(bytes.size()));
    propload_rt_table *h = nullptr, *b = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(small_table().c_str(), &h, err, sizeof err) == 0, err);
    BOOST_REQUIRE_MESSAGE(propload_rt_open(bin.c_str(), &b, err, sizeof err) == 0, err);
    for (double J = 0.55; J < 1.25; J += 0.07) {
        for (double alpha = -0.02; alpha < 0.2; alpha += 0.03) {
            double ch[6], cb[6], rh[6], ih[6], rb[6], ib[6];
            BOOST_TEST(propload_rt_steady(h, J, 0.4, alpha, 0.03, ch) ==
                       propload_rt_steady(b, J, 0.4, alpha, 0.03, cb));
            BOOST_TEST(std::memcmp(ch, cb, sizeof ch) == 0);
            propload_rt_unsteady(h, PROPLOAD_RT_WRT_BETA, J, 0.4, alpha, 1.3, rh, ih);
            propload_rt_unsteady(b, PROPLOAD_RT_WRT_BETA, J, 0.4, alpha, 1.3, rb, ib);
            BOOST_TEST(std::memcmp(rh, rb, sizeof rh) == 0);
            BOOST_TEST(std::memcmp(ih, ib, sizeof ih) == 0);
        }
    }
    propload_rt_close(h);
    propload_rt_close(b);
}

BOOST_AUTO_TEST_CASE(no_allocation_and_no_file_access_after_open) {
    const auto copy = (work / "to_delete.h5").string();
    std::filesystem::copy_file(small_table(), copy,
                               std::filesystem::copy_options::overwrite_existing);
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(copy.c_str(), &t, err, sizeof err) == 0, err);
    std::filesystem::remove(copy); // lookups must not need the file
    double c[6], re[6], im[6], values[16];
    double J[3] = {0.7, 0.8, 0.9}, p[3] = {0.4, 0.4, 0.45}, a[3] = {0.0, 0.05, 0.1},
           b[3] = {0.0, 0.0, 0.02};
    double batch[18];
    unsigned flags[3];
    propload_rt_hint hint{};
    const long before = allocations.load();
    unsigned any = 0;
    for (int k = 0; k < 1000; ++k) {
        any |= propload_rt_steady(t, 0.6 + 0.0005 * k, 0.4, 0.05, 0.01, c);
        any |= propload_rt_steady_hinted(t, &hint, 0.6 + 0.0005 * k, 0.4, 0.05, 0.01, c);
        any |= propload_rt_unsteady(t, k % 2, 0.9, 0.4, 0.05, 0.001 * k, re, im);
        any |= propload_rt_steady_batch(t, 3, J, p, a, b, batch, flags);
        propload_rt_axis(t, 0, 2, values, 16);
        propload_rt_dimensional(c, 1.225, 20.0, 3.25, c);
    }
    BOOST_TEST(allocations.load() == before);
    BOOST_TEST(any == 0u);
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(no_allocation_in_the_lookups_of_format_2) {
    static const std::string path = [] {
        std::filesystem::create_directories(work);
        const auto out = (work / "cross_flow.h5").string();
        TableProvenance p;
        GenerateSettings s;
        s.progress = false;
        s.achieved_error_points = 0;
        generate_cross_flow_table(
            test::bundled_case("thesis_listing31"),
            read_grid_spec(test::source_path("tests/data/cross_flow_small.grid.xml")), out, p, s);
        return out;
    }();
    propload_rt_table* t = nullptr;
    char err[512];
    BOOST_REQUIRE_MESSAGE(propload_rt_open(path.c_str(), &t, err, sizeof err) == 0, err);
    double c[6], ar[6], ai[6], br[6], bi[6], batch[18];
    const double p[3] = {0.4, 0.4, 0.45}, u[3] = {20.0, 25.0, 30.0}, v[3] = {-3.0, 0.0, 4.0},
                 w[3] = {5.0, 1.0, -2.0}, n[3] = {40.0, 40.0, 41.0};
    unsigned flags[3];
    propload_rt_hint hint{};
    const long before = allocations.load();
    unsigned any = 0;
    for (int k = 0; k < 1000; ++k) {
        const double alpha = -0.6 + 0.0012 * k, beta = 0.3 - 0.0006 * k;
        any |= propload_rt_steady(t, 0.9, 0.4, alpha, beta, c);
        any |= propload_rt_steady_velocity(t, 0.4, 30.0, 10.0 * beta, 10.0 * alpha, 40.0, 1.0, c);
        any |= propload_rt_steady_velocity_hinted(t, &hint, 0.4, 30.0, 2.0, -3.0, 40.0, 1.0, c);
        any |= propload_rt_steady_velocity_batch(t, 3, p, u, v, w, n, 1.0, batch, flags);
        any |=
            propload_rt_unsteady_derivatives(t, 0.9, 0.4, alpha, beta, 0.001 * k, ar, ai, br, bi);
        propload_rt_body_axes(c, c);
    }
    BOOST_TEST(allocations.load() == before);
    BOOST_TEST(any == 0u);
    propload_rt_close(t);
}

BOOST_AUTO_TEST_CASE(incomplete_foreign_and_damaged_files_are_refused) {
    char err[512];
    propload_rt_table* t = nullptr;
    // Incomplete: a table created but never filled.
    auto grid = read_grid_spec(test::source_path("tables/thesis_listing31_small.grid.xml"));
    const auto incomplete = (work / "incomplete.h5").string();
    {
        TableProvenance p;
        TableWriter::create(incomplete, grid, p).close();
    }
    BOOST_TEST(propload_rt_open(incomplete.c_str(), &t, err, sizeof err) != 0);
    BOOST_TEST(std::string(err).find("incomplete table") != std::string::npos);
    // Truncated.
    const auto truncated = (work / "truncated.h5").string();
    {
        std::ifstream in(small_table(), std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(truncated, std::ios::binary) << bytes.substr(0, bytes.size() / 3);
    }
    BOOST_TEST(propload_rt_open(truncated.c_str(), &t, err, sizeof err) != 0);
    BOOST_TEST_MESSAGE("truncated: " << err);
    // Foreign: not a table at all.
    const auto foreign = (work / "foreign.txt").string();
    std::ofstream(foreign) << "x y z\n1 2 3\n";
    BOOST_TEST(propload_rt_open(foreign.c_str(), &t, err, sizeof err) != 0);
    BOOST_TEST(std::string(err).find("neither a propload HDF5 table nor an rt-binary table") !=
               std::string::npos);
    BOOST_TEST(t == nullptr);
}

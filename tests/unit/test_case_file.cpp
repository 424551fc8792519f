// Case and polar files: the bundled cases read as their sources describe them, and bad input
// is refused with the file, the line and the field in the message (the CLI tests check exit code
// 2).
#include "io/input_error.hpp"
#include "io/polar_file.hpp"
#include "test_support.hpp"

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace propload;

namespace {

void expect_error(const std::string& file, const std::string& fragment) {
    try {
        read_case_file(test::source_path("tests/data/bad/" + file));
        BOOST_ERROR(file << " was accepted");
    } catch (const InputError& e) {
        const std::string message = e.what();
        BOOST_TEST_CONTEXT(message) {
            BOOST_TEST(message.find(fragment) != std::string::npos);
        }
    }
}

} // namespace

BOOST_AUTO_TEST_CASE(bundled_cases_match_their_sources) {
    const auto& navy = test::bundled_case("navy5868-9").geometry();
    BOOST_TEST(navy.blade_count == 3);
    BOOST_TEST(navy.tip_radius_m == 1.524, boost::test_tools::tolerance(1e-12)); // 5 ft
    // geometry_5868-9.csv: beta_rel = 0 at r/R = 0.75, c/R = 0.1228 there.
    BOOST_TEST(std::abs(navy.twist_at(0.75 * 1.524)) < 1e-9);
    BOOST_TEST(navy.chord_at(0.75 * 1.524) == 0.1228 * 1.524, boost::test_tools::tolerance(1e-9));
    const auto& thesis = test::bundled_case("thesis_listing31").geometry();
    BOOST_TEST(thesis.blade_count == 4);
    BOOST_TEST(thesis.twist_at(0.316) == 31.36172 * test::deg,
               boost::test_tools::tolerance(1e-9)); // Listing 3.1
    BOOST_TEST(thesis.chord_at(1.625) == 0.03, boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(bad_case_files_are_refused_with_location) {
    expect_error("malformed.xml", "malformed.xml:10: malformed XML");
    expect_error("missing_attribute.xml",
                 "missing_attribute.xml:2: <PropGeometry>: missing attribute 'tipRadius'");
    expect_error("missing_polar.xml", "nonexistent.polar: cannot open polar file");
    expect_error("short_polar.xml",
                 "polar covers [-12, 20] deg; the solver needs at least [-90, 90] deg");
    expect_error("non_monotonic.xml",
                 "non_monotonic.xml:6: ChordTable: first column must increase strictly");
    expect_error("nan_in_table.xml",
                 "nan_in_table.xml:9: TwistTable: 'nan' is not a finite number");
    expect_error("hub_beyond_tip.xml", "hubRadius must be smaller than tipRadius");
    expect_error("zero_blades.xml", "bladeCount must be a whole number from 1 to 64");
    expect_error("nothere.xml", "cannot open case file");
    BOOST_CHECK_NO_THROW(read_case_file(test::source_path("tests/data/bad/good.xml")));
}

BOOST_AUTO_TEST_CASE(bad_polar_files_are_refused_with_location) {
    const auto path = test::source_path("tests/data/bad/non_monotonic.polar");
    try {
        read_polar_file(path, PolarCoverage::any);
        BOOST_ERROR("non-monotonic polar accepted");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("non_monotonic.polar:4: alpha_deg") !=
                   std::string::npos);
    }
    BOOST_CHECK_THROW(read_polar_file(test::source_path("tests/data/bad/short.polar")), InputError);
    BOOST_CHECK_NO_THROW(
        read_polar_file(test::source_path("tests/data/bad/short.polar"), PolarCoverage::any));
}

namespace {

// A blade table as NACA reports give it: 0.2 R to 0.975 R, the hub at 0.15 R (issue 13 item 9).
std::string naca_report_case(const std::string& span_attribute) {
    const auto directory = std::filesystem::temp_directory_path() / "propload_test_case_file";
    std::filesystem::create_directories(directory);
    std::filesystem::copy_file(test::source_path("tests/data/bad/good_polar.polar"),
                               directory / "good_polar.polar",
                               std::filesystem::copy_options::overwrite_existing);
    const auto path = (directory / ("naca" + span_attribute.substr(0, 6) + ".xml")).string();
    std::ofstream(path) << "<Propeller name=\"report\">\n"
                           "  <PropGeometry bladeCount=\"3\" hubRadius=\"0.15\" tipRadius=\"1.0\" "
                           "radialCoordinate=\"rOverR\" "
                        << span_attribute
                        << ">\n"
                           "    <ChordTable>\n      0.2 0.10\n      0.9 0.01\n      0.975 0.001\n"
                           "    </ChordTable>\n"
                           "    <TwistTable>\n      0.2 40\n      0.975 10\n    </TwistTable>\n"
                           "  </PropGeometry>\n  <AirfoilSet>\n"
                           "    <CoefTable ndr=\"0.0\" fileName=\"good_polar.polar\"/>\n"
                           "  </AirfoilSet>\n</Propeller>\n";
    return path;
}

} // namespace

BOOST_AUTO_TEST_CASE(blade_tables_short_of_hub_and_tip_are_extended_linearly) {
    const auto c = read_case_file(naca_report_case(""));
    const auto& g = c.propeller.geometry();
    // At the hub (r/R 0.15): the line through the first two rows, 0.2 -> 0.10 and 0.9 -> 0.01.
    const double chord_slope = (0.01 - 0.10) / (0.9 - 0.2);
    BOOST_TEST(g.chord_at(0.15) == 0.10 + chord_slope * (0.15 - 0.2),
               boost::test_tools::tolerance(1e-12));
    // At the tip the line through the last two rows falls below zero: clamped at 0.
    BOOST_TEST(0.001 + (0.001 - 0.01) / (0.975 - 0.9) * (1.0 - 0.975) < 0.0);
    BOOST_TEST(g.chord_at(1.0) == 0.0);
    const double twist_slope = (10.0 - 40.0) / (0.975 - 0.2);
    BOOST_TEST(g.twist_at(1.0) == (10.0 + twist_slope * 0.025) * test::deg,
               boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.twist_at(0.15) == (40.0 - twist_slope * 0.05) * test::deg,
               boost::test_tools::tolerance(1e-12));
    // The given rows are kept.
    BOOST_TEST(g.chord_at(0.2) == 0.10, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(g.twist_at(0.975) == 10.0 * test::deg, boost::test_tools::tolerance(1e-12));
    // One warning per table, naming the span given.
    BOOST_REQUIRE_EQUAL(c.warnings.size(), 2u);
    BOOST_TEST(c.warnings[0].find(":3: ChordTable covers r/R 0.2 to 0.975 only") !=
                   std::string::npos,
               c.warnings[0]);
    BOOST_TEST(c.warnings[1].find(":8: TwistTable covers r/R 0.2 to 0.975 only") !=
                   std::string::npos,
               c.warnings[1]);
    // And the propeller computes.
    BOOST_TEST(c.propeller.steady({0.5, 0.0, 0.0, 0.0}).converged());
}

BOOST_AUTO_TEST_CASE(strict_geometry_span_refuses_short_tables) {
    try {
        read_case_file(naca_report_case("geometrySpan=\"strict\""));
        BOOST_ERROR("a table short of hub and tip was accepted in strict mode");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find(":3: ChordTable: the table must span the blade") !=
                       std::string::npos,
                   e.what());
    }
    // The same without the attribute, strict by the reader's argument (--strict-geometry).
    BOOST_CHECK_THROW(read_case_file(naca_report_case(""), true), InputError);
    // Tables that span the blade give no warning.
    for (const char* name : {"navy5868-9", "thesis_listing31", "beaver"})
        BOOST_TEST(read_case_file(test::source_path(std::string("cases/") + name + "/case.xml"))
                       .warnings.empty());
}

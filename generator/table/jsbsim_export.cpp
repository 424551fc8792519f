#include "jsbsim_export.hpp"

#include "../io/input_error.hpp"
#include "../io/text_file.hpp"
#include "../io/xml_document.hpp"
#include "../model/angle.hpp"
#include "../model/propeller.hpp"
#include "table_file.hpp"
#include "table_inspector.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <vector>

namespace propload {

namespace {

constexpr double feet_per_metre = 1.0 / 0.3048;
constexpr double slug_ft2_per_kg_m2 = 1.0 / (14.59390294 * 0.3048 * 0.3048);
constexpr double pi = std::numbers::pi;

std::string number(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", value);
    return text;
}

// Text for an XML comment, which must not hold "--".
std::string comment_text(std::string text) {
    for (std::size_t at; (at = text.find("--")) != std::string::npos;)
        text.replace(at, 2, "- -");
    return text;
}

// What the export needs of a table: the steady table, its axes, and the propeller's size.
struct ExportSource {
    rt::TableSet set;
    const rt::LookupTable* steady = nullptr;
    std::vector<double> J, pitch_rad, alpha_rad; // alpha: the inclinations exported
    bool cross_flow = false;                     // format 2 (wind_frame.hpp)
    double blade_angle_at_zero_pitch_rad = 0.0;
    double diameter_m = 0.0;
    int blade_count = 0;
};

ExportSource read_source(const std::string& path) {
    ExportSource s;
    if (const auto problem = rt::load_table_file(path, s.set); !problem.empty())
        throw InputError(problem);
    s.steady = s.set.get(rt::TableKind::steady);
    if (!s.steady) throw InputError(path + ": holds no steady table");
    s.J = s.steady->axes[0].breakpoints();
    s.pitch_rad = s.steady->axes[1].breakpoints();
    s.cross_flow = s.set.frame == rt::TableFrame::cross_flow;
    if (s.cross_flow) {
        // Format 2: J_axial is J at alpha = 0; the inclinations every 2.5 deg up to the
        // largest J_cross / J_axial the table covers at the largest J (90 deg at most).
        const auto& cross = s.steady->axes[2].breakpoints();
        const double widest = std::atan2(cross.back(), s.J.back());
        for (int k = 0; k * 2.5 * deg <= widest + 1e-12; ++k)
            s.alpha_rad.push_back(k * 2.5 * deg);
        if (s.alpha_rad.size() < 2)
            throw InputError(path + ": the J_cross axis must reach beyond 0 (the inclined-flow "
                                    "tables)");
    } else {
        s.alpha_rad = s.steady->axes[2].breakpoints();
    }
    const auto& beta = s.steady->axes[3].breakpoints();
    if (!s.cross_flow && (s.alpha_rad.front() > 0.0 || s.alpha_rad.back() <= 0.0 ||
                          beta.front() > 0.0 || beta.back() < 0.0)) {
        throw InputError(path + ": the alpha axis must include 0 and a positive value, and the "
                                "beta axis 0 (the axial slice and the inclined-flow tables)");
    }
    const auto summary = summarise_table(path);
    s.blade_angle_at_zero_pitch_rad = summary.blade_angle_075R_at_zero_pitch_rad;
    const auto doc =
        XmlDocument::from_text(path + " (attribute case_xml)", summary.case_xml, "Propeller");
    const XmlElement* geometry = doc.child(doc.root(), "PropGeometry");
    s.diameter_m = 2.0 * doc.number(geometry, "tipRadius");
    s.blade_count = static_cast<int>(doc.number(geometry, "bladeCount"));
    return s;
}

// At beta = 0 and alpha >= 0, format 2's reference frame itself: no rotation.
LoadVector<double> steady_at(const ExportSource& s, double J, double pitch, double alpha) {
    const double angles[4] = {J, pitch, alpha, 0.0};
    const double cross_flow[3] = {J * std::cos(alpha), pitch, J * std::sin(alpha)};
    LoadVector<double> c{};
    s.steady->evaluate(s.cross_flow ? cross_flow : angles, c.data(), false, nullptr);
    return c;
}

double blade_angle_deg(const ExportSource& s, double pitch_rad) {
    return (pitch_rad + s.blade_angle_at_zero_pitch_rad) / deg;
}

// A table over J (rows) and blade angle (columns), FGTable's 2-D layout.
template <class Cell>
std::string table_data(const ExportSource& s, const std::string& indent, Cell cell) {
    std::string text = indent + "     ";
    for (const double p : s.pitch_rad)
        text += " " + number(blade_angle_deg(s, p));
    text += "\n";
    for (std::size_t i = 0; i < s.J.size(); ++i) {
        text += indent + number(s.J[i]);
        for (std::size_t j = 0; j < s.pitch_rad.size(); ++j)
            text += " " + number(cell(i, j));
        text += "\n";
    }
    return text;
}

std::string propeller_xml(const ExportSource& s, const std::string& table_path,
                          const JsbsimExportSettings& settings) {
    const auto coefficient = [&s](auto naca) {
        return [&s, naca](std::size_t i, std::size_t j) {
            return naca(steady_at(s, s.J[i], s.pitch_rad[j], 0.0));
        };
    };
    std::string x = "<?xml version=\"1.0\"?>\n<!-- Written by `propload export` (format jsbsim) "
                    "from " +
                    comment_text(table_path) +
                    ".\n     C_THRUST = T/(rho n^2 D^4) = (pi^3/8) CFx and C_POWER = P/(rho n^3 "
                    "D^5) = -(pi^4/8) CMx\n     at alpha = beta = 0, over J = V/(nD) (rows) and "
                    "the blade angle at 0.75 R in deg (columns).\n     ixx is not in the table "
                    "(option ixx-kgm2 of the export). -->\n";
    x += "<propeller name=\"" + settings.name + "\" version=\"1.1\">\n";
    x +=
        "  <ixx unit=\"SLUG*FT2\"> " + number(settings.ixx_kgm2 * slug_ft2_per_kg_m2) + " </ixx>\n";
    x += "  <diameter unit=\"IN\"> " + number(s.diameter_m * feet_per_metre * 12.0) +
         " </diameter>\n";
    x += "  <numblades> " + std::to_string(s.blade_count) + " </numblades>\n";
    x += "  <minpitch> " + number(blade_angle_deg(s, s.pitch_rad.front())) + " </minpitch>\n";
    x += "  <maxpitch> " + number(blade_angle_deg(s, s.pitch_rad.back())) + " </maxpitch>\n";
    x += "  <constspeed> 0 </constspeed>\n";
    x += "  <table name=\"C_THRUST\" type=\"internal\">\n    <tableData>\n" +
         table_data(s, "      ", coefficient(naca_thrust_coefficient)) +
         "    </tableData>\n  </table>\n";
    x += "  <table name=\"C_POWER\" type=\"internal\">\n    <tableData>\n" +
         table_data(s, "      ", coefficient(naca_power_coefficient)) +
         "    </tableData>\n  </table>\n";
    x += "</propeller>\n";
    return x;
}

// JSBSim function elements, written as nested text.
std::string property(const std::string& name) {
    return "<property>" + name + "</property>";
}
std::string value(double v) {
    return "<value>" + number(v) + "</value>";
}
std::string op(const std::string& name, const std::vector<std::string>& arguments) {
    std::string text = "<" + name + ">";
    for (const auto& a : arguments)
        text += " " + a;
    return text + " </" + name + ">";
}
std::string named_function(const std::string& name, const std::string& body) {
    return "  <function name=\"" + name + "\">\n    " + body + "\n  </function>\n";
}

std::string inclined_flow_xml(const ExportSource& s, const std::string& table_path,
                              const JsbsimExportSettings& settings) {
    const std::string engine = "propulsion/engine[" + std::to_string(settings.engine) + "]";
    const std::string own = "propload/engine[" + std::to_string(settings.engine) + "]";
    const std::string alpha = property("aero/alpha-rad"), beta = property("aero/beta-rad");
    const double D_ft = s.diameter_m * feet_per_metre;

    // Inclination breakpoints: 0 and the table's positive alpha breakpoints.
    std::vector<double> inclinations{0.0};
    for (const double a : s.alpha_rad) {
        if (a > 0.0) inclinations.push_back(a);
    }
    const double first = inclinations[1];

    std::string x = "<?xml version=\"1.0\"?>\n<!-- Written by `propload export` (format jsbsim) "
                    "from " +
                    comment_text(table_path) + R"(.
     The in-plane loads of inclined flow for the propeller of engine )" +
                    std::to_string(settings.engine) + R"( (README, "Using propload in JSBSim").
     For sense )" + std::to_string(settings.sense) +
                    R"( (1: clockwise seen from behind, as propload's; -1: its mirror image, whose
     loads at (alpha, beta) are propload's at (alpha, -beta) with CFy and CMz of opposite sign).
     Assumes: the propeller axis is the body x axis, the flow at the propeller is the flow at the
     CG (aero/alpha-rad, aero/beta-rad).
     inclination = acos(cos(alpha) cos(beta)); J = advance-ratio / cos(inclination) (propload's J
     uses the whole airspeed, FGPropeller's the axial part). In propload's frame (x forward, y left,
     z up) the loads at (alpha, beta) are those at (inclination, 0) turned about x onto the
     cross-flow (up = cos(beta) sin(alpha), side = sin(beta)); the tables hold each in-plane
     coefficient at (J, blade angle, inclination) divided by sin(inclination) (at 0: the slope of
     the first cell). Body frame (x forward, y right, z down): Y = -Fy, Z = -Fz, M = -My, N = -Mz.
     F = CF (pi^3/8) rho n^2 D^4, M = CM (pi^3/16) rho n^2 D^5. -->
<external_reactions>
)";
    const std::string cos_inclination = own + "/cos-inclination";
    x += named_function(cos_inclination, op("product", {op("cos", {alpha}), op("cos", {beta})}));
    x += named_function(own + "/inclination-rad", op("acos", {property(cos_inclination)}));
    x += named_function(own + "/J", op("quotient", {property(engine + "/advance-ratio"),
                                                    property(cos_inclination)}));
    x += named_function(own + "/crossflow-up",
                        op("product", {op("cos", {beta}), op("sin", {alpha})}));
    // A propeller of sense -1 is the mirror image (y -> -y) of propload's: its loads at (alpha,
    // beta) are those at (alpha, -beta) with CFy, CMx and CMz of opposite sign.
    const auto mirror = [&settings](const std::string& f) {
        return settings.sense < 0 ? op("product", {value(-1.0), f}) : f;
    };
    x += named_function(own + "/crossflow-side", mirror(op("sin", {beta})));
    const std::string rpm = property(engine + "/propeller-rpm");
    const std::string rho = property("atmosphere/rho-slugs_ft3");
    x += named_function(
        own + "/force-scale-lbs",
        op("product", {value(std::pow(pi, 3) / 8.0 * std::pow(D_ft, 4) / 3600.0), rho, rpm, rpm}));
    x += named_function(
        own + "/moment-scale-lbsft",
        op("product", {value(std::pow(pi, 3) / 16.0 * std::pow(D_ft, 5) / 3600.0), rho, rpm, rpm}));

    // Per unit cross-flow: CFy CFz CMy CMz at (J, pitch, inclination, 0) / sin(inclination).
    const std::size_t components[4] = {1, 2, 4, 5};
    for (const std::size_t c : components) {
        std::string t = "<table>\n      <independentVar lookup=\"row\">" + own +
                        "/J</independentVar>\n      <independentVar lookup=\"column\">" + engine +
                        "/blade-angle</independentVar>\n      <independentVar lookup=\"table\">" +
                        own + "/inclination-rad</independentVar>\n";
        for (const double e : inclinations) {
            t +=
                "      <tableData breakPoint=\"" + number(e) + "\">\n" +
                table_data(s, "        ",
                           [&](std::size_t i, std::size_t j) {
                               return e > 0.0
                                          ? steady_at(s, s.J[i], s.pitch_rad[j], e)[c] / std::sin(e)
                                          : steady_at(s, s.J[i], s.pitch_rad[j], first)[c] / first;
                           }) +
                "      </tableData>\n";
        }
        t += "    </table>";
        x += named_function(own + "/" + load_component_names[c] + "-per-crossflow", t);
    }
    const std::string up = property(own + "/crossflow-up"),
                      side = property(own + "/crossflow-side");
    const auto per = [&own](const char* name) {
        return property(own + "/" + name + "-per-crossflow");
    };
    // Turned onto the cross-flow: C_y = T_y up + T_z side, C_z = T_z up - T_y side; for sense -1
    // (side of the mirror image) CFy and CMz change sign.
    const auto turned_y = [&](const char* y, const char* z) {
        return op("sum", {op("product", {per(y), up}), op("product", {per(z), side})});
    };
    const auto turned_z = [&](const char* y, const char* z) {
        return op("difference", {op("product", {per(z), up}), op("product", {per(y), side})});
    };
    x += named_function(own + "/CFy", mirror(turned_y("CFy", "CFz")));
    x += named_function(own + "/CFz", turned_z("CFy", "CFz"));
    x += named_function(own + "/CMy", turned_y("CMy", "CMz"));
    x += named_function(own + "/CMz", mirror(turned_z("CMy", "CMz")));
    const auto& h = settings.hub_location_m;
    const std::string location = "    <location unit=\"M\"> <x> " + number(h[0]) + " </x> <y> " +
                                 number(h[1]) + " </y> <z> " + number(h[2]) + " </z> </location>\n";
    const auto reaction = [&](const char* kind, const char* name, const char* coefficient,
                              const char* scale, const char* axis, bool located) {
        const std::string direction =
            std::string(axis) == "y" ? "<x>0</x> <y>1</y> <z>0</z>" : "<x>0</x> <y>0</y> <z>1</z>";
        return std::string("  <") + kind + " name=\"" + settings.name + "-" + name +
               "\" frame=\"BODY\">\n    <function> " +
               op("product",
                  {value(-1.0), property(own + "/" + coefficient), property(own + "/" + scale)}) +
               " </function>\n" + (located ? location : "") + "    <direction> " + direction +
               " </direction>\n  </" + kind + ">\n";
    };
    x += reaction("force", "side-force", "CFy", "force-scale-lbs", "y", true);
    x += reaction("force", "normal-force", "CFz", "force-scale-lbs", "z", true);
    x += reaction("moment", "pitching-moment", "CMy", "moment-scale-lbsft", "y", false);
    x += reaction("moment", "yawing-moment", "CMz", "moment-scale-lbsft", "z", false);
    x += "</external_reactions>\n";
    return x;
}

} // namespace

JsbsimExportFiles export_jsbsim(const std::string& table_path, const std::string& out_dir,
                                const JsbsimExportSettings& settings) {
    const auto source = read_source(table_path);
    std::error_code error;
    std::filesystem::create_directories(out_dir, error);
    if (error) throw InputError(out_dir + ": cannot create the directory: " + error.message());
    JsbsimExportFiles files{out_dir + "/" + settings.name + ".xml",
                            out_dir + "/" + settings.name + "_inclined_flow.xml"};
    write_text_file_atomically(files.propeller, propeller_xml(source, table_path, settings));
    write_text_file_atomically(files.inclined_flow,
                               inclined_flow_xml(source, table_path, settings));
    return files;
}

} // namespace propload

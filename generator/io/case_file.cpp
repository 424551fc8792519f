#include "case_file.hpp"
#include "../model/angle.hpp"

#include "input_error.hpp"
#include "number_table.hpp"
#include "polar_file.hpp"

#include "xml_document.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>

namespace propload {

namespace {

struct BladeTableOptions {
    bool r_over_r;
    double hub_ratio;
    double scale; // to SI
    bool chord;   // positive values; clamped at 0 where extended
    bool strict;  // refuse a table that does not span the blade
};

NumberTable blade_rows(const XmlDocument& doc, const XmlElement* node, const std::string& field) {
    auto t = parse_number_table(doc.content(node), {2, 2}, doc.path(), XmlDocument::line_of(node),
                                field);
    if (t.rows.size() < 2) doc.fail(node, field + ": at least 2 rows are needed");
    require_increasing_first_column(t, doc.path(), field);
    return t;
}

// The value at ndr `to` on the line through the first two (or last two) rows.
double linear_extension(const std::vector<double>& ndr, const std::vector<double>& value,
                        bool at_hub, double to) {
    const std::size_t a = at_hub ? 0 : ndr.size() - 1, b = at_hub ? 1 : ndr.size() - 2;
    return value[a] + (value[b] - value[a]) / (ndr[b] - ndr[a]) * (to - ndr[a]);
}

// Converts the table's radial column to ndr. A table that does not reach the hub or the tip
// (NACA reports give 0.2 R to 0.975 R) is extended linearly to them, chord clamped at 0, with a
// warning; with geometrySpan="strict" it is refused.
CubicSpline blade_table(const XmlDocument& doc, const XmlElement* node, const std::string& field,
                        const BladeTableOptions& o, std::vector<std::string>& warnings) {
    const auto t = blade_rows(doc, node, field);
    std::vector<double> ndr, value;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        const double coordinate = t.rows[i][0];
        ndr.push_back(o.r_over_r ? (coordinate - o.hub_ratio) / (1.0 - o.hub_ratio) : coordinate);
        if (o.chord && !(t.rows[i][1] > 0.0)) {
            throw InputError(located(doc.path(), t.lines[i], field + ": chord must be positive"));
        }
        value.push_back(t.rows[i][1] * o.scale);
    }
    constexpr double slack = 1e-6;
    const bool short_at_hub = ndr.front() > slack, short_at_tip = ndr.back() < 1.0 - slack;
    if (!short_at_hub && !short_at_tip) return CubicSpline(ndr, value);
    const std::string span = o.r_over_r ? ", r/R from hubRadius/tipRadius to 1" : std::string();
    if (o.strict)
        doc.fail(node, field + ": the table must span the blade from hub to tip (ndr 0 to 1" +
                           span +
                           ") in strict mode (geometrySpan=\"strict\" or --strict-geometry)");
    const auto clamped = [&](double v) { return o.chord ? std::max(v, 0.0) : v; };
    if (short_at_hub) {
        const double v = clamped(linear_extension(ndr, value, true, 0.0));
        ndr.insert(ndr.begin(), 0.0);
        value.insert(value.begin(), v);
    }
    if (short_at_tip) {
        const double v = clamped(linear_extension(ndr, value, false, 1.0));
        ndr.push_back(1.0);
        value.push_back(v);
    }
    char given[160];
    std::snprintf(given, sizeof given, "%s covers %s %g to %g only", field.c_str(),
                  o.r_over_r ? "r/R" : "ndr", t.rows.front()[0], t.rows.back()[0]);
    warnings.push_back(located(doc.path(), XmlDocument::line_of(node),
                               std::string(given) + ": extended linearly to the hub and the tip" +
                                   (o.chord ? " (chord clamped at 0)" : "") +
                                   "; geometrySpan=\"strict\" refuses such tables"));
    return CubicSpline(ndr, value);
}

} // namespace

CaseFile read_case_file(const std::string& path, bool strict_geometry) {
    const XmlDocument reader(path, "Propeller", "case file");
    const XmlElement* root = reader.root();
    const std::string name = reader.attribute(root, "name");

    const XmlElement* geometry_node = reader.child(root, "PropGeometry");
    BladeGeometry geometry;
    const double blades = reader.number(geometry_node, "bladeCount");
    if (!(blades >= 1.0) || blades != std::floor(blades) || blades > 64) {
        reader.fail(geometry_node, "bladeCount must be a whole number from 1 to 64");
    }
    geometry.blade_count = static_cast<int>(blades);
    geometry.hub_radius_m = reader.number(geometry_node, "hubRadius");
    geometry.tip_radius_m = reader.number(geometry_node, "tipRadius");
    if (!(geometry.hub_radius_m > 0.0))
        reader.fail(geometry_node, "hubRadius must be positive (metres)");
    if (geometry.tip_radius_m > max_tip_radius_m)
        reader.fail(geometry_node, "tipRadius must not exceed 50 (metres)");
    if (!(geometry.tip_radius_m > geometry.hub_radius_m)) {
        reader.fail(geometry_node, "hubRadius must be smaller than tipRadius");
    }
    const std::string coordinate = reader.attribute(geometry_node, "radialCoordinate", "ndr");
    if (coordinate != "ndr" && coordinate != "rOverR") {
        reader.fail(geometry_node,
                    "radialCoordinate must be 'ndr' or 'rOverR', not '" + coordinate + "'");
    }
    const bool r_over_r = coordinate == "rOverR";
    const double hub_ratio = geometry.hub_radius_m / geometry.tip_radius_m;
    const std::string span = reader.attribute(geometry_node, "geometrySpan", "extend");
    if (span != "extend" && span != "strict")
        reader.fail(geometry_node, "geometrySpan must be 'extend' or 'strict', not '" + span + "'");
    const bool strict = strict_geometry || span == "strict";
    std::vector<std::string> warnings;
    geometry.chord_m = blade_table(reader, reader.child(geometry_node, "ChordTable"), "ChordTable",
                                   {r_over_r, hub_ratio, 1.0, true, strict}, warnings);
    geometry.twist_rad =
        blade_table(reader, reader.child(geometry_node, "TwistTable"), "TwistTable",
                    {r_over_r, hub_ratio, deg, false, strict}, warnings);

    const XmlElement* set_node = reader.child(root, "AirfoilSet");
    std::vector<AirfoilSet::Section> sections;
    const auto directory = std::filesystem::path(path).parent_path();
    for (const XmlElement* n : reader.children(set_node)) {
        if (XmlDocument::name_of(n) != "CoefTable") {
            reader.fail(n, "unexpected element <" + XmlDocument::name_of(n) + "> in <AirfoilSet>");
        }
        const double ndr = reader.number(n, "ndr");
        if (ndr < 0.0 || ndr > 1.0) reader.fail(n, "CoefTable ndr must lie in [0, 1]");
        if (!sections.empty() && !(ndr > sections.back().ndr))
            reader.fail(n, "CoefTable ndr must increase strictly");
        auto file = std::filesystem::path(reader.attribute(n, "fileName"));
        if (file.is_relative()) file = directory / file;
        try {
            sections.push_back({ndr, Polar(read_polar_file(file.string()).table)});
        } catch (const InputError& e) {
            reader.fail(n, std::string("CoefTable: ") + e.what());
        }
    }
    if (sections.empty()) reader.fail(set_node, "AirfoilSet needs at least one <CoefTable>");

    return {path, reader.text(),
            Propeller(name, std::move(geometry), AirfoilSet(std::move(sections))),
            std::move(warnings)};
}

} // namespace propload

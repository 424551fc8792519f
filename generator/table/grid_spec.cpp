#include "grid_spec.hpp"
#include "../model/angle.hpp"

#include "../io/input_error.hpp"
#include "../io/xml_document.hpp"
#include "../model/operating_point.hpp"
#include "grid_axis.hpp"
#include "table_limits.hpp"

#include <charconv>
#include <cmath>
#include <initializer_list>
#include <map>
#include <numbers>
#include <sstream>

namespace propload {

namespace {

std::vector<double> read_axis(const XmlDocument& doc, const XmlElement* axis,
                              const std::string& name) {
    std::vector<double> values;
    const auto append = [&](const XmlElement* piece, double v) {
        if (!values.empty() && v == values.back() && XmlDocument::name_of(piece) == "Range") return;
        if (!values.empty() && !(v > values.back())) {
            doc.fail(piece, "axis '" + name + "': values must increase strictly (" +
                                std::to_string(v) + " after " + std::to_string(values.back()) +
                                ")");
        }
        if (values.size() == rt::max_axis_points)
            doc.fail(piece, "axis '" + name + "': more than " +
                                std::to_string(rt::max_axis_points) + " values");
        values.push_back(v);
    };
    for (const XmlElement* piece : doc.children(axis)) {
        const std::string kind = XmlDocument::name_of(piece);
        if (kind == "Range") {
            const double start = doc.number(piece, "start"), stop = doc.number(piece, "stop"),
                         step = doc.number(piece, "step");
            if (!(step > 0.0) || stop < start)
                doc.fail(piece, "axis '" + name + "': a Range needs step > 0 and stop >= start");
            const double count = std::floor((stop - start) / step + 1e-9);
            if (count >= static_cast<double>(rt::max_axis_points))
                doc.fail(piece, "axis '" + name + "': range too long");
            for (long i = 0; i <= static_cast<long>(count); ++i)
                append(piece, start + static_cast<double>(i) * step);
        } else if (kind == "Values") {
            std::istringstream lines(doc.content(piece));
            long line = XmlDocument::line_of(piece);
            for (std::string text; std::getline(lines, text); ++line) {
                std::istringstream tokens(text);
                for (std::string token; tokens >> token;) {
                    double v = 0.0;
                    const auto [ptr, ec] =
                        std::from_chars(token.data(), token.data() + token.size(), v);
                    if (ec != std::errc() || ptr != token.data() + token.size() ||
                        !std::isfinite(v)) {
                        throw InputError(located(doc.path(), line,
                                                 "axis '" + name + "': '" + excerpt(token) +
                                                     "' is not a finite number"));
                    }
                    append(piece, v);
                }
            }
        } else {
            doc.fail(piece,
                     "axis '" + name + "': unexpected element <" + kind + "> (Range or Values)");
        }
    }
    if (values.empty()) doc.fail(axis, "axis '" + name + "' is empty");
    return values;
}

bool read_bool(const XmlDocument& doc, const XmlElement* node, const char* name, bool fallback) {
    const std::string v = doc.attribute(node, name, fallback ? "true" : "false");
    if (v == "true" || v == "1") return true;
    if (v == "false" || v == "0") return false;
    doc.fail(node, std::string("attribute '") + name + "' must be true or false, not '" + v + "'");
}

// Every axis given can make a table axis (rt::axis_problem); the message names the axis.
void check_axes(const XmlDocument& doc,
                std::initializer_list<std::pair<const char*, const std::vector<double>*>> named) {
    for (const auto& [name, values] : named) {
        if (values->empty()) continue;
        if (const auto problem = rt::axis_problem(*values); !problem.empty())
            doc.fail(doc.root(), std::string("axis '") + name + "': " + problem);
    }
}

// The table over these axes holds at most rt::max_table_points points; multiplied one axis at
// a time (each below max_axis_points), so no product can wrap.
void check_table_points(const XmlDocument& doc,
                        std::initializer_list<const std::vector<double>*> axes) {
    std::size_t points = 1;
    for (const std::vector<double>* axis : axes) {
        points *= axis->size();
        if (points > rt::max_table_points)
            doc.fail(doc.root(), "the grid has more than " + std::to_string(rt::max_table_points) +
                                     " points in one table");
    }
}

// Version 2: (J_axial, pitch_deg, J_cross[, freq]); J and the angles belong to version 1.
void read_cross_flow_axes(const XmlDocument& doc, GridSpec& spec) {
    spec.format_version = 2;
    if (!spec.advance_ratio.empty() || !spec.alpha_rad.empty() || !spec.beta_rad.empty())
        doc.fail(doc.root(), "axes J_axial and J_cross (format version 2) do not go with J, "
                             "alpha_deg or beta_deg (version 1)");
    const std::pair<const char*, const std::vector<double>*> required[3] = {
        {"J_axial", &spec.j_axial}, {"pitch_deg", &spec.pitch_rad}, {"J_cross", &spec.j_cross}};
    for (const auto& [name, values] : required) {
        if (values->empty()) doc.fail(doc.root(), std::string("missing axis '") + name + "'");
    }
    if (spec.unsteady && spec.freq.empty())
        doc.fail(doc.root(), "missing axis 'freq' (the unsteady tables need it)");
    for (const auto* axis : {&spec.j_axial, &spec.j_cross}) {
        const char* name = axis == &spec.j_axial ? "J_axial" : "J_cross";
        if (axis->front() < 0.0)
            doc.fail(doc.root(), std::string("axis '") + name +
                                     "' must not be negative (reverse axial flow is not modelled; "
                                     "the cross-flow direction is the lookup's rotation)");
    }
    if (std::hypot(spec.j_axial.back(), spec.j_cross.back()) > max_advance_ratio)
        doc.fail(doc.root(), "the corner (J_axial, J_cross) of the grid has J above 20");
    for (const double f : spec.freq) {
        if (f < 0.0 || f > max_frequency_ratio)
            doc.fail(doc.root(), "axis 'freq': frequencies (f/n) must lie in [0, 100]");
    }
    for (auto& a : spec.pitch_rad)
        a *= deg;
    check_axes(doc, {{"J_axial", &spec.j_axial},
                     {"pitch_deg", &spec.pitch_rad},
                     {"J_cross", &spec.j_cross},
                     {"freq", &spec.freq}});
    check_table_points(doc, {&spec.j_axial, &spec.pitch_rad, &spec.j_cross});
    if (!spec.freq.empty())
        check_table_points(doc, {&spec.j_axial, &spec.pitch_rad, &spec.j_cross, &spec.freq});
    if (spec.target_error > 0.0 &&
        spec.j_axial.size() * spec.pitch_rad.size() * spec.j_cross.size() > spec.max_points)
        doc.fail(doc.root(), "maxPoints is below the points of the axes given");
    if (spec.unsteady && spec.unsteady_target_error > 0.0 &&
        spec.j_axial.size() * spec.pitch_rad.size() * spec.j_cross.size() * spec.freq.size() >
            spec.unsteady_max_points)
        doc.fail(doc.root(), "unsteadyMaxPoints is below the points of the axes given");
}

} // namespace

GridSpec read_grid_spec(const std::string& path) {
    const XmlDocument doc(path, "TableGrid", "grid file");
    GridSpec spec;
    spec.path = path;
    spec.xml = doc.text();
    spec.name = doc.attribute(doc.root(), "name", "");

    if (const XmlElement* options = doc.optional_child(doc.root(), "Options")) {
        if (doc.has_attribute(options, "tolerance"))
            spec.tolerance = doc.number(options, "tolerance");
        if (!(spec.tolerance >= min_tolerance && spec.tolerance < max_tolerance))
            doc.fail(options, "tolerance must lie in [1e-7, 0.1)");
        spec.unsteady_tolerance = spec.tolerance;
        if (doc.has_attribute(options, "unsteadyTolerance"))
            spec.unsteady_tolerance = doc.number(options, "unsteadyTolerance");
        if (!(spec.unsteady_tolerance >= min_tolerance && spec.unsteady_tolerance < max_tolerance))
            doc.fail(options, "unsteadyTolerance must lie in [1e-7, 0.1)");
        spec.phase_lag = read_bool(doc, options, "phaseLag", false);
        const std::string tables = doc.attribute(options, "tables", "steady");
        std::istringstream words(tables);
        spec.steady = spec.unsteady = false;
        for (std::string w; words >> w;) {
            if (w == "steady")
                spec.steady = true;
            else if (w == "unsteady")
                spec.unsteady = true;
            else
                doc.fail(options, "tables: unknown table '" + w + "' (steady, unsteady)");
        }
        if (!spec.steady && !spec.unsteady)
            doc.fail(options, "tables: name at least one of steady, unsteady");
        if (doc.has_attribute(options, "targetError")) {
            spec.target_error = doc.number(options, "targetError");
            if (!(spec.target_error == 0.0 ||
                  (spec.target_error >= 1e-5 && spec.target_error <= 0.5)))
                doc.fail(options, "targetError must be 0 (axes as given) or lie in [1e-5, 0.5]");
        }
        if (doc.has_attribute(options, "maxPoints")) {
            const double n = doc.number(options, "maxPoints");
            if (!(n >= 8 && n <= static_cast<double>(rt::max_table_points)))
                doc.fail(options, "maxPoints must lie in [8, 10^7]");
            spec.max_points = static_cast<std::size_t>(n);
        }
        if (doc.has_attribute(options, "unsteadyTargetError")) {
            spec.unsteady_target_error = doc.number(options, "unsteadyTargetError");
            if (!(spec.unsteady_target_error == 0.0 ||
                  (spec.unsteady_target_error >= 1e-5 && spec.unsteady_target_error <= 0.5)))
                doc.fail(options,
                         "unsteadyTargetError must be 0 (axes as given) or lie in [1e-5, 0.5]");
        }
        if (doc.has_attribute(options, "unsteadyMaxPoints")) {
            const double n = doc.number(options, "unsteadyMaxPoints");
            if (!(n >= 16 && n <= static_cast<double>(rt::max_table_points)))
                doc.fail(options, "unsteadyMaxPoints must lie in [16, 10^7]");
            spec.unsteady_max_points = static_cast<std::size_t>(n);
        }
    }

    std::map<std::string, std::vector<double>*> axes{
        {"J", &spec.advance_ratio},     {"pitch_deg", &spec.pitch_rad},
        {"alpha_deg", &spec.alpha_rad}, {"beta_deg", &spec.beta_rad},
        {"freq", &spec.freq},           {"J_axial", &spec.j_axial},
        {"J_cross", &spec.j_cross}};
    for (const XmlElement* node : doc.children(doc.root())) {
        const std::string kind = XmlDocument::name_of(node);
        if (kind == "Options") continue;
        if (kind != "Axis") doc.fail(node, "unexpected element <" + kind + "> in <TableGrid>");
        const std::string name = doc.attribute(node, "name");
        const auto it = axes.find(name);
        if (it == axes.end())
            doc.fail(node, "unknown axis name '" + name +
                               "' (J, pitch_deg, alpha_deg, beta_deg, freq; or J_axial, "
                               "pitch_deg, J_cross, freq)");
        if (!it->second->empty()) doc.fail(node, "axis '" + name + "' appears twice");
        *it->second = read_axis(doc, node, name);
    }
    const auto require = [&](const std::vector<double>& v, const char* name, const char* why) {
        if (v.empty()) doc.fail(doc.root(), std::string("missing axis '") + name + "'" + why);
    };
    if (!spec.j_axial.empty() || !spec.j_cross.empty()) {
        read_cross_flow_axes(doc, spec);
        return spec;
    }
    if (spec.target_error > 0.0 || spec.unsteady_target_error > 0.0)
        doc.fail(doc.root(),
                 std::string(spec.target_error > 0.0 ? "targetError" : "unsteadyTargetError") +
                     " needs the axes of format version 2 (J_axial, pitch_deg, "
                     "J_cross)");
    require(spec.advance_ratio, "J", "");
    require(spec.pitch_rad, "pitch_deg", "");
    require(spec.alpha_rad, "alpha_deg", "");
    if (spec.steady) require(spec.beta_rad, "beta_deg", " (the steady table needs it)");
    if (spec.unsteady) require(spec.freq, "freq", " (the unsteady tables need it)");
    for (const double J : spec.advance_ratio) {
        if (J < 0.0) doc.fail(doc.root(), "axis 'J': advance ratios must not be negative");
        if (J > max_advance_ratio)
            doc.fail(doc.root(), "axis 'J': advance ratios must not exceed 20");
    }
    for (const double f : spec.freq) {
        if (f < 0.0) doc.fail(doc.root(), "axis 'freq': frequencies must not be negative");
        if (f > max_frequency_ratio)
            doc.fail(doc.root(), "axis 'freq': frequencies (f/n) must not exceed 100");
    }
    for (auto* angles : {&spec.pitch_rad, &spec.alpha_rad, &spec.beta_rad}) {
        for (auto& a : *angles)
            a *= deg;
    }
    for (const double a : spec.alpha_rad) {
        if (std::abs(a) > 0.5 * std::numbers::pi + 1e-12)
            doc.fail(doc.root(), "axis 'alpha_deg' must lie in [-90, 90]");
    }
    for (const double b : spec.beta_rad) {
        if (std::abs(b) > 0.5 * std::numbers::pi + 1e-12)
            doc.fail(doc.root(), "axis 'beta_deg' must lie in [-90, 90]");
    }
    check_axes(doc, {{"J", &spec.advance_ratio},
                     {"pitch_deg", &spec.pitch_rad},
                     {"alpha_deg", &spec.alpha_rad},
                     {"beta_deg", &spec.beta_rad},
                     {"freq", &spec.freq}});
    if (spec.steady)
        check_table_points(doc,
                           {&spec.advance_ratio, &spec.pitch_rad, &spec.alpha_rad, &spec.beta_rad});
    if (spec.unsteady)
        check_table_points(doc,
                           {&spec.advance_ratio, &spec.pitch_rad, &spec.alpha_rad, &spec.freq});
    return spec;
}

} // namespace propload

#include "polar_file.hpp"
#include "../model/angle.hpp"

#include "input_error.hpp"
#include "number_table.hpp"
#include "text_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

namespace propload {

PolarFile read_polar_file(const std::string& path, PolarCoverage coverage) {
    const std::string text = read_text_file(path, "polar file");
    const bool input = coverage == PolarCoverage::any;
    auto table = parse_number_table(text, {3, input ? std::size_t{64} : std::size_t{3}, input},
                                    path, 1, "polar (alpha_deg cL cD)");
    std::size_t duplicates = 0;
    if (input) {
        // XFOIL sweeps run up and down from 0 deg repeat that point: identical rows are merged.
        for (std::size_t i = 1; i < table.rows.size();) {
            if (table.rows[i] == table.rows[i - 1]) {
                table.rows.erase(table.rows.begin() + static_cast<long>(i));
                table.lines.erase(table.lines.begin() + static_cast<long>(i));
                ++duplicates;
            } else {
                ++i;
            }
        }
    }
    if (table.rows.size() < 4) {
        throw InputError(located(path, 0,
                                 "polar has " + std::to_string(table.rows.size()) +
                                     " rows; at least 4 are needed"));
    }
    require_increasing_first_column(table, path, "alpha_deg");
    for (std::size_t i = 0; i < table.rows.size(); ++i) {
        if (table.rows[i][2] < 0.0)
            throw InputError(located(path, table.lines[i], "cD must not be negative"));
    }
    const double first = table.rows.front()[0], last = table.rows.back()[0];
    if (coverage == PolarCoverage::solver_range && (first > -90.0 + 1e-9 || last < 90.0 - 1e-9)) {
        char range[96];
        std::snprintf(range, sizeof range,
                      "polar covers [%g, %g] deg; the solver needs at least [-90, 90] deg", first,
                      last);
        throw InputError(
            located(path, 0, std::string(range) + " (extend it: propload polar extend)"));
    }
    PolarFile polar;
    polar.table.source = path;
    polar.merged_duplicate_rows = duplicates;
    for (const auto& row : table.rows) {
        polar.table.alpha_rad.push_back(row[0] * deg);
        polar.table.lift.push_back(row[1]);
        polar.table.drag.push_back(row[2]);
    }
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line[0] == '#') polar.comments.push_back(line.substr(1));
    }
    return polar;
}

void write_polar_file(const std::string& path, const PolarFile& polar) {
    std::ostringstream out;
    for (const auto& c : polar.comments)
        out << '#' << c << '\n';
    out << "# alpha_deg cL cD\n";
    char row[128];
    for (std::size_t i = 0; i < polar.table.alpha_rad.size(); ++i) {
        std::snprintf(row, sizeof row, "%.6f %.6f %.6f\n", polar.table.alpha_rad[i] / deg,
                      polar.table.lift[i], polar.table.drag[i]);
        out << row;
    }
    write_text_file_atomically(path, out.str());
}

} // namespace propload

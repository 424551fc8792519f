#include "table_set.hpp"

#include "table_limits.hpp"

#include <cmath>

namespace propload::rt {

std::string validate(const TableSet& set) {
    bool any = false;
    for (unsigned k = 0; k < table_kind_count; ++k) {
        const auto& t = set.tables[k];
        if (!t) continue;
        any = true;
        const std::size_t expected_components = k == 0 ? 6 : 12;
        if (t->components != expected_components)
            return "table " + std::to_string(k) + ": wrong component count";
        const std::string table = "table " + std::to_string(k);
        const std::size_t dimensions = set.frame == TableFrame::cross_flow && k == 0 ? 3 : 4;
        if (t->dimensions != dimensions)
            return table + ": " + std::to_string(t->dimensions) + " axes (expected " +
                   std::to_string(dimensions) + ")";
        std::size_t points = 1;
        for (std::size_t a = 0; a < dimensions; ++a) {
            const auto& b = t->axes[a].breakpoints();
            if (auto problem = axis_problem(b); !problem.empty())
                return table + ": axis " + std::to_string(a) + ": " + problem;
            points *= b.size(); // at most max_table_points * max_axis_points: no overflow
            if (points > max_table_points)
                return table + ": more than " + std::to_string(max_table_points) + " points";
        }
        if (t->status.size() != points || t->values.size() != points * t->components)
            return table + ": data size does not match its axes";
        for (std::size_t p = 0; p < points; ++p) {
            if (t->status[p] != converged && t->status[p] != flagged)
                return table + ": point " + std::to_string(p) + " was not computed (status " +
                       std::to_string(t->status[p]) + ")";
        }
        for (std::size_t i = 0; i < t->values.size(); ++i) {
            if (!std::isfinite(t->values[i]))
                return table + ": point " + std::to_string(i / t->components) +
                       " holds a value that is not finite";
        }
    }
    return any ? "" : "no table in the file";
}

void prepare(TableSet& set) {
    for (auto& t : set.tables) {
        if (t) t->prepare();
    }
    const LookupTable *d_alpha = set.get(TableKind::d_alpha), *d_beta = set.get(TableKind::d_beta);
    set.derivatives_share_axes = d_alpha && d_beta && d_alpha->dimensions == d_beta->dimensions;
    for (std::size_t a = 0; set.derivatives_share_axes && a < d_alpha->dimensions; ++a)
        set.derivatives_share_axes =
            d_alpha->axes[a].breakpoints() == d_beta->axes[a].breakpoints();
}

} // namespace propload::rt

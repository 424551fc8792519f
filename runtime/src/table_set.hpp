#pragma once
// What a table file holds for the runtime, each table optional: in format version 1 (frame
// `angles`) the steady table over (J, pitch, alpha, beta) and the unsteady derivative tables over
// (J, pitch, alpha, freq), at beta = 0; in version 2 (frame `cross_flow`, wind_frame.hpp) the
// steady table over (J_axial, pitch, J_cross) and the derivatives over (J_axial, pitch, J_cross,
// freq), in the reference frame where the cross-flow runs along +z.
#include "lookup_table.hpp"

#include <optional>
#include <string>

namespace propload::rt {

enum class TableKind : unsigned { steady = 0, d_alpha = 1, d_beta = 2 };
inline constexpr unsigned table_kind_count = 3;

enum class TableFrame : unsigned { angles = 1, cross_flow = 2 }; // = the format version

struct TableSet {
    TableFrame frame = TableFrame::angles;
    std::array<std::optional<LookupTable>, table_kind_count> tables;
    // Both derivative tables over the same breakpoints (set by prepare): a lookup of both
    // locates its cell once.
    bool derivatives_share_axes = false;
    const LookupTable* get(TableKind kind) const {
        const auto& t = tables[static_cast<unsigned>(kind)];
        return t ? &*t : nullptr;
    }
};

// Checks the invariants every loader must establish (axis sizes, value and status counts);
// returns an empty string or what is wrong.
std::string validate(const TableSet& set);
// Readies every table for fast lookups (LookupTable::prepare); after validate.
void prepare(TableSet& set);

} // namespace propload::rt

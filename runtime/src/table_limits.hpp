#pragma once
// The largest tables the generator makes and the loaders accept (README, "Limits"): bounds that
// keep a hostile or damaged file from costing unbounded memory or time, far above any real grid.
#include <cstddef>

namespace propload::rt {

inline constexpr std::size_t max_axis_points = 100000;    // breakpoints of one axis
inline constexpr std::size_t max_table_points = 10000000; // grid points of one table
inline constexpr std::size_t max_table_file_bytes = std::size_t{8} << 30; // 8 GiB

} // namespace propload::rt

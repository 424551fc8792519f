#pragma once
// Writes a table of format version 2 (schemas/table-v2.md) whole: to PATH.partial, completed,
// closed and given its digest there, then renamed to PATH, so that a failed or killed run never
// leaves a table at PATH that looks complete, nor damages one that was there. Throws InputError.
#include "cross_flow_tables.hpp"
#include "grid_spec.hpp"
#include "table_writer.hpp"

#include <string>

namespace propload {

void write_cross_flow_table(const std::string& path, const GridSpec& grid,
                            const TableProvenance& provenance, const CrossFlowTables& tables);

} // namespace propload

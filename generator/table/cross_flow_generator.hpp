#pragma once
// `propload generate` for a grid of format version 2 (grid_spec.hpp): places the steady
// breakpoints (breakpoint_placement.hpp) when the grid asks for a target error, fills the steady
// table over (J_axial, pitch, J_cross) and the unsteady derivatives over the grid's own axes and
// freq, in the reference frame, on threads; measures the error the steady table achieves at
// fresh random points; writes the file whole (cross_flow_writer.hpp). With MPI (parallel), the
// ranks share every evaluation (workers.hpp) and rank 0 writes the file and the progress log.
#include "table_generator.hpp"

namespace propload {

GenerateReport generate_cross_flow_table(const Propeller& propeller, const GridSpec& grid,
                                         const std::string& output,
                                         const TableProvenance& provenance,
                                         const GenerateSettings& settings,
                                         const TableWriter::Parallel* parallel = nullptr);

} // namespace propload

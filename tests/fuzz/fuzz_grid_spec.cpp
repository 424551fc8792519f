// libFuzzer: the grid-spec reader. Any input either reads (within the limits: the row count of
// an accepted grid is computed as the generator does) or throws InputError.
#include "fuzz_input_file.hpp"
#include "io/input_error.hpp"
#include "table/grid_spec.hpp"
#include "table_limits.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const propload::fuzz::InputFile file(data, size, ".grid.xml");
    try {
        const auto grid = propload::read_grid_spec(file.path());
        // Format 1: rows (J, pitch, alpha) of beta or freq; format 2: nodes (J_axial, pitch,
        // J_cross), of freq for the unsteady tables.
        const bool cross_flow = grid.format_version == 2;
        const std::size_t rows =
            cross_flow ? grid.j_axial.size() * grid.pitch_rad.size() * grid.j_cross.size()
                       : grid.advance_ratio.size() * grid.pitch_rad.size() * grid.alpha_rad.size();
        const std::size_t steady = grid.steady ? rows * (cross_flow ? 1 : grid.beta_rad.size()) : 0,
                          unsteady = grid.unsteady ? rows * grid.freq.size() : 0;
        if (rows == 0 || steady > propload::rt::max_table_points ||
            unsteady > propload::rt::max_table_points || (grid.steady && steady == 0) ||
            (grid.unsteady && unsteady == 0))
            std::abort(); // an accepted grid beyond the limits, or with an empty table
    } catch (const propload::InputError&) {
    }
    return 0;
}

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
        const std::size_t rows =
            grid.advance_ratio.size() * grid.pitch_rad.size() * grid.alpha_rad.size();
        if (rows == 0 || rows * grid.beta_rad.size() > propload::rt::max_table_points ||
            rows * grid.freq.size() > propload::rt::max_table_points)
            std::abort(); // an accepted grid beyond the limits
    } catch (const propload::InputError&) {
    }
    return 0;
}

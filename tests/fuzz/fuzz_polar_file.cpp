// libFuzzer: the polar-file reader in both coverages (an XFOIL polar to extend, a solver polar).
#include "fuzz_input_file.hpp"
#include "io/input_error.hpp"
#include "io/polar_file.hpp"

#include <initializer_list>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const propload::fuzz::InputFile file(data, size, ".polar");
    for (const auto coverage :
         {propload::PolarCoverage::any, propload::PolarCoverage::solver_range}) {
        try {
            propload::read_polar_file(file.path(), coverage);
        } catch (const propload::InputError&) {
        }
    }
    return 0;
}

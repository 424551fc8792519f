// libFuzzer: the case-file reader (XML, blade tables, the polars it names). Any input either
// reads or throws InputError; anything else (a crash, a sanitizer report, another exception)
// is a finding.
#include "fuzz_input_file.hpp"
#include "io/case_file.hpp"
#include "io/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const propload::fuzz::InputFile file(data, size, ".xml");
    try {
        propload::read_case_file(file.path());
    } catch (const propload::InputError&) {
    }
    return 0;
}

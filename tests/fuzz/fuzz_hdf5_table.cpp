// libFuzzer: the HDF5 table loader (through propload_rt_open on a file), and lookups on what it
// accepts. Seeds: a table made by propload generate (tests/fuzz/make_seeds.sh). An input with a
// digest block gets its digest recomputed, as a hostile writer would: else nearly every mutation
// would stop at the digest check and HDF5's parsing would go unexercised.
#include "file_digest.hpp"
#include "fuzz_input_file.hpp"
#include "propload/runtime.h"

#include <hdf5.h>

#include <initializer_list>

namespace {
// HDF5 keeps state between files; a failed open must not print its error stack every time.
const bool quiet = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
}();
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)quiet;
    const propload::fuzz::InputFile file(data, size, ".h5");
    if (propload::rt::check_file_digest(file.path()) == propload::rt::FileDigest::differs)
        propload::rt::store_file_digest(file.path());
    propload_rt_table* table = nullptr;
    char err[256];
    if (propload_rt_open(file.path().c_str(), &table, err, sizeof err) != 0) return 0;
    double coeff[6], re[6], im[6];
    for (const double x : {-1.0, 0.0, 0.3, 1.0, 1e300}) {
        propload_rt_steady(table, x, x, x, x, coeff);
        propload_rt_unsteady(table, PROPLOAD_RT_WRT_ALPHA, x, x, x, x, re, im);
    }
    propload_rt_close(table);
    return 0;
}

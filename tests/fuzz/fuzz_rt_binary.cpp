// libFuzzer: the rt-binary loader (propload_rt_open_memory), and lookups on what it accepts.
#include "propload/runtime.h"

#include <cstddef>
#include <cstdint>
#include <initializer_list>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    propload_rt_table* table = nullptr;
    char err[256];
    if (propload_rt_open_memory(data, size, PROPLOAD_RT_EXTRAPOLATE, &table, err, sizeof err) != 0)
        return 0;
    double coeff[6], re[6], im[6];
    propload_rt_hint hint{};
    for (const double x : {-1e300, -1.0, 0.0, 0.5, 1.0, 1e300}) {
        propload_rt_steady(table, x, x, x, x, coeff);
        propload_rt_steady_hinted(table, &hint, x, 0.1, x, 0.0, coeff);
        propload_rt_unsteady(table, PROPLOAD_RT_WRT_ALPHA, x, x, x, x, re, im);
        propload_rt_unsteady(table, PROPLOAD_RT_WRT_BETA, x, x, x, x, re, im);
    }
    propload_rt_close(table);
    return 0;
}

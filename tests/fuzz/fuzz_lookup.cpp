// libFuzzer: the lookups on fixed tables (one uniform and one non-uniform layout, clamped and
// extrapolated), with the query points taken from the input: any doubles, NaN and infinities
// included, with hints carried between queries and an out-of-range hint.
#include "propload/runtime.h"
#include "rt_binary.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using propload::rt::GridAxis;

propload_rt_table* open_table(bool uniform, unsigned options) {
    propload::rt::TableSet set;
    for (unsigned k = 0; k < propload::rt::table_kind_count; ++k) {
        propload::rt::LookupTable t;
        const std::vector<double> axis = uniform ? std::vector<double>{-1.0, 0.0, 1.0, 2.0}
                                                 : std::vector<double>{-1.0, 0.1, 0.15, 3.0};
        for (auto& a : t.axes)
            a = GridAxis(axis);
        t.components = k == 0 ? 6 : 12;
        t.status.assign(t.point_count(), propload::rt::converged);
        for (std::size_t i = 0; i < t.point_count() * t.components; ++i)
            t.values.push_back(static_cast<double>(i % 17) - 8.0);
        set.tables[k] = std::move(t);
    }
    const auto bytes = propload::rt::to_rt_binary(set);
    propload_rt_table* table = nullptr;
    char err[256];
    if (propload_rt_open_memory(bytes.data(), bytes.size(), options, &table, err, sizeof err) != 0)
        std::abort();
    return table;
}

// Values are convex combinations of stored values in [-8, 8] when clamped: out of that range
// (or NaN without a NaN input) is a finding.
void check(const double* v, std::size_t n, unsigned flags, bool clamped) {
    const bool nan_input = (flags & (PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(1) | PROPLOAD_RT_NAN(2) |
                                     PROPLOAD_RT_NAN(3))) != 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (nan_input) continue;
        if (clamped && !(v[i] >= -8.0 - 1e-9 && v[i] <= 8.0 + 1e-9)) std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static propload_rt_table* tables[4] = {
        open_table(true, PROPLOAD_RT_CLAMP), open_table(false, PROPLOAD_RT_CLAMP),
        open_table(true, PROPLOAD_RT_EXTRAPOLATE), open_table(false, PROPLOAD_RT_EXTRAPOLATE)};
    propload_rt_hint hint{};
    if (size >= sizeof hint) std::memcpy(&hint, data, sizeof hint); // any hint, even nonsense
    for (std::size_t offset = 0; offset + 4 * sizeof(double) <= size;
         offset += 4 * sizeof(double)) {
        double x[4];
        std::memcpy(x, data + offset, sizeof x);
        for (int k = 0; k < 4; ++k) {
            double coeff[6], re[6], im[6];
            const bool clamped = k < 2;
            check(coeff, 6, propload_rt_steady(tables[k], x[0], x[1], x[2], x[3], coeff), clamped);
            check(coeff, 6,
                  propload_rt_steady_hinted(tables[k], &hint, x[0], x[1], x[2], x[3], coeff),
                  clamped);
            const unsigned f = propload_rt_unsteady(tables[k], PROPLOAD_RT_WRT_BETA, x[0], x[1],
                                                    x[2], x[3], re, im);
            check(re, 6, f, clamped);
            check(im, 6, f, clamped);
        }
    }
    return 0;
}

// libFuzzer: the lookups on fixed tables (one uniform and one non-uniform layout, clamped and
// extrapolated, of format 1 and of format 2; and both formats with a single pitch, an axis of
// one breakpoint), with the query points taken from the input: any doubles, NaN and infinities
// included, with hints carried between queries and an out-of-range hint; the velocity entry with
// and without a hint; on format 2 also both derivatives at any (alpha, beta), with and without the
// components that the runtime drops.
#include "propload/runtime.h"
#include "rt_binary.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using propload::rt::GridAxis;

propload_rt_table* open_table(bool uniform, unsigned options, bool cross_flow,
                              bool single_pitch = false) {
    propload::rt::TableSet set;
    set.frame =
        cross_flow ? propload::rt::TableFrame::cross_flow : propload::rt::TableFrame::angles;
    for (unsigned k = 0; k < propload::rt::table_kind_count; ++k) {
        propload::rt::LookupTable t;
        t.dimensions = cross_flow && k == 0 ? 3 : 4;
        const std::vector<double> axis = uniform ? std::vector<double>{-1.0, 0.0, 1.0, 2.0}
                                                 : std::vector<double>{-1.0, 0.1, 0.15, 3.0};
        for (std::size_t a = 0; a < t.dimensions; ++a)
            t.axes[a] = GridAxis(a == 1 && single_pitch ? std::vector<double>{0.3} : axis);
        t.components = k == 0 ? 6 : 12;
        t.status.assign(t.point_count(), propload::rt::converged);
        // The non-uniform format 2 tables hold the mirror-symmetric components as exact zeros,
        // as the generator writes them, so that the runtime drops them (4 of 6, 8 and 4 of 12
        // blended).
        for (std::size_t i = 0; i < t.point_count() * t.components; ++i) {
            const std::size_t component = k == 0 ? i % 6 : i % 12 / 2;
            const bool odd = component == 1 || component == 4; // CFy, CMy
            const bool zero = cross_flow && !uniform && odd == (k != 2);
            t.values.push_back(zero ? 0.0 : static_cast<double>(i % 17) - 8.0);
        }
        set.tables[k] = std::move(t);
    }
    const auto bytes = propload::rt::to_rt_binary(set);
    propload_rt_table* table = nullptr;
    char err[256];
    if (propload_rt_open_memory(bytes.data(), bytes.size(), options, &table, err, sizeof err) != 0)
        std::abort();
    return table;
}

// Values are convex combinations of stored values in [-8, 8] when clamped (format 1): out of
// that range (or NaN without a NaN input) is a finding. Format 2 turns the in-plane pairs
// (|pair| <= 8 sqrt 2) and weighs two derivatives by a unit vector's components: |v| <= 16.
void check(const double* v, std::size_t n, unsigned flags, bool clamped, double bound = 8.0) {
    const bool nan_input = (flags & (PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(1) | PROPLOAD_RT_NAN(2) |
                                     PROPLOAD_RT_NAN(3))) != 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (nan_input) continue;
        if (clamped && !(v[i] >= -bound - 1e-9 && v[i] <= bound + 1e-9)) std::abort();
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static propload_rt_table* tables[10] = {open_table(true, PROPLOAD_RT_CLAMP, false),
                                            open_table(false, PROPLOAD_RT_CLAMP, false),
                                            open_table(true, PROPLOAD_RT_EXTRAPOLATE, false),
                                            open_table(false, PROPLOAD_RT_EXTRAPOLATE, false),
                                            open_table(true, PROPLOAD_RT_CLAMP, true),
                                            open_table(false, PROPLOAD_RT_CLAMP, true),
                                            open_table(true, PROPLOAD_RT_EXTRAPOLATE, true),
                                            open_table(false, PROPLOAD_RT_EXTRAPOLATE, true),
                                            open_table(false, PROPLOAD_RT_CLAMP, false, true),
                                            open_table(false, PROPLOAD_RT_CLAMP, true, true)};
    propload_rt_hint hint{};
    if (size >= sizeof hint) std::memcpy(&hint, data, sizeof hint); // any hint, even nonsense
    for (std::size_t offset = 0; offset + 4 * sizeof(double) <= size;
         offset += 4 * sizeof(double)) {
        double x[4];
        std::memcpy(x, data + offset, sizeof x);
        for (int k = 0; k < 10; ++k) {
            double coeff[6], re[6], im[6];
            const bool clamped = k >= 8 || k % 4 < 2, cross_flow = k == 9 || (k >= 4 && k < 8);
            const double bound = cross_flow ? 16.0 : 8.0;
            check(coeff, 6, propload_rt_steady(tables[k], x[0], x[1], x[2], x[3], coeff), clamped,
                  bound);
            check(coeff, 6,
                  propload_rt_steady_hinted(tables[k], &hint, x[0], x[1], x[2], x[3], coeff),
                  clamped, bound);
            const unsigned f = propload_rt_unsteady(tables[k], PROPLOAD_RT_WRT_BETA, x[0], x[1],
                                                    x[2], x[3], re, im);
            check(re, 6, f, clamped, bound);
            check(im, 6, f, clamped, bound);
            // The velocity entry: pitch x[0], (u, v, w) = x[1..3], n D = 1.
            const unsigned fv =
                propload_rt_steady_velocity(tables[k], x[0], x[1], x[2], x[3], 1.0, 1.0, coeff);
            check(coeff, 6, fv, clamped, bound);
            const unsigned fh = propload_rt_steady_velocity_hinted(tables[k], &hint, x[0], x[1],
                                                                   x[2], x[3], 1.0, 1.0, coeff);
            check(coeff, 6, fh, clamped, bound);
            if (!cross_flow) continue;
            double ar[6], ai[6], br[6], bi[6];
            const unsigned fd = propload_rt_unsteady_derivatives(tables[k], x[0], x[1], x[2], x[3],
                                                                 x[0], ar, ai, br, bi);
            for (const double* v : {ar, ai, br, bi})
                check(v, 6, fd, clamped, bound);
        }
    }
    return 0;
}

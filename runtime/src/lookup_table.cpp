#include "lookup_table.hpp"

#include "interpolation_kernel.hpp"

#include <cmath>
#include <limits>

namespace propload::rt {

void LookupTable::prepare() {
    const std::size_t points = point_count();
    clean_cells.assign(points, 0);
    std::size_t size[axis_count] = {}, stride[axis_count] = {};
    std::size_t s = 1;
    for (std::size_t a = dimensions; a-- > 0;) {
        size[a] = axes[a].size();
        stride[a] = s;
        s *= size[a];
    }
    for (std::size_t p = 0; p < points; ++p) {
        // The corners of the cell whose lower corner is p (clipped at the last breakpoints).
        bool clean = true;
        for (unsigned corner = 0; corner < (1u << dimensions) && clean; ++corner) {
            std::size_t q = p;
            for (std::size_t a = 0; a < dimensions; ++a) {
                const bool up = ((corner >> a) & 1u) != 0;
                if (up && (p / stride[a]) % size[a] + 1 < size[a]) q += stride[a];
            }
            clean = status[q] == converged;
        }
        clean_cells[p] = clean ? 1 : 0;
    }
}

std::size_t LookupTable::point_count() const {
    std::size_t n = 1;
    for (std::size_t a = 0; a < dimensions; ++a)
        n *= axes[a].size();
    return n;
}

unsigned LookupTable::evaluate(const double* x, double* out, bool extrapolate,
                               unsigned* hints) const {
    if (dimensions == 3)
        return components == 6 ? interpolate<3, 6>(*this, x, out, extrapolate, hints)
                               : interpolate<3, 12>(*this, x, out, extrapolate, hints);
    return components == 6 ? interpolate<4, 6>(*this, x, out, extrapolate, hints)
                           : interpolate<4, 12>(*this, x, out, extrapolate, hints);
}

} // namespace propload::rt

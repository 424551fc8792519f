#include "lookup_table.hpp"

#include "interpolation_kernel.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace propload::rt {

namespace {

// The stored counts the kernel is compiled for (interpolation_kernel.hpp: blend_components): a
// table whose zero components leave another count keeps them.
bool blendable(std::size_t stored, std::size_t components) {
    return stored == components || stored == 4 || (components == 12 && stored == 8);
}

} // namespace

void LookupTable::prepare() {
    const std::size_t points = point_count();
    if (stored_components == 0 && components <= max_components) {
        std::size_t kept = 0;
        for (std::size_t c = 0; c < components; ++c) {
            bool zero = true; // +0.0 bit for bit: -0.0 or NaN are kept, as stored
            for (std::size_t p = 0; p < points && zero; ++p)
                zero = std::bit_cast<std::uint64_t>(values[p * components + c]) == 0;
            if (!zero) stored_component[kept++] = static_cast<std::uint8_t>(c);
        }
        if (kept == 0 || !blendable(kept, components)) {
            kept = components;
            for (std::size_t c = 0; c < components; ++c)
                stored_component[c] = static_cast<std::uint8_t>(c);
        }
        if (kept < components) {
            for (std::size_t p = 0; p < points; ++p)
                for (std::size_t k = 0; k < kept; ++k)
                    values[p * kept + k] = values[p * components + stored_component[k]];
            values.resize(points * kept);
            values.shrink_to_fit();
        }
        stored_components = kept;
    }
    stores_mirror_plane_components = components == 6 && stored_components == 4 &&
                                     stored_component[0] == 0 && stored_component[1] == 2 &&
                                     stored_component[2] == 3 && stored_component[3] == 5;
    clean_cells.assign(points, 0);
    std::size_t size[axis_count] = {}, stride[axis_count] = {};
    std::size_t s = 1;
    for (std::size_t a = dimensions; a-- > 0;) {
        size[a] = axes[a].size();
        stride[a] = s;
        point_step[a] = size[a] > 1 ? s : 0;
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

double LookupTable::value(std::size_t point, std::size_t component) const {
    if (stored_components == 0) return values[point * components + component];
    for (std::size_t k = 0; k < stored_components; ++k) {
        if (stored_component[k] == component) return values[point * stored_components + k];
    }
    return 0.0;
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

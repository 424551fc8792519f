// The C ABI of the runtime. Every entry point catches everything: no exception crosses it.
#include "../include/propload/runtime.h"
#include "flag_text.hpp"
#include "interpolation_kernel.hpp"
#include "isa_clones.hpp"
#include "rt_binary.hpp"
#include "table_file.hpp"
#include "table_format_v2.hpp"
#include "wind_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <numbers>

struct propload_rt_table {
    propload::rt::TableSet set;
    bool extrapolate = false;
    // The steady table when it is of format 2 and stores the mirror plane's four components (the
    // velocity lookup's common case, velocity_lookup_in_cell), else null. Set on opening.
    const propload::rt::LookupTable* mirror_plane_steady = nullptr;
    // The derivative tables d/dalpha and d/dbeta when the file is of format 2 and holds both
    // (the unsteady lookup's common case, unsteady_lookup_in_cell), else null. Set on opening.
    const propload::rt::LookupTable* cross_flow_derivative[2] = {nullptr, nullptr};
};

namespace {

using propload::rt::LookupTable;
using propload::rt::TableKind;

void set_error(char* err, std::size_t errlen, const std::string& message) {
    if (err && errlen > 0) std::snprintf(err, errlen, "%s", message.c_str());
}

int finish_open(propload::rt::TableSet&& set, unsigned options, propload_rt_table** out) {
    auto* table = new (std::nothrow)
        propload_rt_table{std::move(set), (options & PROPLOAD_RT_EXTRAPOLATE) != 0};
    if (!table) return 3;
    const LookupTable* steady = table->set.get(TableKind::steady);
    if (steady && table->set.frame == propload::rt::TableFrame::cross_flow &&
        steady->stores_mirror_plane_components)
        table->mirror_plane_steady = steady;
    const LookupTable* d_alpha = table->set.get(TableKind::d_alpha);
    const LookupTable* d_beta = table->set.get(TableKind::d_beta);
    if (d_alpha && d_beta && table->set.frame == propload::rt::TableFrame::cross_flow) {
        table->cross_flow_derivative[0] = d_alpha;
        table->cross_flow_derivative[1] = d_beta;
    }
    *out = table;
    return 0;
}

void fill_nan(double* v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        v[i] = std::numeric_limits<double>::quiet_NaN();
}

bool cross_flow(const propload_rt_table* t) {
    return t->set.frame == propload::rt::TableFrame::cross_flow;
}

// A version 2 steady lookup: the reference frame's loads at (J_axial, pitch, J_cross), turned to
// the wind's direction. Inlined into each caller (the angle entries, the batch, the general
// velocity lookup), so that a null hint known there at compile time takes its tests away.
[[gnu::always_inline]] inline unsigned
cross_flow_steady(const propload_rt_table* t, const LookupTable& table, unsigned* hints,
                  double pitch, const propload::rt::WindDirection& wind, double coeff[6]) {
    const double x[3] = {wind.j_axial, pitch, wind.j_cross};
    if (table.stores_mirror_plane_components) { // the common case: four values per corner
        double stored[4];
        const unsigned flags =
            propload::rt::interpolate_stored<3, 4>(table, x, stored, t->extrapolate, hints);
        propload::rt::rotate_mirror_plane_from_reference(stored, wind, coeff);
        return flags;
    }
    double reference[6];
    const unsigned flags =
        propload::rt::interpolate<3, 6>(table, x, reference, t->extrapolate, hints);
    propload::rt::rotate_from_reference(reference, wind, coeff);
    return flags;
}

// The steady table, or null (with coeff NaN when it can be written).
const LookupTable* steady_table(const propload_rt_table* t, double coeff[6]) {
    if (!coeff) return nullptr;
    const LookupTable* table = t ? t->set.get(TableKind::steady) : nullptr;
    if (!table) fill_nan(coeff, 6);
    return table;
}

[[gnu::always_inline]] inline unsigned steady_lookup(const propload_rt_table* t, unsigned* hints,
                                                     double J, double pitch, double alpha,
                                                     double beta, double coeff[6]) {
    const LookupTable* table = steady_table(t, coeff);
    if (!table) return PROPLOAD_RT_NO_TABLE;
    if (cross_flow(t))
        return cross_flow_steady(t, *table, hints, pitch,
                                 propload::rt::wind_of_angles(J, alpha, beta), coeff);
    const double x[4] = {J, pitch, alpha, beta};
    return table->evaluate(x, coeff, t->extrapolate, hints);
}

// 1 / (n D) into inverse_nd, and whether n D can scale a velocity: finite, with a finite inverse
// (not 0, NaN or subnormal).
[[gnu::always_inline]] inline bool inverse_of_nd(double n, double diameter, double& inverse_nd) {
    const double nd = n * diameter;
    inverse_nd = 1.0 / nd;
    return std::isfinite(nd) && std::isfinite(inverse_nd);
}

// A velocity lookup in t's steady table.
[[gnu::always_inline]] inline unsigned velocity_lookup_in(const propload_rt_table* t,
                                                          const LookupTable& table, unsigned* hints,
                                                          double pitch, double u, double v,
                                                          double w, double n, double diameter,
                                                          double coeff[6]) {
    double inverse_nd;
    if (!inverse_of_nd(n, diameter, inverse_nd)) {
        fill_nan(coeff, 6);
        return PROPLOAD_RT_NAN(0) | PROPLOAD_RT_NAN(2);
    }
    if (cross_flow(t))
        return cross_flow_steady(t, table, hints, pitch,
                                 propload::rt::wind_of_velocity(u, v, w, inverse_nd), coeff);
    // Version 1: the angles of the velocity (alpha = atan2(w, u), beta = asin(v / V)).
    const double speed = std::sqrt(u * u + v * v + w * w);
    const double x[4] = {speed * inverse_nd, pitch, std::atan2(w, u),
                         speed > 0.0 ? std::asin(v / speed) : 0.0};
    return table.evaluate(x, coeff, t->extrapolate, hints);
}

// One point of the batch: out of line, so that the loop stays small (the lookup forced into the
// loop measured 40 % slower, 23 -> 32 ns per point).
PROPLOAD_RT_OUT_OF_LINE unsigned batch_velocity_lookup(const propload_rt_table* t,
                                                       const LookupTable& table, double pitch,
                                                       double u, double v, double w, double n,
                                                       double diameter, double coeff[6]) {
    return velocity_lookup_in(t, table, nullptr, pitch, u, v, w, n, diameter, coeff);
}

// A velocity lookup, every case.
PROPLOAD_RT_OUT_OF_LINE unsigned velocity_lookup(const propload_rt_table* t, unsigned* hints,
                                                 double pitch, double u, double v, double w,
                                                 double n, double diameter, double coeff[6]) {
    const LookupTable* table = steady_table(t, coeff);
    if (!table) return PROPLOAD_RT_NO_TABLE;
    return velocity_lookup_in(t, *table, hints, pitch, u, v, w, n, diameter, coeff);
}

// The common case of a velocity lookup, which velocity_lookup answers alike: a table of format 2
// storing the mirror plane's components, n D regular, the cross-flow speed regular or zero
// (regular_wind_of_velocity), the query in a cell whose corners all converged, and with hints
// every coordinate in its hinted cell. Whether it is (coeff written only then). Without calls
// but the binary search of an axis that is not index-mapped, so that its entry points need few
// registers and stack (223 -> 171 instructions per hinted lookup, README "Benchmark").
[[gnu::always_inline]] inline bool velocity_lookup_in_cell(const propload_rt_table* t,
                                                           const unsigned* hints, double pitch,
                                                           double u, double v, double w, double n,
                                                           double diameter, double coeff[6]) {
    const LookupTable* table = t ? t->mirror_plane_steady : nullptr;
    if (!table || !coeff) return false;
    double inverse_nd;
    propload::rt::WindDirection wind;
    if (!inverse_of_nd(n, diameter, inverse_nd) ||
        !propload::rt::regular_wind_of_velocity(u, v, w, inverse_nd, wind))
        return false;
    const double x[3] = {wind.j_axial, pitch, wind.j_cross};
    propload::rt::CellPosition p[3];
    if (hints) {
        if (!propload::rt::locate_in_hinted_cells<3>(*table, x, hints, p)) return false;
    } else {
        if (!propload::rt::all_inside<3>(*table, x)) return false;
        propload::rt::locate_inside<3>(*table, x, nullptr, p);
    }
    const std::size_t base = propload::rt::lowest_corner<3>(*table, p);
    if (!propload::rt::known_clean(*table, base)) return false;
    double stored[4];
    propload::rt::blend_corners<3, 4>(*table, base, p, stored);
    propload::rt::rotate_mirror_plane_from_reference(stored, wind, coeff);
    return true;
}

// The cell of a derivative table, and one table's cell blended: out of line, so that the
// unsteady lookup's loop stays small.
PROPLOAD_RT_OUT_OF_LINE unsigned locate_derivative(const LookupTable& table, const double* x,
                                                   bool extrapolate,
                                                   propload::rt::CellPosition* cell) {
    return propload::rt::locate_cell<4>(table, x, extrapolate, nullptr, cell);
}

PROPLOAD_RT_OUT_OF_LINE unsigned blend_derivative(const LookupTable& table,
                                                  const propload::rt::CellPosition* cell,
                                                  double* reference) {
    return propload::rt::blend_components<4, 12>(table, cell, reference);
}

// A reference table's derivative (re, im interleaved) turned to the wind's frame, times weight,
// added to output.
[[gnu::always_inline]] inline void add_turned(const double* reference,
                                              const propload::rt::WindDirection& wind,
                                              double weight, double* output) {
    double rotated[12];
    for (std::size_t part = 0; part < 2; ++part) // re, then im
        propload::rt::rotate_from_reference(reference + part, wind, rotated + part, 2);
    for (int c = 0; c < 12; ++c)
        output[c] += weight * rotated[c];
}

void copy_split(const double* interleaved, double* re, double* im) {
    for (int c = 0; c < 6; ++c) {
        if (re) re[c] = interleaved[2 * c];
        if (im) im[c] = interleaved[2 * c + 1];
    }
}

// The derivatives at (J, pitch, alpha, beta, freq) into interleaved re/im arrays: d_alpha and
// d_beta, either of which may be null (not wanted). A reference table whose weight is zero in
// every wanted output is not looked up (at beta = 0, d/dalpha needs only the reference d/dalpha).
[[gnu::always_inline]] inline unsigned unsteady_lookup(const propload_rt_table* t, double J,
                                                       double pitch, double alpha, double beta,
                                                       double freq, double* d_alpha,
                                                       double* d_beta) {
    const LookupTable* tables[2] = {t ? t->set.get(TableKind::d_alpha) : nullptr,
                                    t ? t->set.get(TableKind::d_beta) : nullptr};
    if (!tables[0] || !tables[1] || (!cross_flow(t) && beta != 0.0)) {
        if (d_alpha) fill_nan(d_alpha, 12);
        if (d_beta) fill_nan(d_beta, 12);
        return PROPLOAD_RT_NO_TABLE;
    }
    if (!cross_flow(t)) {
        const double x[4] = {J, pitch, alpha, freq};
        unsigned flags = 0;
        if (d_alpha) flags |= tables[0]->evaluate(x, d_alpha, t->extrapolate, nullptr);
        if (d_beta) flags |= tables[1]->evaluate(x, d_beta, t->extrapolate, nullptr);
        return flags;
    }
    const auto chain = propload::rt::angle_chain(J, alpha, beta);
    const double x[4] = {chain.wind.j_axial, pitch, chain.wind.j_cross, freq};
    // weight[output][reference table]
    const double weight[2][2] = {{chain.alpha_theta, chain.alpha_psi},
                                 {chain.beta_theta, chain.beta_psi}};
    double* outputs[2] = {d_alpha, d_beta};
    for (double* output : outputs)
        if (output) std::fill_n(output, 12, 0.0);
    unsigned flags = 0;
    propload::rt::CellPosition cell[4];
    bool located = false;
    for (int k = 0; k < 2; ++k) {
        if (!(d_alpha && weight[0][k] != 0.0) && !(d_beta && weight[1][k] != 0.0)) continue;
        if (!located || !t->set.derivatives_share_axes) {
            flags |= locate_derivative(*tables[k], x, t->extrapolate, cell);
            located = true;
        }
        double reference[12];
        if (flags & propload::rt::nan_flags) // NaN in, NaN out, the flags of both tables
            fill_nan(reference, 12);
        else
            flags |= blend_derivative(*tables[k], cell, reference);
        for (int o = 0; o < 2; ++o)
            if (outputs[o]) add_turned(reference, chain.wind, weight[o][k], outputs[o]);
    }
    return flags;
}

// The common case of the lookup of one derivative at beta = 0 (propload_rt_unsteady), which
// unsteady_lookup answers alike: a file of format 2 with both derivative tables, the query inside
// the table in a cell whose corners all converged. Whether it is (re, im written only then).
// Without sideslip d/dalpha is d/dtheta alone, and d/dbeta d/dpsi alone (AngleChain's weights
// alpha_psi and beta_theta are zero for a finite alpha; a query inside the table has one).
// Without calls but the binary search of an axis that is not index-mapped, and libm's sine and
// cosine of an angle beyond sin_cos's own range.
[[gnu::always_inline]] inline bool unsteady_lookup_in_cell(const propload_rt_table* t,
                                                           bool of_alpha, double J, double pitch,
                                                           double alpha, double freq, double re[6],
                                                           double im[6]) {
    const LookupTable* table = t ? t->cross_flow_derivative[of_alpha ? 0 : 1] : nullptr;
    if (!table) return false;
    const auto chain = propload::rt::angle_chain(J, alpha, 0.0);
    const double x[4] = {chain.wind.j_axial, pitch, chain.wind.j_cross, freq};
    if (!propload::rt::all_inside<4>(*table, x)) return false;
    propload::rt::CellPosition p[4];
    propload::rt::locate_inside<4>(*table, x, nullptr, p);
    const std::size_t base = propload::rt::lowest_corner<4>(*table, p);
    if (!propload::rt::known_clean(*table, base)) return false;
    double reference[12], derivative[12] = {};
    propload::rt::blend_component_corners<4, 12>(*table, base, p, reference);
    add_turned(reference, chain.wind, of_alpha ? chain.alpha_theta : chain.beta_psi, derivative);
    copy_split(derivative, re, im);
    return true;
}

} // namespace

extern "C" {

int propload_rt_open(const char* path, propload_rt_table** out, char* err, size_t errlen) {
    return propload_rt_open_ex(path, PROPLOAD_RT_CLAMP, out, err, errlen);
}

int propload_rt_open_ex(const char* path, unsigned options, propload_rt_table** out, char* err,
                        size_t errlen) {
    try {
        if (!path || !out) {
            set_error(err, errlen, "propload_rt_open: null argument");
            return 1;
        }
        *out = nullptr;
        propload::rt::TableSet set;
        if (const auto problem = propload::rt::load_table_file(path, set); !problem.empty()) {
            set_error(err, errlen, problem);
            return 2;
        }
        return finish_open(std::move(set), options, out);
    } catch (const std::exception& e) {
        set_error(err, errlen, std::string("propload_rt_open: ") + e.what());
    } catch (...) {
        set_error(err, errlen, "propload_rt_open: unknown error");
    }
    return 3;
}

int propload_rt_open_memory(const void* data, size_t size, unsigned options,
                            propload_rt_table** out, char* err, size_t errlen) {
    try {
        if (!data || !out) {
            set_error(err, errlen, "propload_rt_open_memory: null argument");
            return 1;
        }
        *out = nullptr;
        propload::rt::TableSet set;
        if (const auto problem =
                propload::rt::from_rt_binary(static_cast<const unsigned char*>(data), size, set);
            !problem.empty()) {
            set_error(err, errlen, "memory table: " + problem);
            return 2;
        }
        return finish_open(std::move(set), options, out);
    } catch (...) {
        set_error(err, errlen, "propload_rt_open_memory: out of memory or unknown error");
    }
    return 3;
}

void propload_rt_close(propload_rt_table* t) {
    delete t;
}

PROPLOAD_RT_ISA_CLONES unsigned propload_rt_steady(const propload_rt_table* t, double J,
                                                   double pitch, double alpha, double beta,
                                                   double coeff[6]) {
    return steady_lookup(t, nullptr, J, pitch, alpha, beta, coeff);
}

unsigned propload_rt_steady_hinted(const propload_rt_table* t, propload_rt_hint* hint, double J,
                                   double pitch, double alpha, double beta, double coeff[6]) {
    return steady_lookup(t, hint ? hint->cell : nullptr, J, pitch, alpha, beta, coeff);
}

PROPLOAD_RT_ISA_CLONES unsigned propload_rt_steady_velocity(const propload_rt_table* t,
                                                            double pitch, double u, double v,
                                                            double w, double n, double diameter,
                                                            double coeff[6]) {
    if (velocity_lookup_in_cell(t, nullptr, pitch, u, v, w, n, diameter, coeff)) return 0;
    return velocity_lookup(t, nullptr, pitch, u, v, w, n, diameter, coeff);
}

PROPLOAD_RT_ISA_CLONES unsigned
propload_rt_steady_velocity_hinted(const propload_rt_table* t, propload_rt_hint* hint, double pitch,
                                   double u, double v, double w, double n, double diameter,
                                   double coeff[6]) {
    if (!hint) return velocity_lookup(t, nullptr, pitch, u, v, w, n, diameter, coeff);
    if (velocity_lookup_in_cell(t, hint->cell, pitch, u, v, w, n, diameter, coeff)) return 0;
    return velocity_lookup(t, hint->cell, pitch, u, v, w, n, diameter, coeff);
}

PROPLOAD_RT_ISA_CLONES unsigned propload_rt_steady_batch(const propload_rt_table* t, size_t n,
                                                         const double* J, const double* pitch,
                                                         const double* alpha, const double* beta,
                                                         double* coeff, unsigned* flags) {
    if (!J || !pitch || !alpha || !beta || !coeff) return PROPLOAD_RT_NO_TABLE;
    unsigned all = 0;
    for (size_t i = 0; i < n; ++i) {
        const unsigned f =
            steady_lookup(t, nullptr, J[i], pitch[i], alpha[i], beta[i], coeff + 6 * i);
        if (flags) flags[i] = f;
        all |= f;
    }
    return all;
}

PROPLOAD_RT_ISA_CLONES unsigned propload_rt_steady_velocity_batch(
    const propload_rt_table* t, size_t n, const double* pitch, const double* u, const double* v,
    const double* w, const double* rev_per_s, double diameter, double* coeff, unsigned* flags) {
    if (!pitch || !u || !v || !w || !rev_per_s || !coeff) return PROPLOAD_RT_NO_TABLE;
    unsigned all = 0;
    const LookupTable* table = t ? t->set.get(TableKind::steady) : nullptr; // taken once
    for (size_t i = 0; i < n; ++i) {
        double* c = coeff + 6 * i;
        unsigned f = PROPLOAD_RT_NO_TABLE;
        if (table)
            f = batch_velocity_lookup(t, *table, pitch[i], u[i], v[i], w[i], rev_per_s[i], diameter,
                                      c);
        else
            fill_nan(c, 6);
        if (flags) flags[i] = f;
        all |= f;
    }
    return all;
}

PROPLOAD_RT_ISA_CLONES unsigned propload_rt_unsteady(const propload_rt_table* t, int wrt, double J,
                                                     double pitch, double alpha, double freq,
                                                     double re[6], double im[6]) {
    if (!re || !im || (wrt != PROPLOAD_RT_WRT_ALPHA && wrt != PROPLOAD_RT_WRT_BETA)) {
        if (re) fill_nan(re, 6);
        if (im) fill_nan(im, 6);
        return PROPLOAD_RT_NO_TABLE;
    }
    const bool of_alpha = wrt == PROPLOAD_RT_WRT_ALPHA;
    if (unsteady_lookup_in_cell(t, of_alpha, J, pitch, alpha, freq, re, im)) return 0;
    double derivative[12];
    const unsigned flags =
        unsteady_lookup(t, J, pitch, alpha, 0.0, freq, of_alpha ? derivative : nullptr,
                        of_alpha ? nullptr : derivative);
    copy_split(derivative, re, im);
    return flags;
}

PROPLOAD_RT_ISA_CLONES unsigned
propload_rt_unsteady_derivatives(const propload_rt_table* t, double J, double pitch, double alpha,
                                 double beta, double freq, double d_alpha_re[6],
                                 double d_alpha_im[6], double d_beta_re[6], double d_beta_im[6]) {
    double both[2][12];
    const unsigned flags = unsteady_lookup(t, J, pitch, alpha, beta, freq, both[0], both[1]);
    copy_split(both[0], d_alpha_re, d_alpha_im);
    copy_split(both[1], d_beta_re, d_beta_im);
    return flags;
}

int propload_rt_format_version(const propload_rt_table* t) {
    return t ? static_cast<int>(t->set.frame) : 0;
}

const char* propload_rt_instruction_set(void) {
#ifdef PROPLOAD_RT_HAS_ISA_CLONES
    // The test of the clones' resolvers (libgcc's, which includes the OS's support of AVX state).
    return __builtin_cpu_supports("avx2") ? "avx2" : "baseline";
#else
    return "baseline";
#endif
}

size_t propload_rt_axis(const propload_rt_table* t, int table, int axis, double* values,
                        size_t capacity) {
    if (!t || table < 0 || table >= 3 || axis < 0 || axis >= 4) return 0;
    const LookupTable* lookup = t->set.get(static_cast<TableKind>(table));
    if (!lookup || static_cast<size_t>(axis) >= lookup->dimensions) return 0;
    const auto& b = lookup->axes[static_cast<std::size_t>(axis)].breakpoints();
    if (values) {
        for (size_t i = 0; i < b.size() && i < capacity; ++i)
            values[i] = b[i];
    }
    return b.size();
}

void propload_rt_dimensional(const double coeff[6], double rho, double n, double diameter,
                             double loads[6]) {
    if (!coeff || !loads) return;
    const double R = 0.5 * diameter;
    const double tip_speed = 2.0 * std::numbers::pi * n * R;
    const double force = 0.5 * rho * tip_speed * tip_speed * std::numbers::pi * R * R;
    for (int c = 0; c < 3; ++c)
        loads[c] = coeff[c] * force;
    for (int c = 3; c < 6; ++c)
        loads[c] = coeff[c] * force * R;
}

size_t propload_rt_table_flag_text(const propload_rt_table* t, unsigned flags, int table,
                                   char* text, size_t capacity) {
    if (!t || !cross_flow(t)) return propload_rt_flag_text(flags, table, text, capacity);
    return propload::rt::describe_flags(flags, propload::table_v2::axis_names, text, capacity);
}

void propload_rt_body_axes(const double in[6], double out[6]) {
    if (!in || !out) return;
    for (int c = 0; c < 6; ++c)
        out[c] = c % 3 == 0 ? in[c] : -in[c];
}

double propload_rt_advance_ratio(double airspeed, double n, double diameter) {
    const double nd = n * diameter;
    return nd != 0.0 ? airspeed / nd : 0.0;
}

} // extern "C"

/* propload runtime: real-time lookup of propeller load coefficients in tables made by
 * `propload generate` (HDF5, table format version 1) or `propload export --format rt-binary`.
 *
 * Plain C99 and C++. After propload_rt_open, lookups allocate nothing, perform no I/O, take a
 * bounded number of operations, never throw, and may run concurrently on one table.
 *
 * Units: radians for pitch, alpha and beta; J = V/(nD); freq = f/n (excitation frequency over
 * rotational frequency). Coefficients in the thesis normalisation (README, "Axes and signs"):
 * order CFx CFy CFz CMx CMy CMz.
 *
 * Return value of the lookups: 0 when every input lay inside its axis, otherwise the OR of flag
 * bits (PROPLOAD_RT_BELOW(axis) etc.); the result is still computed (clamped, or extrapolated
 * linearly when the table was opened with PROPLOAD_RT_EXTRAPOLATE), except for NaN input,
 * which gives NaN output. */
#ifndef PROPLOAD_RUNTIME_H
#define PROPLOAD_RUNTIME_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct propload_rt_table propload_rt_table;

/* Axes: 0 J, 1 pitch, 2 alpha, 3 beta (steady) or freq (unsteady). */
#define PROPLOAD_RT_AXIS_J 0
#define PROPLOAD_RT_AXIS_PITCH 1
#define PROPLOAD_RT_AXIS_ALPHA 2
#define PROPLOAD_RT_AXIS_BETA 3
#define PROPLOAD_RT_AXIS_FREQ 3

/* Flag bits of a lookup: three per axis. */
#define PROPLOAD_RT_BELOW(axis) (1u << (3 * (axis)))
#define PROPLOAD_RT_ABOVE(axis) (1u << (3 * (axis) + 1))
#define PROPLOAD_RT_NAN(axis) (1u << (3 * (axis) + 2))
#define PROPLOAD_RT_FLAGGED_POINT (1u << 12) /* a corner used was flagged by the solver */
#define PROPLOAD_RT_NO_TABLE (1u << 13)      /* the file holds no such table, or bad arguments */

/* Open options. */
#define PROPLOAD_RT_CLAMP 0u
#define PROPLOAD_RT_EXTRAPOLATE 1u

/* Tables of the unsteady lookups. */
#define PROPLOAD_RT_WRT_ALPHA 0
#define PROPLOAD_RT_WRT_BETA 1

/* Opens an HDF5 table (when the library was built with HDF5) or an rt-binary table, chosen by
 * the file's signature. Returns 0 and sets *out, or a non-zero code with a message in err. */
int propload_rt_open(const char* path, propload_rt_table** out, char* err, size_t errlen);
int propload_rt_open_ex(const char* path, unsigned options, propload_rt_table** out, char* err,
                        size_t errlen);
/* Opens an rt-binary table held in memory (copied; the buffer may be freed afterwards). */
int propload_rt_open_memory(const void* data, size_t size, unsigned options,
                            propload_rt_table** out, char* err, size_t errlen);
void propload_rt_close(propload_rt_table* t);

unsigned propload_rt_steady(const propload_rt_table* t, double J, double pitch, double alpha,
                            double beta, double coeff[6]);
unsigned propload_rt_unsteady(const propload_rt_table* t, int wrt, double J, double pitch,
                              double alpha, double freq, double re[6], double im[6]);

/* Search hint for time-stepping loops: the caller owns it; zero-initialise it once per stream of
 * lookups. With a hint, a lookup near the previous one finds its cell in O(1). */
typedef struct propload_rt_hint {
    unsigned cell[4];
} propload_rt_hint;
unsigned propload_rt_steady_hinted(const propload_rt_table* t, propload_rt_hint* hint, double J,
                                   double pitch, double alpha, double beta, double coeff[6]);

/* Batch: n points, inputs and outputs as arrays (coeff holds 6 n values); flags[i] per point
 * (flags may be NULL). Returns the OR of all flags. */
unsigned propload_rt_steady_batch(const propload_rt_table* t, size_t n, const double* J,
                                  const double* pitch, const double* alpha, const double* beta,
                                  double* coeff, unsigned* flags);

/* Axis queries: table 0 steady, 1 d_alpha, 2 d_beta. Return the number of breakpoints (0 when
 * absent); copy at most capacity of them into values (which may be NULL). */
size_t propload_rt_axis(const propload_rt_table* t, int table, int axis, double* values,
                        size_t capacity);

/* Describes the flag bits of a lookup in words, e.g. "alpha is NaN; J above the table's range",
 * for messages; table 0 steady, 1 d_alpha, 2 d_beta names the fourth axis beta or freq. Writes
 * at most capacity bytes (NUL-terminated) and returns the length of the whole text, as snprintf;
 * "no flags" for 0. */
size_t propload_rt_flag_text(unsigned flags, int table, char* text, size_t capacity);

/* Coefficients to newtons and newton-metres: rho air density (kg/m^3), airspeed (m/s),
 * rotational speed n (rev/s), diameter D (m); F = CF rho (omega R)^2 pi R^2 / 2,
 * M = CM rho (omega R)^2 pi R^3 / 2 with omega = 2 pi n, R = D/2. */
void propload_rt_dimensional(const double coeff[6], double rho, double n, double diameter,
                             double loads[6]);
/* J = V / (n D), or 0 when n D = 0. */
double propload_rt_advance_ratio(double airspeed, double n, double diameter);

#ifdef __cplusplus
}
#endif

#endif

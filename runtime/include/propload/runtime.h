/* propload runtime: real-time lookup of propeller load coefficients in tables made by
 * `propload generate` (HDF5, table format version 2 or 1) or `propload export --format
 * rt-binary`. Every entry point serves both versions: a version 2 table holds the loads over
 * (J_axial, pitch, J_cross) in the frame of its cross-flow and turns them to any inflow
 * direction exactly; a version 1 table spans (J, pitch, alpha, beta) as it was generated.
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

/* Axes of a version 1 table: 0 J, 1 pitch, 2 alpha, 3 beta (steady) or freq (unsteady). */
#define PROPLOAD_RT_AXIS_J 0
#define PROPLOAD_RT_AXIS_PITCH 1
#define PROPLOAD_RT_AXIS_ALPHA 2
#define PROPLOAD_RT_AXIS_BETA 3
#define PROPLOAD_RT_AXIS_FREQ 3
/* Axes of a version 2 table: 0 J_axial = u/(nD) = J cos(theta), 1 pitch, 2 J_cross =
 * sqrt(v^2 + w^2)/(nD) = J sin(theta), 3 freq (unsteady tables only); theta is the total
 * incidence, cos(theta) = cos(alpha) cos(beta). Flag bits name the axes of the table used. */
#define PROPLOAD_RT_AXIS_J_AXIAL 0
#define PROPLOAD_RT_AXIS_J_CROSS 2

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
/* The table's format version: 2 (every inflow direction), 1 (alpha, beta grid), 0 for NULL. */
int propload_rt_format_version(const propload_rt_table* t);
/* The instruction set the lookups run with on this CPU: "avx2" (their AVX2 clones, chosen at
 * load time) or "baseline" (x86-64 without extensions, or a build without the clones). Both give
 * the same results bit for bit; for a log, or to compare timings between machines. */
const char* propload_rt_instruction_set(void);

/* Any alpha and beta of either sign (version 2 tables: every direction up to the table's
 * largest incidence theta). */
unsigned propload_rt_steady(const propload_rt_table* t, double J, double pitch, double alpha,
                            double beta, double coeff[6]);
/* One derivative at beta = 0 (version 1's entry point, kept). */
unsigned propload_rt_unsteady(const propload_rt_table* t, int wrt, double J, double pitch,
                              double alpha, double freq, double re[6], double im[6]);

/* From the simulator's own variables, without trigonometry (version 2 tables: one square root
 * and two divisions; version 1 tables convert to J, alpha, beta):
 *   u, v, w   the propeller's velocity through the air (m/s) in axes x forward along the shaft,
 *             y right, z down: a simulator's body axes when the shaft lies along body x, so that
 *             alpha = atan2(w, u) and beta = asin(v / V);
 *   n         rotational speed (rev/s), diameter D (m): J_axial = u/(nD), J_cross = |(v, w)|/(nD);
 *   pitch     blade pitch added to the twist (rad).
 * The coefficients come in the propeller axes of the thesis (x forward, y left, z up, README
 * "Axes and signs"), like every other lookup; propload_rt_body_axes turns them to body axes.
 * n D = 0 gives NaN and the NaN flags of axes 0 and 2. */
unsigned propload_rt_steady_velocity(const propload_rt_table* t, double pitch, double u, double v,
                                     double w, double n, double diameter, double coeff[6]);

/* Search hint for time-stepping loops: the caller owns it; zero-initialise it once per stream of
 * lookups. With a hint, a lookup near the previous one finds its cell in O(1). */
typedef struct propload_rt_hint {
    unsigned cell[4];
} propload_rt_hint;
unsigned propload_rt_steady_hinted(const propload_rt_table* t, propload_rt_hint* hint, double J,
                                   double pitch, double alpha, double beta, double coeff[6]);
unsigned propload_rt_steady_velocity_hinted(const propload_rt_table* t, propload_rt_hint* hint,
                                            double pitch, double u, double v, double w, double n,
                                            double diameter, double coeff[6]);

/* Batch: n points, inputs and outputs as arrays (coeff holds 6 n values); flags[i] per point
 * (flags may be NULL). Returns the OR of all flags. */
unsigned propload_rt_steady_batch(const propload_rt_table* t, size_t n, const double* J,
                                  const double* pitch, const double* alpha, const double* beta,
                                  double* coeff, unsigned* flags);
unsigned propload_rt_steady_velocity_batch(const propload_rt_table* t, size_t n,
                                           const double* pitch, const double* u, const double* v,
                                           const double* w, const double* rev_per_s,
                                           double diameter, double* coeff, unsigned* flags);

/* The unsteady derivatives with respect to alpha and to beta (per radian, re and im of each of
 * the six components) at any alpha and beta. A version 2 table gives them from its reference
 * derivatives by the rotation and the chain rule for the change of angles; a version 1 table
 * holds them at beta = 0 only, and answers PROPLOAD_RT_NO_TABLE (NaN) for beta != 0. Any of the
 * four outputs may be NULL. */
unsigned propload_rt_unsteady_derivatives(const propload_rt_table* t, double J, double pitch,
                                          double alpha, double beta, double freq,
                                          double d_alpha_re[6], double d_alpha_im[6],
                                          double d_beta_re[6], double d_beta_im[6]);

/* Axis queries: table 0 steady, 1 d_alpha, 2 d_beta. Return the number of breakpoints (0 when
 * absent); copy at most capacity of them into values (which may be NULL). */
size_t propload_rt_axis(const propload_rt_table* t, int table, int axis, double* values,
                        size_t capacity);

/* Describes the flag bits of a lookup in words, e.g. "alpha is NaN; J above the table's range",
 * for messages; table 0 steady, 1 d_alpha, 2 d_beta names the fourth axis beta or freq. Writes
 * at most capacity bytes (NUL-terminated) and returns the length of the whole text, as snprintf;
 * "no flags" for 0. */
size_t propload_rt_flag_text(unsigned flags, int table, char* text, size_t capacity);
/* The same, naming the axes of t's format version (J_axial, pitch, J_cross, freq for 2). */
size_t propload_rt_table_flag_text(const propload_rt_table* t, unsigned flags, int table,
                                   char* text, size_t capacity);

/* Coefficients to newtons and newton-metres: rho air density (kg/m^3), airspeed (m/s),
 * rotational speed n (rev/s), diameter D (m); F = CF rho (omega R)^2 pi R^2 / 2,
 * M = CM rho (omega R)^2 pi R^3 / 2 with omega = 2 pi n, R = D/2. */
void propload_rt_dimensional(const double coeff[6], double rho, double n, double diameter,
                             double loads[6]);
/* From the propeller axes of the thesis (x forward, y left, z up) to body axes (x forward, y
 * right, z down) for a shaft along body x: (X, -Y, -Z, L, -M, -N). in and out may coincide. */
void propload_rt_body_axes(const double in[6], double out[6]);
/* J = V / (n D), or 0 when n D = 0. */
double propload_rt_advance_ratio(double airspeed, double n, double diameter);

#ifdef __cplusplus
}
#endif

#endif

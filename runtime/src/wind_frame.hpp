#pragma once
// The rotor's symmetry (README, "Axes and signs"; schemas/table-v2.md): the loads depend on the
// advance ratio's axial part J_axial = u/(nD) and its cross-flow part J_cross = sqrt(v^2 +
// w^2)/(nD), and the direction of the cross-flow in the disk plane only turns the four in-plane
// components about x. A version 2 table holds them in its reference frame, where the cross-flow
// wind runs along +z (alpha = theta, beta = 0); these functions take a query there and bring
// the result back. Always inline: the hot path of every lookup. No trigonometry on the velocity
// path.
#include "sin_cos.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace propload::rt {

struct WindDirection {
    double j_axial = 0.0, j_cross = 0.0; // J cos(theta) and J sin(theta)
    double ey = 0.0, ez = 1.0; // unit direction of the cross-flow wind in the disk plane (y, z)
};

// (u, v, w): the propeller's velocity through the air in axes x forward along the shaft, y
// right, z down (a simulator's body axes); inverse_nd = 1 / (n D). The relative wind in the
// propeller axes of the thesis (y left, z up) is then (-u, v, w): y and z change sign twice.
// The common cases, a cross-flow speed whose squares are far from underflow and overflow, or no
// cross-flow at all (the reference direction, ey 0 and ez 1, as d holds it): whether it is one,
// and then the direction into d (else d holds J_axial and J_cross only).
[[gnu::always_inline]] inline bool regular_wind_of_velocity(double u, double v, double w,
                                                            double inverse_nd, WindDirection& d) {
    d.j_axial = u * inverse_nd;
    // J_cross >= 0: a negative n D turns the direction of the cross-flow instead.
    const double scale = std::abs(inverse_nd), turn = std::copysign(1.0, inverse_nd);
    // The cross-flow speed before the scaling, so that its square root runs beside the division
    // that gave inverse_nd (the lookup's longest chain of dependent instructions).
    const double cross = std::sqrt(v * v + w * w);
    d.j_cross = cross * scale; // NaN for a NaN component
    if (v == 0.0 && w == 0.0) return true;
    if (!(cross >= 1e-150 && cross <= 1e150)) return false;
    const double inverse = turn / cross;
    d.ey = v * inverse;
    d.ez = w * inverse;
    return true;
}

[[gnu::always_inline]] inline WindDirection wind_of_velocity(double u, double v, double w,
                                                             double inverse_nd) {
    WindDirection d;
    if (regular_wind_of_velocity(u, v, w, inverse_nd, d)) return d;
    const double scale = std::abs(inverse_nd), turn = std::copysign(1.0, inverse_nd);
    const double cross = std::sqrt(v * v + w * w); // as above: a rare case
    if (!std::isnan(cross) && (v != 0.0 || w != 0.0)) {
        // Squares that underflow or overflow, or an infinite cross-flow: the components scaled
        // by the larger, the infinite ones as +-1 (inf / inf would be NaN).
        const double larger = std::max(std::abs(v), std::abs(w));
        const auto unit = [larger](double c) {
            return std::isinf(larger) ? (std::isinf(c) ? std::copysign(1.0, c) : 0.0) : c / larger;
        };
        const double y = unit(v), z = unit(w), length = std::sqrt(y * y + z * z);
        d.ey = turn * y / length;
        d.ez = turn * z / length;
        if (!std::isinf(larger)) d.j_cross = larger * (length * scale);
    }
    return d;
}

// From the angles: (u, v, w) = J (cos(alpha) cos(beta), sin(beta), cos(beta) sin(alpha)), the
// relative wind of eqs. 2.10-2.12 with n D = 1.
[[gnu::always_inline]] inline WindDirection wind_of_angles(double J, double alpha, double beta) {
    const SinCos a = sin_cos(alpha), b = sin_cos(beta);
    return wind_of_velocity(J * b.cos * a.cos, J * b.sin, J * b.cos * a.sin, 1.0);
}

// Turns the six components (CFx CFy CFz CMx CMy CMz, each `stride` doubles apart; the unsteady
// tables interleave re and im) from the reference frame to the wind's: the rotation about x
// that takes +z to (ey, ez).
[[gnu::always_inline]] inline void rotate_from_reference(const double* reference,
                                                         const WindDirection& d, double* out,
                                                         std::size_t stride = 1) {
    for (std::size_t pair = 0; pair < 2; ++pair) {
        const std::size_t x = 3 * pair * stride, y = x + stride, z = y + stride;
        const double ry = reference[y], rz = reference[z];
        out[x] = reference[x];
        out[y] = ry * d.ez + rz * d.ey;
        out[z] = rz * d.ez - ry * d.ey;
    }
}

// The same for a reference whose CFy and CMy are zero (a steady table of format 2, which stores
// CFx CFz CMx CMz: LookupTable::stores_mirror_plane_components): the rotation of (0, rz) is
// (rz ey, rz ez).
[[gnu::always_inline]] inline void
rotate_mirror_plane_from_reference(const double* stored, const WindDirection& d, double* out) {
    out[0] = stored[0];
    out[1] = stored[1] * d.ey;
    out[2] = stored[1] * d.ez;
    out[3] = stored[2];
    out[4] = stored[3] * d.ey;
    out[5] = stored[3] * d.ez;
}

// The chain rule from the reference derivatives to those with respect to alpha and beta: the
// relative wind's unit vector q = (-cos(b) cos(a), sin(b), cos(b) sin(a)) moves, per radian of
// alpha or beta, along dq/da = (cos(b) sin(a), 0, cos(b) cos(a)) and dq/db = (sin(b) cos(a),
// cos(b), -sin(b) sin(a)); its projections on the reference directions, turned into the wind's
// frame, t_theta = (sin(theta), cos(theta) ey, cos(theta) ez) (the reference alpha) and t_psi =
// (0, ez, -ey) (the reference beta), weigh the two reference derivatives.
struct AngleChain {
    WindDirection wind;
    double alpha_theta = 1.0, alpha_psi = 0.0, beta_theta = 0.0, beta_psi = 1.0;
};

[[gnu::always_inline]] inline AngleChain angle_chain(double J, double alpha, double beta) {
    const SinCos a = sin_cos(alpha), b = sin_cos(beta);
    const double ca = a.cos, sa = a.sin, cb = b.cos, sb = b.sin;
    AngleChain c;
    const double qy = sb, qz = cb * sa, cos_theta = cb * ca;
    // Without sideslip (the version 1 entry point) the square root and the divisions below
    // give |qz|, ey = qy and ez = sign(qz) exactly: taken without them.
    const bool no_sideslip = qy == 0.0;
    const double sin_theta = no_sideslip ? std::abs(qz) : std::sqrt(qy * qy + qz * qz);
    // What wind_of_angles gives, with the direction of the cross-flow from the angles alone, so
    // that it is defined at J = 0 too.
    c.wind.j_axial = J * cos_theta;
    c.wind.j_cross = std::abs(J) * sin_theta;
    if (no_sideslip) {
        c.wind.ey = qy;
        if (sin_theta > 0.0) c.wind.ez = std::copysign(1.0, qz);
    } else if (sin_theta > 0.0) {
        c.wind.ey = qy / sin_theta;
        c.wind.ez = qz / sin_theta;
    }
    const double ey = c.wind.ey, ez = c.wind.ez;
    c.alpha_theta = cb * sa * sin_theta + cb * ca * cos_theta * ez;
    c.alpha_psi = -cb * ca * ey;
    c.beta_theta = sb * ca * sin_theta + cos_theta * (cb * ey - sb * sa * ez);
    c.beta_psi = cb * ez + sb * sa * ey;
    return c;
}

} // namespace propload::rt

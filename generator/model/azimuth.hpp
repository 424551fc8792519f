#pragma once
// A blade azimuth gamma with its sine and cosine, so that the azimuths of a ring (gamma_c +- delta)
// and the phase-lagged ones (gamma + Delta_gamma, sec. 2.6) follow by angle addition, one sine and
// cosine per offset instead of one per use.
#include <cmath>

namespace propload {

struct Azimuth {
    double gamma, sin, cos;

    static Azimuth zero() { return {0.0, 0.0, 1.0}; }
    static Azimuth of(double gamma) { return {gamma, std::sin(gamma), std::cos(gamma)}; }
    // The same, from a table where gamma is a node of a ring's trapezoid, pi k / n with n a power
    // of two up to ring_node_divisions (as detail::RingTrapezoid places them: bit for bit the
    // value pi j / ring_node_divisions, j = k ring_node_divisions / n); std::sin and std::cos
    // elsewhere. Equal to of(gamma) bit for bit.
    static Azimuth of_ring_node(double gamma);
    static constexpr int ring_node_divisions = 256;
    // a + b
    static Azimuth sum(const Azimuth& a, const Azimuth& b) {
        return {a.gamma + b.gamma, a.sin * b.cos + a.cos * b.sin, a.cos * b.cos - a.sin * b.sin};
    }
    // -gamma
    Azimuth mirrored() const { return {-gamma, -sin, cos}; }
};

} // namespace propload

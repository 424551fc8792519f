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
    // a + b
    static Azimuth sum(const Azimuth& a, const Azimuth& b) {
        return {a.gamma + b.gamma, a.sin * b.cos + a.cos * b.sin, a.cos * b.cos - a.sin * b.sin};
    }
    // -gamma
    Azimuth mirrored() const { return {-gamma, -sin, cos}; }
};

} // namespace propload

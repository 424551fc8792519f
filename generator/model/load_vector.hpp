#pragma once
// The six load components on the propeller axis, in the order CFx CFy CFz CMx CMy CMz, as a
// plain array of a real or complex scalar, with the few vector operations the integrators need.
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace propload {

inline constexpr std::size_t load_component_count = 6;
inline constexpr std::array<const char*, load_component_count> load_component_names{
    "CFx", "CFy", "CFz", "CMx", "CMy", "CMz"};

template <class Scalar>
using LoadVector = std::array<Scalar, load_component_count>;

// Whether every component is finite (real and imaginary parts of a complex one).
inline bool is_finite(double v) {
    return std::isfinite(v);
}
inline bool is_finite(const std::complex<double>& v) {
    return std::isfinite(v.real()) && std::isfinite(v.imag());
}
template <class Scalar>
bool all_finite(const LoadVector<Scalar>& v) {
    for (const auto& c : v) {
        if (!is_finite(c)) return false;
    }
    return true;
}

// |v|: for a complex component the square root of its norm, not std::abs, which guards against
// an overflow these bounded loads cannot reach by calling hypot (a tenth of an unsteady
// evaluation's time, in the integrators' error estimates).
inline double magnitude_of(double v) {
    return std::abs(v);
}
inline double magnitude_of(const std::complex<double>& v) {
    return std::sqrt(v.real() * v.real() + v.imag() * v.imag());
}

// Vector operations for the integrators, on fixed (std::array) and sized (std::vector, with any
// allocator) vectors of real or complex components.
template <class Scalar, std::size_t N>
std::array<Scalar, N> operator+(std::array<Scalar, N> a, const std::array<Scalar, N>& b) {
    for (std::size_t j = 0; j < N; ++j)
        a[j] += b[j];
    return a;
}
template <class Scalar, std::size_t N>
std::array<Scalar, N>& operator+=(std::array<Scalar, N>& a, const std::array<Scalar, N>& b) {
    for (std::size_t j = 0; j < N; ++j)
        a[j] += b[j];
    return a;
}
template <class Scalar, std::size_t N>
std::array<Scalar, N> operator*(double s, std::array<Scalar, N> a) {
    for (auto& v : a)
        v *= s;
    return a;
}
template <class Scalar, std::size_t N>
std::array<double, N> magnitude(const std::array<Scalar, N>& a) {
    std::array<double, N> m{};
    for (std::size_t j = 0; j < N; ++j)
        m[j] = magnitude_of(a[j]);
    return m;
}
template <class Scalar, std::size_t N>
std::array<Scalar, N> zero_like(const std::array<Scalar, N>&) {
    return {};
}

template <class Scalar, class Alloc>
std::vector<Scalar, Alloc> operator+(std::vector<Scalar, Alloc> a,
                                     const std::vector<Scalar, Alloc>& b) {
    for (std::size_t j = 0; j < a.size(); ++j)
        a[j] += b[j];
    return a;
}
template <class Scalar, class Alloc>
std::vector<Scalar, Alloc>& operator+=(std::vector<Scalar, Alloc>& a,
                                       const std::vector<Scalar, Alloc>& b) {
    for (std::size_t j = 0; j < a.size(); ++j)
        a[j] += b[j];
    return a;
}
template <class Scalar, class Alloc>
std::vector<Scalar, Alloc> operator*(double s, std::vector<Scalar, Alloc> a) {
    for (auto& v : a)
        v *= s;
    return a;
}
template <class Scalar, class Alloc>
std::vector<double> magnitude(const std::vector<Scalar, Alloc>& a) {
    std::vector<double> m(a.size());
    for (std::size_t j = 0; j < a.size(); ++j)
        m[j] = magnitude_of(a[j]);
    return m;
}
template <class Scalar, class Alloc>
std::vector<Scalar, Alloc> zero_like(const std::vector<Scalar, Alloc>& a) {
    return std::vector<Scalar, Alloc>(a.size());
}

// w (a + (4 b + c)), component by component, as one new vector: Simpson's rule on a panel
// (eq. 3.5) with the operations of the expression, so the same bits, without its temporaries.
template <class Vec>
Vec simpson_panel(double w, const Vec& a, const Vec& b, const Vec& c) {
    Vec r = b;
    for (std::size_t j = 0; j < r.size(); ++j)
        r[j] = w * (a[j] + (4.0 * b[j] + c[j]));
    return r;
}

// a += w b, component by component, without a temporary.
template <class Vec>
void add_scaled(Vec& a, double w, const Vec& b) {
    for (std::size_t j = 0; j < a.size(); ++j)
        a[j] += w * b[j];
}

// m += w |a|, component by component, without a temporary (the integrators' running sums of
// magnitudes; m from magnitude() or zero_like of one).
template <class Magnitudes, class Vec>
void add_magnitude(Magnitudes& m, double w, const Vec& a) {
    for (std::size_t j = 0; j < a.size(); ++j)
        m[j] += w * magnitude_of(a[j]);
}

} // namespace propload

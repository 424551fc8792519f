#!/usr/bin/env python3
"""The polynomial coefficients of generator/model/tip_loss.cpp (Prandtl's tip-loss factor).

Prints, as C++ arrays, the monomial coefficients of the Chebyshev interpolants (computed in
50-digit arithmetic with mpmath, Debian python3-mpmath) of
  P(f) = acos(exp(-f)) / sqrt(2 f)               on [0, 1], degree 14
  Q(f) = sqrt(2 f / (exp(2 f) - 1))              on [0, 1], degree 15
  A(z) = asin(sqrt(z)) / sqrt(z)                 on [0, exp(-2)], degree 11
and the largest relative error of each evaluated in double precision by Horner's rule at 4001
points. All three are analytic on their intervals (P and Q have their nearest singularities at
f = +-i pi, A at z = 1), so the interpolants converge geometrically.
usage: scripts/fit_tip_loss.py
"""
import mpmath as mp

mp.mp.dps = 50


def p_of(f):
    f = mp.mpf(f)
    return mp.mpf(1) if f == 0 else mp.acos(mp.exp(-f)) / mp.sqrt(2 * f)


def q_of(f):
    f = mp.mpf(f)
    return mp.mpf(1) if f == 0 else mp.sqrt(2 * f / mp.expm1(2 * f))


def a_of(z):
    z = mp.mpf(z)
    return mp.mpf(1) if z == 0 else mp.asin(mp.sqrt(z)) / mp.sqrt(z)


def monomial_interpolant(function, a, b, degree):
    """Coefficients in x of the Chebyshev interpolant of function on [a, b]."""
    count = degree + 1
    a, b = mp.mpf(a), mp.mpf(b)
    nodes = [mp.cos(mp.pi * (k + mp.mpf(1) / 2) / count) for k in range(count)]
    values = [function((b - a) / 2 * t + (b + a) / 2) for t in nodes]
    chebyshev = [
        (2 if j else 1)
        * sum(values[k] * mp.cos(mp.pi * j * (k + mp.mpf(1) / 2) / count) for k in range(count))
        / count
        for j in range(count)
    ]
    # T_j(t) as monomials in t, then t = scale x + shift
    t_powers = [[mp.mpf(1)], [mp.mpf(0), mp.mpf(1)]]
    for j in range(2, count):
        following = [mp.mpf(0)] + [2 * v for v in t_powers[j - 1]]
        for i, v in enumerate(t_powers[j - 2]):
            following[i] -= v
        t_powers.append(following)
    in_t = [mp.mpf(0)] * count
    for j in range(count):
        for i, v in enumerate(t_powers[j]):
            in_t[i] += chebyshev[j] * v
    scale, shift = 2 / (b - a), -(a + b) / (b - a)
    in_x = [mp.mpf(0)] * count
    for i in range(count):
        for k in range(i + 1):
            in_x[k] += in_t[i] * mp.binomial(i, k) * scale**k * shift ** (i - k)
    return [float(v) for v in in_x]


def horner(coefficients, x):
    result = coefficients[-1]
    for c in reversed(coefficients[:-1]):
        result = result * x + c
    return result


def main():
    for name, function, a, b, degree in [
        ("p_coefficients", p_of, 0, 1, 14),
        ("q_coefficients", q_of, 0, 1, 15),
        ("a_coefficients", a_of, 0, mp.exp(-2), 11),
    ]:
        coefficients = monomial_interpolant(function, a, b, degree)
        worst = 0.0
        for k in range(4001):
            x = float(mp.mpf(a) + (mp.mpf(b) - a) * k / 4000)
            exact = function(x)
            worst = max(worst, abs(float((mp.mpf(horner(coefficients, x)) - exact) / exact)))
        print(f"// largest relative error in double: {worst:.2e}")
        print(f"constexpr std::array<double, {len(coefficients)}> {name}{{")
        for c in coefficients:
            print(f"    {c!r},")
        print("};")


if __name__ == "__main__":
    main()

#!/usr/bin/python3
"""Time of propload.Table.steady per point: one vectorised call on N points (default 1e6)
against a Python loop of scalar calls (on a sample of the points, time per point). On a table of
format 2 also Table.steady_velocity, vectorised. The points: random in the box of the table's
axes (format 2: J_axial, pitch, J_cross, with the cross-flow in a random direction).

usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_lookup.py TABLE.h5 [N]
"""
import sys
import time

import numpy as np

import propload


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    table = propload.Table(sys.argv[1])
    n = int(float(sys.argv[2])) if len(sys.argv) == 3 else 1_000_000
    axes = table.axes["steady"]
    rng = np.random.default_rng(1)
    box = [rng.uniform(a.values[0], a.values[-1], n) for a in axes.values()]
    if table.format_version == 2:
        j_axial, pitch, j_cross = box
        psi = rng.uniform(0.0, 2.0 * np.pi, n)
        v, w = j_cross * np.cos(psi), j_cross * np.sin(psi)
        J = np.hypot(j_axial, j_cross)
        points = [J, pitch, np.arctan2(w, j_axial), np.arcsin(np.divide(v, J, where=J > 0, out=np.zeros(n)))]
        ones = np.ones(n)
        table.steady_velocity(pitch, j_axial, v, w, ones, 1.0)  # warm-up: the first call pages
        start = time.perf_counter()                               # its output in
        table.steady_velocity(pitch, j_axial, v, w, ones, 1.0)
        velocity = (time.perf_counter() - start) / n
    else:
        points = box

    table.steady(*points)  # warm-up
    start = time.perf_counter()
    coeff, _ = table.steady(*points)
    vectorised = (time.perf_counter() - start) / n

    loop_n = min(n, 20_000)
    start = time.perf_counter()
    for i in range(loop_n):
        c, _ = table.steady(points[0][i], points[1][i], points[2][i], points[3][i])
    looped = (time.perf_counter() - start) / loop_n
    assert np.array_equal(c, coeff[loop_n - 1])

    print(f"table {sys.argv[1]}")
    print(f"vectorised: {n} points in one call, {vectorised * 1e9:8.1f} ns per point")
    print(f"Python loop: {loop_n} scalar calls,  {looped * 1e9:8.1f} ns per point "
          f"({looped / vectorised:.0f} times slower)")
    if table.format_version == 2:
        print(f"steady_velocity: {n} points in one call, {velocity * 1e9:8.1f} ns per point")


if __name__ == "__main__":
    main()

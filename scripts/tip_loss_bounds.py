#!/usr/bin/env python3
"""The greatest values of the tip-loss factor's derivative terms that the section solver bounds
(generator/model/tip_loss.hpp): with F = 2/pi arccos(e^-f), f = c / u, u = |sin phi| (eqs.
2.32-2.33),
  |u dF/du|                 = (2/pi) f e^-f / sqrt(1 - e^-2f),
  |2 dF/du + u d2F/du2| u   = |d2F/df2| f^2,
  |2 dF/du + u d2F/du2| c   = |d2F/df2| f^3,   d2F/df2 = -(2/pi) e^2f / (e^2f - 1)^(3/2).
Each is maximised over f > 0 on a fine grid, refined by golden-section search, and printed with
the value rounded up to 5 digits as tip_loss.hpp keeps it. Needs numpy."""
import math

import numpy as np


def log_slope(f):
    return 2.0 / math.pi * f * math.exp(-f) / math.sqrt(-math.expm1(-2.0 * f))


def curvature(f):
    # e^2f / (e^2f - 1)^(3/2) = e^-f / (1 - e^-2f)^(3/2)
    return 2.0 / math.pi * math.exp(-f) / (-math.expm1(-2.0 * f)) ** 1.5


def greatest(g):
    grid = np.linspace(1e-6, 60.0, 600001)
    values = [g(f) for f in grid]
    i = int(np.argmax(values))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    for _ in range(200):
        a, b = hi - ratio * (hi - lo), lo + ratio * (hi - lo)
        if g(a) > g(b):
            hi = b
        else:
            lo = a
    f = 0.5 * (lo + hi)
    return f, g(f)


for name, g in [("tip_loss_log_slope_bound", log_slope),
                ("tip_loss_curvature_per_u", lambda f: curvature(f) * f * f),
                ("tip_loss_curvature_per_c", lambda f: curvature(f) * f ** 3)]:
    f, value = greatest(g)
    print(f"{name}: greatest {value:.9f} at f = {f:.4f}, kept as {math.ceil(value * 1e5) / 1e5:.5f}")

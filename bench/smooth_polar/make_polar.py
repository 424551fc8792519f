#!/usr/bin/env python3
"""Writes analytic.polar: a smooth (infinitely differentiable) stand-in for an airfoil polar, at
1 deg steps over [-180, 180] deg, for the bench's direct-model timing on a smooth integrand
(README, "Benchmark"). With e = alpha - alpha0 (alpha0 = -4 deg), the attached-flow lift
2 pi sin(e) cos(e) blends into the flat plate's 2 sin(e) cos(e) through
s = 1 / (1 + (e / 15 deg)^8) (stall near 15 deg), and cD = 0.008 + 0.012 sin(e)^2 +
1.8 sin(e)^2 (1 - s). Not a real airfoil: only its smoothness matters here."""
import math
import sys

ALPHA0_DEG, STALL_DEG = -4.0, 15.0


def coefficients(alpha_deg):
    e = math.radians(alpha_deg - ALPHA0_DEG)
    e = math.atan2(math.sin(e), math.cos(e))  # in (-pi, pi]
    s = 1.0 / (1.0 + (e / math.radians(STALL_DEG)) ** 8)
    lift = (2.0 * math.pi * s + 2.0 * (1.0 - s)) * math.sin(e) * math.cos(e)
    drag = 0.008 + 0.012 * math.sin(e) ** 2 + 1.8 * math.sin(e) ** 2 * (1.0 - s)
    return lift, drag


def main(path):
    with open(path, "w") as out:
        out.write("# analytic smooth polar, bench/smooth_polar/make_polar.py (not a real airfoil)\n")
        out.write("# alpha_deg cL cD\n")
        for k in range(-180, 181):
            lift, drag = coefficients(k)
            out.write(f"{k:.6f} {lift:.9f} {drag:.9f}\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "analytic.polar")

#!/usr/bin/env python3
"""Closed-form answers of the tutorial models, independent of sinew (the examples test reads
the *.expected.json this writes). Units: mm, N, N/mm^2 (= MPa); EA = E pi r^2."""
import json
import math
from pathlib import Path

EA = 1000.0 * math.pi * 0.5**2  # N: 1 GPa = 1000 N/mm^2, r = 0.5 mm


def bisect(f, lo, hi, steps=200):
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        if (f(lo) < 0) == (f(mid) < 0):
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def v_cable():
    # C at (0, -y): 2 T y / L = 10 N with L = sqrt(30^2 + y^2), T = EA (L - 49.9) / 49.9.
    def imbalance(y):
        length = math.hypot(30, y)
        return 2 * EA * (length - 49.9) / 49.9 * y / length - 10

    y = bisect(imbalance, 40.0, 45.0)
    t = EA * (math.hypot(30, y) - 49.9) / 49.9
    return {"name": "hang", "tension_N": {"AC": t, "BC": t}}


def pulley():
    # Frictionless: the rope carries the load, 20 N, on both sides of the pulley.
    return {"name": "hang", "tension_N": {"ROPE": 20.0}}


def junction(e_slip=1000.0):
    # A at (-d, 0, 0) by symmetry: F = T_CS + 2 T_band cos t, each from its own stretch.
    ea_slip = e_slip * math.pi * 0.5**2
    band_rest = math.hypot(30, 10)

    def tensions(d):
        band = math.hypot(30 + d, 10)
        t_cs = ea_slip * d / 30
        t_band = EA * (band - band_rest) / band_rest
        return t_cs, t_band, (30 + d) / band

    def imbalance(d):
        t_cs, t_band, cos_t = tensions(d)
        return t_cs + 2 * t_band * cos_t - 30

    t_cs, t_band, _ = tensions(bisect(imbalance, 0.0, 5.0))
    return {"name": "pull", "tension_N": {"CS": t_cs, "radial.LB": t_band, "ulnar.LB": t_band,
                                          "EC": 30.0}}


def write(name, case):
    doc = {"computed_by": "examples/tutorial/compute_expected.py (independent of sinew)",
           "tolerance_N": 0.01, "cases": [case]}
    path = Path(__file__).with_name(name + ".expected.json")
    path.write_text(json.dumps(doc, indent=2) + "\n")
    print(path.name, case["tension_N"])


if __name__ == "__main__":
    write("1_v_cable", v_cable())
    write("2_pulley", pulley())
    write("3_junction", junction())

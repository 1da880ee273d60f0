"""CPD/ICPD spacing cost against the point count (docs/methods.md#decision-cpd-solver).

A 40-point sine interpolated by the workbench is the B-spline source; CPD places 1000, 3000
and 10000 points on it (the cost must grow about linearly: 3000 points at most ~5x the cost
of 1000), ICPD the same on a sine with 127 inflections at 147 points.  Prints seconds and
the ratio; exits 1 when 3000 points cost more than 5x 1000.
"""
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import numpy as np  # noqa: E402

from nurbs_wb.core.curve_source import AnalyticCurve, SplineSource  # noqa: E402
from nurbs_wb.core.interpolate import interpolate_curve  # noqa: E402
from nurbs_wb.core.spacing import space_points  # noqa: E402


def timed(source, n, spacing):
    t = time.perf_counter()
    _, rec = space_points(source, n, spacing=spacing)
    return time.perf_counter() - t, rec


def main():
    x = np.linspace(0, 4 * np.pi, 40)
    src = SplineSource(interpolate_curve(np.c_[x, np.sin(x), 0 * x])[0])
    times = {}
    for n in (1000, 3000, 10000):
        times[n], rec = timed(src, n, "cpd")
        print("cpd  %5d points on a 40-point sine B-spline: %7.2f s (spread %.2g, %d "
              "iterations)" % (n, times[n], rec.condition, rec.iterations))
    ratio = times[3000] / times[1000]
    print("cpd  3000 / 1000 points: %.2fx" % ratio)
    A, w = 0.05, 128 * np.pi
    wavy = AnalyticCurve(lambda t: np.stack([t, A * np.sin(w * t), 0 * t], -1),
                         lambda t: np.stack([1 + 0 * t, A * w * np.cos(w * t), 0 * t], -1),
                         lambda t: np.stack([0 * t, -A * w * w * np.sin(w * t), 0 * t], -1),
                         0.0, 1.0)
    t, rec = timed(wavy, 147, "icpd")
    print("icpd  147 points on a sine with %d inflections: %7.2f s" %
          (len(wavy.inflection_lengths()), t))
    return 0 if ratio <= 5.0 else 1


if __name__ == "__main__":
    sys.exit(main())

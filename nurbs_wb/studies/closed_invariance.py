"""Closed curves and their first point: the same loop rolled or reversed must give the same
curve (docs/methods.md#decision-closed-invariant).

For every parameterisation but Custom, degrees 2-5 and three loops (the 12-point ellipse
with uneven spacing, a noisy planar loop, a 3-D loop), the loop is rolled by every shift
and reversed; the study reports the largest distance between the curves (sampled at 401
parameters and compared at the corresponding parameters of the other curve, relative to
the loop's size) and the largest difference of the normalised parameter intervals.

Run ``/usr/bin/python3 -m nurbs_wb.studies.closed_invariance [--json]``.
"""
import argparse
import json

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.scale import box_diagonal

METHODS = tuple(m for m in _methods.ids("param", "curve") if m != "Custom")
DEGREES = (2, 3, 4, 5)
SAMPLES = 401


def loops():
    """``{name: (N, 3) points}``: the three test loops."""
    k = np.arange(12)
    t = 2 * np.pi * k / 12 + 0.1 * np.sin(k)
    ellipse = np.c_[5 * np.cos(t), 2 * np.sin(t), 0 * t]
    rng = np.random.default_rng(7)
    a = 2 * np.pi * (np.arange(17) + 0.3 * rng.uniform(-1, 1, 17)) / 17
    r = 3 * (1 + 0.04 * rng.standard_normal(17))
    noisy = np.c_[r * np.cos(a), 1.5 * r * np.sin(a), np.zeros(17)]
    b = np.linspace(0, 2 * np.pi, 15, endpoint=False) + 0.05 * np.cos(3 * np.arange(15))
    loop3d = np.c_[4 * np.cos(b), 3 * np.sin(b), 1.5 * np.sin(2 * b) + 0.5 * np.cos(3 * b)]
    return {"ellipse": ellipse, "noisy loop": noisy, "3-D loop": loop3d}


def periodic_points(curve, u):
    """Points of a closed core curve at parameters ``u`` taken modulo its period."""
    a = curve.domain[0]
    return curve.evaluate(a + np.mod(np.asarray(u, dtype=float) - a, 1.0))


def loop_differences(points, parameterisation, degree, samples=SAMPLES):
    """``(shape, intervals)``: the largest relative distance between the curve of
    ``points`` and the curves of its rolled and reversed copies, and the largest difference
    of their normalised intervals (matched to the same chords)."""
    from nurbs_wb.core.interpolate import interpolate_curve
    Q = np.asarray(points, dtype=float)
    N = len(Q)
    base, rec = interpolate_curve(Q, closed=True, degree=degree,
                                  parameterisation=parameterisation)
    s = rec.parameters
    d = np.diff(s)
    size = box_diagonal(Q)
    u = np.linspace(0.0, 1.0, samples)
    shape = interval = 0.0
    for k in range(1, N):
        curve, r = interpolate_curve(np.roll(Q, -k, axis=0), closed=True, degree=degree,
                                     parameterisation=parameterisation)
        shape = max(shape, np.abs(periodic_points(curve, u)
                                  - periodic_points(base, u + s[k])).max() / size)
        interval = max(interval, np.abs(np.diff(r.parameters) - np.roll(d, -k)).max())
    curve, r = interpolate_curve(Q[::-1], closed=True, degree=degree,
                                 parameterisation=parameterisation)
    shape = max(shape, np.abs(periodic_points(curve, u)
                              - periodic_points(base, s[N - 1] - u)).max() / size)
    interval = max(interval, np.abs(np.diff(r.parameters) - np.roll(d[::-1], -1)).max())
    return float(shape), float(interval)


def table(methods=METHODS, degrees=DEGREES):
    """``{method: {loop: {degree: (shape, intervals)}}}``."""
    data = loops()
    return {m: {name: {p: loop_differences(Q, m, p) for p in degrees}
                for name, Q in data.items()} for m in methods}


def table_rows(result):
    """``(header, rows)`` of the report: per method and loop, the largest shape and interval
    differences over the degrees."""
    names = list(loops())
    header = ["method"] + ["%s: shape / intervals" % n for n in names]
    rows = []
    for m, row in result.items():
        rows.append([m] + ["%.1e / %.1e" % (max(v[0] for v in row[n].values()),
                                            max(v[1] for v in row[n].values())) for n in names])
    return header, rows


def report_section(out_dir):
    """The invariance table for the HTML report."""
    from nurbs_wb.studies.comparison import html_table
    header, rows = table_rows(table())
    anchor = "docs/methods.md#decision-closed-invariant"
    html = ("<p>Closed curves rolled by every shift and reversed (%s): the largest distance "
            "between the curves relative to the loop's size, and the largest difference of the "
            "normalised intervals, over degrees %s.</p>"
            % (anchor, ", ".join(map(str, DEGREES))) + html_table(header, rows))
    return {"title": "Closed curves independent of their first point", "html": html}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print the table as JSON")
    args = parser.parse_args(argv)
    result = table()
    if args.json:
        print(json.dumps(result, indent=1))
        return
    header, rows = table_rows(result)
    print("largest relative shape difference / interval difference under rolling and "
          "reversal (degrees %s)" % ", ".join(map(str, DEGREES)))
    print("%-6s " % "method" + " ".join("%-22s" % n for n in list(loops())))
    for row in rows:
        print("%-6s " % row[0] + " ".join("%-22s" % c for c in row[1:]))


if __name__ == "__main__":
    main()

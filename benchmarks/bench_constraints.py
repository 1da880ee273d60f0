"""Benchmark: the general constrained interpolant (G2 ends, tangents at points) against the
plain thesis curve and OCC's interpolation with tangents, same points, one process.

Run by hand:  ``/usr/bin/python3 benchmarks/bench_constraints.py [max_exponent]``

For N = 10^2 .. 10^max (default 5) on a wavy 3-D helix, CL parameters, cubic, natural knots:

* ours, plain constrained curve (one tangent row per end, the tridiagonal system);
* ours, tangent + curvature at both ends (the banded Hermite system; FO-free: TCL);
* ours, tangent ends plus a tangent at every 100th point;
* OCC ``interpolate(Points, Parameters, Tangents, TangentFlags)`` with the same tangents at
  the same points (its own knots: a different curve, the same kind of work).

Best of several interleaved repeats (``bench_curve_vs_occ.best_interleaved``); prints ms and the log-log exponent of each between the
two largest N (1 = linear).
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from bench_curve_vs_occ import best_interleaved, points  # noqa: E402 (FreeCAD set up there)

import numpy as np  # noqa: E402

import FreeCAD  # noqa: E402
import Part  # noqa: E402

from nurbs_wb.core.interpolate import interpolate_curve  # noqa: E402


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    top = int(argv[0]) if argv else 5
    sizes = [10 ** e for e in range(2, top + 1)]
    names = ["ours plain", "ours G2 ends", "ours tangents /100", "OCC tangents /100"]
    rows = []
    for n in sizes:
        Q = points(n)
        _, rec = interpolate_curve(Q, parameterisation="CL", magnitudes="TCL")
        T = rec.tangents
        every = list(range(100, n - 1, 100))
        pcs = [(k, T[k]) for k in every]
        vec = [FreeCAD.Vector(*p) for p in Q]
        flags = [k in set(every) or k in (0, n - 1) for k in range(n)]
        tans = [FreeCAD.Vector(*t) for t in T]
        s = [float(x) for x in rec.parameters]

        def occ():
            c = Part.BSplineCurve()
            c.interpolate(Points=vec, Parameters=s, Tangents=tans, TangentFlags=flags)
        fns = [lambda: interpolate_curve(Q, parameterisation="CL", magnitudes="TCL"),
               lambda: interpolate_curve(Q, parameterisation="CL", magnitudes="TCL",
                                         start_condition="curvature",
                                         end_condition="curvature"),
               lambda: interpolate_curve(Q, parameterisation="CL", magnitudes="TCL",
                                         point_constraints=pcs),
               occ]
        rows.append([1e3 * t for t in best_interleaved(fns, 5 if n < 10 ** 5 else 2)])
        print("N=%-8d " % n + "  ".join("%s %9.2f ms" % (name, t)
                                        for name, t in zip(names, rows[-1])))
    if len(sizes) > 1:
        ratio = np.log(sizes[-1] / sizes[-2])
        print("log-log exponents %d -> %d: " % (sizes[-2], sizes[-1]) + ", ".join(
            "%s %.2f" % (name, np.log(b / a) / ratio)
            for name, a, b in zip(names, rows[-2], rows[-1])))
    return 0


if __name__ == "__main__":
    sys.exit(main())

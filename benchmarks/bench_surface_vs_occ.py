"""Surface interpolation time: ours vs ``Part.BSplineSurface.interpolate`` (same process).

Grids of n x n points on a smooth doubly curved surface, n = 20 .. 1000.  Timed (best of
``--repeat`` runs, wall clock):

* ``ours unc CL``: ``interpolate_surface(grid, parameterisation="CL", constrained=False)``
  (bicubic, natural knots) - the construction closest to OCC's;
* ``ours W1+FO``: the defaults (W1 parameters with estimated tangents, FO cross-boundary
  magnitudes, constrained bicubic, improved twists);
* ``OCC``: ``Part.BSplineSurface().interpolate(rows_of_vectors)`` on pre-built vectors
  (the vector conversion is not counted).

Run: ``/usr/bin/python3 benchmarks/bench_surface_vs_occ.py [--sizes 20 50 ...] [--repeat 3]``.
The goal is ratio OCC/ours >= 1 at 200 x 200.
"""
import argparse
import os
import sys
import tempfile
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)
os.environ.setdefault("FREECAD_USER_HOME", tempfile.mkdtemp(prefix="nurbswb-bench-"))
for lib in ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib"):
    if os.path.isdir(lib) and lib not in sys.path:
        sys.path.append(lib)

import FreeCAD  # noqa: E402
import Part  # noqa: E402

from nurbs_wb.core.surface_interpolate import interpolate_surface  # noqa: E402


def grid(n):
    x = np.linspace(0.0, 4.0, n) ** 1.05
    y = np.linspace(0.0, 3.0, n)
    X, Y = np.meshgrid(x, y, indexing="ij")
    return np.stack([X + 0.05 * Y, Y, 0.4 * np.sin(1.3 * X) * np.cos(0.9 * Y)], axis=-1)


def best(func, repeat):
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        func()
        times.append(time.perf_counter() - t0)
    return min(times)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", type=int, nargs="+", default=[20, 50, 100, 200, 300, 500, 1000])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--no-default", action="store_true", help="skip the W1+FO timing")
    args = ap.parse_args(argv)
    print("%6s %12s %12s %12s %10s %10s" % ("n", "ours unc CL", "ours W1+FO", "OCC",
                                            "OCC/unc", "OCC/W1FO"))
    for n in args.sizes:
        g = grid(n)
        vecs = [[FreeCAD.Vector(*p) for p in row] for row in g]
        t_unc = best(lambda: interpolate_surface(g, parameterisation="CL", constrained=False),
                     args.repeat)
        t_def = float("nan") if args.no_default else best(lambda: interpolate_surface(g),
                                                          args.repeat)
        t_occ = best(lambda: Part.BSplineSurface().interpolate(vecs),
                     1 if n >= 300 else args.repeat)
        print("%6d %12.4f %12.4f %12.4f %10.2f %10.2f" % (n, t_unc, t_def, t_occ,
                                                          t_occ / t_unc, t_occ / t_def))
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())

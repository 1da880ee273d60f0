"""Benchmark: our global curve interpolation vs OCC's ``Part.BSplineCurve.interpolate``.

Run by hand:  ``/usr/bin/python3 benchmarks/bench_curve_vs_occ.py [max_exponent]``

Times, in one process and on the same points (a wavy 3-D helix), for
N = 10 .. 10^6:

* ours ``interpolate_curve`` with W1 + FO (the default) and with CL + TCL;
* OCC ``interpolate(Points)`` (its default: chord-length, no end tangents), the
  call alone, the Vector list built beforehand;
* OCC with the same parameters and end derivatives as our CL+TCL curve
  (``Parameters``, ``InitialTangent``, ``FinalTangent``, ``Scale=False``);
* the numpy -> ``FreeCAD.Vector`` conversion a numpy caller of OCC pays on top.

Best of several interleaved repeats (fewer for big N).  Prints ratios ours/OCC and the
fitted log-log scaling exponents between 10^4 and 10^6.
"""
import os
import sys
import tempfile
import time

os.environ.setdefault("FREECAD_USER_HOME", tempfile.mkdtemp(prefix="nurbswb-bench-"))
for _lib in ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib"):
    if os.path.isdir(_lib) and _lib not in sys.path:
        sys.path.append(_lib)
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import numpy as np  # noqa: E402

import FreeCAD  # noqa: E402
import Part  # noqa: E402

from nurbs_wb.core.interpolate import interpolate_curve  # noqa: E402


def points(n):
    t = np.linspace(0.0, 40.0, n)
    return np.c_[np.cos(t) * (1 + 0.1 * np.sin(0.3 * t)), np.sin(t), 0.05 * t + 0.02 * np.sin(5 * t)]


def best_interleaved(fns, repeats):
    """Best time of each function; the repeats are interleaved so that load changes on a
    shared machine hit every contender alike."""
    times = [[] for _ in fns]
    for _ in range(repeats):
        for k, fn in enumerate(fns):
            t0 = time.perf_counter()
            fn()
            times[k].append(time.perf_counter() - t0)
    return [min(t) for t in times]


def run(max_exp=6):
    sizes = [10, 100] + [10 ** k for k in range(3, max_exp + 1)]
    rows = []
    for n in sizes:
        reps = 7 if n <= 10 ** 4 else (5 if n <= 10 ** 5 else 3)
        Q = points(n)
        _, b = interpolate_curve(Q, parameterisation="CL", magnitudes="TCL")
        P = b.parameters.tolist()
        d0, d1 = (FreeCAD.Vector(*d) for d in b.end_derivatives.tolist())
        V = [FreeCAD.Vector(*p) for p in Q.tolist()]

        def convert():
            return [FreeCAD.Vector(*p) for p in Q.tolist()]

        def occ_default():
            Part.BSplineCurve().interpolate(Points=V)

        def occ_same():
            Part.BSplineCurve().interpolate(Points=V, Parameters=P, InitialTangent=d0,
                                            FinalTangent=d1, Scale=False)
        t_w1, t_cl, t_occ, t_occ2, conv = best_interleaved(
            [lambda: interpolate_curve(Q),
             lambda: interpolate_curve(Q, parameterisation="CL", magnitudes="TCL"),
             occ_default, occ_same, convert], reps)
        rows.append((n, t_w1, t_cl, t_occ, t_occ2, conv))
        print_row(rows[-1])
        sys.stdout.flush()
    return rows


HEADER = ("%9s %11s %11s %11s %11s %11s %9s %9s %9s"
          % ("N", "W1+FO [s]", "CL+TCL [s]", "OCC [s]", "OCC same", "conv [s]",
             "W1/OCC", "CL/OCC", "W1/(O+c)"))


def print_row(r):
    n, t_w1, t_cl, t_occ, t_occ2, conv = r
    print("%9d %11.3e %11.3e %11.3e %11.3e %11.3e %9.2f %9.2f %9.2f"
          % (n, t_w1, t_cl, t_occ, t_occ2, conv, t_w1 / t_occ, t_cl / t_occ,
             t_w1 / (t_occ + conv)))


def exponents(rows):
    sel = [r for r in rows if r[0] >= 10 ** 4]
    if len(sel) < 2:
        return {}
    x = np.log10([r[0] for r in sel])
    out = {}
    for i, name in ((1, "W1+FO"), (2, "CL+TCL"), (3, "OCC"), (4, "OCC same")):
        out[name] = float(np.polyfit(x, np.log10([r[i] for r in sel]), 1)[0])
    return out


if __name__ == "__main__":
    max_exp = int(sys.argv[1]) if len(sys.argv) > 1 else 6
    print(HEADER)
    rows = run(max_exp)
    print("scaling exponents (log-log slope, N = 1e4 .. 1e%d): %s" % (max_exp, ", ".join(
        "%s %.3f" % kv for kv in exponents(rows).items())))
    print("OCC = interpolate(Points) call only; OCC same = with our CL+TCL parameters and "
          "end derivatives; conv = numpy -> FreeCAD.Vector list; W1/(O+c) = W1+FO vs OCC "
          "including the conversion")

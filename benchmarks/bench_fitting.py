"""Benchmark: tolerance fitting and fairing against OCC and scipy's FITPACK.

Run by hand:  ``/usr/bin/python3 benchmarks/bench_fitting.py [--quick]
[--only fitting,smoothing,fair]``
(``./run.sh bench`` runs it with the others).

Data (``nurbs_wb.core.fit_samples``, deterministic): NACA 2412 with Gaussian noise, from the
trailing edge round to the trailing edge (the corner at the ends), and NACA 4412 starting at
the leading edge (the trailing-edge corner inside the data); a digitised spiral (grid
0.001, noise 2e-4); a noisy ellipse (noise 1e-3) with four outliers of 0.02.

1. **Tolerance fitting** at the same tolerance and degree 3: ours ``fit_curve`` against OCC
   ``Part.BSplineCurve.approximate(DegMin=3, DegMax=3, Continuity="C2", ParamType=
   "ChordLength", Tolerance)``: poles, true max deviation (both curves measured the same
   way: every point's foot point, ``nurbs_wb.core.foot_points.nearest_points``), wall time
   in the same process.  OCC's time grows quadratically, so it runs up to the size given
   per case.
2. **Smoothing at equal max deviation**: scipy ``splprep`` (k = 3) with its smoothing
   factor ``s`` bisected to the largest whose true max deviation is within the tolerance,
   and OCC's variational smoothing ``approximate(DegMax=3, Continuity="C1",
   LengthWeight=CurvatureWeight=TorsionWeight=1)`` (OCC refuses C2 at degree 3 there);
   ours ``smooth_curve`` at exactly their max deviation: ``int k^2 ds``,
   ``int (dk/ds)^2 ds``, poles, time.
3. **Fair interpolation**: the energy of W1+FO, CL+TCL, CA+TAL and of the optimum
   (``fair_interpolate``) on the same few points.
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

from nurbs_wb.core.bspline import BSplineCurve  # noqa: E402
from nurbs_wb.core.fair_energy import curve_energies  # noqa: E402
from nurbs_wb.core.fair_interpolation import fair_interpolate  # noqa: E402
from nurbs_wb.core.fair_smoothing import smooth_curve  # noqa: E402
from nurbs_wb.core.fit_samples import digitised_spiral, naca4, noisy_ellipse  # noqa: E402
from nurbs_wb.core.fit_tolerance import fit_curve  # noqa: E402
from nurbs_wb.core.foot_points import nearest_points  # noqa: E402
from nurbs_wb.fc.convert import curve_from_part, to_vectors  # noqa: E402


def naca_from_leading_edge(n, noise):
    """NACA 4412 from the leading edge over the lower surface, round the trailing-edge
    corner and back over the upper surface: the corner is inside the data."""
    P = naca4("4412", n, noise=noise, seed=4)
    k = int(np.argmin(P[:, 0]))
    return np.vstack([P[k:], P[1:k + 1]])


#: (name, generator(n), tolerance, sizes, largest size OCC runs)
FIT_CASES = (
    ("NACA 2412 noise 1e-4", lambda n: naca4("2412", n + 1, noise=1e-4), 1e-3,
     (1000, 10000, 100000), 10000),
    ("NACA 2412 noise 1e-4", lambda n: naca4("2412", n + 1, noise=1e-4), 5e-4,
     (1000, 10000), 10000),
    ("NACA 4412 from the LE (corner inside)", lambda n: naca_from_leading_edge(n + 1, 5e-5),
     5e-4, (1000,), 1000),
    ("spiral digitised 1e-3 + 2e-4", lambda n: digitised_spiral(n, noise=2e-4), 2e-3,
     (1000, 10000, 100000), 10000),
    ("ellipse noise 1e-3, 4 outliers", lambda n: noisy_ellipse(
        n, noise=1e-3, outliers=4, outlier_size=0.02), 5e-3, (1000, 10000), 1000),
)
QUICK_SIZES = (1000,)


def true_max(points, curve):
    return float(nearest_points(points, curve)[1].max())


class Timer:
    """Wall and CPU time of a block (the machine may be shared: CPU time is the fairer)."""

    def __enter__(self):
        self.w, self.c = time.perf_counter(), time.process_time()
        return self

    def __exit__(self, *exc):
        self.wall = time.perf_counter() - self.w
        self.cpu = time.process_time() - self.c
        return False


def occ_fit(P, tol):
    bs = Part.BSplineCurve()
    V = to_vectors(P)
    with Timer() as t:
        bs.approximate(Points=V, DegMin=3, DegMax=3, Tolerance=tol, Continuity="C2",
                       ParamType="ChordLength")
    c = curve_from_part(bs)
    return c.n_poles, true_max(P, c), t


def fitting_table(quick):
    print("\n1. Tolerance fitting, degree 3, same tolerance (true max deviation; time: "
          "CPU seconds, wall in brackets)")
    head = ("%-38s %7s %8s | %6s %9s %15s | %6s %9s %15s | %6s %6s"
            % ("data", "points", "tol", "ours", "max dev", "time [s]", "OCC", "max dev",
               "time [s]", "poles", "CPU"))
    print(head + "\n" + "-" * len(head))
    print("%-38s %7s %8s | %6s %9s %15s | %6s %9s %15s | %6s %6s"
          % ("", "", "", "poles", "", "", "poles", "", "", "ratio", "ratio"))
    rows = []
    for name, gen, tol, sizes, occ_max in FIT_CASES:
        for n in (QUICK_SIZES if quick else sizes):
            P = gen(n)
            with Timer() as t_ours:
                curve, rec = fit_curve(P, tol)
            d_ours = true_max(P, curve)
            occ = occ_fit(P, tol) if n <= occ_max else None
            line = "%-38s %7d %8.1e | %6d %9.3g %6.2f (%6.2f) |" % (
                name, len(P), tol, rec.n_poles, d_ours, t_ours.cpu, t_ours.wall)
            if occ:
                line += " %6d %9.3g %6.2f (%6.2f) | %6.2f %6.2f" % (
                    occ[0], occ[1], occ[2].cpu, occ[2].wall, rec.n_poles / occ[0],
                    t_ours.cpu / max(occ[2].cpu, 1e-9))
            else:
                line += " %6s %9s %15s | %6s %6s" % ("-", "-", "not run", "", "")
            print(line)
            sys.stdout.flush()
            rows.append((name, len(P), tol, rec.n_poles, d_ours, t_ours.cpu, occ))
    return rows


# -- smoothing ---------------------------------------------------------------------------
def splprep_curve(P, s, closed):
    from scipy.interpolate import splprep
    X = P[:, :2] if np.allclose(P[:, 2], 0) else P
    if closed:
        X = np.vstack([X, X[:1]])
    tck, _ = splprep(list(X.T), s=s, k=3, per=int(closed), quiet=2)
    t, c, k = tck
    n = len(t) - k - 1
    poles = np.column_stack([np.asarray(ci[:n]) for ci in c])
    return BSplineCurve(k, t, poles, periodic=closed)


def splprep_at(P, tol, closed):
    """splprep with the largest ``s`` (bisection) whose true max deviation is <= tol."""
    lo, hi, best = 0.0, len(P) * tol ** 2, None
    t_best = 0.0
    for _ in range(30):
        s = 0.5 * (lo + hi)
        try:
            with Timer() as timer:
                c = splprep_curve(P, s, closed)
        except Exception:
            hi = s
            continue
        dt = timer.cpu
        d = true_max(P, c)
        if d <= tol:
            lo, best, t_best = s, (c, d), dt
        else:
            hi = s
    return best[0], best[1], t_best


def occ_smooth(P, tol):
    bs = Part.BSplineCurve()
    with Timer() as t:
        bs.approximate(Points=to_vectors(P), DegMax=3, Continuity="C1", Tolerance=tol,
                       LengthWeight=1.0, CurvatureWeight=1.0, TorsionWeight=1.0)
    c = curve_from_part(bs)
    return c, true_max(P, c), t.cpu


#: OCC's smoothing runs up to this many points: at 10^4 on the airfoil its curve loops
#: (int k^2 ds 1.5e6 at max deviation 4.2e-4), and our fit at half that deviation follows the
#: noise (about 1700 poles)
OCC_SMOOTH_POINTS = 1000
SMOOTH_CASES = (
    ("NACA 2412 noise 1e-4", lambda n: naca4("2412", n + 1, noise=1e-4), 1e-3, False,
     (1000, 10000)),
    ("spiral digitised 1e-3 + 2e-4", lambda n: digitised_spiral(n, noise=2e-4), 2e-3, False,
     (1000,)),
    ("ellipse noise 1e-3 (closed)", lambda n: noisy_ellipse(n, noise=1e-3), 5e-3, True,
     (1000, 10000)),
)


def smoothing_table(quick):
    print("\n2. Smoothing at equal max deviation (energies of the curves: int k^2 ds, "
          "int (dk/ds)^2 ds)")
    head = "%-30s %6s %-22s %9s %6s %11s %11s %8s" % ("data", "points", "method", "max dev",
                                                      "poles", "int k^2", "int dk^2",
                                                      "CPU [s]")
    print(head + "\n" + "-" * len(head))
    rows = []
    for name, gen, tol, closed, sizes in SMOOTH_CASES:
        for n in (QUICK_SIZES if quick else sizes):
            P = gen(n)
            refs = [("splprep (FITPACK)",) + splprep_at(P, tol, closed)]
            if not closed and n <= OCC_SMOOTH_POINTS:
                refs.append(("OCC smoothing (C1)",) + occ_smooth(P, tol))
            for label, c, d, t in refs:
                e = curve_energies(c)
                print("%-30s %6d %-22s %9.3g %6d %11.5g %11.5g %8.2f"
                      % (name, n, label, d, c.n_poles, e.bending, e.variation, t))
                for energy in ("curvature", "jerk"):
                    with Timer() as timer:
                        ours, rec = smooth_curve(P, d, energy=energy, closed=closed)
                    t1 = timer.cpu
                    eo = rec.energies
                    print("%-30s %6s %-22s %9.3g %6d %11.5g %11.5g %8.2f"
                          % ("", "", "  ours, " + energy, rec.max_deviation, rec.n_poles,
                             eo.bending, eo.variation, t1))
                    rows.append((name, n, label, energy, e, eo))
                sys.stdout.flush()
    return rows


# -- fair interpolation ------------------------------------------------------------------
FAIR_CASES = (
    ("NACA 4412, 15 points", lambda: naca4("4412", 15)),
    ("spiral, 20 points", lambda: digitised_spiral(20, grid=0.0, turns=2.0)),
    ("wavy line, 12 points", lambda: np.c_[np.linspace(0, 1, 12),
                                           np.sin(5 * np.linspace(0, 1, 12)) ** 3,
                                           np.zeros(12)]),
)


def fair_interpolation_table():
    print("\n3. Fair interpolation: energy of the interpolant (natural knots, cubic)")
    head = "%-22s %-9s %11s %11s %11s %11s  %s" % ("data", "energy", "W1+FO", "CL+TCL",
                                                   "CA+TAL", "optimum", "start")
    print(head + "\n" + "-" * len(head))
    for name, gen in FAIR_CASES:
        Q = gen()
        for energy in ("bending", "variation"):
            _, rec = fair_interpolate(Q, energy=energy)
            m = rec.methods
            cells = ["%11.5g" % m[k] if np.isfinite(m.get(k, np.nan)) else "%11s" % "n/a"
                     for k in ("W1+FO", "CL+TCL", "CA+TAL")]
            print("%-22s %-9s %s %11.5g  %s" % (name, energy, " ".join(cells), rec.optimum,
                                                rec.start))
            sys.stdout.flush()
    print("n/a: outside the method's domain on these points (W1: a tangent at 90 deg "
          "or more to its segment's chord)")


TABLES = {"fitting": fitting_table, "smoothing": smoothing_table,
          "fair": lambda quick: fair_interpolation_table()}


def main(argv):
    """``--quick``: 1000 points only; ``--only fitting,smoothing,fair``: some tables."""
    quick = "--quick" in argv
    only = argv[argv.index("--only") + 1].split(",") if "--only" in argv else list(TABLES)
    print("FreeCAD %s, OCC %s" % (".".join(FreeCAD.Version()[:3]),
                                  getattr(Part, "OCC_VERSION", "?")))
    for name in only:
        TABLES[name](quick)


if __name__ == "__main__":
    main(sys.argv[1:])

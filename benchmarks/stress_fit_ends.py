"""Stress run: tolerance fits with G1/G2 end conditions (``fit_curve``, the Fit curve command).

Not a timing benchmark (``./run.sh bench`` does not run it); run by hand:

    /usr/bin/python3 benchmarks/stress_fit_ends.py [--datasets N] [--seed S] [--all]
        [--jobs J] [--show CATEGORY]

Data sets: shapes (a 120-degree arc, an S-curve, an Archimedean spiral of 1.5 turns, a
parabolic hairpin with a tip radius 1/200 of its size) sampled at equal arc length, at
degree 3, 4, 5, from the fewest points the degree allows up to 60, clean or with Gaussian
noise (two seeds, 0.2 % of the size), at tolerances 2e-4, 1e-3, 5e-3 of the size.  Each data
set is fitted with G1 or G2 at the start, the end and both ends, with end vectors *typed*
(the shape's exact tangent and curvature vector) or *from the data* (the tangent and
curvature vector of the G0 fit at the same tolerance and degree, as the Fit panel fills
them).  ``--datasets N`` draws N of the data sets (seeded), ``--all`` runs every one.

Each fit is one category: ``ok``; ``domain`` (a MethodDomainError, its message counted);
``nurbs`` (another NurbsError); ``crash`` (any other exception); else the failed checks:
``tolerance`` (a point farther than the tolerance on 40,001 samples,
tests/core/dense_checks.py), ``ends`` (end point 1e-9, unit tangent 1e-9, curvature vector
1e-6 relative), ``loop`` (the curve crosses itself, or the data's nearest curve samples run
back: a fold), ``long`` (no loop, but longer than 1.2 x the data polyline and than
1.2 x the G0 fit).  A ``loop`` or ``long`` whose data set's G0 fit (no end vectors) is as bad is counted as
``... (G0 too)``: the data and tolerance make it, not the end condition; one with a typed
tangent more than 30 degrees off the G0 fit's end tangent as ``... (typed off)``: the data
does not follow the typed vector (the shape is sampled too sparsely), the curve has to
turn to meet it.  The G0 fits are counted too (source ``G0``).
"""
import argparse
import collections
import itertools
import os
import sys
import traceback

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "tests", "core"))

import numpy as np  # noqa: E402

from dense_checks import curve_length, dense_distances, loops  # noqa: E402
from nurbs_wb.core.fit_samples import END_SHAPES, end_shape  # noqa: E402
from nurbs_wb.core.fit_tolerance import fit_curve  # noqa: E402
from nurbs_wb.errors import MethodDomainError, NurbsError  # noqa: E402

SIZE = 50.0
NOISE = 2e-3 * SIZE
TOLERANCES = (2e-4 * SIZE, 1e-3 * SIZE, 5e-3 * SIZE)
DEGREES = (3, 4, 5)
DATA = ("clean", 1, 2)                 # clean, or the noise seed
ENDS = [(k, w) for k in ("G1", "G2") for w in ("start", "end", "both")]
SOURCES = ("typed", "data")
SAMPLES = 40001


def counts(degree):
    return sorted({degree + 1, degree + 2, degree + 4, 12, 30, 60})


def shape_points(name, count, data):
    """``count`` points at equal arc length, exact end tangents and curvature vectors."""
    noisy = data != "clean"
    Q, T, K = end_shape(name, count, NOISE if noisy else 0.0, data if noisy else 0, SIZE)
    return Q, (T, K)


def vectors(d1, d2):
    """Unit tangents and curvature vectors from first and second derivatives (rows)."""
    T = d1 / np.linalg.norm(d1, axis=1)[:, None]
    K = (d2 - np.einsum("kd,kd->k", d2, T)[:, None] * T) / \
        np.einsum("kd,kd->k", d1, d1)[:, None]
    return T, K


def curve_ends(curve):
    a, b = curve.domain
    d = curve.derivatives(np.array([a, b]), 2)
    return vectors(d[:, 1], d[:, 2])


def check(curve, Q, tol, ends, T, K, reference=0.0):
    """The failed checks of a fitted curve (empty: every check passed); ``reference``:
    the length of the G0 fit."""
    bad = []
    if dense_distances(Q, curve, SAMPLES).max() > tol * (1 + 1e-6):
        bad.append("tolerance")
    t1, k1 = curve_ends(curve)
    a, b = curve.domain
    E = curve.evaluate(np.array([a, b]))
    end_ok = True
    for i in (0, 1):
        if np.linalg.norm(E[i] - Q[-i]) > 1e-9 * SIZE:
            end_ok = False
        if ends[i] in ("G1", "G2") and np.linalg.norm(t1[i] - T[i]) > 1e-9:
            end_ok = False
        if ends[i] == "G2" and np.linalg.norm(k1[i] - K[i]) > 1e-6 * max(
                np.linalg.norm(K[i]), 1.0 / SIZE):
            end_ok = False
    if not end_ok:
        bad.append("ends")
    polyline = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    if loops(Q, curve):
        bad.append("loop")
    elif curve_length(curve) > 1.2 * max(polyline, reference):
        bad.append("long")
    return bad


def run_one(Q, tol, degree, kind, where, T, K, reference=0.0):
    ends = [kind if where in (w, "both") else "G0" for w in ("start", "end")]
    tangents = [T[i] if ends[i] != "G0" else None for i in (0, 1)]
    curvatures = [K[i] if ends[i] == "G2" else None for i in (0, 1)]
    try:
        curve, rec = fit_curve(Q, tol, degree=degree, ends=tuple(ends),
                               end_tangents=tangents, end_curvatures=curvatures)
    except MethodDomainError as exc:
        return "domain", str(exc)
    except NurbsError as exc:
        return "nurbs", "%s: %s" % (type(exc).__name__, exc)
    except Exception as exc:                       # noqa: BLE001 - counted, not hidden
        return "crash", "%s: %s | %s" % (type(exc).__name__, exc,
                                         traceback.format_exc().splitlines()[-3].strip())
    bad = check(curve, Q, tol, ends, T, K, reference)
    return ("+".join(bad) if bad else "ok"), "%d poles" % rec.n_poles


def datasets():
    out = []
    for shape, degree, data, tol in itertools.product(END_SHAPES, DEGREES, DATA, TOLERANCES):
        for count in counts(degree):
            out.append((shape, degree, count, data, tol))
    return out


def run_dataset(ds):
    shape, degree, count, data, tol = ds
    Q, (T, K) = shape_points(shape, count, data)
    rows = []
    g0_bad, reference = set(), 0.0
    try:
        g0, _ = fit_curve(Q, tol, degree=degree)
        data_vectors = curve_ends(g0)
        reference = curve_length(g0)
        # typed tangents more than 30 degrees off the G0 fit's: the data does not
        # follow them (a shape sampled too sparsely), the curve must turn to meet them
        off = np.einsum("kd,kd->k", T, data_vectors[0]) < np.cos(np.radians(30))
        g0_bad = set(check(g0, Q, tol, ("G0", "G0"), T, K))
        rows.append((ds, "G0", "G0", "-", "+".join(sorted(g0_bad)) or "ok", ""))
    except NurbsError as exc:
        data_vectors = None
        g0_error = str(exc)
        rows.append((ds, "G0", "G0", "-", "domain" if isinstance(exc, MethodDomainError)
                     else "nurbs", g0_error))
    for source in SOURCES:
        if source == "data" and data_vectors is None:
            rows.append((ds, source, "-", "-", "g0-failed", g0_error))
            continue
        TT, KK = (T, K) if source == "typed" else data_vectors
        for kind, where in ENDS:
            cat, msg = run_one(Q, tol, degree, kind, where, TT, KK, reference)
            if cat in g0_bad and cat in ("loop", "long"):
                cat += " (G0 too)"
            elif cat in ("loop", "long") and source == "typed" and \
                    off[[i for i, w in enumerate(("start", "end")) if where in (w, "both")]].any():
                cat += " (typed off)"
            rows.append((ds, source, kind, where, cat, msg))
    return rows


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--datasets", type=int, default=40)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--all", action="store_true")
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--show", default="", help="print the cases of these categories "
                    "(comma-separated, 'bad' for every category but ok)")
    args = ap.parse_args(argv)
    every = datasets()
    if args.all:
        chosen = every
    else:
        rng = np.random.default_rng(args.seed)
        chosen = [every[i] for i in sorted(rng.choice(len(every), size=min(
            args.datasets, len(every)), replace=False))]
    if args.jobs > 1:
        import multiprocessing
        with multiprocessing.Pool(args.jobs) as pool:
            results = pool.map(run_dataset, chosen, chunksize=1)
    else:
        results = [run_dataset(ds) for ds in chosen]
    rows = [r for res in results for r in res]
    show = set(args.show.split(",")) - {""}
    table = collections.Counter(r[4] for r in rows)
    columns = [("p=%d" % p, lambda r, p=p: r[0][1] == p) for p in DEGREES] + \
        [(src, lambda r, src=src: r[1] == src) for src in ("G0",) + SOURCES] + \
        [("1 end", lambda r: r[3] in ("start", "end")), ("both", lambda r: r[3] == "both")]
    print("%d data sets, %d fits (%d with G1/G2 ends)"
          % (len(chosen), len(rows), sum(r[1] != "G0" for r in rows)))
    cats = sorted(table, key=lambda c: (c != "ok", c))
    print("%-20s %5s %s" % ("category", "all", " ".join("%6s" % c for c, _ in columns)))
    for c in cats:
        print("%-20s %5d %s" % (c, table[c], " ".join(
            "%6d" % sum(1 for r in rows if r[4] == c and f(r)) for _, f in columns)))
    messages = collections.Counter((r[4], r[5].split(":")[0][:90]) for r in rows
                                   if r[4] in ("domain", "nurbs", "crash", "g0-failed"))
    for (c, m), n in messages.most_common():
        print("  %-9s %4d  %s" % (c, n, m))
    for r in rows:
        if r[4] in show or ("bad" in show and r[4] != "ok"):
            print(r)
    return 0


if __name__ == "__main__":
    sys.exit(main())

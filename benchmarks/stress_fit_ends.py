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
back: a fold), ``long`` (no loop, but longer than 1.2 x the data polyline and 1.2 x the G0 fit).  A
``loop`` or ``long`` whose data set's G0 fit (no end vectors) is as bad is counted as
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

from dense_checks import dense_distances  # noqa: E402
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


# -- shapes: position, first and second derivative in the shape's own parameter ------------
def arc(t):
    r = 0.5 * SIZE
    c, s = np.cos(t), np.sin(t)
    return (np.c_[r * c, r * s], np.c_[-r * s, r * c], np.c_[-r * c, -r * s])


def s_curve(t):
    a, w, phi = 0.15 * SIZE, 2 * np.pi / SIZE, 0.3
    y = a * np.sin(w * t + phi)
    return (np.c_[t, y], np.c_[np.ones_like(t), a * w * np.cos(w * t + phi)],
            np.c_[np.zeros_like(t), -a * w * w * np.sin(w * t + phi)])


def spiral(t):
    a, b = 0.1 * SIZE, 0.1 * SIZE / np.pi
    r = a + b * t
    c, s = np.cos(t), np.sin(t)
    return (np.c_[r * c, r * s], np.c_[b * c - r * s, b * s + r * c],
            np.c_[-2 * b * s - r * c, 2 * b * c - r * s])


def hairpin(t):
    L, w = 0.5 * SIZE, 0.1 * SIZE          # tip radius w^2 / (2 L) = SIZE / 200
    return (np.c_[L * t * t, w * t], np.c_[2 * L * t, w + 0 * t],
            np.c_[2 * L + 0 * t, 0 * t])


SHAPES = {"arc": (arc, 0.0, 2 * np.pi / 3), "S": (s_curve, 0.0, SIZE),
          "spiral": (spiral, 0.0, 3 * np.pi), "hairpin": (hairpin, -1.0, 1.0)}


def counts(degree):
    return sorted({degree + 1, degree + 2, degree + 4, 12, 30, 60})


def shape_points(name, count, data):
    """``count`` points at equal arc length, exact end tangents and curvature vectors."""
    f, a, b = SHAPES[name]
    t = np.linspace(a, b, 20001)
    P = f(t)[0]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    tt = np.interp(np.linspace(0, s[-1], count), s, t)
    Q = np.c_[f(tt)[0], np.zeros(count)]
    if data != "clean":
        rng = np.random.default_rng(data)
        Q[:, :2] += NOISE * rng.standard_normal((count, 2))
    _, d1, d2 = f(np.array([a, b]))
    d1, d2 = np.c_[d1, np.zeros(2)], np.c_[d2, np.zeros(2)]
    return Q, vectors(d1, d2)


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


def folds(curve, Q):
    """The curve crosses itself (its planar samples), or the data's nearest samples run
    back along it: a loop or a fold."""
    a, b = curve.domain
    u = np.linspace(a, b, 4001)
    S = curve.evaluate(u)
    k = np.argmin(((Q[:, None, :] - S[None, :, :]) ** 2).sum(axis=2), axis=1)
    if np.any(np.diff(u[k]) < -2.0 * (b - a) / 4000):
        return True
    return crosses_itself(curve.evaluate(np.linspace(a, b, 2001))[:, :2])


def crosses_itself(P, block=200):
    """Two non-adjacent segments of the planar polyline ``P`` cross."""
    A, B = P[:-1], P[1:]
    n = len(A)
    for s in range(0, n, block):
        a, b = A[s:s + block, None, :], B[s:s + block, None, :]
        c, d = A[None, :, :], B[None, :, :]

        def orient(p, q, r):
            return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - \
                (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])
        o1, o2 = orient(a, b, c), orient(a, b, d)
        o3, o4 = orient(c, d, a), orient(c, d, b)
        hit = (o1 * o2 < 0) & (o3 * o4 < 0)
        i = np.arange(s, min(n, s + block))[:, None]
        j = np.arange(n)[None, :]
        if np.any(hit & (j > i + 1)):
            return True
    return False


def length(curve):
    a, b = curve.domain
    S = curve.evaluate(np.linspace(a, b, 20001))
    return float(np.linalg.norm(np.diff(S, axis=0), axis=1).sum())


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
    if folds(curve, Q):
        bad.append("loop")
    elif length(curve) > 1.2 * max(polyline, reference):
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
    for shape, degree, data, tol in itertools.product(SHAPES, DEGREES, DATA, TOLERANCES):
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
        reference = length(g0)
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

"""Core geometry <-> native Part geometry (flat knots <-> knots + multiplicities).

The only place that translates between ``nurbs_wb.core`` value types and
``Part.BSplineCurve`` / ``Part.BSplineSurface`` / ``Part.BezierCurve`` /
``Part.BezierSurface``.  Periodic core curves are "unwrapped" (the last ``p``
poles repeat the first ``p``); OCC stores the ``n`` distinct poles and one period
of knots.
"""
import itertools

import numpy as np

import FreeCAD
import Part

from nurbs_wb.core.bspline import BSplineCurve


def to_vector(p):
    """A ``FreeCAD.Vector`` from any 2- or 3-sequence."""
    p = [float(x) for x in p]
    if len(p) == 2:
        p.append(0.0)
    return FreeCAD.Vector(*p[:3])


def to_vectors(points):
    """``FreeCAD.Vector`` list from an (n, 2|3) array (one ``map`` over the columns)."""
    P = np.asarray(points, dtype=float)
    if P.ndim == 2 and P.shape[1] in (2, 3):
        cols = P.T.tolist()
        if len(cols) == 2:
            cols.append([0.0] * P.shape[0])
        return list(map(FreeCAD.Vector, *cols))
    return [to_vector(p) for p in P]


def to_array(vectors):
    """(n, 3) float array from a list of ``FreeCAD.Vector`` (or 3-sequences)."""
    if len(vectors) and isinstance(vectors[0], FreeCAD.Vector):
        try:    # every item a Vector: one pass over their coordinates
            flat = np.fromiter(itertools.chain.from_iterable(vectors), float, 3 * len(vectors))
            return flat.reshape(-1, 3)
        except (TypeError, ValueError):
            pass
    return np.array([[v[0], v[1], v[2]] for v in vectors], dtype=float).reshape(-1, 3)


def knots_and_mults(flat, tol=1e-12):
    """Distinct knots and multiplicities of a flat knot vector (a knot within ``tol``,
    relative, of the first of its run repeats it)."""
    flat = np.asarray(flat, dtype=float)
    scale = max(1.0, float(np.max(np.abs(flat))))
    step = np.diff(flat)
    starts = np.concatenate([[0], np.nonzero(step > tol * scale)[0] + 1])
    group = np.repeat(np.arange(len(starts)), np.diff(np.append(starts, len(flat))))
    if np.all(step >= 0) and np.all(flat - flat[starts][group] <= tol * scale):
        return flat[starts].tolist(), np.diff(np.append(starts, len(flat))).tolist()
    knots, mults = [float(flat[0])], [1]       # a run of tiny steps: the reference loop
    for x in flat[1:]:
        if abs(x - knots[-1]) <= tol * scale:
            mults[-1] += 1
        else:
            knots.append(float(x))
            mults.append(1)
    return knots, mults


def curve_to_part(curve):
    """``Part.BSplineCurve`` equal to a core :class:`BSplineCurve`."""
    p = curve.degree
    weights = None if curve.weights is None else [float(w) for w in curve.weights]
    bs = Part.BSplineCurve()
    if curve.periodic:
        n = curve.n_poles - p
        a, b = curve.domain
        all_knots, all_mults = knots_and_mults(curve.knots)
        tol = 1e-12 * max(1.0, abs(a), abs(b))
        keep = [i for i, k in enumerate(all_knots) if a - tol <= k <= b + tol]
        knots = [all_knots[i] for i in keep]
        mults = [all_mults[i] for i in keep]
        poles = to_vectors(curve.poles[:n])
        if weights is not None:
            weights = weights[:n]
        bs.buildFromPolesMultsKnots(poles, mults, knots, True, p, weights)
    else:
        knots, mults = knots_and_mults(curve.knots)
        bs.buildFromPolesMultsKnots(to_vectors(curve.poles), mults, knots, False, p, weights)
    return bs


def periodic_flat_knots(knots, mults, degree):
    """Unwrapped flat knots of an OCC periodic curve (one period of ``knots``/``mults``).

    One period holds ``n = sum(mults[:-1])`` knots; they are extended periodically so
    that ``U[p]`` is the last copy of the first knot (the pole order then matches OCC's).
    """
    knots = np.asarray(knots, dtype=float)
    mults = np.asarray(mults, dtype=int)
    period = knots[-1] - knots[0]
    one = np.repeat(knots[:-1], mults[:-1])
    n = len(one)
    idx = np.arange(n + 2 * degree + 1) - degree + (mults[0] - 1)
    return one[idx % n] + period * (idx // n)


def curve_from_part(bs):
    """Core :class:`BSplineCurve` from a ``Part.BSplineCurve`` (periodic unwrapped); another
    Part curve (a ``Part.BezierCurve``, say) through its exact ``toBSpline()``."""
    if not hasattr(bs, "KnotSequence"):
        bs = bs.toBSpline()
    p = bs.Degree
    poles = to_array(bs.getPoles())
    weights = np.array(bs.getWeights(), dtype=float)
    if bs.isPeriodic():
        flat = periodic_flat_knots(bs.getKnots(), bs.getMultiplicities(), p)
        poles = np.vstack([poles, poles[:p]])
        weights = np.concatenate([weights, weights[:p]])
    else:
        flat = np.array(bs.KnotSequence, dtype=float)
    w = None if np.allclose(weights, 1.0) else weights
    return BSplineCurve(p, flat, poles, w, periodic=bs.isPeriodic())


def surface_to_part(surface):
    """``Part.BSplineSurface`` equal to a core ``BSplineSurface``.

    The core surface has ``degree_u``, ``degree_v``, flat ``knots_u``/``knots_v``
    and poles ``(nu, nv, 3)`` (optional weights ``(nu, nv)``).
    """
    ku, mu = knots_and_mults(surface.knots_u)
    kv, mv = knots_and_mults(surface.knots_v)
    poles = [to_vectors(row) for row in np.asarray(surface.poles)]
    weights = None
    if getattr(surface, "weights", None) is not None:
        weights = [[float(w) for w in row] for row in surface.weights]
    bs = Part.BSplineSurface()
    bs.buildFromPolesMultsKnots(poles, mu, mv, ku, kv, False, False,
                                surface.degree_u, surface.degree_v, weights)
    return bs


def surface_from_part(bs):
    """Core ``BSplineSurface`` from a non-periodic ``Part.BSplineSurface``."""
    from nurbs_wb.core.bspline_surface import BSplineSurface
    poles = np.array([to_array(row) for row in bs.getPoles()])
    weights = np.array(bs.getWeights(), dtype=float)
    w = None if np.allclose(weights, 1.0) else weights
    return BSplineSurface(bs.UDegree, bs.VDegree, np.array(bs.UKnotSequence),
                          np.array(bs.VKnotSequence), poles, w)


def bezier_curve_to_part(poles, weights=None):
    """``Part.BezierCurve`` through the given control points (optional weights)."""
    bc = Part.BezierCurve()
    bc.setPoles(to_vectors(poles))
    if weights is not None:
        for i, w in enumerate(weights):
            bc.setWeight(i + 1, float(w))
    return bc


def bezier_surface_to_part(poles):
    """``Part.BezierSurface`` from an (m+1, n+1, 3) control net."""
    bs = Part.BezierSurface()
    net = np.asarray(poles, dtype=float)
    bs.increase(net.shape[0] - 1, net.shape[1] - 1)
    for i in range(net.shape[0]):
        for j in range(net.shape[1]):
            bs.setPole(i + 1, j + 1, to_vector(net[i, j]))
    return bs

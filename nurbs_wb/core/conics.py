"""Conics as rational quadratic curves, exact circles and arcs (the course report;
docs/methods.md#conics, docs/methods.md#circle).

* One quadratic rational Bézier segment ``P0, P1, P2`` with weights ``(1, w, 1)``
  (knots ``0 0 0 1 1 1``): ``w = 0`` straight line, ``0 < w < 1`` ellipse, ``w = 1``
  parabola, ``w > 1`` hyperbola (:func:`conic_segment`, :func:`classify_conic`).
* The report's exact circle (radius 1 about (2, 2), seven poles, weights 1/.5/.5/1...)
  and general circles/arcs/ellipses as rational quadratic B-splines with ``w = cos(dθ/2)``
  at the inner poles (Piegl & Tiller A7.1), all returning core :class:`BSplineCurve`.

Pure numpy.
"""
import math

import numpy as np

from nurbs_wb.core.bezier import rational_bezier_eval
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.deprecation import renamed_module_names, renamed_options
from nurbs_wb.errors import InputError

#: The report's conic polygon and the weight of each named conic.
REPORT_CONIC_POLES = np.array([[0.0, 1.0, 0.0], [2.0, 3.0, 0.0], [4.0, 1.0, 0.0]])
REPORT_CONIC_WEIGHTS = {"line": 0.0, "ellipse": 0.5, "parabola": 1.0, "hyperbola": 2.0}

#: The report's exact circle: radius 1 about (2, 2), degree 2.
REPORT_CIRCLE_POLES = np.array([[1, 2, 0], [1, 3, 0], [3, 3, 0], [3, 2, 0], [3, 1, 0],
                                [1, 1, 0], [1, 2, 0]], dtype=float)
REPORT_CIRCLE_KNOTS = np.array([0, 0, 0, .25, .5, .5, .75, 1, 1, 1], dtype=float)
REPORT_CIRCLE_WEIGHTS = np.array([1, .5, .5, 1, .5, .5, 1], dtype=float)
REPORT_CIRCLE_CENTRE = np.array([2.0, 2.0, 0.0])


def classify_conic(weights, tol=1e-12):
    """Name of the conic of a quadratic rational segment with weights ``(w0, w1, w2)``.

    A scalar is taken as the middle weight with ``w0 = w2 = 1``.  The shape factor is
    ``k = w1 / sqrt(w0 w2)`` (Piegl & Tiller (7.4)): ``0`` line, ``< 1`` ellipse, ``1``
    parabola, ``> 1`` hyperbola.
    """
    w = np.atleast_1d(np.asarray(weights, dtype=float))
    if w.size == 1:
        w = np.array([1.0, w[0], 1.0])
    if w.size != 3 or not np.all(np.isfinite(w)) or np.any(w < 0) or w[0] <= 0 or w[2] <= 0:
        raise InputError("a conic segment needs weights (w0 > 0, w1 >= 0, w2 > 0)")
    k = w[1] / math.sqrt(w[0] * w[2])
    if k <= tol:
        return "line"
    if abs(k - 1.0) <= tol:
        return "parabola"
    return "ellipse" if k < 1.0 else "hyperbola"


def _pts3(points, n, what):
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[0] != n or p.shape[1] not in (2, 3):
        raise InputError("%s must be %d points with 2 or 3 coordinates" % (what, n))
    if p.shape[1] == 2:
        p = np.hstack([p, np.zeros((n, 1))])
    if not np.all(np.isfinite(p)):
        raise InputError("%s contain NaN or inf" % what)
    return p


def conic_segment(poles=REPORT_CONIC_POLES, weight=1.0):
    """``(poles (3, 3), weights (3,))`` of the quadratic rational segment ``(1, w, 1)``."""
    P = _pts3(poles, 3, "the conic's control points")
    w = float(weight)
    if not math.isfinite(w) or w < 0:
        raise InputError("the conic weight must be finite and >= 0 (got %s)" % weight)
    return P, np.array([1.0, w, 1.0])


def conic_points(poles=REPORT_CONIC_POLES, weight=1.0, t=None):
    """Points of the conic segment (any weight >= 0, including the line ``w = 0``)."""
    P, w = conic_segment(poles, weight)
    t = np.linspace(0.0, 1.0, 101) if t is None else t
    return rational_bezier_eval(P, w, t)


def conic_curve(poles=REPORT_CONIC_POLES, weight=1.0):
    """The conic segment as a core :class:`BSplineCurve` (knots ``0 0 0 1 1 1``).

    For ``w = 0`` (the degenerate line, which a positive-weight NURBS cannot store) the
    result is the non-rational quadratic with its middle pole at the chord midpoint:
    the same point set ``P0 P2``, uniformly parameterised.
    """
    P, w = conic_segment(poles, weight)
    knots = [0.0, 0.0, 0.0, 1.0, 1.0, 1.0]
    if w[1] == 0.0:
        P = np.array([P[0], 0.5 * (P[0] + P[2]), P[2]])
        return BSplineCurve(2, knots, P)
    return BSplineCurve(2, knots, P, w)


def report_circle():
    """The report's exact circle of radius 1 about (2, 2) (seven poles, degree 2)."""
    return BSplineCurve(2, REPORT_CIRCLE_KNOTS, REPORT_CIRCLE_POLES, REPORT_CIRCLE_WEIGHTS)


def report_rounded_bspline():
    """The report's counter-example: the same poles, all weights 1, uniform knots."""
    n, p = len(REPORT_CIRCLE_POLES), 2
    knots = np.concatenate([[0, 0], np.linspace(0, 1, n - p + 1), [1, 1]])
    return BSplineCurve(p, knots, REPORT_CIRCLE_POLES)


def _frame(normal, xdir):
    z = np.asarray(normal, dtype=float)
    if z.shape != (3,) or not np.all(np.isfinite(z)) or np.linalg.norm(z) == 0:
        raise InputError("the normal must be a non-zero 3-vector")
    z = z / np.linalg.norm(z)
    if xdir is None:
        a = np.array([1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        if abs(z[2]) > 0.9:  # the usual XY case: keep global X
            a = np.array([1.0, 0.0, 0.0])
        x = a - z * (a @ z)
    else:
        x = np.asarray(xdir, dtype=float)
        x = x - z * (x @ z)
    if np.linalg.norm(x) < 1e-12:
        raise InputError("the x direction must not be parallel to the normal")
    x = x / np.linalg.norm(x)
    return x, np.cross(z, x), z


@renamed_options(renamed={"center": "centre"})
def arc_curve(centre=(0.0, 0.0, 0.0), radius=1.0, start_deg=0.0, end_deg=360.0,
              normal=(0.0, 0.0, 1.0), xdir=None, radius2=None):
    """Exact circular (or elliptic, with ``radius2``) arc as a rational quadratic B-spline.

    Piegl & Tiller A7.1: the sweep is split into ``ceil(sweep / 90°)`` equal pieces; each
    piece has inner weight ``cos(dθ/2)``; the interior knots are double.  The angle runs
    from ``xdir`` towards ``normal x xdir``; ``end_deg - start_deg`` in (0, 360].
    """
    r = float(radius)
    r2 = r if radius2 is None else float(radius2)
    if not (math.isfinite(r) and r > 0 and math.isfinite(r2) and r2 > 0):
        raise InputError("radii must be positive numbers (got %s, %s)" % (radius, radius2))
    sweep = math.radians(float(end_deg) - float(start_deg))
    if not (0.0 < sweep <= 2.0 * math.pi + 1e-12):
        raise InputError("the arc sweep end - start must be in (0, 360] degrees")
    c = np.asarray(centre, dtype=float).ravel()
    if c.size == 2:
        c = np.append(c, 0.0)
    if c.shape != (3,) or not np.all(np.isfinite(c)):
        raise InputError("the centre must be a 2- or 3-vector of numbers")
    x, y, _ = _frame(normal, xdir)
    narcs = max(1, int(math.ceil(sweep / (0.5 * math.pi) - 1e-9)))
    d = sweep / narcs
    w1 = math.cos(0.5 * d)
    a0 = math.radians(float(start_deg))
    angles = a0 + d * np.arange(narcs + 1)
    ends = np.cos(angles)[:, None] * (r * x) + np.sin(angles)[:, None] * (r2 * y)
    mids_a = angles[:-1] + 0.5 * d
    mids = (np.cos(mids_a)[:, None] * (r * x) + np.sin(mids_a)[:, None] * (r2 * y)) / w1
    poles = np.empty((2 * narcs + 1, 3))
    poles[0::2] = c + ends
    poles[1::2] = c + mids
    weights = np.ones(2 * narcs + 1)
    weights[1::2] = w1
    inner = np.repeat(np.arange(1, narcs) / narcs, 2)
    knots = np.concatenate([[0, 0, 0], inner, [1, 1, 1]])
    return BSplineCurve(2, knots, poles, weights)


@renamed_options(renamed={"center": "centre"})
def circle_curve(centre=(0.0, 0.0, 0.0), radius=1.0, normal=(0.0, 0.0, 1.0), xdir=None):
    """Full exact circle (nine poles, four quarter arcs), starting on ``xdir``."""
    return arc_curve(centre, radius, 0.0, 360.0, normal, xdir)


@renamed_options(renamed={"center": "centre"})
def ellipse_curve(centre=(0.0, 0.0, 0.0), major=2.0, minor=1.0, normal=(0.0, 0.0, 1.0),
                  xdir=None):
    """Full exact ellipse with semi-axes ``major`` (along ``xdir``) and ``minor``."""
    return arc_curve(centre, major, 0.0, 360.0, normal, xdir, radius2=minor)


def arc_through_points(p0, p1, p2):
    """Exact circular arc from ``p0`` through ``p1`` to ``p2`` (3-D, non-collinear)."""
    P = _pts3([p0, p1, p2], 3, "the three arc points")
    a, b = P[0] - P[1], P[2] - P[1]
    axb = np.cross(a, b)
    den = 2.0 * (axb @ axb)
    if den <= 1e-24 * max(1.0, float(np.abs(P).max())) ** 4:
        raise InputError("the three points are collinear or coincident: no circle passes "
                         "through them")
    centre = P[1] + (np.cross(a @ a * b - b @ b * a, axb)) / den
    normal = np.cross(P[1] - P[0], P[2] - P[1])
    x = P[0] - centre
    radius = float(np.linalg.norm(x))
    v2 = P[2] - centre
    n = normal / np.linalg.norm(normal)
    end = math.degrees(math.atan2(np.cross(x, v2) @ n, x @ v2)) % 360.0
    return arc_curve(centre, radius, 0.0, end if end > 0 else 360.0, n, x)


__getattr__ = renamed_module_names(globals(), {"REPORT_CIRCLE_CENTER": "REPORT_CIRCLE_CENTRE"})

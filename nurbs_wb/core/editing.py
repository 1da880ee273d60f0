"""The editing model of direct manipulation in the 3D view (docs/methods.md#editing).

Pure functions that map a handle move to new source data, so that everything the edit
mode decides is tested without a GUI:

* **Drag planes** (:func:`drag_plane`, :class:`DragPlane`): a dragged handle stays in a
  plane through its position -- the view plane, the sketch plane of a sketch's point, or a
  principal plane (XY, XZ, YZ); the pointer's ray meets it in the new position.
* **Snapping** (:func:`nearest_within`): the handle or vertex nearest to the pointer within
  a radius on screen.
* **Curve data** (:func:`moved_point`, :func:`inserted_point`, :func:`deleted_point`,
  :func:`insertion_index`, :func:`parameter_near_ray`): the data points after a move, an
  insertion at a curve parameter (between the data parameters around it) or a deletion;
  :func:`span_samples`, the parameters of the preview polylines; :func:`surface_preview`,
  a surface's iso-curves through its data and the jets of one row and column.
* **Tangent handles** (:func:`tangent_handle`, :func:`derivative_from_handle`,
  :func:`keywords_with_tangent`: the curve with the dragged derivative) and **twist
  handles** (:func:`twist_handle`, :func:`twist_from_handle`): the scale conventions that
  turn a handle's length into a derivative magnitude ``|C'(s_k)|`` or a twist ``S_uv``
  (docs/methods.md#decision-handle-scales; both depend on the parameter domain, which is
  [0, 1] for the workbench's curves and surfaces).
* **Grid data** (:func:`grid_selection`, :func:`moved_grid`): a grid point, its row or
  its column moved by one displacement.
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.errors import InputError

#: the planes a handle can be dragged in
PLANES = ("view", "sketch", "XY", "XZ", "YZ")
_PRINCIPAL_NORMALS = {"XY": (0.0, 0.0, 1.0), "XZ": (0.0, 1.0, 0.0), "YZ": (1.0, 0.0, 0.0)}
#: a ray whose direction makes a cosine below this with the plane normal misses the plane
GRAZING = 1e-6
#: what a grid handle moves: the point, its whole row (u index) or its column (v index)
SELECTIONS = ("point", "row", "column")
#: a tangent handle is this fraction of the derivative times the mean parameter interval
#: (the inner Bézier point of a cubic span of average parameter length)
TANGENT_HANDLE_FRACTION = 1.0 / 3.0
#: a twist handle is this fraction of the twist times the two mean parameter intervals
#: (how far the twist moves the inner Bézier point of an average bicubic corner patch)
TWIST_HANDLE_FRACTION = 1.0 / 9.0


def _vector(v, what):
    a = np.asarray(v, dtype=float).reshape(-1)
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise InputError("%s must be a finite 3-vector, got %r" % (what, v))
    return a


def _unit(v, what):
    a = _vector(v, what)
    n = np.linalg.norm(a)
    if n <= 1e-300:
        raise InputError("%s is zero: give a direction" % what)
    return a / n


# -- drag planes ------------------------------------------------------------------------

@dataclass(frozen=True)
class DragPlane:
    """The plane a handle moves in: through ``origin`` with unit ``normal``."""
    origin: np.ndarray
    normal: np.ndarray

    def project(self, point):
        """``point`` moved along the normal into the plane."""
        p = _vector(point, "the point")
        return p - np.dot(p - self.origin, self.normal) * self.normal

    def intersect(self, ray_origin, ray_direction):
        """Where the pointer's line meets the plane, or None when it runs (almost)
        parallel to it (:data:`GRAZING`): the handle then stays where it is."""
        o = _vector(ray_origin, "the ray origin")
        d = _unit(ray_direction, "the ray direction")
        c = float(np.dot(d, self.normal))
        if abs(c) < GRAZING:
            return None
        return o + (np.dot(self.origin - o, self.normal) / c) * d


def drag_plane(mode, anchor, view_direction, sketch_normal=None):
    """The :class:`DragPlane` of ``mode`` (one of :data:`PLANES`) through ``anchor``.

    ``view``: normal to the view direction; ``sketch``: the plane of the sketch the point
    belongs to (``sketch_normal``, global); ``XY``/``XZ``/``YZ``: the principal planes.
    """
    if mode not in PLANES:
        raise InputError("unknown drag plane %r; valid: %s" % (mode, ", ".join(PLANES)))
    if mode == "view":
        normal = _unit(view_direction, "the view direction")
    elif mode == "sketch":
        if sketch_normal is None:
            raise InputError("this point does not come from a sketch: drag it in the view "
                             "plane or a principal plane")
        normal = _unit(sketch_normal, "the sketch normal")
    else:
        normal = np.array(_PRINCIPAL_NORMALS[mode])
    return DragPlane(_vector(anchor, "the handle position"), normal)


# -- snapping ---------------------------------------------------------------------------

def nearest_within(target, candidates, radius, exclude=()):
    """Index of the candidate nearest to ``target`` (screen position ``(2,)``) within
    ``radius`` (same units, pixels), or None.  ``candidates``: ``(K, 2)``; ``exclude``:
    indices that are never returned (the dragged handle itself)."""
    c = np.asarray(candidates, dtype=float).reshape(-1, 2)
    if not len(c):
        return None
    d = np.linalg.norm(c - np.asarray(target, dtype=float).reshape(1, 2), axis=1)
    if len(exclude):
        d[np.asarray(list(exclude), dtype=int)] = np.inf
    k = int(np.argmin(d))
    return k if d[k] <= radius else None


# -- curve data -------------------------------------------------------------------------

def _points(points):
    p = np.array(points, dtype=float).reshape(-1, 3)
    if not np.all(np.isfinite(p)):
        raise InputError("the data points contain NaN or infinity")
    return p


def _index(index, n, what="data point"):
    k = int(index)
    if k != index or not 0 <= k < n:
        raise InputError("%s %r does not exist (there are %d)" % (what, index, n))
    return k


def moved_point(points, index, position):
    """Copy of ``points`` (N, 3) with point ``index`` at ``position``."""
    p = _points(points)
    p[_index(index, len(p))] = _vector(position, "the new position")
    return p


def insertion_index(parameters, u, closed=False, tol=1e-9):
    """Index a point at curve parameter ``u`` takes among the data points.

    ``parameters``: the data parameters (closed curves: one more, the return to the first
    point).  The new point goes between the data points whose parameters enclose ``u``;
    ``u`` on a data parameter (within ``tol``) is an :class:`InputError`.
    """
    s = np.asarray(parameters, dtype=float).reshape(-1)
    if len(s) < 2 or np.any(np.diff(s) <= 0):
        raise InputError("the data parameters must be increasing (got %d values)" % len(s))
    u = float(u)
    if not s[0] - tol <= u <= s[-1] + tol:
        raise InputError("parameter %.6g is outside the curve's data parameters [%.6g, %.6g]"
                         % (u, s[0], s[-1]))
    if np.min(np.abs(s - u)) <= tol * max(1.0, s[-1] - s[0]):
        raise InputError("there is a data point at parameter %.6g already: insert between "
                         "two points" % u)
    return int(np.searchsorted(s, u, side="right"))


def inserted_point(points, parameters, u, position, closed=False):
    """``(new points, index)``: ``position`` (the curve's point at ``u``) inserted among
    ``points`` at :func:`insertion_index` (a closed curve's last interval returns to the
    first point: a point there goes last)."""
    p = _points(points)
    k = insertion_index(parameters, u, closed)
    n_expected = len(p) + (1 if closed else 0)
    if len(np.asarray(parameters).reshape(-1)) != n_expected:
        raise InputError("%d data parameters do not fit %d points (%s curve)"
                         % (len(np.asarray(parameters).reshape(-1)), len(p),
                            "closed" if closed else "open"))
    return np.insert(p, k, _vector(position, "the new point"), axis=0), k


def deleted_point(points, index, min_points=2):
    """Copy of ``points`` without point ``index``; fewer than ``min_points`` left is an
    :class:`InputError` (the curve could not be built)."""
    p = _points(points)
    k = _index(index, len(p))
    if len(p) - 1 < min_points:
        raise InputError("the curve needs at least %d data points: %d would be left"
                         % (min_points, len(p) - 1))
    return np.delete(p, k, axis=0)


def closest_on_polyline_to_line(samples, origin, direction):
    """``(segment k, fraction f in [0, 1], distance)`` of the polyline point ``samples``
    (M, 3) nearest to the line ``origin + t direction`` (vectorised over the segments)."""
    P = np.asarray(samples, dtype=float).reshape(-1, 3)
    if len(P) < 2:
        raise InputError("a polyline needs at least 2 points")
    o = _vector(origin, "the ray origin")
    d = _unit(direction, "the ray direction")
    A, B = P[:-1], P[1:]
    # project onto the plane normal to d: the line becomes a point, the distance planar
    def flat(x):
        return x - np.outer(x @ d, d)
    a, e = flat(A - o), flat(B - A)
    ee = np.einsum("ij,ij->i", e, e)
    with np.errstate(divide="ignore", invalid="ignore"):
        f = np.where(ee > 0, -np.einsum("ij,ij->i", a, e) / ee, 0.0)
    f = np.clip(f, 0.0, 1.0)
    dist = np.linalg.norm(a + f[:, None] * e, axis=1)
    k = int(np.argmin(dist))
    return k, float(f[k]), float(dist[k])


def parameter_near_ray(curve, origin, direction, per_span=32):
    """``(u, distance)``: the parameter of ``curve`` (a :class:`~nurbs_wb.core.bspline.BSplineCurve`)
    whose point is nearest to the pointer's ray, and that distance (model units).

    The curve is sampled ``per_span`` times per knot span; the nearest polyline point's
    parameter is refined by Newton steps on the ray distance (kept inside the sample
    interval)."""
    brk = curve.span_parameters()
    x = np.linspace(0.0, 1.0, int(per_span) + 1)[:-1]
    u = np.concatenate([(a + x * (b - a)) for a, b in zip(brk[:-1], brk[1:])] + [brk[-1:]])
    k, f, _ = closest_on_polyline_to_line(curve.evaluate(u), origin, direction)
    lo, hi = u[k], u[k + 1]
    t = lo + f * (hi - lo)
    o, d = _vector(origin, "the ray origin"), _unit(direction, "the ray direction")
    for _ in range(4):
        D = curve.derivatives(t, 2)[0]
        r = D[0] - o
        r -= np.dot(r, d) * d
        c1 = D[1] - np.dot(D[1], d) * d
        c2 = D[2] - np.dot(D[2], d) * d
        g, h = np.dot(r, c1), np.dot(c1, c1) + np.dot(r, c2)
        if h <= 0:
            break
        t = float(np.clip(t - g / h, lo, hi))
    r = curve.evaluate(t) - o
    return float(t), float(np.linalg.norm(r - np.dot(r, d) * d))


def span_samples(breaks, per_span, cap):
    """Parameters sampling the spans between the increasing ``breaks`` (knot values):
    ``per_span`` per span (fewer, at least 2, when there would be more than ``cap`` in
    all), every break included -- the preview polylines of the edit mode."""
    brk = np.asarray(breaks, dtype=float).reshape(-1)
    if len(brk) < 2:
        raise InputError("at least 2 break parameters are needed, got %d" % len(brk))
    spans = len(brk) - 1
    per = int(max(2, min(int(per_span), int(cap) // spans)))
    x = np.linspace(0.0, 1.0, per + 1)[:-1]
    u = (brk[:-1, None] + x[None, :] * np.diff(brk)[:, None]).ravel()
    return np.append(u, brk[-1])


def surface_preview(surface, parameters_u, parameters_v, samples_u, samples_v, row, column):
    """The preview of a non-rational surface in the edit mode, from one basis evaluation per
    direction: ``(rows (R, Mv, 3), columns (C, Mu, 3), row_jet (3, Mv, 3),
    column_jet (3, Mu, 3))`` -- the iso-curves through the data rows (``u = s_i``, sampled
    at ``samples_v``) and columns (``v = t_j``, at ``samples_u``), and the points, first and
    second derivatives along the iso-curves of data row ``row`` and column ``column`` (their
    curvature combs)."""
    from nurbs_wb.core.basis import basis_matrix
    if surface.weights is not None:
        raise InputError("the edit preview is for non-rational surfaces")
    p, q = surface.degree_u, surface.degree_v
    P = surface.poles                                             # (nu, nv, 3)
    nu, nv = P.shape[:2]
    bs = basis_matrix(p, surface.knots_u, parameters_u)[0]       # (R, nu)
    bt = basis_matrix(q, surface.knots_v, parameters_v)[0]       # (C, nv)
    Bu = basis_matrix(p, surface.knots_u, samples_u, 2)          # (3, Mu, nu)
    Bv = basis_matrix(q, surface.knots_v, samples_v, 2)          # (3, Mv, nv)
    row_poles = (bs @ P.reshape(nu, -1)).reshape(len(bs), nv, 3)            # (R, nv, 3)
    col_poles = np.einsum("cj,ijd->cid", bt, P)                              # (C, nu, 3)
    rows = np.einsum("mj,rjd->rmd", Bv[0], row_poles)
    cols = np.einsum("mi,cid->cmd", Bu[0], col_poles)
    row_jet = np.einsum("kmj,jd->kmd", Bv, row_poles[int(row)])
    col_jet = np.einsum("kmi,id->kmd", Bu, col_poles[int(column)])
    return rows, cols, row_jet, col_jet


# -- handle scales (docs/methods.md#decision-handle-scales) ------------------------------

def mean_interval(parameters):
    """Mean parameter interval ``(s_last - s_first) / (number of intervals)``."""
    s = np.asarray(parameters, dtype=float).reshape(-1)
    if len(s) < 2 or not s[-1] > s[0]:
        raise InputError("the parameters must span an interval (got %d values)" % len(s))
    return float((s[-1] - s[0]) / (len(s) - 1))


def tangent_handle(derivative, parameters):
    """The tangent handle (a vector from the data point) of ``C'(s_k) = derivative``:
    ``derivative * mean interval / 3`` (:data:`TANGENT_HANDLE_FRACTION`)."""
    return _vector(derivative, "the derivative") * (TANGENT_HANDLE_FRACTION
                                                    * mean_interval(parameters))


def derivative_from_handle(handle, parameters):
    """``(unit tangent, magnitude)`` of the derivative a tangent handle stands for: the
    inverse of :func:`tangent_handle` (``|C'| = 3 |handle| / mean interval``)."""
    h = _vector(handle, "the tangent handle")
    length = float(np.linalg.norm(h))
    if length <= 1e-300:
        raise InputError("the tangent handle has zero length: drag it away from its point")
    return h / length, length / (TANGENT_HANDLE_FRACTION * mean_interval(parameters))


def keywords_with_tangent(keywords, index, n_points, tangent, magnitude,
                          other_magnitude=None):
    """The :func:`~nurbs_wb.core.interpolate.interpolate_curve` keywords with the derivative
    at data point ``index`` given, ``C'(s_k) = magnitude * tangent`` (a tangent handle
    dragged; docs/methods.md#constraints).

    An end of an open curve becomes (at least) a tangent end with that tangent and
    magnitude; the other end keeps its condition and gets ``other_magnitude`` (its magnitude
    before the drag), so that it does not move; an unconstrained curve's other end stays
    free.  Any other point (every point of a closed curve) gets a point constraint, keeping
    a curvature imposed there."""
    from dataclasses import replace
    from nurbs_wb.core.constraints import EndCondition, PointConstraint, point_constraints
    kw = dict(keywords)
    closed = bool(kw.get("closed", False))
    k = _index(index, int(n_points))
    t = _unit(tangent, "the tangent")
    tau = float(magnitude)
    if not (np.isfinite(tau) and tau > 0):
        raise InputError("the derivative magnitude must be positive, got %r" % (magnitude,))
    if not closed and k in (0, n_points - 1):
        names = ("start_condition", "end_condition")
        i = 0 if k == 0 else 1
        default = EndCondition(1 if kw.get("constrained", True) else 0)
        ends = [kw.get(name) or default for name in names]
        own = ends[i]
        ends[i] = EndCondition(max(1, own.order), t, tau, own.curvature)
        other = ends[1 - i]
        if other.order and other.magnitude is None and other_magnitude:
            ends[1 - i] = replace(other, magnitude=float(other_magnitude))
        kw[names[0]], kw[names[1]] = ends
        kw["constrained"] = True
        return kw
    kept = [c for c in point_constraints(kw.get("point_constraints"), n_points, closed)]
    curvature = next((c.curvature for c in kept if c.index == k), None)
    kw["point_constraints"] = [c for c in kept if c.index != k] + [
        PointConstraint(k, t, tau, curvature)]
    return kw


def twist_handle(twist, parameters_u, parameters_v):
    """The handle (a vector from the corner grid point) of the twist ``S_uv``:
    ``twist * mean Δu * mean Δv / 9`` (:data:`TWIST_HANDLE_FRACTION`)."""
    return _vector(twist, "the twist") * (TWIST_HANDLE_FRACTION * mean_interval(parameters_u)
                                          * mean_interval(parameters_v))


def twist_from_handle(handle, parameters_u, parameters_v):
    """The twist ``S_uv`` a twist handle stands for (the inverse of :func:`twist_handle`)."""
    return _vector(handle, "the twist handle") / (
        TWIST_HANDLE_FRACTION * mean_interval(parameters_u) * mean_interval(parameters_v))


# -- grid data --------------------------------------------------------------------------

def grid_selection(shape, i, j, mode="point"):
    """``(K, 2)`` grid indices a handle at ``(i, j)`` moves: the point, its row (all
    ``(i, *)``) or its column (all ``(*, j)``) of a grid of ``shape`` ``(R, C)``."""
    R, C = (int(x) for x in shape[:2])
    i, j = _index(i, R, "grid row"), _index(j, C, "grid column")
    if mode not in SELECTIONS:
        raise InputError("unknown selection %r; valid: %s" % (mode, ", ".join(SELECTIONS)))
    if mode == "row":
        return np.column_stack([np.full(C, i), np.arange(C)])
    if mode == "column":
        return np.column_stack([np.arange(R), np.full(R, j)])
    return np.array([[i, j]])


def moved_grid(grid, selection, delta):
    """Copy of ``grid`` (R, C, 3) with the points of ``selection`` (K, 2) moved by
    ``delta``."""
    g = np.array(grid, dtype=float)
    if g.ndim != 3 or g.shape[2] != 3:
        raise InputError("the grid must be an (R, C, 3) array, got shape %r" % (g.shape,))
    sel = np.asarray(selection, dtype=int).reshape(-1, 2)
    for i, j in sel:
        _index(i, g.shape[0], "grid row"), _index(j, g.shape[1], "grid column")
    g[sel[:, 0], sel[:, 1]] += _vector(delta, "the displacement")
    return g


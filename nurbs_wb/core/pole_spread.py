"""Poles far outside their data: the check of every interpolated curve and surface.

docs/methods.md#decision-pole-spread.  A collocation system can be solved to round-off
and still give a curve that swings hundreds or millions of times the size of its points:
two points whose parameters are very close, with a tangent, an end magnitude or a knot
that does not fit the chord between them, force the curve to turn within that tiny
parameter step.  The condition estimate of the system does not tell these cases from
harmless ones (the same close pair with fitting tangents has the same condition and a
good curve), and the solution-to-right-hand-side growth is hidden when the right-hand
side holds large derivative values, so the result itself is measured: the spread of the
poles against the spread of the points (:func:`~nurbs_wb.core.banded.data_size` of each,
linear in the number of poles).

* :func:`pole_spread` -- that ratio;
* :func:`close_intervals` -- the parameter intervals far shorter than the median one;
* :func:`spread_warnings` / :func:`surface_spread_warnings` -- ``[BuildWarning]``:
  empty, or one naming the cause and the fix (counting points, rows and columns from 1)
  when the poles spread more than :data:`POLE_SPREAD_LIMIT` times the data;
* :func:`across_spread_warnings` -- the same for any surface interpolated across items
  (:class:`Across`: grid rows and columns, sections, the curves of a network), used by
  :func:`surface_spread_warnings`, skinning and network surfaces.
"""
import numpy as np

from nurbs_wb.core.banded import data_size
from nurbs_wb.core.knots import ill_conditioning_hint
from nurbs_wb.core.point_numbers import point_number
from nurbs_wb.core.records import BuildWarning

#: Poles spreading wider than this multiple of the data get a warning: the curve then
#: reaches tens of times beyond its data, which no design asks for; interpolants of
#: ordinary data stay below a few (docs/methods.md#decision-pole-spread).
POLE_SPREAD_LIMIT = 1e2
#: A parameter interval shorter than this fraction of the median interval makes its two
#: points (rows, columns) "very close compared with their neighbours".
CLOSE_INTERVAL = 1e-2


def pole_spread(poles, points):
    """The spread of ``poles`` as a multiple of the spread of ``points`` (the largest
    coordinate range of each, :func:`~nurbs_wb.core.banded.data_size`)."""
    P, Q = np.asarray(poles, dtype=float), np.asarray(points, dtype=float)
    return data_size(P.reshape(-1, P.shape[-1])) / data_size(Q.reshape(-1, Q.shape[-1]))


def close_intervals(params, most=3):
    """The intervals ``k`` (``[s_k, s_{k+1}]``) of ``params`` shorter than
    :data:`CLOSE_INTERVAL` times the median interval, shortest first (at most ``most``);
    empty for fewer than two intervals."""
    d = np.diff(np.asarray(params, dtype=float))
    typical = float(np.median(d)) if d.size >= 2 else 0.0
    if not typical > 0.0:
        return []
    order = np.argsort(d, kind="stable")[:most]
    return [int(k) for k in order if d[k] < CLOSE_INTERVAL * typical]


def _head(ratio, what):
    return ("the poles spread %.3g x as wide as the %s: the %s swings far outside them; "
            % (ratio, *what))


def _pairs_cause(ks, n, gaps, name, first=0, number=lambda i: i + 1, labels=None):
    """``(cause, fixes, items)`` for the close pairs ``k``, ``k + 1`` (mod ``n``) of ``ks``:
    ``gaps`` are the distances between consecutive items (points, rows, columns: ``name``;
    item ``i`` is named ``number((i + first) % n)``, or ``labels[i]`` when given); pairs
    close in space are told apart from pairs with close parameters only."""
    typical = float(np.median(gaps))
    near = [k for k in ks if gaps[k] < CLOSE_INTERVAL * typical]
    param = [k for k in ks if k not in near]
    if labels is None:
        pair = lambda k: "%s %d and %d" % (name, number((k + first) % n),
                                           number((k + 1 + first) % n))
    else:
        pair = lambda k: "%s and %s" % (labels[k], labels[(k + 1) % n])
    causes, fixes = [], []
    if len(near) == 1:
        causes.append("%s are very close compared with their neighbours (%.3g apart, "
                      "typically %.3g)" % (pair(near[0]), gaps[near[0]], typical))
    elif near:
        causes.append("%s are very close compared with their neighbours (typically %.3g "
                      "apart)" % (joined_words(["%s (%.3g apart)" % (pair(k), gaps[k])
                                           for k in near], "and"), typical))
    if near:
        fixes.append("remove one of %s" % ("them" if len(near) == 1 else "each pair"))
    if param:
        causes.append("%s have very close parameters" % joined_words([pair(k) for k in param],
                                                                 "and"))
        fixes.append("space their parameters further apart")
    items = sorted({i for k in ks for i in (k, (k + 1) % n)})
    return "; ".join(causes), fixes, items


def joined_words(items, word="or"):
    """``"a, b or c"`` (``word`` before the last item) of a list of texts."""
    return items[0] if len(items) == 1 else "%s %s %s" % (", ".join(items[:-1]), word,
                                                          items[-1])


def _condition_name(k, n, closed, first=0):
    if not closed and k == 0:
        return "the start condition"
    if not closed and k == n - 1:
        return "the end condition"
    return "the tangent at point %d" % point_number((k + first) % n)


def spread_warnings(points, poles, params, conditioned=(), *, closed=False, knots=None,
                    seam=0):
    """``[BuildWarning]`` for a curve through ``points`` at ``params`` whose ``poles``
    spread more than :data:`POLE_SPREAD_LIMIT` times the points (empty otherwise).

    ``conditioned``: the indices (0-based) of the points with derivative rows (end
    conditions, tangents); ``closed``: ``params`` are the ``N + 1`` parameters of a
    closed curve, whose ``points`` run from the data point ``seam`` (0-based, as the
    user numbers them); ``knots``: the knot rule (named in the fix).  The warning names the
    pairs of points with close parameters (:func:`close_intervals`) when there are some,
    else the derivative conditions or the knots."""
    ratio = pole_spread(poles, points)
    if not ratio > POLE_SPREAD_LIMIT:
        return []
    Q = np.asarray(points, dtype=float)
    n = len(Q)
    conditioned = sorted({int(i) for i in conditioned})
    head = _head(ratio, ("points", "curve"))
    ks = close_intervals(params)
    if ks:
        gaps = np.linalg.norm(np.diff(np.vstack([Q, Q[:1]]) if closed else Q, axis=0), axis=1)
        cause, fixes, items = _pairs_cause(ks, n, gaps, "points", seam, point_number)
        fixes += ["drop %s" % _condition_name(i, n, closed, seam) for i in items
                  if i in conditioned]
        fixes += ["use natural knots"] if knots == "uniform" else []
        return [BuildWarning(head + cause + ": " + joined_words(fixes + [
            "use the ES parameterisation"]))]
    if not conditioned or knots == "uniform":
        return [BuildWarning(head + ill_conditioning_hint(knots))]
    return [BuildWarning(head + "the derivative conditions (at point%s %s) pull the poles "
                         "out: give magnitudes comparable to the data size, tangents closer "
                         "to the directions of the neighbouring chords, or fewer conditions"
                         % ("s" if len(conditioned) > 1 else "",
                            joined_words([str(point_number((i + seam) % n)) for i in conditioned],
                                    "and")))]


def surface_spread_warnings(grid, poles, s, t, *, constrained, knots=None):
    """``[BuildWarning]`` for a surface through the ``(R, C, 3)`` ``grid`` at ``(s, t)``
    whose ``poles`` spread more than :data:`POLE_SPREAD_LIMIT` times the grid (empty
    otherwise); the warning names the pairs of rows and columns with close parameters
    (:func:`close_intervals`) when there are some, else the cross-boundary derivatives or
    the knots."""
    Q = np.asarray(grid, dtype=float)
    return across_spread_warnings(
        Q, poles, [Across(s, item_gaps(Q, 0), "rows"), Across(t, item_gaps(Q, 1), "columns")],
        ("grid", "surface"), knots=knots,
        edge_fix="interpolate without cross-boundary derivatives (unconstrained)"
        if constrained else None,
        derivative_cause="the cross-boundary derivatives or the twists pull the poles out: "
        "give magnitudes and twists comparable to the grid size, or interpolate without "
        "them (unconstrained)" if constrained else None)


class Across:
    """One direction a surface interpolates across: the ``params`` of its items (grid
    rows, sections, curves of a network; ``N + 1`` values when ``closed``), the ``gaps``
    between consecutive items (:func:`item_gaps`), their plural ``name`` and, optionally,
    their ``labels`` for the messages (else counted from 1)."""

    def __init__(self, params, gaps, name, labels=None, closed=False):
        self.params, self.gaps, self.name = params, np.asarray(gaps, dtype=float), name
        self.labels, self.closed = labels, bool(closed)


def item_gaps(values, axis, closed=False):
    """Largest distance between consecutive items of ``values`` (``(..., 3)``, items along
    ``axis`` of a 3-d array) -> ``N - 1`` gaps (``N`` when ``closed``: the last item to the
    first)."""
    V = np.moveaxis(np.asarray(values, dtype=float), axis, 0)
    if closed:
        V = np.concatenate([V, V[:1]])
    return np.linalg.norm(np.diff(V, axis=0), axis=-1).reshape(V.shape[0] - 1, -1).max(axis=1)


def across_spread_warnings(data, poles, directions, what, *, knots=None, edge_fix=None,
                           derivative_cause=None):
    """``[BuildWarning]`` for a surface interpolated across ``directions``
    (:class:`Across`) whose ``poles`` spread more than :data:`POLE_SPREAD_LIMIT` times its
    ``data`` (empty otherwise): the pairs of items with close parameters
    (:func:`close_intervals`), with the fixes (remove one, ``edge_fix`` when a pair is at
    an open edge, natural knots, the ES parameterisation), else ``derivative_cause`` (the
    derivative data pulling the poles out) unless the knots are uniform, else the knots.
    ``what``: ``(data, result)`` words of the head, e.g. ``("sections", "surface")``."""
    ratio = pole_spread(poles, data)
    if not ratio > POLE_SPREAD_LIMIT:
        return []
    head = _head(ratio, what)
    causes, fixes, edge = [], [], False
    for d in directions:
        ks = close_intervals(d.params)
        if ks:
            n = d.gaps.size + (0 if d.closed else 1)
            cause, more, items = _pairs_cause(ks, n, d.gaps, d.name, labels=d.labels)
            causes.append(cause)
            fixes += [f for f in more if f not in fixes]
            edge = edge or not d.closed and (items[0] == 0 or items[-1] == n - 1)
    if causes:
        if edge_fix and edge:
            fixes.append(edge_fix)
        fixes += ["use natural knots"] if knots in ("uniform", "averaged") else []
        return [BuildWarning(head + "; ".join(causes) + ": " + joined_words(fixes + [
            "use the ES parameterisation"]))]
    if derivative_cause and knots != "uniform":
        return [BuildWarning(head + derivative_cause)]
    return [BuildWarning(head + ill_conditioning_hint(knots))]

"""Functions represented in spline spaces, and span refinement, for the multi-span fill
(docs/methods.md#fill-multispan).

The curve operations themselves (knot insertion, degree elevation, pieces, merged knot
vectors) are those of :mod:`nurbs_wb.core.compatibility`; this module adds

* :func:`represent` — the poles of any vector function known to lie in a space (a
  polynomial blend, a product of a polynomial and a spline), by collocation at the
  space's Greville abscissae (Schoenberg–Whitney holds there; a banded solve), checked
  against the function at dense samples, so exact to round-off or it raises;
* :func:`in_space` — a non-rational curve in a space of at least its degree whose knots
  hold its own (elevation, then insertion);
* :func:`halves` — the two pieces of a curve at a parameter, each on [0, 1];
* :func:`span_samples`, :func:`bisected` — Gauss points per span, span bisection.
"""
import numpy as np

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.banded import BandedSystem
from nurbs_wb.core.basis import collocation_rows
from nurbs_wb.errors import InputError, SingularSystemError

#: knots of different pieces closer than this (on [0, 1]) are one knot
KNOT_SNAP = 1e-10
#: the most poles a space built here may have
MAX_POLES = 4096


def _check_size(n):
    if n > MAX_POLES:
        raise InputError("a spline space with %d poles is too large (at most %d): use fewer "
                         "spans or a lower tolerance" % (n, MAX_POLES))


def represent(values, degree, knots, scale=1.0, tol=1e-11):
    """Poles ``(n, d)`` of the function ``values(u) -> (M, d)`` in the space ``(degree,
    knots)``, by collocation at the Greville abscissae.

    ``values`` must lie in the space; the result is checked at 8 points per span and a
    :class:`SingularSystemError` is raised if it differs by more than ``tol * scale``.
    """
    U = np.asarray(knots, dtype=float)
    n = len(U) - degree - 1
    _check_size(n)
    g = cp.greville(degree, U)
    system = BandedSystem(*collocation_rows(degree, U, g),
                          what="collocation at the Greville abscissae")
    P = system.solve(np.asarray(values(g), dtype=float))
    spans = np.unique(U)
    t = (spans[:-1, None] + np.linspace(0, 1, 8)[None, :] * np.diff(spans)[:, None]).ravel()
    first, rows = collocation_rows(degree, U, t)
    idx = first[:, None] + np.arange(degree + 1)[None, :]
    err = float(np.max(np.abs(np.einsum("ij,ijk->ik", rows, P[idx]) - values(t))))
    if not err <= tol * max(1.0, scale):
        raise SingularSystemError("the function does not lie in the degree-%d space with "
                                  "these knots (deviation %.3g): a knot is missing or its "
                                  "multiplicity is too low" % (degree, err))
    return P


def in_space(curve, degree, knots):
    """The non-rational ``curve`` in the space ``(degree, knots)`` (same shape)."""
    if curve.is_rational:
        raise InputError("a rational curve has no exact non-rational representation")
    _check_size(len(knots) - degree - 1)
    c = cp.elevate_degree(curve, int(degree) - curve.degree)
    return cp.onto_knots(c, knots, KNOT_SNAP)


def halves(curve, s):
    """``(left, right)`` pieces of a curve on [0, 1] at ``s``, each rescaled onto [0, 1]."""
    if not 0.0 < s < 1.0:
        raise InputError("split parameter %s is not inside (0, 1)" % s)
    return (cp.rescaled(cp.segment(curve, 0.0, s)), cp.rescaled(cp.segment(curve, s, 1.0)))


def span_samples(knots, per_span):
    """``per_span`` points inside every non-empty span (Gauss–Legendre nodes), ascending."""
    x, _ = np.polynomial.legendre.leggauss(per_span)
    spans = np.unique(np.asarray(knots, dtype=float))
    h = np.diff(spans)
    return (spans[:-1, None] + 0.5 * (x[None, :] + 1.0) * h[:, None]).ravel()


def bisected(knots, spans_to_split):
    """``knots`` with the midpoint of every span index in ``spans_to_split`` inserted."""
    spans = np.unique(np.asarray(knots, dtype=float))
    mids = [0.5 * (spans[i] + spans[i + 1]) for i in sorted(set(spans_to_split))]
    return np.sort(np.concatenate([np.asarray(knots, dtype=float), mids]))

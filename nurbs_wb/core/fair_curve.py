"""*Fair* an existing B-spline curve: the fairest nearby curve (docs/methods.md#fair-edge).

Fairing trades two objectives, closeness and fairness; the rule here is: **least energy
subject to a maximum deviation**.  Among the B-splines on the curve's own knots (optionally
refined: ``refine`` knots inserted in every span, so the original stays one of the
candidates), find the one minimising the energy (:mod:`nurbs_wb.core.fair_smoothing`, by
default ``jerk``: ``int |C'''|^2 du``, which evens out the curvature
plot) such that every one of ``samples`` points of the original curve lies within
``tolerance`` of the new curve, and the ends keep the chosen continuity with the original:

* ``G0``: the end points;
* ``G1``: and the tangent directions;
* ``G2``: and the curvature vectors.

The original is a strictly feasible start (deviation 0), so the barrier method starts from
it and the energy can only go down.  The deviation is then measured densely; where the
original is beyond the tolerance between the samples, those points become samples and the
smoothing runs again (``TOLERANCE_ROUNDS``).  A degree-1 curve is elevated exactly to degree
3 first; an original with a multiple interior knot is faired on the knots of a tolerance fit
(it is not in the C^(p-1) space on its own knots) with ``REFINE`` knots in every span of
the fit, and ``refine`` divides every span of that space again into ``refine + 1``.  The
energies "before" are those of the original: for an original with corners (a polyline) they
are not defined (``inf``, :mod:`nurbs_wb.core.fair_energy`), and the summary says so.
Rational curves are not supported (convert or approximate them first).
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.fair_energy import EnergyRecord, curve_energies
from nurbs_wb.core.fair_smoothing import REFINE, smooth_curve
from nurbs_wb.core.fit_tolerance import check_tolerance
from nurbs_wb.core.foot_points import nearest_points
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.errors import InputError

CONTINUITIES = ("G0", "G1", "G2")
#: samples of the original per knot span (at least ``MIN_SAMPLES`` in all)
SAMPLES_PER_SPAN = 24
MIN_SAMPLES = 200
#: points of the original (at least; 8 per sample) on which the deviation is measured
CHECK_POINTS = 4000
#: smoothing runs, at most, to bring the measured deviation within the tolerance
TOLERANCE_ROUNDS = 4
#: the samples are held within this fraction less than the tolerance, and the measured
#: deviation within a tenth of it less (so that a denser check stays within too)
MARGIN = 1e-3


@dataclass
class FairRecord:
    """What :func:`fair_curve` did."""
    tolerance: float
    max_deviation: float              # of the original (CHECK_POINTS) from the new curve
    continuity: tuple
    energy: str
    before: EnergyRecord
    after: EnergyRecord
    n_poles: int
    warnings: List[BuildWarning] = field(default_factory=list)

    def summary(self):
        head = "max deviation %.3g (tolerance %.3g); " % (self.max_deviation, self.tolerance)
        if self.before.corners:
            return head + ("curvature variation %.6g, bending energy %.6g; before: %s"
                           % (self.after.variation, self.after.bending,
                              self.before.summary()))
        return head + ("curvature variation %.6g -> %.6g, bending energy %.6g -> %.6g"
                       % (self.before.variation, self.after.variation,
                          self.before.bending, self.after.bending))


def _peaks_above(d, tol):
    """Indices of the local maxima of ``d`` above ``tol``."""
    left = np.concatenate([[-np.inf], d[:-1]])
    right = np.concatenate([d[1:], [-np.inf]])
    return np.flatnonzero((d > tol) & (d >= left) & (d >= right))


def _reduced_knots(curve):
    """The interior knots of ``curve`` that repeat (where it may have a corner)."""
    vals, counts = np.unique(curve.knots[curve.degree + 1:-curve.degree - 1],
                             return_counts=True)
    a, b = curve.domain
    return vals[(counts > 1) & (vals > a) & (vals < b)]


def _with_values(u, values):
    """The sorted parameters ``u`` with ``values`` among them (those of ``u`` within
    round-off of one replaced by it)."""
    if not len(values):
        return u
    keep = np.ones(u.size, dtype=bool)
    i = np.searchsorted(u, values)
    for j in (np.clip(i - 1, 0, u.size - 1), np.clip(i, 0, u.size - 1)):
        keep[j[np.abs(u[j] - values) <= 1e-12 * (u[-1] - u[0])]] = False
    return np.union1d(u[keep], values)


def _end_data(curve, u):
    d = curve.derivatives(np.array([u]), 2)[0]
    t = d[1] / np.linalg.norm(d[1])
    k = (d[2] - (d[2] @ t) * t) / float(d[1] @ d[1])
    return t, k


def fair_curve(curve, tolerance, *, continuity="G2", energy="jerk", refine=0,
               samples=None, progress=None):
    """Fairer curve within ``tolerance`` of ``curve`` -> ``(BSplineCurve, FairRecord)``.

    ``curve``: a non-rational :class:`~nurbs_wb.core.bspline.BSplineCurve` (open or
    periodic) of degree 1..7; ``continuity``: ``G0``/``G1``/``G2`` or a (start, end) pair
    (ignored for periodic curves); ``energy``: ``curvature`` or ``jerk``; ``refine``: knots
    inserted per span (0..3) of the original's knots, or, for an original with a multiple
    interior knot, of the tolerance fit's knots refined by ``REFINE``; ``samples``: points of the original that must stay within
    the tolerance (default ``SAMPLES_PER_SPAN`` per span).
    """
    from nurbs_wb.core.bspline import BSplineCurve
    if not isinstance(curve, BSplineCurve):
        raise InputError("fair_curve needs a B-spline curve")
    if curve.is_rational:
        raise InputError("rational curves cannot be faired here; approximate the curve by "
                         "a non-rational B-spline first")
    if isinstance(refine, bool) or int(refine) != refine or not 0 <= int(refine) <= 3:
        raise InputError("refine must be 0, 1, 2 or 3 knots per span, got %r" % (refine,))
    cont = (continuity, continuity) if isinstance(continuity, str) else tuple(continuity)
    if len(cont) != 2 or any(c not in CONTINUITIES for c in cont):
        raise InputError("continuity must be G0, G1 or G2 (or a pair), got %r"
                         % (continuity,))
    if curve.degree == 1:
        # a line or a polyline: the same curve as a cubic (exact elevation)
        from nurbs_wb.core.compatibility import elevate_degree
        curve = elevate_degree(curve, 2)
    a, b = curve.domain
    p = curve.degree
    breaks = curve.span_parameters()
    # an original with a corner or a reduced continuity (a multiple interior knot) is not
    # in the C^(p-1) space on its knots: fair it on the knots of a tolerance fit instead
    own_knots = bool(curve.periodic) or not _reduced_knots(curve).size
    closed = bool(curve.periodic)
    m = breaks.size - 1
    count = max(MIN_SAMPLES, SAMPLES_PER_SPAN * m) if samples is None else int(samples)
    if count < p + 2:
        raise InputError("need at least %d samples, got %d" % (p + 2, count))
    # the knots of reduced continuity are samples too: at a corner the distance to a
    # rounded curve peaks sharply
    kinks = _reduced_knots(curve)
    u = _with_values(np.linspace(a, b, count, endpoint=not closed), kinks)
    Q = curve.evaluate(u)
    s = (u - a) / (b - a)
    knots = (breaks - a) / (b - a)
    if refine:
        lo, hi = knots[:-1], knots[1:]
        extra = (lo[:, None] + (hi - lo)[:, None] * np.arange(1, int(refine) + 1)[None, :]
                 / (int(refine) + 1)).ravel()
        knots = np.sort(np.concatenate([knots, extra]))
    if closed:
        knots = knots[:-1]
        ends = end_t = end_k = None
    else:
        t0, k0 = _end_data(curve, a)
        t1, k1 = _end_data(curve, b)
        ends = cont
        end_t = (t0 if cont[0] != "G0" else None, t1 if cont[1] != "G0" else None)
        end_k = (k0 if cont[0] == "G2" else None, k1 if cont[1] == "G2" else None)
    tol = check_tolerance(tolerance)
    prog = as_progress(progress)
    dense = _with_values(np.linspace(a, b, max(CHECK_POINTS, 8 * count), endpoint=not closed),
                         kinks)
    original = curve.evaluate(dense)
    # the barrier holds the samples within the tolerance; between them the original may
    # be a little farther.  Each round adds the farthest points between the samples as
    # samples, and from the second on also narrows the tolerance at the samples by the
    # excess ratio
    target = tol * (1.0 - MARGIN)
    for rnd in range(TOLERANCE_ROUNDS):
        new, rec = smooth_curve(Q, target, energy=energy, degree=p, closed=closed,
                                ends=ends, end_tangents=end_t, end_curvatures=end_k,
                                knots=knots if own_knots else None, parameters=s,
                                refine=(REFINE + 1) * (int(refine) + 1) - 1,
                                progress=prog.span(rnd / TOLERANCE_ROUNDS,
                                                   (rnd + 1) / TOLERANCE_ROUNDS))
        # back on the original's domain
        out = BSplineCurve(p, a + (b - a) * new.knots, new.poles, periodic=closed)
        d = nearest_points(original, out)[1]
        between = float(d.max())
        if between <= tol * (1.0 - 0.1 * MARGIN):
            break
        u = np.union1d(u, dense[_peaks_above(d, tol)])
        Q = curve.evaluate(u)
        s = (u - a) / (b - a)
        if rnd:
            target *= tol / between
    prog.done()
    warnings = list(rec.warnings)
    if between > tol:
        warnings.append(BuildWarning(
            "the faired curve misses its tolerance: the original is up to %.3g from it "
            "(tolerance %.3g); use a larger tolerance or %s" % (
                between, tol, "another number of knots added per span (Refine)" if refine
                else "add knots per span (Refine)"), "tolerance"))
    return out, FairRecord(tolerance=tol, max_deviation=between,
                           continuity=cont if not closed else (),
                           energy=energy, before=curve_energies(curve),
                           after=curve_energies(out), n_poles=out.n_poles,
                           warnings=warnings)

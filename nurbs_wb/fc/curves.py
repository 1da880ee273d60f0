"""Interpolated curves as ``Part.BSplineCurve`` and their cross-check against OCC.

``bspline_curve_from_points`` is the console entry point: a list of vectors and the
method keywords of :func:`nurbs_wb.core.interpolate.interpolate_curve` in, a native
``Part.BSplineCurve`` out.

``occ_crosscheck`` builds OpenCASCADE's own interpolant (``GeomAPI_Interpolate``
through ``Part.BSplineCurve.interpolate``) through the same points and measures how far
it is from ours:

* mode ``"same-system"``: open constrained cubic with natural knots (thesis (2.45)).
  OCC gets the same parameters and the same end derivatives ``C_u(0), C_u(1)``
  (``Scale=False``): both solve the same linear system (thesis (2.6)-(2.8)), so the
  poles must agree to round-off; ``pole_difference`` is the max pole distance
  divided by the size of the data (bounding-box diagonal);
* mode ``"occ-defaults"``: any other construction (other degree, knots,
  magnitudes, unconstrained -- OCC's unconstrained interpolant imposes its own end
  conditions, N + 2 poles, so it is a different system; OCC's periodic interpolant
  differs from ours too): OCC's interpolant with its own defaults (chord-length
  parameters, ``PeriodicFlag`` for closed curves) -- a shape comparison only.

Deviation (linear in the number of samples; ``samples_per_span`` per span of our
curve, ``per_span`` = max on each of our spans):

* same-system: both curves live on the same parameter interval [0, 1], so the
  distance ``|C(u) - C_occ(u)|`` at equal parameters is measured (an upper bound of
  the geometric distance);
* occ-defaults: every sample ``C(u)`` is projected onto OCC's curve by Newton steps
  started from the corresponding parameter (our data parameters map piecewise
  linearly to OCC's parameters of the same data points), and OCC's samples are
  projected back onto ours the same way (a symmetric, discrete Hausdorff distance).

(:func:`nurbs_wb.core.quality.curve_to_curve_deviation` measures the same quantity
by a global nearest-sample search, which costs O(samples^2): 10 s per recompute at
200 points, so it is used only by the tests, to confirm this measurement.)
"""
import numpy as np

import FreeCAD  # noqa: F401  (Part needs the FreeCAD runtime)
import Part

from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part, curve_to_part, to_array, to_vectors

#: samples per span of the deviation measurement (at most MAX_SAMPLES in all)
CROSSCHECK_SAMPLES = 64
MAX_SAMPLES = 16384


def points_array(vectors):
    """(N, 3) float array from ``FreeCAD.Vector``s, 2/3-sequences or an array."""
    if isinstance(vectors, np.ndarray):
        pts = np.asarray(vectors, dtype=float)
    else:
        try:
            pts = to_array(vectors) if len(vectors) and hasattr(vectors[0], "x") \
                else np.asarray(vectors, dtype=float)
        except (TypeError, ValueError) as exc:
            raise InputError("points must be FreeCAD vectors or (x, y, z) triples: %s" % exc)
    if pts.ndim == 2 and pts.shape[1] == 2:
        pts = np.hstack([pts, np.zeros((len(pts), 1))])
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise InputError("points must be a list of (x, y, z) points, got shape %s"
                         % (pts.shape,))
    return pts


def interpolate_to_part(points, **method):
    """``(Part.BSplineCurve, core BSplineCurve, CurveBuild)`` for ``interpolate_curve``."""
    curve, build = interpolate_curve(points_array(points), **method)
    return curve_to_part(curve), curve, build


def bspline_curve_from_points(vectors, **method):
    """A ``Part.BSplineCurve`` interpolating ``vectors``.

    ``method``: the keywords of :func:`nurbs_wb.core.interpolate.interpolate_curve`
    (``degree``, ``parameterisation``, ``magnitudes``, ``knots``, ``tangents``,
    ``end_tangents``, ``constrained``, ``closed``, ``parameters``,
    ``end_magnitudes``, ``tangent_method``).  Raises a ``NurbsError`` on bad input.
    """
    return interpolate_to_part(vectors, **method)[0]


def crosscheck_mode(build):
    """Which OCC construction is comparable with ``build`` (see module docstring)."""
    if (build.degree == 3 and build.knot_method == "natural" and not build.closed
            and build.constrained and build.end_derivatives is not None):
        return "same-system"
    return "occ-defaults"


def occ_interpolant(points, build, mode=None):
    """OCC's ``Part.BSplineCurve`` through ``points`` for the given cross-check mode."""
    Q = points_array(points)
    mode = mode or crosscheck_mode(build)
    occ = Part.BSplineCurve()
    if mode == "same-system":
        d0, d1 = to_vectors(build.end_derivatives)
        occ.interpolate(Points=to_vectors(Q), Parameters=[float(s) for s in build.params],
                        InitialTangent=d0, FinalTangent=d1, Scale=False)
    else:
        if build.closed:
            Q = _without_closing_point(Q)
        occ.interpolate(Points=to_vectors(Q), PeriodicFlag=bool(build.closed))
    return occ


def occ_crosscheck(points, curve, build, samples_per_span=CROSSCHECK_SAMPLES):
    """Compare our curve with OCC's interpolant through the same ``points``.

    ``curve``: our core ``BSplineCurve`` or a ``Part.BSplineCurve``; ``build``: its
    ``CurveBuild``.  Returns ``dict(max_deviation, relative_deviation, per_span,
    mode, pole_difference, occ_curve, note)``; ``pole_difference`` (relative to the
    data size) is None in mode ``occ-defaults``.  If OCC refuses the points the
    mode is ``"occ-failed"``, the deviations are NaN and ``note`` holds OCC's message.
    """
    Q = points_array(points)
    if build.closed:
        Q = _without_closing_point(Q)
    ours = curve if hasattr(curve, "evaluate") else curve_from_part(_clamped_copy(curve))
    size = max(float(np.linalg.norm(np.ptp(Q, axis=0))), np.finfo(float).tiny)
    mode = crosscheck_mode(build)
    try:
        occ = occ_interpolant(Q, build, mode)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the curve
        nan = float("nan")
        return dict(max_deviation=nan, relative_deviation=nan, per_span=[], mode="occ-failed",
                    pole_difference=None, occ_curve=None,
                    note="OCC interpolation failed: %s" % exc)
    theirs = curve_from_part(_clamped_copy(occ))
    if mode == "same-system":
        dmax, per_span = parametric_deviation(ours, theirs, samples_per_span)
    else:
        ours_sites = np.asarray(build.params, dtype=float)
        occ_sites = _occ_data_parameters(occ, Q, build.closed)
        dmax, per_span = corresponding_deviation(ours, theirs, ours_sites, occ_sites,
                                                 samples_per_span)
    pole_diff = None
    note = "poles compared" if mode == "same-system" else \
        "OCC defaults (chord-length parameters%s): shape deviation only" % (
            ", periodic" if build.closed else "")
    if mode == "same-system":
        if theirs.n_poles == ours.n_poles:
            pole_diff = float(np.max(np.linalg.norm(theirs.poles - ours.poles, axis=1))) / size
        else:
            note = "OCC built %d poles, ours %d: shape deviation only" % (theirs.n_poles,
                                                                         ours.n_poles)
    return dict(max_deviation=dmax, relative_deviation=dmax / size,
                per_span=[float(x) for x in per_span], mode=mode,
                pole_difference=pole_diff, occ_curve=occ, note=note)


def span_samples(curve, samples_per_span):
    """``(u, span index)``: ``samples_per_span`` parameters in each span, plus the end."""
    brk = curve.span_parameters()
    n = max(8, min(int(samples_per_span), MAX_SAMPLES // max(1, len(brk) - 1)))
    local = np.linspace(0.0, 1.0, n, endpoint=False)
    u = (brk[:-1, None] + local[None, :] * np.diff(brk)[:, None]).ravel()
    span = np.repeat(np.arange(len(brk) - 1), n)
    return np.append(u, brk[-1]), np.append(span, len(brk) - 2)


def _per_span_max(d, span, n_spans):
    out = np.zeros(n_spans)
    np.maximum.at(out, span, d)
    return out


def parametric_deviation(c1, c2, samples_per_span=CROSSCHECK_SAMPLES):
    """``(max, per-span max)`` of ``|c1(u) - c2(u)|`` over the spans of ``c1``."""
    u, span = span_samples(c1, samples_per_span)
    d = np.linalg.norm(c1.evaluate(u) - c2.evaluate(u), axis=1)
    return float(d.max()), _per_span_max(d, span, len(c1.span_parameters()) - 1)


def project_near(curve, points, u0, steps=8):
    """Foot-point distances of ``points`` on ``curve`` by Newton from guesses ``u0``."""
    a, b = curve.domain
    u = np.clip(np.asarray(u0, dtype=float), a, b)
    for _ in range(steps):
        d = curve.derivatives(u, 2)
        r = d[:, 0, :] - points
        f = np.einsum("ij,ij->i", d[:, 1, :], r)
        fp = np.einsum("ij,ij->i", d[:, 2, :], r) + np.einsum("ij,ij->i", d[:, 1, :],
                                                              d[:, 1, :])
        with np.errstate(divide="ignore", invalid="ignore"):
            step = np.where(np.abs(fp) > 1e-300, f / fp, 0.0)
        u = np.clip(u - step, a, b)
        if np.max(np.abs(step)) <= 1e-14 * (b - a):
            break
    return np.linalg.norm(curve.evaluate(u) - points, axis=1)


def corresponding_deviation(c1, c2, sites1, sites2, samples_per_span=CROSSCHECK_SAMPLES):
    """Symmetric max distance between two curves through the same data points.

    ``sites1``/``sites2``: the parameters of the data points on each curve; they map
    one curve's parameter to the other's piecewise linearly (the Newton start).
    Returns ``(max, per-span max over the spans of c1)``.
    """
    u, span = span_samples(c1, samples_per_span)
    d1 = project_near(c2, c1.evaluate(u), np.interp(u, sites1, sites2))
    w, _ = span_samples(c2, samples_per_span)
    d2 = project_near(c1, c2.evaluate(w), np.interp(w, sites2, sites1))
    per_span = _per_span_max(d1, span, len(c1.span_parameters()) - 1)
    return float(max(d1.max(), d2.max())), per_span


def _occ_data_parameters(occ, Q, closed):
    """Parameters of the data points on OCC's curve (closed: plus the period end)."""
    first, last = occ.FirstParameter, occ.LastParameter
    w = np.array([occ.parameter(FreeCAD.Vector(*map(float, q))) for q in Q], dtype=float)
    w[0] = first
    if closed:
        w = np.append(w, last)
    else:
        w[-1] = last
    if np.any(np.diff(w) <= 0):   # projection ambiguity: fall back to proportional sites
        w = first + (last - first) * np.linspace(0.0, 1.0, len(w))
    return w


def _clamped_copy(bs):
    """Non-periodic copy of a periodic ``Part.BSplineCurve`` (same geometry).

    OCC's periodic interpolant can carry end multiplicity 2, which
    ``convert.curve_from_part`` does not unwrap; the clamped form is exact.
    """
    if not bs.isPeriodic():
        return bs
    c = bs.copy()
    c.setNotPeriodic()
    return c


def _without_closing_point(Q, tol=1e-12):
    scale = max(float(np.ptp(Q, axis=0).max()), np.finfo(float).tiny)
    if len(Q) > 2 and np.linalg.norm(Q[-1] - Q[0]) <= tol * scale:
        return Q[:-1]
    return Q

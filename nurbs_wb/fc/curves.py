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

Deviation: :func:`nurbs_wb.core.deviation.curve_deviation`: both curves pass through the
data points, ours at its parameters, OCC's at its own (its knots: cumulative chord lengths),
so every sample of one curve starts its projection onto the other at the corresponding
parameter; ``samples_per_span`` interior samples per span (a count linear in the data, at
most :data:`MAX_SAMPLES` per curve beyond 3 per span), each span's maximum refined
(``per_span`` = max on each of our spans).  Same-system mode with the same knots measures
``|C(u) - C_occ(u)|`` at equal parameters (an upper bound of the distance between the
curves; docs/methods.md#decision-crosscheck-measure).
"""
import numpy as np

from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.deviation import curve_deviation
from nurbs_wb.core.quality import project_points_to_curve
from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part, curve_to_part, to_array
from nurbs_wb.fc.crosscheck import (CrossCheckRecord, crosscheck_mode,  # noqa: F401
                                    occ_interpolant, without_closing_point)
from nurbs_wb.fc.jobs import run_job

#: interior samples per span of the deviation measurement (at most MAX_SAMPLES per curve,
#: at least 3 per span)
CROSSCHECK_SAMPLES = 8
MAX_SAMPLES = 2 ** 18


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


def occ_crosscheck(points, curve, build, samples_per_span=CROSSCHECK_SAMPLES):
    """Compare our curve with OCC's interpolant through the same ``points``.

    ``curve``: our core ``BSplineCurve`` or a ``Part.BSplineCurve``; ``build``: its
    ``CurveBuild``.  Returns a :class:`~nurbs_wb.fc.crosscheck.CrossCheckRecord`;
    ``pole_difference`` (relative to the data size) is None in mode ``occ-defaults``.  If
    OCC refuses the points the mode is ``"occ-failed"``, the deviations are NaN and
    ``note`` holds OCC's message.
    """
    Q = points_array(points)
    if build.closed:
        Q = without_closing_point(Q)
    ours = curve if hasattr(curve, "evaluate") else curve_from_part(curve)
    size = max(box_diagonal(Q), np.finfo(float).tiny)
    mode = crosscheck_mode(build)
    try:
        occ = occ_interpolant(Q, build, mode)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the curve
        return CrossCheckRecord.failed(exc)
    theirs = curve_from_part(occ)
    ours_params = np.asarray(build.parameters, dtype=float)
    pole_diff = None
    same = mode == "same-system"
    note = "poles compared" if same else \
        "OCC defaults (chord-length parameters%s): shape deviation only" % (
            ", periodic" if build.closed else "")
    if same and theirs.n_poles == ours.n_poles:
        pole_diff = float(np.max(np.linalg.norm(theirs.poles - ours.poles, axis=1))) / size
    elif same:
        note = "OCC built %d poles, ours %d: shape deviation only" % (theirs.n_poles,
                                                                     ours.n_poles)
    equal = same and theirs.n_poles == ours.n_poles and np.allclose(
        theirs.knots, ours.knots, rtol=0.0, atol=1e-12 * max(1.0, np.ptp(ours.knots)))
    theirs_params = ours_params if same else occ_data_parameters(Q, theirs, build.closed,
                                                                 size)
    dev = run_job(lambda progress: curve_deviation(        # numpy only: may run in a thread
        ours, ours_params, theirs, theirs_params, samples_per_span=samples_per_span,
        max_samples=MAX_SAMPLES, equal_parameters=equal), "Cross-checking against OCC",
        threadsafe=True)
    note += "; %s of %d samples" % ("distance at equal parameters" if equal else
                                     "projections", dev.samples)
    return CrossCheckRecord(dev.max, dev.max / size, mode, note, occ,
                            per_span=dev.per_span.tolist(), pole_difference=pole_diff,
                            mean_deviation=dev.mean, samples=dev.samples)


def occ_data_parameters(Q, occ_curve, closed, size):
    """The parameters at which OCC's default interpolant passes through the points ``Q``:
    their cumulative chord lengths (with the closing chord if ``closed``), checked; if
    they do not reproduce the points, the points' projections onto the curve."""
    chords = np.linalg.norm(np.diff(np.vstack([Q, Q[:1]]) if closed else Q, axis=0), axis=1)
    t = np.concatenate([[0.0], np.cumsum(chords)])
    a, b = occ_curve.domain
    if abs(t[-1] - b) <= 1e-9 * max(1.0, b) and abs(a) <= 1e-12 * max(1.0, b):
        gap = np.linalg.norm(occ_curve.evaluate(np.clip(t[:len(Q)], a, b)) - Q, axis=1)
        if gap.max() <= 1e-9 * size:
            return t
    u = project_points_to_curve(Q, occ_curve)[0]
    return np.append(u, b) if closed else u

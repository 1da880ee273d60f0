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

Deviation: :func:`nurbs_wb.core.quality.curve_to_curve_deviation` (``samples_per_span``
samples per span of each curve, at most :data:`MAX_SAMPLES` in all, projected onto the other
by Newton steps from the nearest sample found by a k-d tree: a symmetric, discrete Hausdorff
distance; ``per_span`` = max on each of our spans).
"""
import numpy as np

from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.quality import curve_to_curve_deviation
from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_from_part, curve_to_part, to_array
from nurbs_wb.fc.crosscheck import (CrossCheckRecord, crosscheck_mode,  # noqa: F401
                                    occ_interpolant, without_closing_point)

#: samples per span of the deviation measurement (at most MAX_SAMPLES per curve)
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
    size = max(float(np.linalg.norm(np.ptp(Q, axis=0))), np.finfo(float).tiny)
    mode = crosscheck_mode(build)
    try:
        occ = occ_interpolant(Q, build, mode)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the curve
        return CrossCheckRecord.failed(exc)
    theirs = curve_from_part(occ)
    n_spans = max(1, len(ours.span_parameters()) - 1)
    n = max(8, min(int(samples_per_span), MAX_SAMPLES // n_spans))
    dev = curve_to_curve_deviation(ours, theirs, n)
    dmax, per_span = dev.max, dev.per_span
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
    return CrossCheckRecord(dmax, dmax / size, mode, note, occ,
                            per_span=[float(x) for x in per_span], pole_difference=pole_diff)

"""OpenCASCADE's own interpolants, the independent reference of our curves and surfaces,
and the record of a comparison with them.

:func:`occ_interpolant` is the one way the workbench asks OCC to interpolate: points give a
``Part.BSplineCurve`` (``GeomAPI_Interpolate``), a grid a ``Part.BSplineSurface``
(``GeomAPI_PointsToBSplineSurface``).  With the ``build`` record of one of our curves it
builds the construction comparable with it (:func:`crosscheck_mode`): mode
``"same-system"`` gives OCC our parameters and end derivatives (``Scale=False``), so both
solve the same system of thesis (2.6)-(2.8); otherwise OCC uses its own defaults.
:func:`nurbs_wb.fc.curves.occ_crosscheck` and
:func:`nurbs_wb.fc.surface_crosscheck.surface_crosscheck` measure the distance and return a
:class:`CrossCheckRecord`.
"""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

import FreeCAD  # noqa: F401  (Part needs the FreeCAD runtime)
import Part

from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import deprecated
from nurbs_wb.fc.convert import to_vectors


def crosscheck_mode(build):
    """Which OCC construction is comparable with a curve ``build``: ``"same-system"`` for an
    open constrained cubic with natural knots (thesis (2.45)), else ``"occ-defaults"``."""
    if (build.degree == 3 and build.knot_method == "natural" and not build.closed
            and build.constrained and build.end_derivatives is not None
            and getattr(build, "constraints", None) is None):     # not a G2 / Hermite curve
        return "same-system"
    return "occ-defaults"


def occ_interpolant(points, build=None, mode=None, closed=False):
    """OCC's interpolant through ``points``.

    ``(N, 3)`` points give a ``Part.BSplineCurve``: with OCC's defaults (chord-length
    parameters; periodic if ``build`` or ``closed`` says so, the closing point dropped) or,
    in mode ``"same-system"`` (the default :func:`crosscheck_mode` of ``build``), with our
    parameters and end derivatives.  An ``(R, C, 3)`` grid gives a ``Part.BSplineSurface``
    with OCC's defaults (bicubic, its own parameters and end conditions).
    """
    Q = np.asarray(points, dtype=float)
    if Q.ndim == 3:
        surface = Part.BSplineSurface()
        surface.interpolate([to_vectors(row) for row in Q])
        return surface
    mode = mode or (crosscheck_mode(build) if build is not None else "occ-defaults")
    curve = Part.BSplineCurve()
    if mode == "same-system":
        d0, d1 = to_vectors(build.end_derivatives)
        curve.interpolate(Points=to_vectors(Q), Parameters=[float(s) for s in build.parameters],
                          InitialTangent=d0, FinalTangent=d1, Scale=False)
        return curve
    closed = bool(closed or (build is not None and build.closed))
    if closed:
        Q = without_closing_point(Q)
    curve.interpolate(Points=to_vectors(Q), PeriodicFlag=closed)
    return curve


def without_closing_point(Q, tol=1e-12):
    """``Q`` without its last point if that repeats the first (relative ``tol``)."""
    scale = max(float(column_ranges(Q).max()), np.finfo(float).tiny)
    if len(Q) > 2 and np.linalg.norm(Q[-1] - Q[0]) <= tol * scale:
        return Q[:-1]
    return Q


_DEPRECATED_KEYS = {"occ_curve": "occ_geometry", "occ_surface": "occ_geometry"}


@dataclass
class CrossCheckRecord:
    """How far our curve or surface is from OCC's interpolant through the same data.

    ``max_deviation`` / ``relative_deviation`` (divided by the data's bounding-box
    diagonal) are NaN when OCC refused the data (``mode == "occ-failed"``, ``note`` holds
    its message).  Curves: ``per_span`` maxima and, in mode ``"same-system"``, the
    relative ``pole_difference``; surfaces: ``mean_deviation`` over ``samples`` points.
    """
    max_deviation: float
    relative_deviation: float
    mode: str
    note: str
    occ_geometry: Optional[object] = None
    per_span: List[float] = field(default_factory=list)
    pole_difference: Optional[float] = None
    mean_deviation: float = float("nan")
    samples: int = 0

    @property
    def occ_curve(self):
        """OCC's ``Part.BSplineCurve`` (curves)."""
        return self.occ_geometry

    @property
    def occ_surface(self):
        """OCC's ``Part.BSplineSurface`` (surfaces)."""
        return self.occ_geometry

    def __getitem__(self, key):
        """The first release's dict access (``check["max_deviation"]``)."""
        deprecated("a cross-check is a CrossCheckRecord: read check.%s" % key)
        return getattr(self, _DEPRECATED_KEYS.get(key, key))

    @classmethod
    def not_measured(cls):
        """The record of a cross-check that was switched off (mode ``"off"``)."""
        nan = float("nan")
        return cls(nan, nan, "off", "cross-check off")

    @classmethod
    def failed(cls, message, **extra):
        """The record of a comparison OCC refused (deviations NaN)."""
        nan = float("nan")
        return cls(nan, nan, "occ-failed", "OCC interpolation failed: %s" % message, **extra)


#: above this relative deviation the "same system" constructions no longer agree to round-off
SAME_SYSTEM_TOLERANCE = 1e-8


def crosscheck_summary(mode, max_deviation, relative_deviation, pole_difference=None,
                       note="", kind="curve", tr=None):
    """What a cross-check means, in plain words (the ``CrossCheckSummary`` output and the
    task panels' line).

    Mode ``"same-system"``: OpenCASCADE solved our system (our parameters and end
    derivatives), so the two agree to round-off; anything larger is reported as a fault.
    Mode ``"occ-defaults"``: OpenCASCADE's own interpolant is another curve or surface (its
    own parameters and end conditions); the distance says how much our methods change the
    shape, it is not an error.  Mode ``"occ-failed"``: no comparison; ``"off"``: not
    measured (yet).  Numbers are written
    with three significant digits, so small deviations stay readable (``3.1e-13 mm``).
    ``tr(text)`` translates the sentences (the GUI passes its ``translate``).
    """
    tr = tr or (lambda text: text)
    if mode == "off":
        return tr("Not measured yet: CrossCheckState says when it runs (the CrossCheck "
                  "property; Edit > Preferences > NURBS for new objects).")
    values = {"kind": tr(kind), "dev": "%.3g" % max_deviation,
              "rel": "%.3g" % relative_deviation,
              "pole": "%.3g" % (pole_difference if pole_difference is not None else 0.0),
              "note": note}
    if mode == "occ-failed" or not (max_deviation >= 0):
        return tr("No comparison: OpenCASCADE could not build its interpolant ({note})."
                  ).format(**values)
    if mode == "same-system":
        if relative_deviation <= SAME_SYSTEM_TOLERANCE:
            text = tr("Same system as OpenCASCADE's interpolator (given our parameters and end "
                      "derivatives): agrees to {dev} mm")
            if pole_difference is not None and pole_difference >= 0:
                text += tr(", poles to {pole} relative")
            return (text + tr(" (round-off).")).format(**values)
        return tr("Same system as OpenCASCADE's interpolator, yet {dev} mm apart ({rel} of "
                  "the data's size): this should not happen, please report it.").format(**values)
    return tr("Compared with OpenCASCADE's own interpolant, a different {kind} (its own "
              "parameters and end conditions): {dev} mm apart at most ({rel} of the data's "
              "size). A difference is expected: it shows how much the chosen methods change "
              "the shape.").format(**values)

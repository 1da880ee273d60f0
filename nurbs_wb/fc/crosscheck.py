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


def occ_interpolant(points, build=None, mode=None):
    """OCC's interpolant through ``points``.

    ``(N, 3)`` points give a ``Part.BSplineCurve``: with OCC's defaults (chord-length
    parameters; periodic if ``build`` is closed, the closing point dropped) or, in mode
    ``"same-system"`` (the default :func:`crosscheck_mode` of ``build``), with our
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
    closed = bool(build is not None and build.closed)
    if closed:
        Q = without_closing_point(Q)
    curve.interpolate(Points=to_vectors(Q), PeriodicFlag=closed)
    return curve


def without_closing_point(Q, tol=1e-12):
    """``Q`` without its last point if that repeats the first (relative ``tol``)."""
    scale = max(float(np.ptp(Q, axis=0).max()), np.finfo(float).tiny)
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
    def failed(cls, message, **extra):
        """The record of a comparison OCC refused (deviations NaN)."""
        nan = float("nan")
        return cls(nan, nan, "occ-failed", "OCC interpolation failed: %s" % message, **extra)

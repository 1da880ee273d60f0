"""NURBS curves from data, conics and exact circles as parametric objects (the course
report's NURBS curves; docs/methods.md#conics, docs/methods.md#circle).

* :class:`NurbsCurve`: poles + weights + flat knot vector + degree, validated by the core
  (:class:`nurbs_wb.core.bspline.BSplineCurve`), shown as a native rational
  ``Part.BSplineCurve``.
* :class:`Conic`: one quadratic rational segment ``P0 P1 P2`` with weights ``(1, w, 1)``;
  ``ConicType`` reports line / ellipse / parabola / hyperbola (:mod:`nurbs_wb.core.conics`).
* :class:`NurbsCircle`: an exact circle or arc (rational quadratic, ``w = cos(dθ/2)``).

Factories: :func:`make_nurbs_curve`, :func:`make_conic`, :func:`make_report_conics`,
:func:`make_circle`, :func:`make_report_circle` (the report's seven-pole circle as a
:class:`NurbsCurve`, so its data can be edited).
"""
import FreeCAD
import numpy as np

from nurbs_wb.core import conics
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, attach_view_provider, add_feature, add_properties
from nurbs_wb.fc.convert import curve_to_part, to_array, to_vector


def nurbs_from_data(poles, weights, knots, degree):
    """Validated core curve from raw data (empty weights = all 1)."""
    P = np.asarray(poles, dtype=float)
    if P.ndim != 2 or P.shape[0] < 2:
        raise InputError("a NURBS curve needs at least 2 poles")
    w = None if weights is None or len(weights) == 0 else np.asarray(weights, dtype=float)
    if w is not None and w.shape != (P.shape[0],):
        raise InputError("need one weight per pole: %d poles, %d weights"
                         % (P.shape[0], w.size))
    k = np.asarray(knots, dtype=float)
    p = int(degree)
    if p >= P.shape[0]:
        raise InputError("degree %d needs at least %d poles (got %d)" % (p, p + 1, P.shape[0]))
    if k.size == 0:
        raise InputError("the knot vector is empty: give %d flat knots (e.g. %d zeros, "
                         "interior knots, %d ones)" % (P.shape[0] + p + 1, p + 1, p + 1))
    curve = BSplineCurve(p, k, P, w)
    a, b = curve.domain
    inner = k[(k > a) & (k < b)]
    if inner.size:
        _, counts = np.unique(inner, return_counts=True)
        if counts.max() > p:
            raise InputError("an interior knot has multiplicity %d > degree %d: the curve "
                             "would break apart there" % (counts.max(), p))
    return curve


NURBS_CURVE_PROPERTIES = (
    ("App::PropertyVectorList", "Poles", "NURBS", "Control points"),
    ("App::PropertyFloatList", "Weights", "NURBS",
     "One positive weight per pole (empty: all 1)"),
    ("App::PropertyFloatList", "Knots", "NURBS",
     "Flat knot vector: poles + degree + 1 non-decreasing values"),
    ("App::PropertyIntegerConstraint", "Degree", "NURBS", "Degree"),
    ("App::PropertyBool", "IsRational", "Result", "Weights not all equal"),
    ("App::PropertyInteger", "NumberOfPoles", "Result", "Pole count"),
)


class NurbsCurve(FeatureProxy):
    """Proxy: NURBS curve from poles, weights and a flat knot vector."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_teaching", "TeachingViewProvider", ("NurbsWB_NurbsCurve",))

    def __init__(self, obj):
        add_properties(obj, NURBS_CURVE_PROPERTIES, ("IsRational", "NumberOfPoles"))
        obj.Degree = (2, 1, 25, 1)
        obj.Proxy = self

    def execute(self, obj):
        curve = nurbs_from_data(to_array(obj.Poles), list(obj.Weights), list(obj.Knots),
                                obj.Degree)
        obj.Shape = curve_to_part(curve).toShape()
        obj.IsRational = curve.is_rational
        obj.NumberOfPoles = curve.n_poles


CONIC_PROPERTIES = (
    ("App::PropertyVectorList", "Poles", "Conic", "P0, P1, P2"),
    ("App::PropertyFloat", "Weight", "Conic",
     "Middle weight: 0 line, < 1 ellipse, 1 parabola, > 1 hyperbola"),
    ("App::PropertyString", "ConicType", "Result", "Kind of conic"),
)


class Conic(FeatureProxy):
    """Proxy: quadratic rational segment with weights (1, w, 1)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_teaching", "TeachingViewProvider", ("NurbsWB_Conic",))

    def __init__(self, obj):
        add_properties(obj, CONIC_PROPERTIES, ("ConicType",))
        obj.Proxy = self

    def execute(self, obj):
        P = to_array(obj.Poles)
        if len(P) != 3:
            raise InputError("a conic segment needs exactly 3 poles P0, P1, P2 (got %d)"
                             % len(P))
        curve = conics.conic_curve(P, obj.Weight)
        obj.Shape = curve_to_part(curve).toShape()
        obj.ConicType = conics.classify_conic(obj.Weight)


CIRCLE_PROPERTIES = (
    ("App::PropertyVector", "Center", "Circle", "Centre"),
    ("App::PropertyFloat", "Radius", "Circle", "Radius (> 0)"),
    ("App::PropertyVector", "Normal", "Circle", "Plane normal"),
    ("App::PropertyVector", "XDirection", "Circle",
     "Direction of angle 0 (projected into the plane)"),
    ("App::PropertyAngle", "StartAngle", "Circle", "Start angle"),
    ("App::PropertyAngle", "EndAngle", "Circle",
     "End angle (start + 360 for a full circle)"),
    ("App::PropertyInteger", "NumberOfPoles", "Result", "Pole count"),
    ("App::PropertyFloat", "MaxRadiusError", "Result",
     "Largest | |C(t) - centre| - radius | at 200 samples"),
)


class NurbsCircle(FeatureProxy):
    """Proxy: exact circle or arc as a rational quadratic B-spline."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_teaching", "TeachingViewProvider", ("NurbsWB_Circle",))

    def __init__(self, obj):
        add_properties(obj, CIRCLE_PROPERTIES, ("NumberOfPoles", "MaxRadiusError"))
        obj.Radius = 1.0
        obj.Normal = FreeCAD.Vector(0, 0, 1)
        obj.XDirection = FreeCAD.Vector(1, 0, 0)
        obj.StartAngle = 0.0
        obj.EndAngle = 360.0
        obj.Proxy = self

    def execute(self, obj):
        c = [obj.Center.x, obj.Center.y, obj.Center.z]
        curve = conics.arc_curve(c, obj.Radius, float(obj.StartAngle), float(obj.EndAngle),
                                 normal=[obj.Normal.x, obj.Normal.y, obj.Normal.z],
                                 xdir=[obj.XDirection.x, obj.XDirection.y, obj.XDirection.z])
        d = np.linalg.norm(curve.sample(200) - np.array(c), axis=1)
        obj.Shape = curve_to_part(curve).toShape()
        obj.NumberOfPoles = curve.n_poles
        obj.MaxRadiusError = float(np.max(np.abs(d - obj.Radius)))


def make_nurbs_curve(poles, weights=None, knots=None, degree=2, doc=None, name="NurbsCurve"):
    """NURBS curve object from poles, weights and a flat knot vector."""
    obj = add_feature(doc, NurbsCurve, name)
    obj.Poles = [to_vector(p) for p in np.asarray(poles, dtype=float)]
    obj.Weights = [] if weights is None else [float(w) for w in weights]
    obj.Knots = [] if knots is None else [float(k) for k in knots]
    obj.Degree = int(degree)
    attach_view_provider(obj)
    obj.Document.recompute()
    return obj


def make_report_circle(doc=None):
    """The report's exact circle (radius 1 about (2, 2)) as a NURBS curve object."""
    obj = make_nurbs_curve(conics.REPORT_CIRCLE_POLES, conics.REPORT_CIRCLE_WEIGHTS,
                           conics.REPORT_CIRCLE_KNOTS, 2, doc, name="ReportCircle")
    obj.Label = "Report circle (NURBS)"
    return obj


def make_conic(poles=None, weight=1.0, doc=None, name="Conic"):
    """Conic segment object; default poles are the report's (0,1), (2,3), (4,1)."""
    obj = add_feature(doc, Conic, name)
    P = conics.REPORT_CONIC_POLES if poles is None else poles
    obj.Poles = [to_vector(p) for p in np.asarray(P, dtype=float)]
    obj.Weight = float(weight)
    attach_view_provider(obj)
    obj.Document.recompute()
    obj.Label = "Conic (%s, w=%g)" % (obj.ConicType or "?", weight)
    return obj


def make_report_conics(doc=None):
    """The report's four conics (line, ellipse, parabola, hyperbola) on one polygon."""
    return [make_conic(None, w, doc, name="Conic_" + kind)
            for kind, w in sorted(conics.REPORT_CONIC_WEIGHTS.items(), key=lambda kv: kv[1])]


def make_circle(center=(0.0, 0.0, 0.0), radius=1.0, start_deg=0.0, end_deg=360.0,
                normal=(0.0, 0.0, 1.0), xdir=(1.0, 0.0, 0.0), doc=None, name="NurbsCircle"):
    """Exact NURBS circle/arc object."""
    obj = add_feature(doc, NurbsCircle, name)
    obj.Center = to_vector(center)
    obj.Radius = float(radius)
    obj.Normal = to_vector(normal)
    obj.XDirection = to_vector(xdir)
    obj.StartAngle = float(start_deg)
    obj.EndAngle = float(end_deg)
    attach_view_provider(obj)
    obj.Document.recompute()
    return obj

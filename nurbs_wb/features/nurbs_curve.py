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
from nurbs_wb.features.base import FeatureProxy, all_or_nothing, factory, teaching_view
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
    ("App::PropertyVectorList", "Poles", "NURBS",
     "Control points"),
    ("App::PropertyFloatList", "Weights", "NURBS",
     "One positive weight per pole (empty: all 1)"),
    ("App::PropertyFloatList", "Knots", "NURBS",
     "Flat knot vector: poles + degree + 1 non-decreasing values"),
    ("App::PropertyIntegerConstraint", "Degree", "NURBS",
     "Degree"),
    ("App::PropertyBool", "IsRational", "Result",
     "Weights not all equal"),
    ("App::PropertyInteger", "NumberOfPoles", "Result",
     "Pole count"),
)


class NurbsCurve(FeatureProxy):
    """Proxy: NURBS curve from poles, weights and a flat knot vector."""

    VIEW_PROVIDER = teaching_view("NurbsWB_NurbsCurve")
    PROPERTIES = NURBS_CURVE_PROPERTIES
    OUTPUTS = ("IsRational", "NumberOfPoles")
    DEFAULTS = dict(Degree=(2, 1, 25, 1))
    KEYWORDS = {"weights": "Weights", "knots": "Knots", "degree": "Degree"}

    def build(self, obj):
        return nurbs_from_data(to_array(obj.Poles), list(obj.Weights), list(obj.Knots),
                               obj.Degree)

    def assign(self, obj, curve):
        obj.Shape = curve_to_part(curve).toShape()
        obj.IsRational = curve.is_rational
        obj.NumberOfPoles = curve.n_poles


CONIC_PROPERTIES = (
    ("App::PropertyVectorList", "Poles", "Conic",
     "P0, P1, P2"),
    ("App::PropertyFloat", "Weight", "Conic",
     "Middle weight: 0 line, < 1 ellipse, 1 parabola, > 1 hyperbola"),
    ("App::PropertyString", "ConicType", "Result",
     "Kind of conic"),
)


class Conic(FeatureProxy):
    """Proxy: quadratic rational segment with weights (1, w, 1)."""

    VIEW_PROVIDER = teaching_view("NurbsWB_Conic")
    PROPERTIES = CONIC_PROPERTIES
    OUTPUTS = ("ConicType",)
    KEYWORDS = {"weight": "Weight"}

    def build(self, obj):
        P = to_array(obj.Poles)
        if len(P) != 3:
            raise InputError("a conic segment needs exactly 3 poles P0, P1, P2 (got %d)"
                             % len(P))
        return conics.conic_curve(P, obj.Weight)

    def assign(self, obj, curve):
        obj.Shape = curve_to_part(curve).toShape()
        obj.ConicType = conics.classify_conic(obj.Weight)


CIRCLE_PROPERTIES = (
    ("App::PropertyVector", "Center", "Circle",
     "Centre"),
    ("App::PropertyDistance", "Radius", "Circle",
     "Radius (> 0)"),
    ("App::PropertyVector", "Normal", "Circle",
     "Plane normal"),
    ("App::PropertyVector", "XDirection", "Circle",
     "Direction of angle 0 (projected into the plane)"),
    ("App::PropertyAngle", "StartAngle", "Circle",
     "Start angle"),
    ("App::PropertyAngle", "EndAngle", "Circle",
     "End angle (start + 360 for a full circle)"),
    ("App::PropertyInteger", "NumberOfPoles", "Result",
     "Pole count"),
    ("App::PropertyDistance", "MaxRadiusError", "Result",
     "Largest | |C(t) - centre| - radius | at 200 samples"),
)


class NurbsCircle(FeatureProxy):
    """Proxy: exact circle or arc as a rational quadratic B-spline."""

    VIEW_PROVIDER = teaching_view("NurbsWB_Circle")
    PROPERTIES = CIRCLE_PROPERTIES
    OUTPUTS = ("NumberOfPoles", "MaxRadiusError")
    DEFAULTS = dict(Radius=1.0, Normal=FreeCAD.Vector(0, 0, 1),
                    XDirection=FreeCAD.Vector(1, 0, 0), StartAngle=0.0, EndAngle=360.0)

    def build(self, obj):
        c = [obj.Center.x, obj.Center.y, obj.Center.z]
        curve = conics.arc_curve(c, float(obj.Radius), float(obj.StartAngle),
                                 float(obj.EndAngle),
                                 normal=[obj.Normal.x, obj.Normal.y, obj.Normal.z],
                                 xdir=[obj.XDirection.x, obj.XDirection.y, obj.XDirection.z])
        return curve, np.linalg.norm(curve.sample(200) - np.array(c), axis=1)

    def assign(self, obj, result):
        curve, d = result
        obj.Shape = curve_to_part(curve).toShape()
        obj.NumberOfPoles = curve.n_poles
        obj.MaxRadiusError = float(np.max(np.abs(d - float(obj.Radius))))


@factory(legacy=("source", "weights", "knots", "degree", "doc", "name"))
def make_nurbs_curve(source=None, *, doc=None, name="NurbsCurve", weights=None, knots=None,
                     degree=2, **options):
    """NURBS curve object from poles (``source``), weights and a flat knot vector."""
    def inputs(obj):
        obj.Poles = [to_vector(p) for p in np.asarray(source, dtype=float)]
        obj.Weights = [] if weights is None else [float(w) for w in weights]
        obj.Knots = [] if knots is None else [float(k) for k in knots]
        obj.Degree = int(degree)
    return NurbsCurve.create(doc, name, inputs, options)


@factory(legacy=("doc",))
def make_report_circle(source=None, *, doc=None, name="ReportCircle", **options):
    """The report's exact circle (radius 1 about (2, 2)) as a NURBS curve object."""
    obj = make_nurbs_curve(conics.REPORT_CIRCLE_POLES, weights=conics.REPORT_CIRCLE_WEIGHTS,
                           knots=conics.REPORT_CIRCLE_KNOTS, degree=2, doc=doc, name=name,
                           **options)
    obj.Label = "Report circle (NURBS)"
    return obj


@factory(legacy=("source", "weight", "doc", "name"))
def make_conic(source=None, *, doc=None, name="Conic", weight=1.0, **options):
    """Conic segment object on the poles ``source`` (default: the report's (0,1), (2,3),
    (4,1)) with middle weight ``weight``."""
    P = conics.REPORT_CONIC_POLES if source is None else source

    def inputs(obj):
        obj.Poles = [to_vector(p) for p in np.asarray(P, dtype=float)]
        obj.Weight = float(weight)
    obj = Conic.create(doc, name, inputs, options)
    obj.Label = "Conic (%s, w=%g)" % (obj.ConicType or "?", weight)
    return obj


@factory(legacy=("doc",))
def make_report_conics(source=None, *, doc=None, name="Conic", **options):
    """The report's four conics (line, ellipse, parabola, hyperbola) on one polygon, named
    ``name + "_" + kind``."""
    with all_or_nothing(doc) as doc:
        return [make_conic(doc=doc, name="%s_%s" % (name, kind), weight=w, **options)
                for kind, w in sorted(conics.REPORT_CONIC_WEIGHTS.items(),
                                      key=lambda kv: kv[1])]


@factory(legacy=("centre", "radius", "start_deg", "end_deg", "normal", "xdir", "doc", "name"),
         renamed={"center": "centre"})
def make_circle(source=None, *, doc=None, name="NurbsCircle", centre=(0.0, 0.0, 0.0),
                radius=1.0, start_deg=0.0, end_deg=360.0, normal=(0.0, 0.0, 1.0),
                xdir=(1.0, 0.0, 0.0), **options):
    """Exact NURBS circle/arc object."""
    def inputs(obj):
        obj.Center = to_vector(centre)
        obj.Radius = float(radius)
        obj.Normal = to_vector(normal)
        obj.XDirection = to_vector(xdir)
        obj.StartAngle = float(start_deg)
        obj.EndAngle = float(end_deg)
    return NurbsCircle.create(doc, name, inputs, options)

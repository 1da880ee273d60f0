"""Parametric Generalised Cornu Spiral (thesis §4.2, docs/methods.md#gcs) as a native B-spline
edge.

The shape is a cubic ``Part.BSplineCurve`` interpolating the exact spiral
(:class:`nurbs_wb.core.gcs.GCS`) at equal arc-length steps with the exact end
tangents, refined until the deviation from the spiral is within ``Tolerance``
(:func:`nurbs_wb.core.gcs.gcs_bspline`); its parameter approximates arc length.
The spiral starts at the origin with tangent +x in the object's Placement.
Usable as the source of a resampled curve.
"""
import FreeCAD

from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, attach_view_provider, add_feature, add_properties

OUTPUTS = ("AchievedDeviation", "PoleCount", "Winding", "InflectionLength")


def build_gcs_shape(S, r, k0, k1, tolerance):
    """``(Part.Edge, deviation, n_poles, gcs)`` of the spiral (pure function)."""
    from nurbs_wb.core.gcs import GCS, gcs_bspline
    from nurbs_wb.fc.convert import curve_to_part
    g = GCS(S, r, k0, k1)
    curve, dev, _n = gcs_bspline(g, tolerance)
    return curve_to_part(curve).toShape(), dev, curve.n_poles, g


PROPERTIES = (
    ("App::PropertyLength", "S", "GCS", "Arc length of the spiral"),
    ("App::PropertyFloat", "r", "GCS",
     "Shape factor r > -1 (0 = clothoid, curvature linear in arc length)"),
    ("App::PropertyFloat", "Kappa0", "GCS", "Signed curvature at the start"),
    ("App::PropertyFloat", "Kappa1", "GCS", "Signed curvature at the end"),
    ("App::PropertyFloat", "Tolerance", "GCS",
     "Largest allowed deviation of the B-spline from the exact spiral"),
    ("App::PropertyFloat", "AchievedDeviation", "Result",
     "Measured deviation of the B-spline from the exact spiral"),
    ("App::PropertyInteger", "PoleCount", "Result",
     "Number of control points of the B-spline"),
    ("App::PropertyAngle", "Winding", "Result",
     "Signed total winding angle theta(S)"),
    ("App::PropertyFloat", "InflectionLength", "Result",
     "Arc length of the inflection (-1 if none)"),
)


class GCSCurve(FeatureProxy):
    """Proxy of the GCS curve object (``Part::FeaturePython``)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_spacing", "ViewProviderGCSCurve", ())

    def __init__(self, obj):
        add_properties(obj, PROPERTIES, OUTPUTS)
        obj.S = 10.0
        obj.r = 0.0
        obj.Kappa0 = 0.0
        obj.Kappa1 = 0.5
        obj.Tolerance = 1e-7
        obj.Proxy = self

    def execute(self, obj):
        S = float(obj.S.Value if hasattr(obj.S, "Value") else obj.S)
        edge, dev, n, g = build_gcs_shape(S, obj.r, obj.Kappa0, obj.Kappa1, obj.Tolerance)
        edge.Placement = obj.Placement
        obj.Shape = edge
        obj.AchievedDeviation = float(dev)
        obj.PoleCount = int(n)
        import math
        obj.Winding = math.degrees(g.winding())
        xi = g.inflection_length()
        obj.InflectionLength = -1.0 if xi is None else float(xi)


def make_gcs_curve(S, r, k0, k1, tolerance=1e-7, doc=None):
    """Create a GCS curve object ``GCS(S, r, k0, k1)`` approximated to ``tolerance``."""
    doc = doc or FreeCAD.ActiveDocument
    if doc is None:
        raise InputError("no active document: open or create one first")
    from nurbs_wb.core.gcs import GCS
    GCS(S, r, k0, k1)                       # validate before creating anything
    if not tolerance > 0:
        raise InputError("the tolerance must be positive, got %s" % (tolerance,))
    obj = add_feature(doc, GCSCurve, "GCSCurve")
    obj.S = float(S)
    obj.r = float(r)
    obj.Kappa0 = float(k0)
    obj.Kappa1 = float(k1)
    obj.Tolerance = float(tolerance)
    attach_view_provider(obj)
    obj.recompute()
    return obj

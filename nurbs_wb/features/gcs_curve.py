"""Parametric Generalised Cornu Spiral (thesis §4.2, docs/methods.md#gcs) as a native B-spline
edge.

The shape is a cubic ``Part.BSplineCurve`` interpolating the exact spiral
(:class:`nurbs_wb.core.gcs.GCS`) at equal arc-length steps with the exact end
tangents, refined until the deviation from the spiral is within ``Tolerance``
(:func:`nurbs_wb.core.gcs.source_bspline`); its parameter approximates arc length.
The spiral starts at the origin with tangent +x in the object's Placement.
Usable as the source of a resampled curve.
"""
import math

from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory

OUTPUTS = ("AchievedDeviation", "PoleCount", "Winding", "InflectionLength")


def build_gcs_shape(S, r, k0, k1, tolerance):
    """``(Part.Edge, deviation, n_poles, gcs)`` of the spiral (pure function)."""
    from nurbs_wb.core.gcs import GCS, source_bspline
    from nurbs_wb.fc.convert import curve_to_part
    g = GCS(S, r, k0, k1)
    curve, fit = source_bspline(g, tolerance=tolerance)
    dev = fit.deviation
    return curve_to_part(curve).toShape(), dev, curve.n_poles, g


PROPERTIES = (
    ("App::PropertyLength", "S", "GCS",
     "Arc length of the spiral"),
    ("App::PropertyFloat", "r", "GCS",
     "Shape factor r > -1 (0 = clothoid, curvature linear in arc length)"),
    ("App::PropertyFloat", "Kappa0", "GCS",
     "Signed curvature at the start"),
    ("App::PropertyFloat", "Kappa1", "GCS",
     "Signed curvature at the end"),
    ("App::PropertyFloat", "Tolerance", "GCS",
     "Largest allowed deviation of the B-spline from the exact spiral"),
    ("App::PropertyDistance", "AchievedDeviation", "Result",
     "Measured deviation of the B-spline from the exact spiral"),
    ("App::PropertyInteger", "PoleCount", "Result",
     "Number of control points of the B-spline"),
    ("App::PropertyAngle", "Winding", "Result",
     "Signed total winding angle theta(S)"),
    ("App::PropertyDistance", "InflectionLength", "Result",
     "Arc length of the inflection (-1 if none)"),
)


DEFAULTS = dict(S=10.0, r=0.0, Kappa0=0.0, Kappa1=0.5, Tolerance=1e-7)
KEYWORDS = {"S": "S", "r": "r", "k0": "Kappa0", "k1": "Kappa1", "tolerance": "Tolerance"}


class GCSCurve(FeatureProxy):
    """Proxy of the GCS curve object (``Part::FeaturePython``)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_spacing", "ViewProviderGCSCurve", ())
    PROPERTIES, OUTPUTS, DEFAULTS, KEYWORDS = PROPERTIES, OUTPUTS, DEFAULTS, KEYWORDS

    def build(self, obj):
        S = float(obj.S.Value if hasattr(obj.S, "Value") else obj.S)
        return build_gcs_shape(S, obj.r, obj.Kappa0, obj.Kappa1, obj.Tolerance)

    def assign(self, obj, result):
        edge, dev, n, g = result
        edge.Placement = obj.Placement
        obj.Shape = edge
        obj.AchievedDeviation = float(dev)
        obj.PoleCount = int(n)
        obj.Winding = math.degrees(g.winding())
        xi = g.inflection_length()
        obj.InflectionLength = -1.0 if xi is None else float(xi)


@factory(legacy=("S", "r", "k0", "k1", "tolerance", "doc"))
def make_gcs_curve(source=None, *, doc=None, name="GCSCurve", S=10.0, r=0.0, k0=0.0, k1=0.5,
                   tolerance=1e-7, **options):
    """Create a GCS curve object ``GCS(S, r, k0, k1)`` approximated to ``tolerance``
    (``source``: not used, the spiral has no input object)."""
    from nurbs_wb.core.gcs import GCS
    if source is not None:
        raise InputError("a GCS curve has no source object: give S, r, k0, k1")
    GCS(S, r, k0, k1)                       # validate before creating anything
    if not tolerance > 0:
        raise InputError("the tolerance must be positive, got %s" % (tolerance,))
    options.update(S=float(S), r=float(r), k0=float(k0), k1=float(k1),
                   tolerance=float(tolerance))
    return GCSCurve.create(doc, name, None, options)

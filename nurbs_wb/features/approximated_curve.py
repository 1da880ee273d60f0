"""Least-squares approximated curve: the approximation counterpart of the interpolated curve.

Data points come from linked objects (``Source``: sketch, vertices, Points object, wire --
:func:`nurbs_wb.fc.points.points_from_links`), a points file (``PointsFile``: CSV / TXT /
XYZ, :func:`nurbs_wb.io.points_file.read_points`) or the ``Points`` vector list, in that
order of precedence.  The fit is :func:`nurbs_wb.core.approximate.approximate_curve`
(Piegl & Tiller §9.4.1, averaging knots (9.68)); residuals are outputs.  Parameterisations
that need tangents (FSimp, W*) use tangents estimated by the circle method
(:func:`nurbs_wb.core.tangents.estimate_tangents`).
"""
import numpy as np

from nurbs_wb.core import methods
from nurbs_wb.core.approximate import approximate_curve
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, attach_view_provider, add_feature, add_properties, set_enumeration
from nurbs_wb.fc.convert import curve_to_part, to_array, to_vector

#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods`
METHOD_PROPERTIES = {"Parameterisation": "param", "KnotMethod": "knots"}
DEFAULTS = {"Parameterisation": "CL", "KnotMethod": "auto"}
OUTPUTS = ("MaxResidual", "RMSResidual", "NumberOfDataPoints", "Residuals", "Summary",
           "Warnings")


def data_points(obj):
    """(M, 3) data points of an approximated-curve object (Source, PointsFile, Points)."""
    if obj.Source:
        from nurbs_wb.fc.points import points_from_links
        return points_from_links(obj.Source)
    if obj.PointsFile:
        from nurbs_wb.io.points_file import read_points
        return read_points(obj.PointsFile)
    if obj.Points:
        return to_array(obj.Points)
    raise InputError("no data points: link a sketch/Points object in Source, choose a "
                     "PointsFile, or fill Points")


PROPERTIES = (
    ("App::PropertyLinkSubList", "Source", "Data",
     "Sketch, vertices, Points object or wire giving the data points"),
    ("App::PropertyFile", "PointsFile", "Data",
     "CSV/TXT/XYZ file of points (used when Source is empty)"),
    ("App::PropertyVectorList", "Points", "Data",
     "Data points (used when Source and PointsFile are empty)"),
    ("App::PropertyIntegerConstraint", "NumberOfPoles", "Approximation",
     "Number of control points (<= number of data points)"),
    ("App::PropertyIntegerConstraint", "Degree", "Approximation", "Degree"),
    ("App::PropertyEnumeration", "Parameterisation", "Approximation",
     "How the data parameters are chosen (Custom: Parameters): "
     + methods.choices_text("param", "approx")),
    ("App::PropertyFloatList", "Parameters", "Approximation",
     "One parameter per data point for the Custom parameterisation"),
    ("App::PropertyFloatList", "PointWeights", "Approximation",
     "Optional positive weight per data point (empty: all 1)"),
    ("App::PropertyBool", "InterpolateEnds", "Approximation",
     "Pass exactly through the first and last data point"),
    ("App::PropertyEnumeration", "KnotMethod", "Approximation",
     "Knot rule: " + methods.choices_text("knots", "approx")),
    ("App::PropertyFloat", "MaxResidual", "Result",
     "Largest distance from a data point to its curve point"),
    ("App::PropertyFloat", "RMSResidual", "Result", "RMS of the distances"),
    ("App::PropertyInteger", "NumberOfDataPoints", "Result", "Data points"),
    ("App::PropertyFloatList", "Residuals", "Result",
     "Distance of each data point to C(u_k)"),
    ("App::PropertyString", "Summary", "Result", "One-line fit summary"),
    ("App::PropertyStringList", "Warnings", "Result",
     "What the fit had to adjust (e.g. the knot rule)"),
)


class ApproximatedCurve(FeatureProxy):
    """Proxy: least-squares B-spline through data points."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_teaching", "TeachingViewProvider", ("NurbsWB_ApproximateCurve",))

    def __init__(self, obj):
        add_properties(obj, PROPERTIES, OUTPUTS)
        obj.NumberOfPoles = (8, 2, 100000, 1)
        obj.Degree = (3, 1, 25, 1)
        for prop, kind in METHOD_PROPERTIES.items():
            set_enumeration(obj, prop, methods.ids(kind, "approx"), DEFAULTS[prop])
        obj.InterpolateEnds = True
        obj.Proxy = self

    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        # documents saved before a knot rule was renamed ("averaging" is "averaged-ls")
        choices = methods.ids("knots", "approx")
        if tuple(obj.getEnumerationsOfProperty("KnotMethod")) != choices:
            set_enumeration(obj, "KnotMethod", choices,
                            methods.current_id("knots", str(obj.KnotMethod)))

    def execute(self, obj):
        Q = data_points(obj)
        method = obj.Parameterisation
        params = tangents = None
        if method == "Custom":
            params = list(obj.Parameters)
            if len(params) != len(Q):
                raise InputError("the Custom parameterisation needs one parameter per data "
                                 "point (%d), %d given in Parameters" % (len(Q), len(params)))
        elif methods.get("param", method).needs_tangents:
            from nurbs_wb.core.tangents import estimate_tangents
            tangents = estimate_tangents(Q, tangent_method="circle")
        weights = list(obj.PointWeights) or None
        curve, rec = approximate_curve(Q, obj.NumberOfPoles, degree=obj.Degree,
                                       parameterisation=method, parameters=params,
                                       tangents=tangents, weights=weights,
                                       interpolate_ends=obj.InterpolateEnds,
                                       knots=methods.current_id("knots", obj.KnotMethod))
        obj.Shape = curve_to_part(curve).toShape()
        obj.MaxResidual = rec.max_residual
        obj.RMSResidual = rec.rms_residual
        obj.NumberOfDataPoints = len(Q)
        obj.Residuals = [float(r) for r in rec.residuals]
        obj.Summary = rec.summary()
        obj.Warnings = list(rec.warnings)


def make_approximated_curve(source, n_poles=None, degree=3, parameterisation="CL",
                            weights=None, interpolate_ends=True, parameters=None, doc=None,
                            name="ApproximatedCurve"):
    """Least-squares curve object.

    ``source``: an (M, 2|3) point array / list of vectors, a document object (sketch,
    Points object, wire), a ``[(obj, subelements)]`` link list, or a path to a points file.
    ``n_poles=None`` picks ``min(8, M)`` (at least ``degree + 1``) from the data.
    """
    obj = add_feature(doc, ApproximatedCurve, name)
    if isinstance(source, str):
        obj.PointsFile = source
    elif hasattr(source, "TypeId"):
        obj.Source = [(source, "")]
    elif isinstance(source, list) and source and isinstance(source[0], tuple) \
            and hasattr(source[0][0], "TypeId"):
        obj.Source = source
    else:
        obj.Points = [to_vector(p) for p in np.asarray(
            [[v[0], v[1], v[2]] if hasattr(v, "x") else v for v in source], dtype=float)]
    if n_poles is None:
        try:
            n_poles = min(8, len(data_points(obj)))
        except Exception:  # unreadable data: execute reports it
            n_poles = 8
        n_poles = max(int(degree) + 1, n_poles)
    obj.NumberOfPoles = int(n_poles)
    obj.Degree = int(degree)
    obj.Parameterisation = parameterisation
    if parameters is not None:
        obj.Parameters = [float(u) for u in parameters]
    if weights is not None:
        obj.PointWeights = [float(w) for w in weights]
    obj.InterpolateEnds = bool(interpolate_ends)
    attach_view_provider(obj)
    obj.Document.recompute()
    return obj

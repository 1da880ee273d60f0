"""Least-squares approximated curve: the approximation counterpart of the interpolated curve.

Data points come from linked objects (``Source``: sketch, vertices, Points object, wire --
:func:`nurbs_wb.fc.points.points_from_links`), a points file (``PointsFile``: CSV / TXT /
XYZ, :func:`nurbs_wb.io.points_file.read_points`) or the ``Points`` vector list, in that
order of precedence.  The fit is :func:`nurbs_wb.core.approximate.approximate_curve`
(Piegl & Tiller §9.4.1, averaging knots (9.68)); residuals are outputs.  Parameterisations
that need tangents (FSimp, W*) use tangents estimated by the circle method
(:func:`nurbs_wb.core.tangents.estimate_tangents`).
"""
import os

import numpy as np

from nurbs_wb.core import methods
from nurbs_wb.core.approximate import approximate_curve
from nurbs_wb.core.point_numbers import numbered_as_given, shown_numbers
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, fallback_properties, teaching_view
from nurbs_wb.features.data_file import (DATA_FILE_HIDDEN, DATA_FILE_OUTPUTS, DataFileMixin,
                                         data_file_properties, file_property_value,
                                         read_object_file)
from nurbs_wb.fc.convert import curve_to_part, to_array, to_vector
from nurbs_wb.fc.links import is_link, link_sub_list

OUTPUTS = ("MaxResidual", "RMSResidual", "NumberOfDataPoints", "Residuals", "Summary",
           "Warnings", "DataPoints", "DataParameters", "FallbackSegments")


def data_points(obj):
    """(M, 3) data points of an approximated-curve object (Source, PointsFile, Points)."""
    if obj.Source:
        from nurbs_wb.fc.points import points_from_links
        return points_from_links(obj.Source)
    if obj.PointsFile:
        from nurbs_wb.io.points_file import read_points
        return read_object_file(obj, read_points)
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
    ("App::PropertyIntegerConstraint", "Degree", "Approximation",
     "Degree"),
    ("App::PropertyEnumeration", "Parameterisation", "Approximation",
     "How the data parameters are chosen (Custom: Parameters): "
     + methods.choices_words("param", "approx")),
    ("App::PropertyFloatList", "Parameters", "Approximation",
     "One parameter per data point for the Custom parameterisation"),
    ("App::PropertyFloatList", "PointWeights", "Approximation",
     "Optional positive weight per data point (empty: all 1)"),
    ("App::PropertyBool", "InterpolateEnds", "Approximation",
     "Pass exactly through the first and last data point"),
    ("App::PropertyEnumeration", "KnotMethod", "Approximation",
     "Knot rule: " + methods.choices_words("knots", "approx")),
    ("App::PropertyDistance", "MaxResidual", "Result",
     "Largest distance from a data point to its curve point"),
    ("App::PropertyDistance", "RMSResidual", "Result",
     "RMS of the distances"),
    ("App::PropertyInteger", "NumberOfDataPoints", "Result",
     "Data points"),
    ("App::PropertyFloatList", "Residuals", "Result",
     "Distance of each data point to its curve point"),
    ("App::PropertyString", "Summary", "Result",
     "One-line fit summary"),
    ("App::PropertyVectorList", "DataPoints", "Result",
     "The data points used (global)"),
    ("App::PropertyFloatList", "DataParameters", "Result",
     "Parameter of each data point on the curve"),
    ("App::PropertyStringList", "Warnings", "Result",
     "What the fit had to adjust (e.g. the knot rule)"),
) + fallback_properties("Approximation")


DEFAULTS = dict(NumberOfPoles=(8, 2, 100000, 1), Degree=(3, 1, 25, 1), Parameterisation="CL",
                InterpolateEnds=True, KnotMethod="auto", Strict=False)
#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods`
METHOD_PROPERTIES = {"Parameterisation": "param", "KnotMethod": "knots"}
ENUMERATIONS = {prop: methods.ids(kind, "approx") for prop, kind in METHOD_PROPERTIES.items()}
#: documents saved before a knot rule was renamed ("averaging" is "averaged-ls")
RENAMED_VALUES = {"KnotMethod": methods.renamed_ids("knots")}
KEYWORDS = {"n_poles": "NumberOfPoles", "degree": "Degree",
            "parameterisation": "Parameterisation", "interpolate_ends": "InterpolateEnds",
            "strict": "Strict"}


class ApproximatedCurve(DataFileMixin, FeatureProxy):
    """Proxy: least-squares B-spline through data points."""

    VIEW_PROVIDER = teaching_view("NurbsWB_ApproximateCurve")
    PROPERTIES = PROPERTIES + data_file_properties("Data")
    OUTPUTS = OUTPUTS + DATA_FILE_OUTPUTS
    HIDDEN = DATA_FILE_HIDDEN
    DEFAULTS, ENUMERATIONS = DEFAULTS, ENUMERATIONS
    RENAMED_VALUES, KEYWORDS = RENAMED_VALUES, dict(KEYWORDS, embed_points="EmbedPoints")
    DATA_FILE, EMBED, LINKS = "PointsFile", True, "Source"


    def build(self, obj):
        from nurbs_wb.features.interpolated_curve import without_repeats
        Q = data_points(obj)
        method = obj.Parameterisation
        params = tangents = numbering = None
        weights = list(obj.PointWeights) or None
        repeated = []
        if method != "Custom":   # as the interpolated curve: repeated points dropped, named
            given = len(Q)
            Q, repeated, numbering = without_repeats(Q)
            if weights is not None and len(weights) == given:
                weights = [weights[numbering.number(k) - 1] for k in range(len(Q))]
        if method == "Custom":
            params = list(obj.Parameters)
            if len(params) != len(Q):
                raise InputError("the Custom parameterisation needs one parameter per data "
                                 "point (%d), %d given in Parameters" % (len(Q), len(params)))
        with numbered_as_given(numbering):      # messages count the points as given
            if method != "Custom" and methods.get("param", method).needs_tangents:
                from nurbs_wb.core.tangents import estimate_tangents
                tangents = estimate_tangents(Q, tangent_method="circle")
            curve, rec = approximate_curve(Q, obj.NumberOfPoles, degree=obj.Degree,
                                           parameterisation=method, parameters=params,
                                           tangents=tangents, weights=weights,
                                           interpolate_ends=obj.InterpolateEnds,
                                           knots=obj.KnotMethod, strict=bool(obj.Strict))
        rec.warnings[:0] = repeated
        return Q, curve, rec, numbering

    def assign(self, obj, result):
        Q, curve, rec, numbering = result
        obj.Shape = curve_to_part(curve).toShape()
        self.write_outputs(obj, dict(
            MaxResidual=rec.max_residual, RMSResidual=rec.rms_residual,
            NumberOfDataPoints=len(Q),
            Residuals=np.asarray(rec.residuals, dtype=float).tolist(),
            DataPoints=np.asarray(Q, dtype=float),
            DataParameters=np.asarray(rec.parameters, dtype=float).tolist(),
            Summary=rec.summary(), Warnings=[str(w) for w in rec.warnings],
            FallbackSegments=shown_numbers(rec.fallback_segments, numbering)))

    def option_weights(self, obj, value):
        obj.PointWeights = [float(w) for w in value]

    def option_parameters(self, obj, value):
        obj.Parameters = [float(u) for u in value]

    def option_knots(self, obj, value):
        """The least-squares knot rule (an old identifier is accepted, with a warning)."""
        obj.KnotMethod = methods.get("knots", value, "approx").id


@factory(legacy=("source", "n_poles", "degree", "parameterisation", "weights",
                 "interpolate_ends", "parameters", "doc", "name"),
         renamed={"knot_method": "knots"})
def make_approximated_curve(source=None, *, doc=None, name="ApproximatedCurve", points=None,
                            file=None, n_poles=None, degree=None, parameterisation="CL",
                            interpolate_ends=True, **options):
    """Least-squares curve object.

    ``source``: a document object (sketch, Points object, wire), a ``[(obj, subelements)]``
    link list, or (as the first release took them) an (M, 2|3) point array / list of
    vectors or a path to a points file; ``points``: (x, y, z) triples and ``file``: a
    CSV/TXT/XYZ path, as the other curve factories take them.
    ``degree=None`` picks ``min(3, M - 1)`` for the ``M`` data points (two points: the
    line through them), ``n_poles=None`` ``min(8, M)`` (at least ``degree + 1``).
    ``options``: ``weights`` (one per point), ``parameters`` (Custom), ``knots`` (the
    least-squares knot rule) or property names.
    """
    if points is None and file is None:
        if isinstance(source, (str, os.PathLike)):
            source, file = None, source
        elif source is not None and not is_link(source):
            source, points = None, source

    def inputs(obj):
        if source is not None:
            obj.Source = link_sub_list(source)
        if file is not None:
            obj.PointsFile = file_property_value(file, obj.Document)
        if points is not None:
            obj.Points = [to_vector(p) for p in np.asarray(
                [[v[0], v[1], v[2]] if hasattr(v, "x") else v for v in points], dtype=float)]
        count = len(data_points(obj)) if n_poles is None or degree is None else 0
        p = max(1, min(3, count - 1)) if degree is None else int(degree)
        obj.Degree = p
        obj.NumberOfPoles = int(max(p + 1, min(8, count)) if n_poles is None else n_poles)
    options.update(parameterisation=parameterisation, interpolate_ends=bool(interpolate_ends))
    if degree is not None:
        options.update(degree=int(degree))
    return ApproximatedCurve.create(doc, name, inputs, options)

"""Interpolated curve: a parametric ``Part::FeaturePython`` (thesis Ch.2-3;
docs/methods.md#interpolation).

Source of the data points (the first non-empty one is used):

* ``Source`` (``App::PropertyLinkSubList``): objects and/or sub-elements, read in
  order by :func:`nurbs_wb.fc.points.points_from_links` -- a sketch (all its
  vertices, or the selected ``VertexN``/``EdgeN``), vertices/edges of any shape, a
  Points object, a Draft wire/B-spline, a wire;
* ``PointsFile`` (``App::PropertyFile``): a CSV/TXT/XYZ file
  (:func:`nurbs_wb.io.points_file.read_points`; a relative path is taken relative
  to the document's folder);
* ``TypedPoints`` (``App::PropertyVectorList``).

A points file edited on disk is picked up by the next recompute (``mustExecute``
compares its time stamp and size).  The method properties are the core's identifiers (the enumerations are built from
the core's tuples).  The link makes the curve recompute when its source changes (move
a sketch point: the curve follows).  Bad input raises a ``NurbsError`` in
``execute``: FreeCAD marks the object invalid, shows the message in the report view
and keeps the last good shape; no output property is touched by a failed recompute.

End conditions (free, tangent, tangent + curvature; estimated, typed or matched to an
adjacent edge), tangents at data points, the seam of a closed curve and the continuity
report of the joins are in :mod:`nurbs_wb.features.curve_conditions`
(docs/methods.md#constraints).

The shape is one edge in global coordinates (``Placement`` is reset by each
recompute).  ``Part::FeaturePython`` stores its Shape in the file, so a document
opened without the workbench still shows the last curve.
"""

import numpy as np


from nurbs_wb.core import methods
from nurbs_wb.core.interpolate import (drop_repeated_points, interpolate_curve,
                                       repeated_points)
from nurbs_wb.core.point_numbers import (PointNumbering, numbered_as_given, seam_numbering,
                                         shown_numbers)
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.features import crosscheck
from nurbs_wb.features.base import FeatureProxy, factory, finite_or_minus_one, has_proxy_type
from nurbs_wb.features.data_file import (DATA_FILE_HIDDEN, DATA_FILE_OUTPUTS, DataFileMixin,
                                         data_file_properties, file_property_value,
                                         read_object_file)
from nurbs_wb.fc.convert import curve_to_part, to_vectors
from nurbs_wb.fc.crosscheck import crosscheck_summary
from nurbs_wb.fc.curves import occ_crosscheck
from nurbs_wb.fc.links import link_sub_list
from nurbs_wb.fc.points import COINCIDENT, points_from_links
from nurbs_wb.fc.property_io import read_vectors
from nurbs_wb.features import curve_conditions as _conditions
from nurbs_wb.io.points_file import read_points

TYPE = "NurbsWB::InterpolatedCurve"
#: the first release's EndTangentMode values (migrated to Start/End conditions on restore,
#: :func:`nurbs_wb.features.curve_conditions.migrate`)
END_TANGENT_MODES = ("Estimated", "Typed", "FromAdjacentEdges")

OUTPUTS = ("NumberOfPoints", "DataPoints", "DataParameters", "KnotVector", "EndMagnitudes",
           "TangentSource", "CrossCheckDeviation", "CrossCheckRelative",
           "CrossCheckPoleDifference", "CrossCheckMode", "CrossCheckPerSpan",
           "CrossCheckMeasured", "CrossCheckSummary", "Warnings", "FallbackSegments") + \
    _conditions.OUTPUTS + crosscheck.OUTPUTS


def _choices_tip(title, kind):
    """Tooltip of a method enumeration: the registry's plain-words choices."""
    return "%s: %s" % (title, methods.choices_words(kind, "curve"))


# Property table: (type, name, group, tooltip).  Read by the FeatureProxy base
# (features.base.setup_properties), so a file saved by an older version gains new
# properties on restore.
PROPERTIES = (
    ("App::PropertyLinkSubList", "Source", "Source",
     "Objects or sub-elements giving the data points, in order: a sketch (all vertices, "
     "or its VertexN/EdgeN), vertices or edges of any shape, a Points object, a Draft "
     "wire/B-spline, a wire"),
    ("App::PropertyFile", "PointsFile", "Source",
     "CSV/TXT/XYZ points file (used when Source is empty); relative to the document"),
    ("App::PropertyVectorList", "TypedPoints", "Source",
     "Points typed in (used when Source and PointsFile are empty)"),
    ("App::PropertyBool", "IncludeConstruction", "Source",
     "Also read the construction lines/arcs of linked sketches (points always count)"),
    ("App::PropertyEnumeration", "Parameterisation", "Interpolation",
     _choices_tip("Data parameterisation", "param")),
    ("App::PropertyEnumeration", "Magnitudes", "Interpolation",
     _choices_tip("End derivative magnitudes of a constrained curve", "mag")),
    ("App::PropertyEnumeration", "Knots", "Interpolation",
     _choices_tip("Knot vector", "knots")),
    ("App::PropertyIntegerConstraint", "Degree", "Interpolation",
     "Degree of the B-spline (3 = cubic, the recommended choice)"),
    ("App::PropertyBool", "Constrained", "Interpolation",
     "Impose the end derivatives (tangent directions and magnitudes); off = unconstrained"),
    ("App::PropertyBool", "Closed", "Interpolation",
     "Closed periodic curve through all points (C2 at the seam for cubics)"),
    ("App::PropertyEnumeration", "TangentMethod", "Interpolation",
     _choices_tip("Tangent estimate for point-only data (needed by the W/Farin methods and "
                  "estimated end tangents)", "tangent")),
    ("App::PropertyBool", "Strict", "Interpolation",
     "Refuse a W parameterisation that is undefined on some segment; off (default): those "
     "segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md"
     "#decision-w-fallback)"),
    ("App::PropertyFloatList", "CustomParameters", "Interpolation",
     "Parameters for Parameterisation = Custom (one per point, increasing)"),
    ("App::PropertyFloatList", "CustomEndMagnitudes", "Interpolation",
     "tau_0, tau_M for Magnitudes = Custom"),
    ) + _conditions.END_PROPERTIES + _conditions.POINT_PROPERTIES + (
    ("App::PropertyInteger", "NumberOfPoints", "Results",
     "Number of data points used"),
    ("App::PropertyVectorList", "DataPoints", "Results",
     "The data points used (global)"),
    ("App::PropertyFloatList", "DataParameters", "Results",
     "Data parameters s_k on [0, 1] (closed: one more, for the return to the first point)"),
    ("App::PropertyFloatList", "KnotVector", "Results",
     "Flat knot vector"),
    ("App::PropertyFloatList", "EndMagnitudes", "Results",
     "End derivative magnitudes tau_0, tau_M (empty when unconstrained or closed)"),
    ("App::PropertyString", "TangentSource", "Results",
     "Where the tangents came from"),
    ("App::PropertyDistance", "CrossCheckDeviation", "Results",
     "Max distance between this curve and OpenCASCADE's interpolant through the same points"),
    ("App::PropertyFloat", "CrossCheckRelative", "Results",
     "CrossCheckDeviation divided by the data's bounding-box diagonal"),
    ("App::PropertyFloat", "CrossCheckPoleDifference", "Results",
     "Same-system mode: max pole difference / data size (round-off expected); else -1"),
    ("App::PropertyString", "CrossCheckMode", "Results",
     "same-system (OCC given our parameters and end derivatives: poles must agree) or "
     "occ-defaults (OCC's own interpolant: shape deviation only)"),
    ("App::PropertyFloatList", "CrossCheckPerSpan", "Results",
     "Max cross-check deviation on each span"),
    ("App::PropertyBool", "CrossCheckMeasured", "Results",
     "False when OpenCASCADE could not interpolate the data (the deviations are then -1)"),
    ("App::PropertyString", "CrossCheckSummary", "Results",
     "What the cross-check means: agreement with OpenCASCADE on the same system, or the "
     "distance to its own (different) interpolant"),
    ("App::PropertyStringList", "Warnings", "Results",
     "Warnings of the last build"),
    ("App::PropertyIntegerList", "FallbackSegments", "Results",
     "Segments (counted from 1: segment k joins points k and k+1) where the parameterisation "
     "was undefined and W0RP magnitudes were used (empty: none; Strict refuses instead)"),
) + _conditions.OUTPUT_PROPERTIES + crosscheck.PROPERTIES

DEFAULTS = dict(Parameterisation="W1", Magnitudes="FO", Knots="natural", Constrained=True,
                Closed=False, TangentMethod="circle", IncludeConstruction=False,
                Degree=(3, 1, 25, 1), CrossCheckPoleDifference=-1.0, Strict=False,
                **_conditions.DEFAULTS, **crosscheck.DEFAULTS)

#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods`
METHOD_PROPERTIES = {"Parameterisation": "param", "Magnitudes": "mag", "Knots": "knots",
                     "TangentMethod": "tangent"}
ENUMERATIONS = dict({prop: methods.ids(kind, "curve")
                     for prop, kind in METHOD_PROPERTIES.items()},
                    **_conditions.ENUMERATIONS, **crosscheck.ENUMERATIONS)


KEYWORDS = dict({"parameterisation": "Parameterisation", "magnitudes": "Magnitudes",
                 "knots": "Knots", "degree": "Degree", "constrained": "Constrained",
                 "closed": "Closed", "tangent_method": "TangentMethod",
                 "include_construction": "IncludeConstruction", "seam_point": "Seam",
                 "strict": "Strict", "crosscheck": "CrossCheck"},
                **_conditions.KEYWORDS)


# -- the pure build --------------------------------------------------------------------

class CurveResult:
    """Everything one recompute produces (assigned in one go by ``_assign``); ``check`` is
    the OCC cross-check once measured (:mod:`nurbs_wb.features.crosscheck`)."""

    def __init__(self, points, part_curve, build, check=None, curve=None, joins=(None, None),
                 numbering=None):
        self.points, self.part_curve, self.build, self.check = points, part_curve, build, check
        self.curve, self.joins, self.numbering = curve, joins, numbering
        self.check_state = ""


def source_points(obj):
    """(N, 3) data points of the curve's source (links, else file, else typed points)."""
    links = [(o, s) for o, s in (obj.Source or []) if o is not None]
    if links:
        return points_from_links(links, include_construction=bool(obj.IncludeConstruction))
    if obj.PointsFile:
        return read_object_file(obj, read_points)
    typed = read_vectors(obj, "TypedPoints")
    if len(typed):
        return typed
    raise InputError("the curve has no points: link a sketch, vertices, a Points object or a "
                     "wire (Source), or set PointsFile, or type TypedPoints")


def without_repeats(points):
    """``(points, warnings, numbering)``: the data points without those that repeat the
    point before them (within ``COINCIDENT``), the warning naming them (counted from 1) and
    the :class:`~nurbs_wb.core.point_numbers.PointNumbering` of the points kept -- what
    every curve object does with repeated points (not with Custom parameters, which are
    one per point as given).  The object builds inside ``numbered_as_given(numbering)``,
    so that the messages of the build count the points as given."""
    repeat = repeated_points(points, COINCIDENT)
    points, repeated = drop_repeated_points(points, repeat=repeat)
    return points, repeated, PointNumbering(~repeat)


def method_keywords(obj, points):
    """The ``interpolate_curve`` keywords described by the object's properties (the end
    conditions and point constraints: :func:`condition_inputs`)."""
    return condition_inputs(obj, points)[1]


def condition_inputs(obj, points, numbering=None):
    """``(points, keywords, adjacent edges)``: the keywords of :func:`method_keywords`
    and the points with ends matched to an edge moved onto it
    (:mod:`nurbs_wb.features.curve_conditions`; ``numbering``: the points' numbers among
    the source's, when repeated points were dropped: :func:`without_repeats`)."""
    kw = _method_keywords(obj)
    cond = _conditions.condition_inputs(obj, points, kw["closed"], kw["constrained"],
                                        numbering)
    kw.update(cond.keywords)
    return cond.points, kw, cond.edges


def _method_keywords(obj):
    kw = dict(degree=int(obj.Degree), parameterisation=str(obj.Parameterisation),
              magnitudes=str(obj.Magnitudes), knots=str(obj.Knots),
              constrained=bool(obj.Constrained), closed=bool(obj.Closed),
              tangent_method=str(obj.TangentMethod), strict=bool(obj.Strict))
    if kw["parameterisation"] == "Custom":
        if not len(obj.CustomParameters):
            raise InputError("Parameterisation is Custom but CustomParameters is empty: give "
                             "one increasing parameter per data point")
        kw["parameters"] = list(obj.CustomParameters)
    if kw["magnitudes"] == "Custom" and len(obj.CustomEndMagnitudes):
        if len(obj.CustomEndMagnitudes) != 2:
            raise InputError("CustomEndMagnitudes needs exactly 2 values (tau_0, tau_M), got %d"
                             % len(obj.CustomEndMagnitudes))
        kw["end_magnitudes"] = list(obj.CustomEndMagnitudes)
    return kw


def interpolation_inputs(obj, points):
    """``(points, keywords, adjacent edges, warnings, numbering)`` of an interpolation
    through ``points`` (the source's, or those of an edit) with the object's methods and
    conditions: repeated points dropped (:func:`without_repeats`; not with Custom
    parameters, which are one per point as given) and :func:`condition_inputs`.  The
    caller interpolates inside ``numbered_as_given(numbering)``."""
    repeated, numbering = [], None
    if obj.Parameterisation != "Custom":
        points, repeated, numbering = without_repeats(points)
    with numbered_as_given(numbering):
        points, kw, joins = condition_inputs(obj, points, numbering)
    return points, kw, joins, repeated, numbering


def build_curve(obj):
    """Read the source and interpolate -> :class:`CurveResult` (no side effect; the
    cross-check is measured as ``CrossCheck`` says, see :func:`measure_crosscheck`)."""
    points = source_points(obj)
    if len(points) < 2:
        raise InputError("at least 2 points are needed, got %d" % len(points))
    points, kw, joins, repeated, numbering = interpolation_inputs(obj, points)
    with numbered_as_given(numbering):      # messages count the points as given
        curve, build = interpolate_curve(points, **kw)
    build.warnings[:0] = repeated
    part_curve = curve_to_part(curve)
    used = points
    if build.closed and len(points) > len(build.parameters) - 1:
        used = points[:len(build.parameters) - 1]     # the core dropped a closing duplicate
    if build.seam:
        used = np.roll(used, -build.seam, axis=0)     # the points from the seam on
    return CurveResult(used, part_curve, build, curve=curve, joins=joins, numbering=numbering)


def measure_crosscheck(result):
    """The OCC cross-check of a :class:`CurveResult`."""
    return occ_crosscheck(result.points, result.curve, result.build)


def crosscheck_outputs(c):
    """The cross-check outputs of a check record."""
    return dict(CrossCheckDeviation=finite_or_minus_one(c.max_deviation),
                CrossCheckRelative=finite_or_minus_one(c.relative_deviation),
                CrossCheckPoleDifference=-1.0 if c.pole_difference is None else
                float(c.pole_difference),
                CrossCheckMode="%s (%s)" % (c.mode, c.note),
                CrossCheckPerSpan=[float(x) for x in c.per_span],
                CrossCheckMeasured=bool(np.isfinite(c.max_deviation)),
                CrossCheckSummary=crosscheck_summary(c.mode, c.max_deviation,
                                                     c.relative_deviation, c.pole_difference,
                                                     c.note, "curve"))


def blank_crosscheck():
    """The cross-check outputs while the check is not computed (-1: not measured)."""
    return dict(CrossCheckDeviation=-1.0, CrossCheckRelative=-1.0,
                CrossCheckPoleDifference=-1.0, CrossCheckMode="not computed",
                CrossCheckPerSpan=[], CrossCheckMeasured=False,
                CrossCheckSummary=crosscheck_summary("off", -1.0, -1.0))


def _assign(proxy, obj, r):
    """Write a :class:`CurveResult`: the shape, the outputs that changed, the check."""
    b = r.build
    edge = r.part_curve.toShape()
    lines, gaps, angles, curvatures = _conditions.continuity_outputs(edge, r.joins)
    bases, tips = _conditions.handle_vectors(r.points, b)
    obj.Shape = edge
    proxy.write_outputs(obj, dict(
        NumberOfPoints=len(r.points), DataPoints=np.asarray(r.points, dtype=float),
        DataParameters=np.asarray(b.parameters, dtype=float).tolist(),
        KnotVector=np.asarray(b.knots, dtype=float).tolist(),
        EndMagnitudes=[] if b.tau0 is None and b.tau1 is None else
        [float(t) if t is not None else 0.0 for t in (b.tau0, b.tau1)],
        Continuity=lines, JoinGaps=gaps, JoinAngles=angles,
        JoinCurvatureDifferences=curvatures,
        HandleBases=np.asarray(bases, dtype=float).reshape(-1, 3),
        HandleTips=np.asarray(tips, dtype=float).reshape(-1, 3),
        TangentSource=b.tangent_source or "none",
        Warnings=[str(w) for w in b.warnings],
        FallbackSegments=shown_numbers(b.fallback_segments,
                                       seam_numbering(r.numbering, b.seam, len(r.points)))))
    proxy.deliver_crosscheck(obj, r)


# -- the proxy -------------------------------------------------------------------------

class InterpolatedCurve(DataFileMixin, crosscheck.CrossChecked, FeatureProxy):
    """Proxy of the interpolated curve (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_interpolated_curve", "ViewProviderInterpolatedCurve", ())
    PROPERTIES = PROPERTIES + data_file_properties("Source")
    OUTPUTS = OUTPUTS + DATA_FILE_OUTPUTS
    HIDDEN = DATA_FILE_HIDDEN + _conditions.HIDDEN
    DEFAULTS, ENUMERATIONS = DEFAULTS, ENUMERATIONS
    KEYWORDS = dict(KEYWORDS, embed_points="EmbedPoints")
    DATA_FILE, EMBED, LINKS = "PointsFile", True, "Source"
    PREFERENCES = {"Parameterisation": "Parameterisation", "Magnitudes": "Magnitudes",
                   "Knots": "Knots", "CrossCheck": "CrossCheck"}
    DISPLAY_PROPERTIES = ("CrossCheck",)
    RENAMED_PROPERTIES = _conditions.RENAMED_PROPERTIES
    REMOVED_PROPERTIES = _conditions.REMOVED_PROPERTIES

    def migrate(self, obj):
        _conditions.migrate(obj)

    build = staticmethod(build_curve)
    measure_crosscheck = staticmethod(measure_crosscheck)
    crosscheck_outputs = staticmethod(crosscheck_outputs)
    blank_crosscheck = staticmethod(blank_crosscheck)

    def assign(self, obj, result):
        _assign(self, obj, result)


    # -- console options that set more than one property ------------------------------
    def option_parameters(self, obj, value):
        obj.CustomParameters = [float(v) for v in value]
        obj.Parameterisation = "Custom"

    def option_end_magnitudes(self, obj, value):
        obj.CustomEndMagnitudes = [float(v) for v in value]
        obj.Magnitudes = "Custom"

    def option_end_tangents(self, obj, value):
        _conditions.set_end_tangents(obj, value)

    def option_start_edge(self, obj, value):
        _conditions.set_end_edge(obj, "Start", value)

    def option_end_edge(self, obj, value):
        _conditions.set_end_edge(obj, "End", value)

    def option_start_curvature(self, obj, value):
        _conditions.set_end_curvature(obj, "Start", value)

    def option_end_curvature(self, obj, value):
        _conditions.set_end_curvature(obj, "End", value)

    def option_point_constraints(self, obj, value):
        _conditions.set_point_constraints(obj, value)


# -- factory ---------------------------------------------------------------------------

@factory(legacy=("source", "points", "file", "doc", "name"))
def make_interpolated_curve(source=None, *, doc=None, name="InterpolatedCurve", points=None,
                            file=None, **options):
    """Create an interpolated curve object; returns it, built and valid.

    ``source``: a document object, ``(obj, ["Vertex1", ...])`` or a list of these;
    ``points``: FreeCAD vectors / (x, y, z) triples; ``file``: a CSV/TXT/XYZ path.
    ``options``: core keywords (``parameterisation="CL"``, ``magnitudes="TCL"``,
    ``knots``, ``degree``, ``constrained``, ``closed``, ``tangent_method``,
    ``parameters``, ``end_magnitudes``, ``end_tangents``, ``start_edge``,
    ``end_edge``, ``start_condition``/``end_condition`` (``"Free"``, ``"Tangent"``,
    ``"Curvature"``), ``start_curvature``/``end_curvature`` (typed vectors),
    ``point_constraints`` (the core's ``(index, tangent[, magnitude[, curvature]])``,
    0-based indices), ``sketch_tangents``, ``seam_point`` (1-based), ``strict``) or
    property names (docs/methods.md#constraints).  On bad input a ``NurbsError`` is raised
    and no object is left in the document.  A W parameterisation undefined on some
    segments uses the W0RP fallback there (``FallbackSegments``) unless ``strict=True``.
    """
    return InterpolatedCurve.create(doc, name, source_inputs(source, file, points), options)


def source_inputs(source, file, points):
    """The ``inputs`` hook of a factory whose object reads :func:`source_points`: links,
    a points file or typed points (2-D points get z = 0)."""
    def inputs(obj):
        obj.Source = link_sub_list(source)
        if file is not None:
            obj.PointsFile = file_property_value(file, obj.Document)
        if points is not None:
            obj.TypedPoints = to_vectors(np.asarray(
                [[p[0], p[1], p[2] if len(p) > 2 else 0.0] for p in points], dtype=float))
    return inputs


links_value = link_sub_list       # the first release's name


def is_interpolated_curve(obj):
    """True for an object made by :func:`make_interpolated_curve`."""
    return has_proxy_type(obj, TYPE)


__all__ = ["InterpolatedCurve", "make_interpolated_curve", "build_curve", "source_points",
           "is_interpolated_curve", "NurbsError"]

"""Resampled curve: data points spaced on a source edge, interpolated, with its errors.

On recompute the linked edge becomes a curve source (:mod:`nurbs_wb.fc.edge_source`);
``Spacing`` places the points (thesis Chapter 5, :mod:`nurbs_wb.core.spacing`),
their number is fixed (``Count``), from the winding rule (5.12) or the smallest
count meeting the tolerances (:mod:`nurbs_wb.core.point_count`); the points are
interpolated with exact tangents (``Parameterisation`` + ``Magnitudes``, cubic,
natural knots) and the maximum positional (4.7) and relative curvature (4.9)
errors against the source are stored.  Shape = compound of the interpolated
edge and the points as vertices.
"""
import numpy as np

from nurbs_wb.core import methods
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, fallback_properties
from nurbs_wb.fc.links import link_sub

COUNT_MODES = ("fixed", "winding", "tolerance")
OUTPUTS = ("Points", "PointCount", "MaxPositionalError", "MaxCurvatureError", "Condition",
           "SourceKind", "Warnings", "DataParameters", "FallbackSegments")


#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods`
METHOD_PROPERTIES = {"Spacing": "spacing", "Parameterisation": "param", "Magnitudes": "mag"}


def resample_edge(edge, spacing="cpd", count_mode="fixed", count=8, positional_tol=0.0,
                  curvature_tol=0.0, parameterisation="W1", magnitudes="FO",
                  extra_per_section=False, max_count=200, progress=None, strict=True):
    """Pure function: ``(ResampleRecord, source)`` for a ``Part.Edge`` (see the module doc).

    ``progress``: a :class:`~nurbs_wb.core.progress.Progress` of the tolerance search;
    ``strict=False``: a W method undefined on some segment takes the fallback magnitudes
    there (docs/methods.md#decision-w-fallback)."""
    from nurbs_wb.fc.edge_source import edge_source
    if count_mode not in COUNT_MODES:
        raise InputError("unknown count mode %r; valid: %s" % (count_mode, ", ".join(COUNT_MODES)))
    src = edge_source(edge)
    return resample_source(src, spacing, count_mode, count, positional_tol, curvature_tol,
                           parameterisation, magnitudes, extra_per_section, max_count,
                           progress, strict), src


def resample_source(src, spacing, count_mode, count, positional_tol, curvature_tol,
                    parameterisation, magnitudes, extra_per_section, max_count, progress=None,
                    strict=True):
    """The ``ResampleRecord`` of :func:`resample_edge` on a curve source (core work only)."""
    from nurbs_wb.core import point_count as pc
    from nurbs_wb.core.records import BuildWarning
    if count_mode == "fixed":
        n = int(count)
        if n < 2:
            raise InputError("Count must be at least 2, got %d" % n)
        return pc.resample(src, n, spacing=spacing, parameterisation=parameterisation,
                           magnitudes=magnitudes, strict=strict)[1]
    if count_mode == "winding":
        n = pc.winding_rule_count(src, extra_per_section=extra_per_section).n
        return pc.resample(src, n, spacing=spacing, parameterisation=parameterisation,
                           magnitudes=magnitudes, strict=strict)[1]
    ptol = positional_tol if positional_tol and positional_tol > 0 else None
    ctol = curvature_tol if curvature_tol and curvature_tol > 0 else None
    if ptol is None and ctol is None:
        raise InputError("count mode 'tolerance' needs PositionalTolerance > 0 and/or "
                         "CurvatureTolerance > 0")
    tc = pc.count_for_tolerance(src, positional_tol=ptol, curvature_tol=ctol,
                                spacing=spacing, parameterisation=parameterisation,
                                magnitudes=magnitudes, n_max=max_count, progress=progress,
                                strict=strict)
    res = tc.result
    if res is None:
        raise InputError("no point count up to %d could be interpolated" % max_count)
    if not tc.met:
        res.warnings.append(BuildWarning("the tolerance is not met with the maximum of "
                                         "%d points" % max_count))
    return res


def build_shape(res):
    """Compound of the interpolated edge and the data points as vertices."""
    import Part
    from nurbs_wb.fc.convert import curve_to_part, to_vector
    parts = [curve_to_part(res.curve).toShape()]
    parts += [Part.Vertex(to_vector(p)) for p in res.spacing_record.points]
    return Part.Compound(parts)


PROPERTIES = (
    ("App::PropertyLinkSub", "Source", "Source",
     "Source edge (object + EdgeN), or an object with a single edge"),
    ("App::PropertyEnumeration", "Spacing", "Spacing",
     "Spacing method: " + methods.choices_words("spacing", "resample")),
    ("App::PropertyEnumeration", "CountMode", "Spacing",
     "fixed = Count points; winding = the winding rule per convex section; "
     "tolerance = smallest count meeting the tolerances"),
    ("App::PropertyIntegerConstraint", "Count", "Spacing",
     "Number of points for CountMode = fixed"),
    ("App::PropertyBool", "ExtraPerSection", "Spacing",
     "Winding rule: one extra point per convex section (strongly varying "
     "curvature)"),
    ("App::PropertyDistance", "PositionalTolerance", "Spacing",
     "CountMode = tolerance: max positional error (0 = not used)"),
    ("App::PropertyFloat", "CurvatureTolerance", "Spacing",
     "CountMode = tolerance: max relative curvature error in % (0 = not used)"),
    ("App::PropertyIntegerConstraint", "MaxCount", "Spacing",
     "CountMode = tolerance: largest count tried"),
    ("App::PropertyEnumeration", "Parameterisation", "Interpolation",
     "Data parameterisation (W1 recommended): "
     + methods.choices_words("param", "resample")),
    ("App::PropertyEnumeration", "Magnitudes", "Interpolation",
     "End derivative magnitudes (FO recommended): " + methods.choices_words("mag", "resample")),
    ("App::PropertyVectorList", "Points", "Result",
     "The spaced data points"),
    ("App::PropertyInteger", "PointCount", "Result",
     "Number of points"),
    ("App::PropertyDistance", "MaxPositionalError", "Result",
     "Max positional error against the source"),
    ("App::PropertyFloat", "MaxCurvatureError", "Result",
     "Max relative curvature error against the source, %"),
    ("App::PropertyFloat", "Condition", "Result",
     "How well the spacing condition holds (CPD: spread of d+e)"),
    ("App::PropertyString", "SourceKind", "Result",
     "How the source edge is evaluated"),
    ("App::PropertyStringList", "Warnings", "Result",
     "Warnings"),
    ("App::PropertyFloatList", "DataParameters", "Result",
     "Parameter s_k of each point (Points) on the interpolated curve, on [0, 1]"),
) + fallback_properties("Interpolation")


DEFAULTS = dict(Spacing="cpd", CountMode="fixed", Count=(8, 2, 10000, 1),
                MaxCount=(200, 3, 10000, 1), PositionalTolerance=0.0, CurvatureTolerance=0.0,
                Parameterisation="W1", Magnitudes="FO", Strict=False)
ENUMERATIONS = dict({prop: methods.ids(kind, "resample")
                     for prop, kind in METHOD_PROPERTIES.items()}, CountMode=COUNT_MODES)
KEYWORDS = {"spacing": "Spacing", "count_mode": "CountMode", "count": "Count",
            "tolerance": "PositionalTolerance", "curvature_tolerance": "CurvatureTolerance",
            "parameterisation": "Parameterisation", "magnitudes": "Magnitudes",
            "extra_per_section": "ExtraPerSection", "max_count": "MaxCount", "strict": "Strict"}


class ResampledCurve(FeatureProxy):
    """Proxy of the resampled curve (``Part::FeaturePython``)."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_spacing", "ViewProviderResampledCurve", ())
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    KEYWORDS = KEYWORDS
    PREFERENCES = {"Spacing": "Spacing", "Parameterisation": "Parameterisation",
                   "Magnitudes": "Magnitudes"}

    def compute(self, obj):
        """``(ResampleRecord, source)`` from the properties (no side effects); a long
        resampling shows its progress and can be cancelled (:func:`nurbs_wb.fc.jobs.run_job`;
        pure core work, in a worker thread if the GUI wants, unless the edge is evaluated
        through OCC)."""
        from nurbs_wb.fc.edge_source import edge_source, linked_edge
        from nurbs_wb.fc.jobs import run_job
        if obj.Source is None:
            raise InputError("the resampled curve has no source: link an edge")
        src_obj, subs = obj.Source
        src = edge_source(linked_edge(src_obj, subs))
        options = (obj.Spacing, obj.CountMode, obj.Count, float(obj.PositionalTolerance),
                   obj.CurvatureTolerance, obj.Parameterisation, obj.Magnitudes,
                   obj.ExtraPerSection, obj.MaxCount)
        res = run_job(lambda progress: resample_source(src, *options, progress=progress,
                                                       strict=bool(obj.Strict)),
                      "Resampling %s (%s spacing, %s count)" % (obj.Label, obj.Spacing,
                                                                 obj.CountMode),
                      threadsafe="generic" not in src.kind)
        return res, src

    build = compute

    def assign(self, obj, result):
        res, src = result
        obj.Shape = build_shape(res)
        cur = res.max_curvature_error
        self.write_outputs(obj, dict(
            Points=np.asarray(res.spacing_record.points, dtype=float),
            DataParameters=np.asarray(res.curve_record.parameters, dtype=float).tolist(),
            PointCount=int(res.n), MaxPositionalError=float(res.max_positional_error),
            MaxCurvatureError=float(cur) if cur is not None else -1.0,
            Condition=float(res.spacing_record.condition),
            SourceKind=str(getattr(src, "kind", "")),
            Warnings=[str(w) for w in res.warnings],
            FallbackSegments=[int(k) + 1 for k in res.curve_record.fallback_segments]))


@factory(legacy=("source", "spacing", "count_mode", "count", "tolerance",
                 "curvature_tolerance", "parameterisation", "magnitudes", "extra_per_section",
                 "doc"))
def make_resampled_curve(source=None, *, doc=None, name="ResampledCurve", spacing=None,
                         count_mode="fixed", count=8, tolerance=None, curvature_tolerance=None,
                         parameterisation=None, magnitudes=None, extra_per_section=False,
                         **options):
    """Create a resampled curve.

    ``source``: ``(obj, "EdgeN")``, ``(obj, ["EdgeN"])`` or an object with one edge.
    ``tolerance`` (positional) / ``curvature_tolerance`` (%) are used with
    ``count_mode="tolerance"``; ``options``: ``max_count`` or property names.  ``spacing``,
    ``parameterisation`` and ``magnitudes`` left out are the preferred ones (``cpd``, ``W1``
    and ``FO`` unless set in Edit > Preferences > NURBS).
    """
    link = link_sub(source, "resampled curve")
    if link is None:
        raise InputError("no source curve: give an object (and its EdgeN)")
    src_obj, subs = link
    check_methods(spacing or "cpd", count_mode, parameterisation or "W1", magnitudes or "FO")
    from nurbs_wb.fc.edge_source import linked_edge
    linked_edge(src_obj, subs)              # validate the link before creating anything

    def inputs(obj):
        obj.Source = (src_obj, list(subs))
    options.update(count_mode=count_mode, count=max(2, int(count)),
                   extra_per_section=bool(extra_per_section))
    options.update({k: v for k, v in (("spacing", spacing), ("magnitudes", magnitudes),
                                      ("parameterisation", parameterisation)) if v is not None})
    if tolerance is not None:
        options["tolerance"] = float(tolerance)
    if curvature_tolerance is not None:
        options["curvature_tolerance"] = float(curvature_tolerance)
    return ResampledCurve.create(doc or src_obj.Document, name, inputs, options,
                                 label="Resampled_" + src_obj.Label)


def check_methods(spacing, count_mode, parameterisation, magnitudes):
    """``InputError`` naming the valid choices for an unknown method name."""
    methods.get("spacing", spacing, "resample")
    if count_mode not in COUNT_MODES:
        raise InputError("unknown count mode %r; valid: %s" % (count_mode, ", ".join(COUNT_MODES)))
    methods.get("param", parameterisation, "resample")
    methods.get("mag", magnitudes, "resample")

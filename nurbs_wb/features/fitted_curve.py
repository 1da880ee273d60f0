"""Fitted curve: a B-spline within a tolerance of many (noisy) points
(docs/methods.md#fit-tolerance, docs/methods.md#fair-smoothing).

The data points come from the sources the interpolated curve takes (``Source`` links,
``PointsFile``, ``TypedPoints``: :func:`nurbs_wb.features.interpolated_curve.source_points`).
``Energy = none`` gives the tolerance fit with a locally minimal pole count
(:func:`nurbs_wb.core.fit_tolerance.fit_curve`); ``curvature``/``jerk`` the fairest curve
within the tolerance (:func:`nurbs_wb.core.fair_smoothing.smooth_curve`).  The per-point
deviations are outputs (the view colours the data points by them); ``CrossCheck`` runs
OCC's ``approximate`` at the same tolerance and degree for comparison (``Auto``: up to
``CROSSCHECK_POINTS`` points, since OCC's time grows quadratically).
"""
import time

import numpy as np

from nurbs_wb.core import methods
from nurbs_wb.core.fit_tolerance import END_CONDITIONS
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, has_proxy_type
from nurbs_wb.features.data_file import (DATA_FILE_HIDDEN, DATA_FILE_OUTPUTS, DataFileMixin,
                                         data_file_properties)
from nurbs_wb.fc.convert import curve_to_part, to_vectors

TYPE = "NurbsWB::FittedCurve"
ENERGIES = ("none",) + methods.ids("energy", "approx")
CROSSCHECKS = ("Auto", "On", "Off")
#: ``CrossCheck = Auto`` runs OCC up to this many points
CROSSCHECK_POINTS = 2000

OUTPUTS = ("NumberOfPoles", "MaxDeviation", "Deviations", "DataPoints", "NumberOfDataPoints",
           "DataParameters",
           "Bending", "CurvatureVariation", "OCCPoles", "OCCMaxDeviation", "OCCSeconds",
           "Seconds", "Summary", "Warnings")

_END = "free / G0 = through the end point / G1 = and the tangent / G2 = and the curvature"
PROPERTIES = (
    ("App::PropertyLinkSubList", "Source", "Source",
     "Objects or sub-elements giving the data points, in order: a sketch, vertices or "
     "edges, a Points object, a Draft wire/B-spline, a wire"),
    ("App::PropertyFile", "PointsFile", "Source",
     "CSV/TXT/XYZ points file (used when Source is empty); relative to the document"),
    ("App::PropertyVectorList", "TypedPoints", "Source",
     "Points typed in (used when Source and PointsFile are empty)"),
    ("App::PropertyBool", "IncludeConstruction", "Source",
     "Also read the construction lines/arcs of linked sketches"),
    ("App::PropertyFloat", "Tolerance", "Fit",
     "Largest distance allowed between a data point and the curve (true distance)"),
    ("App::PropertyIntegerConstraint", "Degree", "Fit", "Degree of the B-spline (2-7)"),
    ("App::PropertyEnumeration", "Parameterisation", "Fit",
     "Start parameters, then corrected to the foot points: "
     + methods.choices_words("param", "approx")),
    ("App::PropertyFloatList", "CustomParameters", "Fit",
     "One increasing parameter per point for the Custom parameterisation"),
    ("App::PropertyBool", "Closed", "Fit",
     "Closed periodic curve, as smooth at the seam as elsewhere"),
    ("App::PropertyEnumeration", "Energy", "Fit",
     "none = fewest poles (locally minimal); curvature / jerk = the fairest curve within "
     "the tolerance (least second / third derivative energy)"),
    ("App::PropertyEnumeration", "StartCondition", "Ends", "Start of an open curve: " + _END),
    ("App::PropertyEnumeration", "EndCondition", "Ends", "End of an open curve: " + _END),
    ("App::PropertyVector", "StartTangent", "Ends", "Start tangent direction (G1, G2)"),
    ("App::PropertyVector", "EndTangent", "Ends", "End tangent direction (G1, G2)"),
    ("App::PropertyVector", "StartCurvature", "Ends",
     "Start curvature vector (G2): its direction is the principal normal, its length "
     "the curvature (zero: a straight end)"),
    ("App::PropertyVector", "EndCurvature", "Ends",
     "End curvature vector (G2; zero: a straight end)"),
    ("App::PropertyEnumeration", "CrossCheck", "Fit",
     "Run OCC's approximate at the same tolerance and degree (Auto: up to %d points; it "
     "is slow for many points)" % CROSSCHECK_POINTS),
    ("App::PropertyInteger", "NumberOfPoles", "Result", "Poles of the fitted curve"),
    ("App::PropertyFloat", "MaxDeviation", "Result",
     "Largest distance of a data point to the curve"),
    ("App::PropertyFloatList", "Deviations", "Result", "Distance of each point to the curve"),
    ("App::PropertyVectorList", "DataPoints", "Result", "The data points used"),
    ("App::PropertyInteger", "NumberOfDataPoints", "Result", "Data points"),
    ("App::PropertyFloatList", "DataParameters", "Result",
     "Parameter of each data point on the curve (its foot point; Custom starts from these)"),
    ("App::PropertyFloat", "Bending", "Result",
     "Bending energy of the curve: the squared curvature integrated over the length"),
    ("App::PropertyFloat", "CurvatureVariation", "Result",
     "Curvature variation of the curve: the squared rate of change of the curvature "
     "integrated over the length"),
    ("App::PropertyInteger", "OCCPoles", "Result",
     "Poles of OCC's approximate at the same tolerance (-1: not run)"),
    ("App::PropertyFloat", "OCCMaxDeviation", "Result",
     "True max deviation of OCC's curve (-1: not run)"),
    ("App::PropertyFloat", "OCCSeconds", "Result", "Time OCC took (-1: not run)"),
    ("App::PropertyFloat", "Seconds", "Result", "Time this fit took"),
    ("App::PropertyString", "Summary", "Result", "One-line summary"),
    ("App::PropertyStringList", "Warnings", "Result", "What the fit had to adjust"),
)

DEFAULTS = dict(Tolerance=0.01, Degree=(3, 2, 7, 1), Parameterisation="CL", Energy="none",
                StartCondition="G0", EndCondition="G0", CrossCheck="Auto")
METHOD_PROPERTIES = {"Parameterisation": "param"}
ENUMERATIONS = {"Parameterisation": methods.ids("param", "approx"), "Energy": ENERGIES,
                "StartCondition": END_CONDITIONS, "EndCondition": END_CONDITIONS,
                "CrossCheck": CROSSCHECKS}
KEYWORDS = {"tolerance": "Tolerance", "degree": "Degree",
            "parameterisation": "Parameterisation", "closed": "Closed", "energy": "Energy",
            "cross_check": "CrossCheck"}


def _vector(v):
    a = np.array([v.x, v.y, v.z], dtype=float)
    return a if np.linalg.norm(a) > 0 else None


def fit_keywords(obj):
    """The core keywords described by the object's properties."""
    kw = dict(degree=int(obj.Degree), parameterisation=str(obj.Parameterisation),
              closed=bool(obj.Closed))
    if kw["parameterisation"] == "Custom":
        if not len(obj.CustomParameters):
            raise InputError("Parameterisation is Custom but CustomParameters is empty: give "
                             "one increasing parameter per data point")
        kw["parameters"] = list(obj.CustomParameters)
    if not obj.Closed:
        ends = (str(obj.StartCondition), str(obj.EndCondition))
        kw["ends"] = ends
        # a vector counts only for the end conditions that use it
        kw["end_tangents"] = tuple(_vector(v) if e in ("G1", "G2") else None
                                   for v, e in zip((obj.StartTangent, obj.EndTangent), ends))
        # a zero curvature vector is a straight end (curvature 0), not a missing one
        kw["end_curvatures"] = tuple(np.array([v.x, v.y, v.z], dtype=float) if e == "G2"
                                     else None
                                     for v, e in zip((obj.StartCurvature, obj.EndCurvature),
                                                     ends))
    return kw


class FitResult:
    """What one build of a fitted curve produced."""

    def __init__(self, points, curve, record, energies, occ, seconds):
        self.points, self.curve, self.record = points, curve, record
        self.energies, self.occ, self.seconds = energies, occ, seconds


def build_fit(obj):
    """Read the points, fit (or smooth), cross-check -> :class:`FitResult`."""
    from nurbs_wb.core.fair_energy import curve_energies
    from nurbs_wb.core.fair_smoothing import smooth_curve
    from nurbs_wb.core.fit_tolerance import fit_curve
    from nurbs_wb.core.point_numbers import numbered_as_given
    from nurbs_wb.features.interpolated_curve import source_points, without_repeats
    Q, repeated, numbering = source_points(obj), [], None
    kw = fit_keywords(obj)
    if "parameters" not in kw:      # as the interpolated curve: repeated points dropped
        Q, repeated, numbering = without_repeats(Q)
    t0 = time.perf_counter()
    with numbered_as_given(numbering):      # messages count the points as given
        if obj.Energy == "none":
            curve, rec = fit_curve(Q, obj.Tolerance, **kw)
        else:
            curve, rec = smooth_curve(Q, obj.Tolerance, energy=str(obj.Energy), **kw)
    seconds = time.perf_counter() - t0
    rec.warnings[:0] = repeated
    occ = None
    run = obj.CrossCheck == "On" or (obj.CrossCheck == "Auto" and len(Q) <= CROSSCHECK_POINTS)
    if run and not obj.Closed:
        from nurbs_wb.fc.fitting import occ_approximate
        occ = occ_approximate(Q, obj.Tolerance, int(obj.Degree))[1]
    return FitResult(Q, curve, rec, curve_energies(curve), occ, seconds)


class FittedCurve(DataFileMixin, FeatureProxy):
    """Proxy of the fitted curve (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_fitted_curve", "ViewProviderFittedCurve", ())
    PROPERTIES = PROPERTIES + data_file_properties("Source")
    OUTPUTS = OUTPUTS + DATA_FILE_OUTPUTS
    HIDDEN = DATA_FILE_HIDDEN
    DEFAULTS, ENUMERATIONS = DEFAULTS, ENUMERATIONS
    KEYWORDS = dict(KEYWORDS, embed_points="EmbedPoints")
    DATA_FILE, EMBED, LINKS = "PointsFile", True, "Source"

    build = staticmethod(build_fit)

    def assign(self, obj, result):
        r = result
        obj.Shape = curve_to_part(r.curve).toShape()
        obj.NumberOfPoles = int(r.record.n_poles)
        obj.MaxDeviation = float(r.record.max_deviation)
        obj.Deviations = [float(x) for x in r.record.distances]
        obj.DataPoints = to_vectors(r.points)
        obj.NumberOfDataPoints = len(r.points)
        obj.DataParameters = [float(u) for u in r.record.parameters]
        obj.Bending = float(r.energies.bending)
        obj.CurvatureVariation = float(r.energies.variation)
        obj.OCCPoles = -1 if r.occ is None else int(r.occ.n_poles)
        obj.OCCMaxDeviation = -1.0 if r.occ is None else float(r.occ.max_deviation)
        obj.OCCSeconds = -1.0 if r.occ is None else float(r.occ.seconds)
        obj.Seconds = float(r.seconds)
        obj.Summary = r.record.summary()
        obj.Warnings = [str(w) for w in r.record.warnings]

    def option_parameters(self, obj, value):
        obj.CustomParameters = [float(v) for v in value]
        obj.Parameterisation = "Custom"

    def option_ends(self, obj, value):
        start, end = (value, value) if isinstance(value, str) else value
        obj.StartCondition, obj.EndCondition = str(start), str(end)

    def option_end_tangents(self, obj, value):
        self._end_vectors(obj, value, ("StartTangent", "EndTangent"), "G1")

    def option_end_curvatures(self, obj, value):
        self._end_vectors(obj, value, ("StartCurvature", "EndCurvature"), "G2")

    @staticmethod
    def _end_vectors(obj, value, props, kind):
        """Set the two end vectors (None: not given) and raise each end given one to at
        least ``kind``."""
        rows = [np.zeros(3) if v is None else np.asarray(v, float) for v in value]
        for prop, vec in zip(props, to_vectors(np.array(rows))):
            setattr(obj, prop, vec)
        order = {k: i for i, k in enumerate(END_CONDITIONS)}
        for prop, row in zip(("StartCondition", "EndCondition"), rows):
            if np.linalg.norm(row) > 0 and order[getattr(obj, prop)] < order[kind]:
                setattr(obj, prop, kind)


@factory()
def make_fitted_curve(source=None, *, doc=None, name="FittedCurve", points=None, file=None,
                      **options):
    """Fitted curve object, built and valid (``NurbsError`` and no object on bad input).

    ``source``: a document object, ``(obj, ["Vertex1", ...])`` or a list of these;
    ``points``: (x, y, z) triples; ``file``: a CSV/TXT/XYZ path.  ``options``:
    ``tolerance``, ``degree``, ``parameterisation``, ``closed``, ``energy``
    (none/curvature/jerk), ``ends``, ``end_tangents``, ``end_curvatures``,
    ``parameters``, ``cross_check`` or property names.
    """
    from nurbs_wb.features.interpolated_curve import source_inputs
    return FittedCurve.create(doc, name, source_inputs(source, file, points), options)


def is_fitted_curve(obj):
    """True for an object made by :func:`make_fitted_curve`."""
    return has_proxy_type(obj, TYPE)

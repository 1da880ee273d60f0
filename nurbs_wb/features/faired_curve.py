"""Faired curve: *Fair* applied to an existing B-spline edge (docs/methods.md#fair-edge).

``Source`` links one edge (object + ``EdgeN``, or an object with one edge); its B-spline
(:func:`nurbs_wb.fc.fitting.bspline_of_edge`) is faired by
:func:`nurbs_wb.core.fair_curve.fair_curve`: the least energy (``Energy``) on the edge's knots
(``Refine`` extra knots per span) such that the original stays within ``Tolerance``, the ends
kept ``StartContinuity``/``EndContinuity`` (G0/G1/G2) with the original.  The energies before
and after are outputs; an original with corners (a polyline) has none before (``inf``: its
curvature is concentrated in the corners), which ``Summary`` says.
"""
from nurbs_wb.core import methods
from nurbs_wb.core.fair_curve import CONTINUITIES
from nurbs_wb.features.base import FeatureProxy, factory, has_proxy_type
from nurbs_wb.fc.convert import curve_to_part
from nurbs_wb.fc.links import link_sub

TYPE = "NurbsWB::FairedCurve"
ENERGIES = methods.ids("energy", "approx")
OUTPUTS = ("NumberOfPoles", "MaxDeviation", "BendingBefore", "BendingAfter",
           "VariationBefore", "VariationAfter", "Summary", "Warnings")

PROPERTIES = (
    ("App::PropertyLinkSub", "Source", "Source",
     "The B-spline edge to fair (object + EdgeN, an object with one edge, or a wire of "
     "several edges, joined)"),
    ("App::PropertyFloat", "Tolerance", "Fair",
     "Largest distance allowed between the original curve and the faired one"),
    ("App::PropertyEnumeration", "Energy", "Fair",
     "Energy made least: " + methods.choices_words("energy", "approx")),
    ("App::PropertyEnumeration", "StartContinuity", "Fair",
     "Kept at the start: G0 = point, G1 = and tangent, G2 = and curvature"),
    ("App::PropertyEnumeration", "EndContinuity", "Fair",
     "Kept at the end: G0 = point, G1 = and tangent, G2 = and curvature"),
    ("App::PropertyIntegerConstraint", "Refine", "Fair",
     "Knots inserted in every span of the original (more freedom, more poles); for an "
     "original with corners (a polyline), in every span of the tolerance fit it is faired "
     "on"),
    ("App::PropertyInteger", "NumberOfPoles", "Result", "Poles of the faired curve"),
    ("App::PropertyFloat", "MaxDeviation", "Result",
     "Largest distance of the original (4000 points or more) to the faired curve"),
    ("App::PropertyFloat", "BendingBefore", "Result",
     "Bending energy of the original (inf for an original with corners, e.g. a polyline: "
     "its curvature is concentrated there)"),
    ("App::PropertyFloat", "BendingAfter", "Result", "Bending energy of the faired curve"),
    ("App::PropertyFloat", "VariationBefore", "Result",
     "Curvature variation of the original (inf for an original with corners)"),
    ("App::PropertyFloat", "VariationAfter", "Result",
     "Curvature variation of the faired curve"),
    ("App::PropertyString", "Summary", "Result", "One-line summary"),
    ("App::PropertyStringList", "Warnings", "Result", "What fairing had to adjust"),
)
DEFAULTS = dict(Tolerance=0.01, Energy="jerk", StartContinuity="G2", EndContinuity="G2",
                Refine=(0, 0, 3, 1))
METHOD_PROPERTIES = {"Energy": "energy"}
ENUMERATIONS = {"Energy": ENERGIES, "StartContinuity": CONTINUITIES,
                "EndContinuity": CONTINUITIES}
KEYWORDS = {"tolerance": "Tolerance", "energy": "Energy", "refine": "Refine"}


def build_fair(obj):
    """The linked edge's B-spline, faired -> ``(curve, FairRecord)``."""
    from nurbs_wb.core.fair_curve import fair_curve
    from nurbs_wb.fc.fitting import bspline_to_fair
    src = obj.Source
    original = bspline_to_fair(src[0] if src else None, src[1] if src else None)
    return fair_curve(original, obj.Tolerance,
                      continuity=(str(obj.StartContinuity), str(obj.EndContinuity)),
                      energy=str(obj.Energy), refine=int(obj.Refine))


class FairedCurve(FeatureProxy):
    """Proxy of the faired curve (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_fitted_curve", "ViewProviderFairedCurve", ())
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    KEYWORDS = KEYWORDS

    build = staticmethod(build_fair)

    def assign(self, obj, result):
        curve, rec = result
        obj.Shape = curve_to_part(curve).toShape()
        obj.NumberOfPoles = int(rec.n_poles)
        obj.MaxDeviation = float(rec.max_deviation)
        obj.BendingBefore, obj.BendingAfter = float(rec.before.bending), float(
            rec.after.bending)
        obj.VariationBefore, obj.VariationAfter = float(rec.before.variation), float(
            rec.after.variation)
        obj.Summary = rec.summary()
        obj.Warnings = [str(w) for w in rec.warnings]

    def option_continuity(self, obj, value):
        start, end = (value, value) if isinstance(value, str) else value
        obj.StartContinuity, obj.EndContinuity = str(start), str(end)


@factory()
def make_faired_curve(source=None, *, doc=None, name="FairedCurve", **options):
    """Faired curve of an edge, built and valid (``NurbsError`` and no object on bad input).

    ``source``: an object with one edge, or ``(obj, "EdgeN")``; ``options``:
    ``tolerance``, ``continuity`` (G0/G1/G2 or a pair), ``energy`` (jerk/curvature),
    ``refine`` or property names.
    """
    def inputs(obj):
        obj.Source = link_sub(source)
    return FairedCurve.create(doc, name, inputs, options)


def is_faired_curve(obj):
    """True for an object made by :func:`make_faired_curve`."""
    return has_proxy_type(obj, TYPE)


__all__ = ["FairedCurve", "make_faired_curve", "is_faired_curve"]

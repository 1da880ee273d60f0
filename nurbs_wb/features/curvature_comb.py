"""Curvature comb: a parametric display object (``App::FeaturePython``, no shape).

It links edges or faces of a source object; on recompute it samples them
(:mod:`nurbs_wb.fc.comb_data`) and stores the comb as properties (``CombPoints``,
``CombTips``, ``CombCounts``), which the view provider
(:mod:`nurbs_wb.gui.vp_curvature_comb`) draws with Coin nodes.  The link makes the comb
recompute whenever its source changes.
"""
import FreeCAD

from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, attach_view_provider, add_feature, add_properties
from nurbs_wb.fc import comb_data
from nurbs_wb.fc.convert import to_vectors

OUTPUTS = ("MaxCurvature", "CombPoints", "CombTips", "CombCounts")


PROPERTIES = (
    ("App::PropertyLinkSub", "Source", "Comb",
     "Edges or faces whose curvature is shown"),
    ("App::PropertyFloat", "Scale", "Comb",
     "Tooth length per unit curvature (negative flips the teeth)"),
    ("App::PropertyIntegerConstraint", "Density", "Comb",
     "Samples per edge (or per iso-curve)"),
    ("App::PropertyIntegerConstraint", "IsoCurves", "Comb",
     "Iso-curves per direction for faces"),
    ("App::PropertyFloat", "MaxCurvature", "Result",
     "Largest curvature found on the source"),
    ("App::PropertyVectorList", "CombPoints", "Result",
     "Sample points on the source (all curves stacked)"),
    ("App::PropertyVectorList", "CombTips", "Result", "Tooth tips"),
    ("App::PropertyIntegerList", "CombCounts", "Result",
     "Number of samples of each combed curve"),
)


class CurvatureComb(FeatureProxy):
    """Proxy of the curvature comb display object."""

    VIEW_PROVIDER = ("nurbs_wb.gui.vp_curvature_comb", "ViewProviderCurvatureComb", ())

    def __init__(self, obj):
        add_properties(obj, PROPERTIES, OUTPUTS)
        obj.Scale = 1.0
        obj.Density = (100, 2, 10000, 10)
        obj.IsoCurves = (5, 1, 100, 1)
        for name in ("CombPoints", "CombTips", "CombCounts"):
            obj.setEditorMode(name, 2)
        obj.Proxy = self

    def source_shapes(self, obj):
        """The linked sub-shapes (global placement applied), or the whole shape."""
        if obj.Source is None:
            raise InputError("the curvature comb has no source: link an edge or a face")
        src, subs = obj.Source
        subs = [s for s in (subs or []) if s]
        if not subs:
            shape = getattr(src, "Shape", None)
            if shape is None or shape.isNull():
                raise InputError("the comb's source %s has no shape" % src.Label)
            return [shape]
        return [src.getSubObject(s) for s in subs]

    def execute(self, obj):
        shapes = self.source_shapes(obj)
        comb = comb_data.shape_comb(shapes, obj.Density, obj.Scale, obj.IsoCurves)
        obj.MaxCurvature = comb.max_curvature
        obj.CombPoints = to_vectors(comb.points)
        obj.CombTips = to_vectors(comb.tips)
        obj.CombCounts = [int(n) for n in comb.counts]


def make_curvature_comb(source_obj, sub_elements=None, scale=None, density=100,
                        iso_curves=5, doc=None):
    """Create a curvature comb on ``source_obj`` (its ``sub_elements``, e.g. ``["Edge1"]``;
    None = the whole shape).  ``scale=None`` picks one that makes the longest tooth 20 % of
    the source's size."""
    doc = doc or FreeCAD.ActiveDocument
    if doc is None:
        raise InputError("no active document: open or create one first")
    if isinstance(sub_elements, str):
        sub_elements = [sub_elements]
    subs = list(sub_elements or [])
    obj = add_feature(doc, CurvatureComb, "CurvatureComb", "App::FeaturePython")
    obj.Source = (source_obj, subs)
    obj.Density = max(2, int(density))
    obj.IsoCurves = max(1, int(iso_curves))
    if scale is None:
        shapes = obj.Proxy.source_shapes(obj)
        unit = comb_data.shape_comb(shapes, obj.Density, 1.0, obj.IsoCurves)
        scale = comb_data.auto_scale(shapes, unit)
    obj.Scale = float(scale)
    obj.Label = "Comb_" + source_obj.Label
    attach_view_provider(obj)
    obj.recompute()
    return obj


def find_combs(source_obj, sub_elements=None, doc=None):
    """Existing combs linking ``source_obj`` (with exactly ``sub_elements`` if given)."""
    doc = doc or source_obj.Document
    out = []
    for o in doc.Objects:
        if isinstance(getattr(o, "Proxy", None), CurvatureComb) and o.Source:
            src, subs = o.Source
            if src == source_obj and (sub_elements is None
                                      or sorted(subs or []) == sorted(sub_elements)):
                out.append(o)
    return out

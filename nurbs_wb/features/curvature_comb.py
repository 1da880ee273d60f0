"""Curvature comb: a parametric display object (``App::FeaturePython``, no shape).

It links edges or faces of a source object; on recompute it samples them
(:mod:`nurbs_wb.fc.comb_data`) and stores the comb as properties (``CombPoints``,
``CombTips``, ``CombCounts``), which the view provider
(:mod:`nurbs_wb.gui.vp_curvature_comb`) draws with Coin nodes.  The link makes the comb
recompute whenever its source changes.
"""
from nurbs_wb.errors import InputError, deprecated
from nurbs_wb.features.base import FeatureProxy, factory
from nurbs_wb.fc import comb_data
from nurbs_wb.fc.links import link_sub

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
    ("App::PropertyVectorList", "CombTips", "Result",
     "Tooth tips"),
    ("App::PropertyIntegerList", "CombCounts", "Result",
     "Number of samples of each combed curve"),
)


DEFAULTS = dict(Scale=1.0, Density=(100, 2, 10000, 10), IsoCurves=(5, 1, 100, 1))
KEYWORDS = {"scale": "Scale", "density": "Density", "iso_curves": "IsoCurves"}


class CurvatureComb(FeatureProxy):
    """Proxy of the curvature comb display object."""

    TYPE_ID = "App::FeaturePython"
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_curvature_comb", "ViewProviderCurvatureComb", ())
    PROPERTIES, OUTPUTS, DEFAULTS, KEYWORDS = PROPERTIES, OUTPUTS, DEFAULTS, KEYWORDS
    HIDDEN = ("CombPoints", "CombTips", "CombCounts")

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

    DISPLAY_PROPERTIES = ("Scale",)

    def build(self, obj):
        return comb_data.shape_comb(self.source_shapes(obj), obj.Density, obj.Scale,
                                    obj.IsoCurves)

    def assign(self, obj, comb):
        self.write_outputs(obj, dict(
            MaxCurvature=comb.max_curvature, CombPoints=comb.points, CombTips=comb.tips,
            CombCounts=[int(n) for n in comb.counts]))

    def show(self, obj, comb):
        """A new ``Scale`` only moves the tooth tips (no sampling)."""
        comb.rescale(obj.Scale)
        self.write_outputs(obj, dict(CombTips=comb.tips))


@factory(legacy=("source", "sub_elements", "scale", "density", "iso_curves", "doc"))
def make_curvature_comb(source=None, *, doc=None, name="CurvatureComb", scale=None,
                        density=100, iso_curves=5, sub_elements=None, **options):
    """Create a curvature comb on ``source``: an object (its whole shape) or
    ``(obj, ["Edge1", ...])``.  ``scale=None`` picks one that makes the longest tooth 20 %
    of the source's size."""
    if sub_elements is not None:
        deprecated("make_curvature_comb(): give source=(obj, %r) instead of sub_elements="
                   % (sub_elements,), stacklevel=4)
        source = (source, sub_elements)
    link = link_sub(source, "curvature comb")
    if link is None:
        raise InputError("the curvature comb has no source: link an edge or a face")
    source_obj = link[0]

    def inputs(obj):
        obj.Source = link
        obj.Density = max(2, int(density))
        obj.IsoCurves = max(1, int(iso_curves))
        obj.Scale = float(auto_scale(obj) if scale is None else scale)
    return CurvatureComb.create(doc or source_obj.Document, name, inputs, options,
                                label="Comb_" + source_obj.Label)


def auto_scale(obj):
    """The comb scale that makes the longest tooth of ``obj``'s source 20 % of its size."""
    shapes = obj.Proxy.source_shapes(obj)
    unit = comb_data.shape_comb(shapes, obj.Density, 1.0, obj.IsoCurves)
    return comb_data.auto_scale(shapes, unit)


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

"""Section surface: a parametric ``Part::FeaturePython`` through ordered section curves
(docs/methods.md#surface-sections).

``Sections`` (``App::PropertyLinkSubList``): sketches, wires or edges, in order (a whole
object is one section, its edges joined; named edges are one section each).  ``StartFace``
/ ``EndFace``: optional neighbouring faces along the first / last section; the surface then
leaves them tangentially (cross directions in their tangent planes, magnitudes by
``Magnitudes``).  The options are the core's
(:func:`nurbs_wb.core.skinning.skin_sections`) plus Loft's: ``Closed`` (periodic across
the sections), ``Ruled``, ``Solid``, ``Seam`` (lining up closed sections).  A W
parameterisation undefined between some sections uses the W0RP fallback there, listed in
``FallbackSegments`` (docs/methods.md#decision-w-fallback), unless ``Strict`` is set.

Outputs (read-only): the parameters across the sections, knots, pole counts, the sections'
largest distance to the surface measured by OCC on their iso-curves
(docs/methods.md#decision-iso-curve-check), the normal angle to the
neighbouring faces, which sections were reversed or re-seamed, warnings.  Bad input raises
a ``NurbsError``: the object keeps its last good shape.
"""
from nurbs_wb.core import methods
from nurbs_wb.core.skinning import SEAM_MODES, skin_sections
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, has_proxy_type
from nurbs_wb.fc.curve_checks import edge_samples, iso_curve_deviations, size_of
from nurbs_wb.fc.curve_inputs import curves_from_links
from nurbs_wb.fc.links import link_sub, link_sub_list
from nurbs_wb.fc.neighbour_faces import cross_tangents, linked_face, normal_angles
from nurbs_wb.fc.surface_shapes import solid_shape, surface_face

TYPE = "NurbsWB::SectionSurface"
#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods` (scope surface)
METHOD_KINDS = {"Parameterisation": "param", "Magnitudes": "mag", "Knots": "knots",
                "TangentMethod": "tangent"}
#: points per neighbour edge at which the normal angle is measured
ANGLE_SAMPLES = 41

PROPERTIES = (
    ("App::PropertyLinkSubList", "Sections", "Source",
     "Section curves in order: sketches, wires (edges joined) or single edges"),
    ("App::PropertyLinkSub", "StartFace", "Source",
     "Optional face along the first section: the surface leaves it tangentially"),
    ("App::PropertyLinkSub", "EndFace", "Source",
     "Optional face along the last section: the surface meets it tangentially"),
    ("App::PropertyEnumeration", "Parameterisation", "Across sections",
     "Parameterisation of the pole columns across the sections, averaged; "
     "Custom = CustomParameters: " + methods.choices_words("param", "surface")),
    ("App::PropertyEnumeration", "Magnitudes", "Across sections",
     "End-derivative magnitudes across the sections (constrained interpolation): "
     + methods.choices_words("mag", "surface")),
    ("App::PropertyEnumeration", "Knots", "Across sections",
     "Knot rule across the sections: " + methods.choices_words("knots", "surface")),
    ("App::PropertyIntegerConstraint", "Degree", "Across sections",
     "Degree across the sections (lowered to what the number of sections allows)"),
    ("App::PropertyBool", "Constrained", "Across sections",
     "End derivatives across the sections (constrained interpolation); off = unconstrained"),
    ("App::PropertyEnumeration", "TangentMethod", "Across sections",
     "Tangent estimate of the pole columns (W methods and end directions): "
     + methods.choices_words("tangent", "surface")),
    ("App::PropertyFloatList", "CustomParameters", "Across sections",
     "Parameters for Parameterisation = Custom (one per section, +1 when Closed)"),
    ("App::PropertyBool", "Strict", "Across sections",
     "Refuse a W parameterisation that is undefined between some sections; off (default): "
     "those segments use W0RP magnitudes, listed in FallbackSegments "
     "(docs/methods.md#decision-w-fallback)"),
    ("App::PropertyBool", "Closed", "Loft options",
     "Periodic across the sections: the last section joins the first"),
    ("App::PropertyBool", "Ruled", "Loft options", "Straight (degree 1) between sections"),
    ("App::PropertyBool", "Solid", "Loft options",
     "Make a solid (closed sections; planar end sections get caps)"),
    ("App::PropertyEnumeration", "Seam", "Loft options",
     "Closed sections: nearest = turn them the same way and cut each at its corner/point "
     "nearest the previous section's start; none = as given"),
    ("App::PropertyFloatList", "Parameters", "Results", "Parameters of the sections (u)"),
    ("App::PropertyFloatList", "KnotsU", "Results", "Flat knot vector across the sections"),
    ("App::PropertyFloatList", "KnotsV", "Results", "Flat knot vector along the sections"),
    ("App::PropertyInteger", "PolesU", "Results", "Poles across the sections"),
    ("App::PropertyInteger", "PolesV", "Results", "Poles along the sections"),
    ("App::PropertyInteger", "DegreeUsed", "Results", "Degree across the sections used"),
    ("App::PropertyDistance", "SectionDeviation", "Results",
     "Largest distance from the sections to the surface: 60 points of each section "
     "projected by OCC onto the surface's iso-curve at the section's parameter"),
    ("App::PropertyFloat", "SectionRelative", "Results",
     "SectionDeviation divided by the sections' size"),
    ("App::PropertyAngle", "StartAngle", "Results",
     "Largest normal angle to StartFace along the first section (deg; -1 without a face)"),
    ("App::PropertyAngle", "EndAngle", "Results",
     "Largest normal angle to EndFace along the last section (deg; -1 without a face)"),
    ("App::PropertyIntegerList", "ReversedSections", "Results",
     "Sections turned round to run like the previous one"),
    ("App::PropertyIntegerList", "ReseamedSections", "Results",
     "Closed sections cut again near the previous one's start"),
    ("App::PropertyStringList", "Warnings", "Results", "Warnings of the last build"),
    ("App::PropertyStringList", "FallbackSegments", "Results",
     "Segments across the sections (counted from 1) where the parameterisation was undefined "
     "and W0RP magnitudes were used (empty: none; Strict refuses instead)"),
)
OUTPUTS = ("Parameters", "KnotsU", "KnotsV", "PolesU", "PolesV", "DegreeUsed",
           "SectionDeviation", "SectionRelative", "StartAngle", "EndAngle", "ReversedSections",
           "ReseamedSections", "Warnings", "FallbackSegments")
DEFAULTS = dict(Parameterisation="W1", Magnitudes="FO", Knots="natural", Degree=(3, 1, 25, 1),
                Constrained=True, TangentMethod="circle", Closed=False, Ruled=False,
                Solid=False, Seam="nearest", StartAngle=-1.0, EndAngle=-1.0, Strict=False)
ENUMERATIONS = dict({prop: methods.ids(kind, "surface") for prop, kind in METHOD_KINDS.items()},
                    Seam=SEAM_MODES)
RENAMED_VALUES = {prop: methods.renamed_ids(kind) for prop, kind in METHOD_KINDS.items()}
KEYWORDS = {"parameterisation": "Parameterisation", "magnitudes": "Magnitudes",
            "knots": "Knots", "degree": "Degree", "constrained": "Constrained",
            "tangent_method": "TangentMethod", "closed": "Closed", "ruled": "Ruled",
            "solid": "Solid", "seam": "Seam", "strict": "Strict"}


class SectionResult:
    """Everything one recompute produces (assigned in one go)."""

    def __init__(self, shape, surface, record, deviation, relative, angles, warnings):
        self.shape, self.surface, self.record = shape, surface, record
        self.deviation, self.relative, self.angles = deviation, relative, angles
        self.warnings = warnings


def method_keywords(obj):
    """The ``skin_sections`` keywords described by the object's properties."""
    kw = dict(parameterisation=str(obj.Parameterisation), magnitudes=str(obj.Magnitudes),
              knots=str(obj.Knots), degree=int(obj.Degree), constrained=bool(obj.Constrained),
              closed=bool(obj.Closed), ruled=bool(obj.Ruled), seam=str(obj.Seam),
              tangent_method=str(obj.TangentMethod), strict=bool(obj.Strict))
    if kw["parameterisation"] == "Custom":
        if not len(obj.CustomParameters):
            raise InputError("Parameterisation is Custom: give CustomParameters (one per "
                             "section, one more when Closed)")
        kw["parameters"] = list(obj.CustomParameters)
    return kw


def build_section_surface(obj):
    """Read the sections, skin them, check with OCC -> :class:`SectionResult`."""
    sections = curves_from_links(obj.Sections, "section")
    if len(sections) < 2:
        raise InputError("a section surface needs at least 2 sections: link sketches, wires "
                         "or edges in order (Sections)")
    faces = {end: linked_face(getattr(obj, prop), end)
             for end, prop in (("start", "StartFace"), ("end", "EndFace"))}
    kw = method_keywords(obj)
    for end, face in faces.items():
        if face is not None:
            kw["%s_tangents" % end] = cross_tangents(face)
    surface, record = skin_sections([c for c, _ in sections], **kw)
    part, face = surface_face(surface)
    shape = solid_shape(face, record) if obj.Solid else face
    curves = [c for c, _ in sections]
    dev = iso_curve_deviations(part, curves, record.parameters, "u")   # section k: u = s_k
    size = max(size_of(curves), 1e-300)
    angles = {}
    for end, neighbour in faces.items():
        if neighbour is not None:
            edge = record.sections[0 if end == "start" else -1]
            angles[end] = float(normal_angles(face, neighbour,
                                              edge_samples(edge, ANGLE_SAMPLES)).max())
    return SectionResult(shape, surface, record, float(dev.max()), float(dev.max() / size),
                         angles, list(record.warnings))


def assign_section_surface(obj, r):
    rec = r.record
    obj.Shape = r.shape
    obj.Parameters = [float(x) for x in rec.parameters]
    obj.KnotsU = [float(x) for x in rec.knots_u]
    obj.KnotsV = [float(x) for x in rec.knots_v]
    obj.PolesU, obj.PolesV = int(rec.n_poles[0]), int(rec.n_poles[1])
    obj.DegreeUsed = int(rec.degree)
    obj.SectionDeviation, obj.SectionRelative = r.deviation, r.relative
    obj.StartAngle = r.angles.get("start", -1.0)
    obj.EndAngle = r.angles.get("end", -1.0)
    obj.ReversedSections = [k for k, f in enumerate(rec.reversed_sections) if f]
    obj.ReseamedSections = [k for k, s in enumerate(rec.seam_parameters) if s is not None]
    obj.Warnings = [str(w) for w in r.warnings]
    obj.FallbackSegments = ["sections %d-%d" % (k + 1, k + 2) for k in rec.fallback_segments]


class SectionSurface(FeatureProxy):
    """Proxy of the section surface (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_curve_surfaces", "ViewProviderSectionSurface", ())
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    RENAMED_VALUES, KEYWORDS = RENAMED_VALUES, KEYWORDS
    PREFERENCES = {"Parameterisation": "Parameterisation", "Magnitudes": "Magnitudes",
                   "Knots": "Knots"}

    build, assign = staticmethod(build_section_surface), staticmethod(assign_section_surface)

    def option_parameters(self, obj, value):
        """``parameters=[...]``: Custom parameters across the sections."""
        obj.CustomParameters = [float(x) for x in value]
        obj.Parameterisation = "Custom"

    def option_start_face(self, obj, value):
        """``start_face=(obj, "FaceN")``: the neighbour along the first section."""
        obj.StartFace = link_sub(value, "start face")

    def option_end_face(self, obj, value):
        """``end_face=(obj, "FaceN")``: the neighbour along the last section."""
        obj.EndFace = link_sub(value, "end face")


@factory()
def make_section_surface(source=None, *, doc=None, name="SectionSurface", **options):
    """Create a section surface through ``source`` (sketches, wires or edges in order);
    returns it, built and valid.  ``options``: core keywords of
    :func:`~nurbs_wb.core.skinning.skin_sections` (``parameterisation``, ``magnitudes``,
    ``knots``, ``degree``, ``constrained``, ``closed``, ``ruled``, ``seam``,
    ``tangent_method``, ``parameters``, ``strict``), ``solid``, ``start_face``/``end_face``
    (links to neighbouring faces) or property names.  On bad input a ``NurbsError`` is raised and no
    object is left in the document."""
    def inputs(obj):
        obj.Sections = link_sub_list(source)
    return SectionSurface.create(doc, name, inputs, options)


def is_section_surface(obj):
    """True for an object made by :func:`make_section_surface`."""
    return has_proxy_type(obj, TYPE)


__all__ = ["SectionSurface", "make_section_surface", "build_section_surface",
           "is_section_surface"]

"""Face analysis: a parametric display object (``App::FeaturePython``, no shape) colouring
faces by their Gaussian, mean or largest absolute curvature, by their deviation from a
reference, or with zebra stripes (docs/methods.md#analysis-curvature,
docs/methods.md#analysis-maps, docs/methods.md#analysis-zebra).

It links faces (or whole objects) of any Part shape; on recompute
:func:`nurbs_wb.fc.face_analysis.analyse_faces` triangulates them and evaluates the map
exactly at the vertices; the triangulation, colours or stripe coordinates and the legend's
range are stored as properties, which the view provider
(:mod:`nurbs_wb.gui.vp_face_analysis`) draws with Coin nodes.  The links make it recompute
whenever its faces or its reference change.
"""
import numpy as np

from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, finite_or_minus_one
from nurbs_wb.fc.convert import to_array, to_vectors
from nurbs_wb.fc.face_analysis import MODES, analyse_faces, shape_faces
from nurbs_wb.fc.links import grouped_links, link_entries, link_sub_list

SCHEMES = ("Rainbow", "Diverging")

OUTPUTS = ("Minimum", "Maximum", "UsedMin", "UsedMax", "Vertices", "Warnings", "MeshPoints",
           "MeshTriangles", "MeshNormals", "VertexColours", "ZebraCoordinates",
           "MarkerPoints", "MarkerColours")
HIDDEN = ("MeshPoints", "MeshTriangles", "MeshNormals", "VertexColours", "ZebraCoordinates",
          "MarkerPoints", "MarkerColours")

PROPERTIES = (
    ("App::PropertyLinkSubList", "Source", "Analysis",
     "Faces to analyse (FaceN, or whole objects: all their faces)"),
    ("App::PropertyEnumeration", "Mode", "Analysis",
     "Gaussian / mean / largest absolute curvature, deviation from the Reference, or zebra "
     "stripes"),
    ("App::PropertyLinkSubList", "Reference", "Analysis",
     "Deviation: reference faces (signed distance along the normal), or vertices / a "
     "points object (distance of each point to the faces)"),
    ("App::PropertyEnumeration", "ColourScheme", "Range",
     "Rainbow (blue to red) or Diverging (blue, white, red: for signed values)"),
    ("App::PropertyBool", "AutoRange", "Range",
     "Range from the values (else from RangeMin to RangeMax)"),
    ("App::PropertyFloat", "RangeMin", "Range", "Lower end of the colour range"),
    ("App::PropertyFloat", "RangeMax", "Range", "Upper end of the colour range"),
    ("App::PropertyBool", "SymmetricRange", "Range",
     "Automatic range centred on 0 (as far below 0 as above)"),
    ("App::PropertyFloat", "ClipPercent", "Range",
     "Automatic range: percentage of values ignored at each end (spikes at poles)"),
    ("App::PropertyInteger", "Stripes", "Zebra", "Black and white stripe pairs per 180°"),
    ("App::PropertyVector", "StripeAxis", "Zebra", "Direction of the light tubes"),
    ("App::PropertyVector", "EyeDirection", "Zebra", "Direction towards the eye"),
    ("App::PropertyFloat", "Deflection", "Display",
     "Triangulation deflection (0 means 0.2 % of the faces' size)"),
    ("App::PropertyBool", "ShowLegend", "Display", "Draw the colour bar beside the faces"),
    ("App::PropertyFloat", "Minimum", "Result", "Smallest value on the faces"),
    ("App::PropertyFloat", "Maximum", "Result", "Largest value on the faces"),
    ("App::PropertyFloat", "UsedMin", "Result", "Lower end of the range shown"),
    ("App::PropertyFloat", "UsedMax", "Result", "Upper end of the range shown"),
    ("App::PropertyInteger", "Vertices", "Result", "Vertices of the triangulation"),
    ("App::PropertyStringList", "Warnings", "Result", "Notes from the analysis"),
    ("App::PropertyVectorList", "MeshPoints", "Result", "Triangulation vertices"),
    ("App::PropertyIntegerList", "MeshTriangles", "Result", "Vertex indices, 3 per triangle"),
    ("App::PropertyVectorList", "MeshNormals", "Result", "Unit normals at the vertices"),
    ("App::PropertyColorList", "VertexColours", "Result", "Colour of each vertex"),
    ("App::PropertyFloatList", "ZebraCoordinates", "Result", "Stripe coordinate per vertex"),
    ("App::PropertyVectorList", "MarkerPoints", "Result", "Reference points (deviation)"),
    ("App::PropertyColorList", "MarkerColours", "Result", "Colour of each reference point"),
)

DEFAULTS = dict(Mode="Gaussian curvature", ColourScheme="Rainbow", AutoRange=True,
                RangeMin=-1.0, RangeMax=1.0, SymmetricRange=False, ClipPercent=0.0,
                Stripes=12, StripeAxis=(1.0, 0.0, 0.0), EyeDirection=(0.0, 0.0, 1.0),
                Deflection=0.0, ShowLegend=True)
ENUMERATIONS = {"Mode": MODES, "ColourScheme": SCHEMES}
KEYWORDS = {"mode": "Mode", "scheme": "ColourScheme", "stripes": "Stripes",
            "deflection": "Deflection", "clip": "ClipPercent"}


def _reference(links):
    """``(faces, points)`` of the Reference links: faces, or vertices / point objects."""
    from nurbs_wb.fc.points import points_from_links
    faces, point_links = [], []
    for obj, subs in link_entries(links or []):
        if any(s.startswith("Face") for s in subs) or (
                not subs and getattr(getattr(obj, "Shape", None), "Faces", None)):
            faces.extend(shape_faces([(obj, tuple(subs))]))
        else:
            point_links.append((obj, tuple(subs)))
    points = to_array(points_from_links(point_links)) if point_links else None
    return faces, points


class FaceAnalysis(FeatureProxy):
    """Proxy of the face analysis (never rename: files store this class path)."""

    Type = "NurbsFaceAnalysis"
    TYPE_ID = "App::FeaturePython"
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_face_analysis", "ViewProviderFaceAnalysis", ())
    PROPERTIES, OUTPUTS, HIDDEN, DEFAULTS = PROPERTIES, OUTPUTS, HIDDEN, DEFAULTS
    ENUMERATIONS, KEYWORDS = ENUMERATIONS, KEYWORDS

    def build(self, obj):
        faces = shape_faces(obj.Source)
        ref_faces, ref_points = _reference(obj.Reference) if obj.Mode == "Deviation" else ((),
                                                                                           None)
        auto = bool(obj.AutoRange)
        if not auto and not obj.RangeMax > obj.RangeMin:
            raise InputError("RangeMax (%g) must be greater than RangeMin (%g)"
                             % (obj.RangeMax, obj.RangeMin))
        if obj.Stripes < 1:
            raise InputError("Stripes must be at least 1 (got %d)" % obj.Stripes)
        return analyse_faces(
            faces, obj.Mode, reference_faces=ref_faces, reference_points=ref_points,
            deflection=obj.Deflection if obj.Deflection > 0 else None,
            scheme=obj.ColourScheme.lower(), vmin=None if auto else obj.RangeMin,
            vmax=None if auto else obj.RangeMax, symmetric=bool(obj.SymmetricRange),
            clip=float(obj.ClipPercent), stripes=int(obj.Stripes),
            axis=to_array([obj.StripeAxis])[0], eye=to_array([obj.EyeDirection])[0])

    def assign(self, obj, rec):
        obj.Minimum = finite_or_minus_one(rec.minimum)
        obj.Maximum = finite_or_minus_one(rec.maximum)
        obj.UsedMin, obj.UsedMax = float(rec.lo), float(rec.hi)
        obj.Vertices = len(rec.points)
        obj.Warnings = list(rec.warnings)
        obj.MeshPoints = to_vectors(rec.points)
        obj.MeshTriangles = [int(i) for i in rec.triangles.ravel()]
        obj.MeshNormals = to_vectors(np.nan_to_num(rec.normals))
        obj.VertexColours = ([] if rec.colours is None
                             else [tuple(float(c) for c in rgb) for rgb in rec.colours])
        obj.ZebraCoordinates = [] if rec.zebra is None else [float(z) for z in rec.zebra]
        if rec.markers is not None:
            from nurbs_wb.core.analysis_maps import colours
            obj.MarkerPoints = to_vectors(rec.markers)
            obj.MarkerColours = [tuple(float(c) for c in rgb) for rgb in
                                 colours(rec.marker_values, rec.lo, rec.hi,
                                         obj.ColourScheme.lower())]
        else:
            obj.MarkerPoints, obj.MarkerColours = [], []


@factory()
def make_face_analysis(source=None, *, doc=None, name="FaceAnalysis", reference=None,
                       **options):
    """Analysis of the faces ``source`` (``[(obj, "FaceN"), ...]`` or objects) with
    ``mode=`` one of :data:`nurbs_wb.fc.face_analysis.MODES` and any other property as a
    keyword; ``reference``: faces or points for the deviation.  Bad input raises a
    ``NurbsError`` and leaves no object."""
    def inputs(obj):
        obj.Source = link_sub_list(grouped_links(source))
        if reference:
            obj.Reference = link_sub_list(grouped_links(reference))
    return FaceAnalysis.create(doc, name, inputs, options)


def is_face_analysis(obj):
    return isinstance(getattr(obj, "Proxy", None), FaceAnalysis)

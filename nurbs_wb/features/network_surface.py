"""Network surface: a parametric ``Part::FeaturePython`` through a network of u- and
v-curves, Gordon's Boolean sum (docs/methods.md#surface-network).

``UCurves`` / ``VCurves`` (``App::PropertyLinkSubList``): sketches, wires or edges, any order
and direction; every u-curve must cross every v-curve once (within ``Tolerance``).  The
options are the core's (:func:`nurbs_wb.core.network.network_surface`): how the crossing
parameters are chosen (``Parameterisation``: the curves' own or any curve
parameterisation of the crossing points), how curves are moved to them
(``Reparameterisation``: smooth C1 or linear C0,
docs/methods.md#decision-network-compatibility), knots and degree across the curves.  A W
parameterisation undefined between some crossings uses the W0RP fallback there, listed in
``FallbackSegments`` (docs/methods.md#decision-w-fallback), unless ``Strict`` is set.

Outputs (read-only): the crossing parameters, knots and pole counts, the largest gap
between crossing curves, the curves' largest distance to the surface measured by OCC
on their iso-curves (docs/methods.md#decision-iso-curve-check), how many curves were reparameterised, warnings.  Bad input (curves that do not
meet, meet twice or are out of order) raises a ``NurbsError`` naming the curves.
"""
from nurbs_wb.core import methods
from nurbs_wb.core.network import CURVES, REPARAMETERISATIONS, network_surface
from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, has_proxy_type
from nurbs_wb.fc.curve_checks import edge_samples, iso_curve_deviations, size_of
from nurbs_wb.fc.curve_inputs import curves_from_links
from nurbs_wb.fc.links import link_entries, link_sub_list
from nurbs_wb.fc.neighbour_faces import (cross_tangents, face_along, linked_face,
                                         normal_angles)
from nurbs_wb.fc.surface_shapes import surface_face

TYPE = "NurbsWB::NetworkSurface"
#: points along a boundary curve at which the normal angle to its face is measured
ANGLE_SAMPLES = 41
#: the curves' own crossing parameters, or any surface parameterisation of the registry
NETWORK_PARAMETERISATIONS = (CURVES,) + methods.ids("param", "surface")

PROPERTIES = (
    ("App::PropertyLinkSubList", "UCurves", "Source",
     "Curves of one direction (profiles): sketches, wires or edges, any order"),
    ("App::PropertyLinkSubList", "VCurves", "Source",
     "Curves of the other direction (guides), each crossing every u-curve once"),
    ("App::PropertyLinkSubList", "BoundaryFaces", "Source",
     "Optional faces (FaceN) along boundary curves (first/last u- or v-curve): the surface "
     "meets them tangentially (the curves crossing a boundary must leave its face "
     "tangentially too)"),
    ("App::PropertyEnumeration", "Parameterisation", "Network",
     "Crossing parameters: curves = the curves' own, averaged (nothing moved if they "
     "agree); or a parameterisation of the crossing points along each curve, averaged; "
     "Custom = CustomParametersU/V: " + methods.choices_words("param", "surface")),
    ("App::PropertyEnumeration", "Reparameterisation", "Network",
     "How curves are moved to the common crossing parameters (shape kept): smooth = C1 "
     "quadratic map (degree doubles); linear = piecewise linear (C0: creases possible)"),
    ("App::PropertyEnumeration", "Knots", "Network",
     "Knot rule across the curves: " + methods.choices_words("knots", "surface")),
    ("App::PropertyIntegerConstraint", "Degree", "Network",
     "Degree across the curves (lowered to the number of curves less one)"),
    ("App::PropertyFloat", "Tolerance", "Network",
     "Largest gap allowed between crossing curves (0 = 1e-7 of the network's size)"),
    ("App::PropertyFloatList", "CustomParametersU", "Network",
     "Crossing parameters of the v-curves along u (Custom; sorted order)"),
    ("App::PropertyFloatList", "CustomParametersV", "Network",
     "Crossing parameters of the u-curves along v (Custom; sorted order)"),
    ("App::PropertyBool", "Strict", "Network",
     "Refuse a W parameterisation that is undefined between some crossings; off (default): "
     "those segments use W0RP magnitudes, listed in FallbackSegments "
     "(docs/methods.md#decision-w-fallback)"),
    ("App::PropertyFloatList", "ParametersU", "Results", "u of the sorted v-curves"),
    ("App::PropertyFloatList", "ParametersV", "Results", "v of the sorted u-curves"),
    ("App::PropertyFloatList", "KnotsU", "Results", "Flat knot vector in u"),
    ("App::PropertyFloatList", "KnotsV", "Results", "Flat knot vector in v"),
    ("App::PropertyInteger", "PolesU", "Results", "Poles in u"),
    ("App::PropertyInteger", "PolesV", "Results", "Poles in v"),
    ("App::PropertyDistance", "MaxGap", "Results", "Largest distance between crossing curves"),
    ("App::PropertyDistance", "CurveDeviation", "Results",
     "Largest distance from the network curves to the surface: 60 points of each curve "
     "projected by OCC onto the surface's iso-curve at the curve's parameter"),
    ("App::PropertyFloat", "CurveRelative", "Results",
     "CurveDeviation divided by the network's size"),
    ("App::PropertyFloatList", "FaceAngles", "Results",
     "Largest normal angle to each boundary face along its curve (deg, OCC, 41 points)"),
    ("App::PropertyInteger", "Reparameterised", "Results",
     "Curves moved to the common crossing parameters"),
    ("App::PropertyStringList", "Warnings", "Results", "Warnings of the last build"),
    ("App::PropertyStringList", "FallbackSegments", "Results",
     "The curves between whose crossings the parameterisation was undefined and W0RP "
     "magnitudes were used (empty: none; Strict refuses instead)"),
)
OUTPUTS = ("ParametersU", "ParametersV", "KnotsU", "KnotsV", "PolesU", "PolesV", "MaxGap",
           "CurveDeviation", "CurveRelative", "FaceAngles", "Reparameterised", "Warnings",
           "FallbackSegments")
DEFAULTS = dict(Parameterisation=CURVES, Reparameterisation="smooth", Knots="natural",
                Degree=(3, 1, 25, 1), Tolerance=0.0, Strict=False)
ENUMERATIONS = {"Parameterisation": NETWORK_PARAMETERISATIONS,
                "Reparameterisation": REPARAMETERISATIONS,
                "Knots": methods.ids("knots", "surface")}
RENAMED_VALUES = {"Parameterisation": methods.renamed_ids("param"),
                  "Knots": methods.renamed_ids("knots")}
KEYWORDS = {"parameterisation": "Parameterisation", "reparameterisation": "Reparameterisation",
            "knots": "Knots", "degree": "Degree", "tolerance": "Tolerance", "strict": "Strict"}


def boundary_faces(links, u, v):
    """``[(("u" | "v", index), face, curve)]`` of the linked boundary faces, each along the
    network curve it touches (``u``, ``v``: ``[(curve, name)]``)."""
    curves = [c for c, _ in u + v]
    names = [n for _, n in u + v]
    out = []
    for obj, subs in link_entries(links):
        for sub in subs or [""]:
            face = linked_face((obj, [sub] if sub else []), "boundary")
            k = face_along(face, curves, names)
            key = ("u", k) if k < len(u) else ("v", k - len(u))
            out.append((key, face, curves[k]))
    if len({k for k, _, _ in out}) < len(out):
        raise InputError("two boundary faces lie along one curve; link one face per boundary")
    return out


class NetworkResult:
    """Everything one recompute produces (assigned in one go)."""

    def __init__(self, shape, surface, record, deviation, relative, face_angles):
        self.shape, self.surface, self.record = shape, surface, record
        self.deviation, self.relative, self.face_angles = deviation, relative, face_angles


def method_keywords(obj):
    """The ``network_surface`` keywords described by the object's properties."""
    kw = dict(parameterisation=str(obj.Parameterisation),
              reparameterisation=str(obj.Reparameterisation), knots=str(obj.Knots),
              degree=int(obj.Degree), strict=bool(obj.Strict))
    if obj.Tolerance < 0:
        raise InputError("Tolerance must be positive (or 0 for the default)")
    if obj.Tolerance > 0:
        kw["tolerance"] = float(obj.Tolerance)
    if kw["parameterisation"] == "Custom":
        if not (len(obj.CustomParametersU) and len(obj.CustomParametersV)):
            raise InputError("Parameterisation is Custom: give CustomParametersU (one per "
                             "v-curve) and CustomParametersV (one per u-curve)")
        kw["parameters"] = (list(obj.CustomParametersU), list(obj.CustomParametersV))
    return kw


def build_network_surface(obj):
    """Read the curves, build the Gordon surface, check with OCC -> :class:`NetworkResult`."""
    u = curves_from_links(obj.UCurves, "u-curve")
    v = curves_from_links(obj.VCurves, "v-curve")
    if len(u) < 2 or len(v) < 2:
        raise InputError("a network surface needs at least 2 u-curves and 2 v-curves (got %d "
                         "and %d): select at least 2 curves in each direction, each crossing "
                         "the curves of the other" % (len(u), len(v)))
    curves = [c for c, _ in u + v]
    faces = boundary_faces(obj.BoundaryFaces, u, v)
    surface, record = network_surface(
        [c for c, _ in u], [c for c, _ in v], names=([n for _, n in u], [n for _, n in v]),
        boundary_tangents={k: cross_tangents(f) for k, f, _ in faces}, **method_keywords(obj))
    part, face = surface_face(surface)
    # sorted u-curve k (input u_order[k]) lies at v = parameters_v[k], v-curves at u
    dev = float(max(iso_curve_deviations(part, [u[i][0] for i in record.u_order],
                                         record.parameters_v, "v").max(),
                    iso_curve_deviations(part, [v[j][0] for j in record.v_order],
                                         record.parameters_u, "u").max()))
    angles = [float(normal_angles(face, f, edge_samples(c, ANGLE_SAMPLES)).max())
              for _, f, c in faces]
    result = NetworkResult(face, surface, record, dev, dev / max(size_of(curves), 1e-300),
                           angles)
    result.fallback = fallback_pairs(record, [n for _, n in u], [n for _, n in v])
    return result


def fallback_pairs(record, u_names, v_names):
    """``["A and B"]``: the curves between whose crossings the W0RP fallback was used."""
    between = {"u": [v_names[j] for j in record.v_order],
               "v": [u_names[i] for i in record.u_order]}
    out = []
    for d, k in record.fallback_segments:
        names = between[d]
        out.append("%s and %s" % (names[k % len(names)], names[(k + 1) % len(names)]))
    return out


def assign_network_surface(obj, r):
    rec = r.record
    obj.Shape = r.shape
    obj.ParametersU = [float(x) for x in rec.parameters_u]
    obj.ParametersV = [float(x) for x in rec.parameters_v]
    obj.KnotsU = [float(x) for x in r.surface.knots_u]
    obj.KnotsV = [float(x) for x in r.surface.knots_v]
    obj.PolesU, obj.PolesV = (int(n) for n in r.surface.n_poles)
    obj.MaxGap = rec.max_gap
    obj.CurveDeviation, obj.CurveRelative = r.deviation, r.relative
    obj.FaceAngles = r.face_angles
    obj.Reparameterised = int(sum(rec.u_reparameterised) + sum(rec.v_reparameterised))
    obj.Warnings = [str(w) for w in rec.warnings]
    obj.FallbackSegments = list(r.fallback)


class NetworkSurface(FeatureProxy):
    """Proxy of the network surface (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_curve_surfaces", "ViewProviderNetworkSurface", ())
    PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS = PROPERTIES, OUTPUTS, DEFAULTS, ENUMERATIONS
    RENAMED_VALUES, KEYWORDS = RENAMED_VALUES, KEYWORDS
    PREFERENCES = {"Knots": "Knots"}    # its parameterisation is the curves' own by default

    build, assign = staticmethod(build_network_surface), staticmethod(assign_network_surface)

    def option_parameters(self, obj, value):
        """``parameters=(u, v)``: Custom crossing parameters (sorted order)."""
        obj.CustomParametersU = [float(x) for x in value[0]]
        obj.CustomParametersV = [float(x) for x in value[1]]
        obj.Parameterisation = "Custom"


@factory()
def make_network_surface(source=None, *, doc=None, name="NetworkSurface", v_curves=None,
                         boundary_faces=None, **options):
    """Create a network surface; returns it, built and valid.

    ``source``: the u-curves (sketches, wires or edges), ``v_curves``: the v-curves,
    ``boundary_faces``: faces along the first/last u- or v-curve to meet tangentially;
    ``options``: core keywords of :func:`~nurbs_wb.core.network.network_surface`
    (``parameterisation``, ``reparameterisation``, ``knots``, ``degree``, ``tolerance``,
    ``parameters``) or property names.  On bad input a ``NurbsError`` is raised and no
    object is left in the document."""
    def inputs(obj):
        obj.UCurves = link_sub_list(source)
        obj.VCurves = link_sub_list(v_curves)
        obj.BoundaryFaces = link_sub_list(boundary_faces)
    return NetworkSurface.create(doc, name, inputs, options)


def is_network_surface(obj):
    """True for an object made by :func:`make_network_surface`."""
    return has_proxy_type(obj, TYPE)


__all__ = ["NetworkSurface", "make_network_surface", "build_network_surface",
           "is_network_surface"]

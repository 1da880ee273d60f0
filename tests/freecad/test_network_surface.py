"""Headless FreeCAD: the network surface object (curves on the Part surface by OCC
projection, any order/direction, recompute on change, save/reopen, refusals naming the
curves)."""
import math

import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid, part_feature

from nurbs_wb.errors import NurbsError
from nurbs_wb.features.network_surface import is_network_surface, make_network_surface
from nurbs_wb.fc.curve_checks import curve_deviations

V = FreeCAD.Vector


def f(x, y):
    return 2 * math.sin(.3 * x) * math.cos(.25 * y)


def _curve(doc, name, pts):
    c = Part.BSplineCurve()
    c.interpolate([V(*p) for p in pts])
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = c.toShape()
    return obj


def _network(doc, xs=(0, 5, 10), ys=(0, 4, 10)):
    u = [_curve(doc, "U%d" % i, [(x, y, f(x, y)) for y in
                                 sorted(set(np.linspace(0, 10, 11)) | set(ys))])
         for i, x in enumerate(xs)]
    v = [_curve(doc, "V%d" % j, [(x, y, f(x, y)) for x in
                                 sorted(set(np.linspace(0, 10, 11)) | set(xs))])
         for j, y in enumerate(ys)]
    doc.recompute()
    return u, v


def _relative(obj, curves):
    edges = [c.Shape.Edges[0] for c in curves]
    dev = curve_deviations(obj.Shape.Faces[0].Surface, edges)
    return dev.max() / max(e.BoundBox.DiagonalLength for e in edges)


def test_network_curves_lie_on_the_surface_by_occ_projection(doc):
    u, v = _network(doc)
    obj = make_network_surface(u, v_curves=v, doc=doc)
    assert_valid(obj)
    assert is_network_surface(obj)
    occ = _relative(obj, u + v)                  # OCC's own projection, independent
    assert occ < 1e-9 and obj.MaxGap < 1e-9
    assert obj.CurveRelative == pytest.approx(occ, abs=1e-13)   # the fast check agrees


def test_the_check_follows_curves_given_out_of_order_and_reversed(doc):
    """The check measures each curve against the iso-curve at its own parameter: curves
    given out of order (and one reversed) are matched to theirs."""
    u, v = _network(doc, xs=(0, 3, 6, 10), ys=(0, 4, 7, 10))
    rev = u[2].Shape.Edges[0].Curve.copy()
    rev.reverse()
    u[2].Shape = rev.toShape()
    doc.recompute()
    obj = make_network_surface([u[2], u[0], u[3], u[1]], v_curves=[v[3], v[1], v[0], v[2]],
                               doc=doc)
    assert_valid(obj)
    assert obj.CurveRelative < 1e-9
    assert _relative(obj, u + v) < 1e-9                  # OCC's projection agrees


@pytest.mark.parametrize("options", [dict(reparameterisation="linear"),
                                     dict(parameterisation="CL"), dict(degree=2)])
def test_network_options(doc, options):
    u, v = _network(doc)
    obj = make_network_surface(u, v_curves=v, doc=doc, **options)
    assert_valid(obj)
    assert obj.CurveRelative < 1e-9


def test_any_order_and_direction(doc):
    u, v = _network(doc)
    rev = doc.addObject("Part::Feature", "Rev")
    rev.Shape = v[1].Shape.Edges[0].reversed()
    doc.recompute()
    obj = make_network_surface([u[2], u[0], u[1]], v_curves=[rev, v[2], v[0]], doc=doc)
    assert obj.isValid() and obj.CurveRelative < 1e-9


def test_recompute_follows_a_changed_curve_and_reopens(doc, reopen_recompute):
    u, v = _network(doc)
    obj = make_network_surface(u, v_curves=v, doc=doc, reparameterisation="linear")
    poles = obj.PolesU
    # the middle u-curve moved up: the v-curves no longer meet it, the object says so
    u[1].Placement = FreeCAD.Placement(V(0, 0, 0.5), FreeCAD.Rotation())
    doc.recompute()
    assert not obj.isValid()
    # ... and replaced by one through more points of the same surface: the surface follows
    u[1].Placement = FreeCAD.Placement()
    c = Part.BSplineCurve()
    c.interpolate([V(5, y, f(5, y)) for y in sorted(set(np.linspace(0, 10, 21)) | {4.0})])
    u[1].Shape = c.toShape()
    doc.recompute()
    assert obj.isValid() and obj.PolesU != poles and obj.CurveRelative < 1e-9
    again, = reopen_recompute(doc, obj)
    assert is_network_surface(again) and again.Reparameterisation == "linear"
    assert again.CurveRelative < 1e-9


def test_curves_that_miss_are_refused_by_name(doc):
    u, v = _network(doc)
    v[1].Placement = FreeCAD.Placement(V(0, 0, 0.3), FreeCAD.Rotation())
    doc.recompute()
    n = len(doc.Objects)
    with pytest.raises(NurbsError, match=r"U0 and V1 do not meet: they are 0\.3 apart"):
        make_network_surface(u, v_curves=v, doc=doc)
    with pytest.raises(NurbsError, match="at least 2 u-curves"):
        make_network_surface(u[:1], v_curves=v, doc=doc)
    assert len(doc.Objects) == n


def test_a_boundary_face_is_met_tangentially(doc):
    # the network on z = 0.3 x + 0.02 y^2; the neighbour: the u-curve x = 0 swept back
    # along the v-curves' direction (1, 0, 0.3), so they leave it tangentially
    g = lambda x, y: 0.3 * x + 0.02 * y * y                              # noqa: E731
    u, v = [], []
    for i, x in enumerate((0, 5, 10)):
        u.append(_curve(doc, "U%d" % i, [(x, y, g(x, y)) for y in np.linspace(0, 10, 11)]))
    for j, y in enumerate((0, 4, 10)):
        v.append(_curve(doc, "V%d" % j, [(x, y, g(x, y)) for x in np.linspace(0, 10, 11)]))
    edge = u[0].Shape.Edges[0]
    sheet = Part.makeRuledSurface(edge, edge.translated(V(-3, 0, -0.9)))
    face = doc.addObject("Part::Feature", "Neighbour")
    face.Shape = sheet
    doc.recompute()
    obj = make_network_surface(u, v_curves=v, doc=doc, boundary_faces=[(face, "Face1")])
    assert_valid(obj)
    assert obj.CurveRelative < 1e-9 and len(obj.FaceAngles) == 1
    assert obj.FaceAngles[0] < 1e-3, obj.FaceAngles
    with pytest.raises(NurbsError, match="away from the nearest u-curve"):
        far = doc.addObject("Part::Feature", "Far")
        far.Shape = sheet.translated(V(-20, 0, 0))
        doc.recompute()
        make_network_surface(u, v_curves=v, doc=doc, boundary_faces=[(far, "Face1")],
                             name="Bad")


def test_boundary_faces_along_both_directions_are_met_tangentially(doc, reopen_recompute):
    # a bumped patch of a polynomial sheet; the sheet around it as four faces (strips)
    from nurbs_wb.fc.convert import curve_to_part
    from nurbs_wb.fc.curve_checks import edge_samples
    from nurbs_wb.fc.neighbour_faces import normal_angles
    from nurbs_wb.studies.network_surfaces import sheet_neighbours
    from nurbs_wb.studies.surface_cases import sheet_network
    uc, vc = sheet_network()
    u = [part_feature(doc, "U%d" % i, curve_to_part(c).toShape()) for i, c in enumerate(uc)]
    v = [part_feature(doc, "V%d" % j, curve_to_part(c).toShape()) for j, c in enumerate(vc)]
    strips = [part_feature(doc, "Strip%d" % k, f) for k, f in enumerate(sheet_neighbours())]
    free = make_network_surface(u, v_curves=v, doc=doc, name="Free")
    only_u = make_network_surface(u, v_curves=v, doc=doc, name="OnlyU",
                                  boundary_faces=[(s, "Face1") for s in strips[:2]])
    every = make_network_surface(u, v_curves=v, doc=doc, name="Every",
                                 boundary_faces=[(s, "Face1") for s in strips])
    for obj in (free, only_u, every):
        assert_valid(obj)
        assert obj.CurveRelative < 1e-9
    # measured with OCC at 41 points along each boundary curve, atan2 of cross and dot
    assert len(only_u.FaceAngles) == 2 and max(only_u.FaceAngles) < 1e-6, only_u.FaceAngles
    assert len(every.FaceAngles) == 4 and max(every.FaceAngles) < 1e-6, every.FaceAngles
    y0 = strips[2].Shape.Faces[0]                # the face along the first v-curve
    for obj in (free, only_u):
        assert normal_angles(obj.Shape.Faces[0], y0, edge_samples(vc[0], 41)).max() > 0.1
    again, = reopen_recompute(doc, every)
    assert len(again.FaceAngles) == 4 and max(again.FaceAngles) < 1e-6, again.FaceAngles


def test_close_crossing_parameters_warn_of_spread(doc):
    """Custom parameters 10^-6 apart for two u-curves 1 apart: the object's Warnings say
    the poles spread and name the curves; spaced parameters build without it."""
    u, v = _network(doc, xs=(0, 4, 5, 10))
    obj = make_network_surface(u, v_curves=v, doc=doc,
                               parameters=([0, 0.4, 1], [0, 0.4, 0.4 + 1e-6, 1]))
    assert obj.isValid(), obj.getStatusString()
    spread = [w for w in obj.Warnings if "poles spread" in w]
    assert len(spread) == 1, obj.Warnings
    assert "U1 and U2 have very close parameters: space their parameters further apart" \
        in spread[0]
    obj.CustomParametersV = [0, 0.4, 0.5, 1]
    doc.recompute()
    assert obj.isValid() and not any("poles spread" in w for w in obj.Warnings)


def test_arcs_from_the_document_make_a_network_with_a_warning(doc):
    """Part arcs (rational B-splines once converted) among the u-curves: the surface passes
    within the network tolerance of each arc as OCC projects them, and the warnings name
    the arcs replaced by polynomial B-splines."""
    R = 7.0
    arcs = []
    for i, z in enumerate((0.0, 4.0, 10.0)):
        a = doc.addObject("Part::Feature", "Arc%d" % i)
        a.Shape = Part.makeCircle(R, V(0, 0, z), V(0, 0, 1), 0, 120)
        arcs.append(a)
    lines = []
    for j, t in enumerate(np.radians([0.0, 40.0, 80.0, 120.0])):
        p = V(R * math.cos(t), R * math.sin(t), 0)
        line = doc.addObject("Part::Feature", "Line%d" % j)
        line.Shape = Part.makeLine(p, p + V(0, 0, 10))
        lines.append(line)
    doc.recompute()
    obj = make_network_surface(arcs, v_curves=lines, doc=doc)
    assert_valid(obj)
    face = obj.Shape.Faces[0]
    size = max(a.Shape.BoundBox.DiagonalLength for a in arcs + lines)
    for a in arcs + lines:
        assert face.distToShape(a.Shape)[0] < 1e-7 * size
        for k in range(0, 21):
            q = a.Shape.Edges[0].valueAt(a.Shape.Edges[0].FirstParameter + k / 20 * (
                a.Shape.Edges[0].LastParameter - a.Shape.Edges[0].FirstParameter))
            assert face.distToShape(Part.Vertex(q))[0] < 1e-7 * size
    text = " ".join(obj.Warnings)
    assert "Arc0, Arc1 and Arc2 are arcs or conics" in text and "converted" in text, text

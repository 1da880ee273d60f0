"""Headless FreeCAD: the interpolated curve's end conditions, point constraints, seam and
continuity report (features/curve_conditions.py; docs/methods.md#constraints), measured
independently with OCC on the Part edges; save/reopen; bad input leaves no object."""
import math
import os

import numpy as np
import pytest

import FreeCAD
import Part
import Sketcher  # noqa: F401

from conftest import assert_valid, part_feature as _feature, reopened

from nurbs_wb.errors import InputError
from nurbs_wb.features.interpolated_curve import make_interpolated_curve

V = FreeCAD.Vector
DATA = [(0, 0, 0), (12, 9, 0), (25, 13, 1), (38, 9, 2), (50, 0, 2)]


def _xyz(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def occ_end(edge, at_end):
    """Point, unit tangent and curvature vector of a Part edge at one end, from OCC's
    derivatives: ``K = (r' x r'') x r' / |r'|^4``."""
    u = edge.LastParameter if at_end else edge.FirstParameter
    r1, r2 = _xyz(edge.derivative1At(u)), _xyz(edge.derivative2At(u))
    return (_xyz(edge.valueAt(u)), r1 / np.linalg.norm(r1),
            np.cross(np.cross(r1, r2), r1) / np.linalg.norm(r1) ** 4)


def measured_join(curve_edge, at_end, neighbour):
    """(gap / curve length, tangent angle in rad by atan2, relative curvature difference) of
    the curve's end with the touching end of ``neighbour`` (oriented along the curve)."""
    p, t, k = occ_end(curve_edge, at_end)
    ends = [occ_end(neighbour, e) for e in (False, True)]
    q, s, m = min(ends, key=lambda e: np.linalg.norm(e[0] - p))
    touching_last = np.linalg.norm(ends[1][0] - p) <= np.linalg.norm(ends[0][0] - p)
    # the neighbour continues into the curve at its start / the curve into it at its end
    if touching_last == at_end:
        s = -s
    angle = math.atan2(np.linalg.norm(np.cross(t, s)), float(t @ s))
    scale = max(np.linalg.norm(k), np.linalg.norm(m), 1.0 / curve_edge.Length)
    return (np.linalg.norm(p - q) / curve_edge.Length, angle, np.linalg.norm(k - m) / scale)


def neighbours(doc):
    """A line, an arc and a B-spline ending/starting at the data's first and last points."""
    line_in = _feature(doc, "LineIn", Part.makeLine(V(-10, -8, 0), V(0, 0, 0)))
    arc = Part.ArcOfCircle(Part.Circle(V(0, -20, 0), V(0, 0, 1), 20), 1.0, math.pi / 2)
    arc_in = _feature(doc, "ArcIn", Part.Edge(arc))          # arrives at (0, 0, 0)
    bs = Part.BSplineCurve()
    bs.interpolate([V(50, 0, 2), V(60, -6, 3), V(70, -4, 5), V(82, 3, 5)])
    spline_out = _feature(doc, "SplineOut", bs.toShape())  # leaves (50, 0, 2)
    arc2 = Part.ArcOfCircle(Part.Circle(V(50, 15, 2), V(0, 0, 1), 15), -math.pi / 2, 0.4)
    arc_out = _feature(doc, "ArcOut", Part.Edge(arc2))       # starts at (50, 0, 2)
    line_back = _feature(doc, "LineBack", Part.makeLine(V(60, -5, 2), V(50, 0, 2)))
    return {"line": line_in, "arc": arc_in}, {"spline": spline_out, "arc": arc_out,
                                              "reversed line": line_back}


@pytest.mark.parametrize("first", ["line", "arc"])
@pytest.mark.parametrize("last", ["spline", "arc", "reversed line"])
@pytest.mark.parametrize("par", ["W1", "CL"])
def test_g2_joins_matched_to_edges(doc, first, last, par):
    ins, outs = neighbours(doc)
    obj = make_interpolated_curve(points=DATA, doc=doc, parameterisation=par,
                                  start_edge=(ins[first], ["Edge1"]),
                                  end_edge=(outs[last], ["Edge1"]),
                                  start_condition="Curvature", end_condition="Curvature")
    assert_valid(obj)
    edge = obj.Shape.Edges[0]
    for at_end, nb in ((False, ins[first]), (True, outs[last])):
        gap, angle, curvature = measured_join(edge, at_end, nb.Shape.Edges[0])
        assert gap < 1e-12 and angle < 1e-10 and curvature < 1e-9, (at_end, gap, angle,
                                                                   curvature)
    # the report says the same
    assert all(line.split(": ")[1].startswith("G2") for line in obj.Continuity)
    assert max(obj.JoinGaps) < 1e-12 * edge.Length
    assert max(obj.JoinAngles) < math.degrees(1e-10)
    assert max(obj.JoinCurvatureDifferences) < 1e-9
    assert obj.CrossCheckMode.startswith("occ-defaults")     # a G2 curve is not OCC's system


def test_g1_join_reports_its_curvature_jump(doc):
    ins, outs = neighbours(doc)
    obj = make_interpolated_curve(points=DATA, doc=doc, start_edge=(ins["arc"], ["Edge1"]))
    assert_valid(obj)
    gap, angle, curvature = measured_join(obj.Shape.Edges[0], False, ins["arc"].Shape.Edges[0])
    assert gap < 1e-12 and angle < 1e-10 and curvature > 1e-3
    assert obj.Continuity[0].startswith("start: G1")
    assert obj.JoinGaps[1] == -1.0 and len(obj.Continuity) == 1


def test_typed_curvature_and_a_free_end(doc):
    obj = make_interpolated_curve(points=DATA, doc=doc, start_curvature=(0.0, 0.02, 0.0),
                                  end_condition="Free", StartTangent=V(1, 0, 0))
    assert_valid(obj)
    p, t, k = occ_end(obj.Shape.Edges[0], False)
    assert np.allclose(t, [1, 0, 0], atol=1e-12) and np.allclose(k, [0, 0.02, 0], atol=1e-12)
    assert (obj.StartCondition, obj.StartFrom, obj.EndCondition) == ("Curvature", "Typed",
                                                                     "Free")
    assert obj.EndMagnitudes[1] == 0.0 and obj.EndMagnitudes[0] > 0


def test_interior_tangents_from_sketch_lines_typed_and_edges(doc):
    sk = doc.addObject("Sketcher::SketchObject", "Points")
    for x, y, _ in DATA:
        sk.addGeometry(Part.Point(V(x, y, 0)))
    sk.addGeometry(Part.LineSegment(V(12, 9, 0), V(18, 7, 0)), True)     # construction
    doc.recompute()
    guide = _feature(doc, "Guide", Part.makeLine(V(23, 5, 0), V(45.5, 11, 0)))  # through (38, 9)
    obj = make_interpolated_curve(sk, doc=doc, sketch_tangents=True,
                                  TangentEdges=[(guide, "Edge1")], TangentEdgesCurvature=True,
                                  point_constraints=[(2, (1, 0.2, 0), 40.0)])
    assert_valid(obj)
    e = obj.Shape.Edges[0]
    s = list(obj.DataParameters)
    for k, want in ((1, (6, -2, 0)), (2, (1, 0.2, 0)), (3, (15, 4, 0))):
        d = _xyz(e.derivative1At(s[k]))
        want = np.array(want, dtype=float) / np.linalg.norm(want)
        assert np.linalg.norm(d / np.linalg.norm(d) - want) < 1e-12, k
    assert abs(np.linalg.norm(_xyz(e.derivative1At(s[2]))) - 40.0) < 1e-10
    d1, d2 = _xyz(e.derivative1At(s[3])), _xyz(e.derivative2At(s[3]))
    assert np.linalg.norm(np.cross(d1, d2)) / np.linalg.norm(d1) ** 3 < 1e-12   # the line's 0
    assert len(obj.HandleBases) == 3 + 2 and len(obj.HandleTips) == 5
    assert "construction" not in " ".join(obj.Warnings)


def test_seam_point_starts_the_closed_curve_and_keeps_its_shape(doc):
    a = np.linspace(0, 2 * np.pi, 11)[:-1] + 0.1 * np.sin(np.arange(10))
    loop = [(20 * math.cos(t), 10 * math.sin(t), 2 * math.sin(2 * t)) for t in a]
    plain = make_interpolated_curve(points=loop, doc=doc, closed=True)
    seamed = make_interpolated_curve(points=loop, doc=doc, closed=True, seam_point=4)
    assert_valid(seamed)
    e0, e1 = plain.Shape.Edges[0], seamed.Shape.Edges[0]
    assert (e1.valueAt(e1.FirstParameter) - V(*loop[3])).Length < 1e-9
    for u in np.linspace(e1.FirstParameter, e1.LastParameter, 25):
        assert e0.distToShape(Part.Vertex(e1.valueAt(u)))[0] < 1e-9
    assert seamed.DataPoints[0] == V(*loop[3])
    rolled = make_interpolated_curve(points=loop[3:] + loop[:3], doc=doc, closed=True)
    np.testing.assert_allclose(np.array(seamed.DataParameters), np.array(rolled.DataParameters),
                               rtol=0, atol=1e-15)


def test_new_properties_save_and_reopen(doc, tmp_path):
    ins, outs = neighbours(doc)
    obj = make_interpolated_curve(points=DATA, doc=doc, name="Joined",
                                  start_edge=(ins["arc"], ["Edge1"]), start_condition="Curvature",
                                  end_tangents=[(0, 0, 0), (1, -1, 0)],
                                  point_constraints=[(2, (1, 0.1, 0), None, (0, -0.05, 0))])
    closed = make_interpolated_curve(points=DATA[:4] + [(20, -10, 0)], doc=doc, name="Loop",
                                     closed=True, parameterisation="CL", seam_point=2)
    assert_valid(obj)
    assert_valid(closed)
    poles = [[_xyz(p) for p in o.Shape.Edges[0].Curve.getPoles()] for o in (obj, closed)]
    saved = {p: getattr(obj, p) for p in ("StartCondition", "StartFrom", "EndCondition",
                                          "EndFrom", "TangentPoints", "PointMagnitudes",
                                          "CurvaturePoints", "Continuity", "JoinGaps")}
    with reopened(doc, tmp_path / "conditions.FCStd") as doc2:
        o2, c2 = doc2.getObject("Joined"), doc2.getObject("Loop")
        assert {p: getattr(o2, p) for p in saved} == saved
        assert o2.StartEdge[0].Name == "ArcIn" and c2.Seam == 2
        assert (o2.EndTangent.x, o2.EndTangent.y) == (1.0, -1.0)
        assert o2.PointCurvatures[0] == V(0, -0.05, 0)
        for o in (o2, c2):
            o.touch()
        doc2.recompute()
        for o, want in zip((o2, c2), poles):
            assert_valid(o)
            got = [_xyz(p) for p in o.Shape.Edges[0].Curve.getPoles()]
            np.testing.assert_allclose(got, want, rtol=0, atol=1e-12 * 100)


BAD = [
    ("an edge that does not touch the end", dict(start_condition="Curvature"),
     "does not touch"),
    ("curvature with a zero tangent", dict(start_curvature=(0, 1, 0)), "needs a tangent"),
    ("curvature of a point without a tangent", dict(CurvaturePoints=[3],
                                                     PointCurvatures=[V(0, 1, 0)]),
     "have no tangent"),
    ("a tangent edge through no data point", dict(TangentEdges="far"), "passes through no"),
    ("a seam beyond the points", dict(closed=True, seam_point=9, parameterisation="CL"),
     "Seam is 9"),
]


@pytest.mark.parametrize("what, options, fragment", BAD, ids=[b[0] for b in BAD])
def test_bad_conditions_give_a_message_and_no_object(doc, what, options, fragment):
    far = _feature(doc, "Far", Part.makeLine(V(200, 0, 0), V(300, 0, 0)))
    options = dict(options)
    if options.get("start_condition"):
        options["start_edge"] = (far, ["Edge1"])
    if options.get("TangentEdges") == "far":
        options["TangentEdges"] = [(far, "Edge1")]
    n = len(doc.Objects)
    with pytest.raises(InputError) as info:
        make_interpolated_curve(points=DATA, doc=doc, **options)
    assert fragment in str(info.value), str(info.value)
    assert len(doc.Objects) == n


def test_a_point_constraint_on_an_end_is_refused(doc):
    with pytest.raises(InputError, match="end conditions"):
        make_interpolated_curve(points=DATA, doc=doc, point_constraints=[(0, (1, 0, 0))])
    assert not [o for o in doc.Objects if o.Name.startswith("Interpolated")]


@pytest.mark.parametrize("make", ["circle", "bspline", "line"])
def test_points_near_an_edge_are_those_occ_finds_near_it(make):
    """The sampled candidates + OCC confirmation pick exactly the points the per-point OCC
    distance picks (points on, just inside and just outside the limit, and far away)."""
    from nurbs_wb.fc.joins import points_near_edge
    if make == "circle":
        edge = Part.makeCircle(10, V(0, 0, 0), V(0, 0, 1), 0, 270)
    elif make == "line":
        edge = Part.makeLine(V(0, 0, 0), V(40, 3, 1))
    else:
        bs = Part.BSplineCurve()
        bs.interpolate([V(0, 0, 0), V(5, 8, 1), V(12, -3, 0), V(20, 4, 2), V(30, 0, 0)])
        edge = bs.toShape()
    rng = np.random.default_rng(3)
    limit = 1e-3
    us = rng.uniform(edge.FirstParameter, edge.LastParameter, 300)
    on = np.array([_xyz(edge.valueAt(u)) for u in us])
    offsets = rng.normal(size=on.shape)
    offsets /= np.linalg.norm(offsets, axis=1)[:, None]
    scale = np.r_[np.zeros(60), rng.uniform(0, 0.9, 60), rng.uniform(1.1, 3, 60),
                  rng.uniform(10, 1e4, 120)] * limit
    P = on + offsets * scale[:, None]
    want = [k for k in range(len(P))
            if edge.distToShape(Part.Vertex(V(*P[k])))[0] <= limit]
    assert 60 <= len(want) < 240
    assert points_near_edge(edge, P, limit) == want

"""Headless FreeCAD: fills that meet their neighbours (docs/methods.md#fill-neighbours) -- the
multi-span scheme of the N-sided fill feature on holes cut from a free-form B-spline surface, a
sphere and a torus, measured with OCC (41 points per edge, atan2 angles), side by side with
Surface Filling in G1 mode on the same edges and face."""
import numpy as np
import pytest
from conftest import assert_valid

import FreeCAD
import Part

from nurbs_wb.errors import NurbsError
from nurbs_wb.fc.fill_measure import boundary_angles, internal_angles, normal_angle_deg
from nurbs_wb.fc.fill_neighbours import edge_side, fill_inputs
from nurbs_wb.fc.surface_projection import SurfaceProjector
from nurbs_wb.features.nsided_fill import make_nsided_fill
from nurbs_wb.studies.fill_neighbours import SURFACES, compare, hole, neighbour_object

GOAL_DEG = 1e-6


def _hole_objects(doc, surface, N):
    obj, names, fname, tol = neighbour_object(doc, hole(surface, N), "Around")
    return obj, [(obj, n) for n in names], [(obj, fname)], tol


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("N", (3, 5, 7))
def test_feature_is_g1_to_the_face_around_the_hole(doc, surface, N):
    obj, edges, faces, tol = _hole_objects(doc, surface, N)
    fill = make_nsided_fill(edges, faces=faces, doc=doc)
    assert_valid(fill)
    assert fill.Scheme == "Multi-span" and fill.Shape.ShapeType == "Shell"
    assert len(fill.Shape.Faces) == N and fill.Shape.isValid()
    assert fill.NeighbourFaces == ["Around.Face1"] * N
    # measured again here with OCC, independently of the feature's own outputs
    nb = obj.Shape.Faces[0]
    shapes = [obj.Shape.getElement(n) for _, n in edges]
    angles, gaps = boundary_angles(fill.Shape, shapes, [nb] * N, samples=41)
    inner = internal_angles(fill.Shape, samples=41)
    assert len(inner) == N                                  # the N spokes
    assert max(angles) < GOAL_DEG and max(a for _, a in inner) < GOAL_DEG
    assert fill.MaxNeighbourG1AngleDeg < GOAL_DEG and fill.MaxInternalG1AngleDeg < GOAL_DEG
    size = fill.Shape.BoundBox.DiagonalLength
    if surface == "freeform":                               # polynomial sides: exact
        assert max(gaps) < 1e-9 * size and max(fill.BoundaryApproximation) == 0.0
    else:                                                   # reported tolerance
        assert max(gaps) <= max(fill.BoundaryApproximation) + 1e-9 * size
        assert max(fill.BoundaryApproximation) <= 1e-9 * size


def test_surface_filling_is_coarser_on_the_same_edges_and_face(doc):
    ours, occ = compare(doc, "sphere", 5)
    assert ours["ok"] and occ["ok"]
    assert ours["boundary_deg"] < GOAL_DEG < 1e-4 < occ["boundary_deg"]
    assert ours["internal_deg"] < GOAL_DEG


def test_save_reopen_and_recompute_when_the_edges_change(doc, reopen_recompute):
    obj, edges, faces, _ = _hole_objects(doc, "sphere", 3)
    fill = make_nsided_fill(edges, faces=faces, doc=doc)
    assert_valid(fill)
    area, z = fill.Shape.Area, fill.Shape.BoundBox.Center.z
    again, = reopen_recompute(doc, fill)
    assert again.Scheme == "Multi-span" and again.MaxNeighbourG1AngleDeg < GOAL_DEG
    assert abs(again.Shape.Area - area) < 1e-9 * area
    d2 = again.Document
    around = d2.getObject("Around")
    around.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, 5), FreeCAD.Rotation())
    d2.recompute()
    assert_valid(again)
    assert abs(again.Shape.BoundBox.Center.z - z - 5) < 1e-6
    assert again.MaxNeighbourG1AngleDeg < GOAL_DEG


def test_bad_input_is_refused_and_leaves_no_object(doc):
    obj, edges, faces, _ = _hole_objects(doc, "torus outer", 5)
    other = doc.addObject("Part::Feature", "Far")
    other.Shape = Part.makeBox(1, 1, 1, FreeCAD.Vector(100, 0, 0))
    n = len(doc.Objects)
    for kw in (dict(faces=[(other, "Face1")]),                 # next to no edge
               dict(faces=faces, Scheme="Bicubic"),            # faces need multi-span
               dict(faces=[(obj, "Edge1")])):                  # not a face
        with pytest.raises(NurbsError):
            make_nsided_fill(edges, doc=doc, name="Bad", **kw)
        assert len(doc.Objects) == n


def test_sides_and_projection():
    circle = Part.Circle(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 3.0)
    arc = Part.Edge(circle, 0.2, 1.5)
    s = edge_side(arc, "arc")
    assert s.exact is None
    J = s.jets(np.array([0.0, 1.0]), 2)
    assert np.allclose(J[0, 0], [3 * np.cos(0.2), 3 * np.sin(0.2), 0])
    assert np.isclose(np.linalg.norm(J[0, 1]), 3 * 1.3)
    bs = Part.BSplineCurve()
    bs.interpolate([FreeCAD.Vector(i, i * i % 3, 0) for i in range(6)])
    e = Part.Edge(bs, 0.2, 0.9)
    ex = edge_side(e, "bs")
    assert ex.exact is not None
    assert np.allclose(ex.exact.evaluate(0.5), np.array(e.valueAt(0.55))[:3], atol=1e-12)
    srf = Part.BSplineSurface()
    srf.interpolate([[FreeCAD.Vector(i, j, np.sin(i + j)) for j in range(5)] for i in range(5)])
    pr = SurfaceProjector(srf)
    u0, u1, v0, v1 = srf.bounds()
    a, b = u0 + 0.31 * (u1 - u0), v0 + 0.67 * (v1 - v0)
    u, v = pr.uv(srf.value(a, b) + srf.normal(a, b) * 0.01)
    assert abs(u - a) < 1e-9 and abs(v - b) < 1e-9
    assert normal_angle_deg([0, 0, 1], [0, 0, -1]) == 0.0
    assert np.isclose(normal_angle_deg([0, 0, 1], [0, 1e-9, 1]), np.degrees(1e-9), rtol=1e-6)


def test_fill_inputs_pair_edges_with_the_faces_that_own_them(doc):
    obj, edges, faces, _ = _hole_objects(doc, "freeform", 3)
    names, shapes, sides, planes, fnames = fill_inputs(edges, faces)
    assert fnames == ["Around.Face1"] * 3 and all(p is not None for p in planes)
    assert all(s.exact is not None for s in sides)
    names, shapes, sides, planes, fnames = fill_inputs(edges, None)
    assert planes == [None] * 3

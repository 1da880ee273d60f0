"""Where the edit mode writes (nurbs_wb.fc.edit_sources) and the given twists of surface
objects, headless: sketch vertices found for every data point and moved through the
solver as far as the constraints allow, embedded points that keep the shape, typed grids
written back through Transpose, GivenTwists."""
import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid

from nurbs_wb.errors import InputError
from nurbs_wb.fc import edit_sources as es
from nurbs_wb.fc.convert import surface_from_part, to_array
from nurbs_wb.features.interpolated_curve import make_interpolated_curve
from nurbs_wb.features.interpolated_surface import make_interpolated_surface

V = FreeCAD.Vector
PTS = [(0, 0, 0), (10, 8, 0), (22, 11, 0), (34, 7, 0), (45, -2, 0), (57, -8, 0)]


def chained_sketch(doc, placement=None):
    import Sketcher
    sk = doc.addObject("Sketcher::SketchObject", "Chain")
    if placement is not None:
        sk.Placement = placement
    pts = [V(*p) for p in PTS[:4]]
    for a, b in zip(pts[:-1], pts[1:]):
        sk.addGeometry(Part.LineSegment(a, b))
    sk.addGeometry(Part.Point(V(*PTS[4])))
    sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 1))
    sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0))
    sk.addConstraint(Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0))
    doc.recompute()
    return sk


def test_sketch_source_maps_every_data_point_to_its_vertices(doc):
    pl = FreeCAD.Placement(V(1, 2, 3), FreeCAD.Rotation(V(0, 1, 0), 40))
    sk = chained_sketch(doc, pl)
    obj = make_interpolated_curve(sk, doc=doc, parameterisation="CL", magnitudes="TCL")
    src = es.curve_edit_source(obj)
    assert src.kind == "sketch" and len(src.refs) == obj.NumberOfPoints == 5
    # the shared end of segments 0 and 1 (coincident) and of 1 and 2 (not constrained)
    assert sorted(r[1:] for r in src.refs[1]) == [(0, 2), (1, 1)]
    assert sorted(r[1:] for r in src.refs[2]) == [(1, 2), (2, 1)]
    assert [r[1:] for r in src.refs[4]] == [(3, 1)]
    np.testing.assert_allclose(es.read_sketch_points(src), to_array(obj.DataPoints),
                               atol=1e-9)
    np.testing.assert_allclose(es.sketch_normal(sk),
                               np.array(pl.Rotation.multVec(V(0, 0, 1))), atol=1e-12)


def test_sketch_moves_go_through_the_solver(doc):
    pl = FreeCAD.Placement(V(0, 0, 5), FreeCAD.Rotation(V(1, 0, 0), 30))
    sk = chained_sketch(doc, pl)
    obj = make_interpolated_curve(sk, doc=doc, parameterisation="CL", magnitudes="TCL")
    src = es.curve_edit_source(obj)
    # a free shared vertex: both segment ends follow (one without a constraint too)
    target = np.array(pl.multVec(V(21, 14, 0)))
    reached = es.move_sketch_point(src.refs[2], target + 3.0 * es.sketch_normal(sk))
    np.testing.assert_allclose(reached, target, atol=1e-9)       # taken into the plane
    for geo, pos in ((1, 2), (2, 1)):
        np.testing.assert_allclose(np.array(sk.getPoint(geo, pos)), (21, 14, 0), atol=1e-9)
    # the start is fixed by its constraints: it stays, and says so
    start = es.read_point(src.refs[0])
    reached = es.move_sketch_point(src.refs[0], np.array(pl.multVec(V(-4, 6, 0))))
    np.testing.assert_allclose(reached, start, atol=1e-9)
    doc.recompute()
    assert_valid(obj)
    assert obj.Shape.distToShape(Part.Vertex(V(*target)))[0] < 1e-7


def test_other_sources_embed_their_points_without_changing_the_curve(doc, tmp_path):
    import Points
    cloud = doc.addObject("Points::Feature", "Cloud")
    cloud.Points = Points.Points([V(*p) for p in PTS])
    doc.recompute()
    path = tmp_path / "pts.csv"
    path.write_text("\n".join("%g,%g,%g" % p for p in PTS))
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    for source, kw in ((cloud, {}), (None, {"file": str(path)}),
                       ((box, ["Vertex1", "Vertex2", "Vertex4", "Vertex3"]), {})):
        obj = make_interpolated_curve(source, doc=doc, parameterisation="CL",
                                      magnitudes="TCL", **kw)
        src = es.curve_edit_source(obj)
        assert src.kind == "embed" and src.reason.startswith("the points come from")
        poles = obj.Shape.Edges[0].Curve.getPoles()
        es.embed_curve_points(obj)
        doc.recompute()
        assert_valid(obj)
        assert len(obj.Source) == 0 and obj.PointsFile == ""
        assert es.curve_edit_source(obj).kind == "typed"
        np.testing.assert_allclose(to_array(obj.Shape.Edges[0].Curve.getPoles()),
                                   to_array(poles), atol=1e-12)
    # a sketch of which only some points are vertices cannot go through the solver
    sk = chained_sketch(doc)
    mixed = make_interpolated_curve([sk, cloud], doc=doc, parameterisation="CL",
                                    magnitudes="TCL")
    assert es.curve_edit_source(mixed).kind == "embed"


def test_typed_grids_are_written_back_through_transpose(doc):
    u, v = np.meshgrid(np.linspace(0, 4, 4), np.linspace(0, 5, 5), indexing="ij")
    typed = np.dstack([u, v, np.sin(u) * np.cos(v)])             # typed as 4 x 5
    obj = make_interpolated_surface(grid=typed, doc=doc, transpose=True)
    assert (obj.Rows, obj.Columns) == (5, 4)
    used = to_array(obj.GridPoints).reshape(5, 4, 3)
    used[3, 1] += (0.0, 0.0, 2.0)
    es.set_typed_grid(obj, used)
    doc.recompute()
    assert_valid(obj)
    np.testing.assert_allclose(to_array(obj.GridPoints).reshape(5, 4, 3), used)
    assert obj.GridColumns == 5 and obj.Transpose
    es.embed_surface_grid(obj)
    doc.recompute()
    assert not obj.Transpose and obj.GridColumns == 4
    np.testing.assert_allclose(to_array(obj.GridPoints).reshape(5, 4, 3), used)


def test_given_twists_keep_the_surface_then_set_its_corner_twists(doc):
    u, v = np.meshgrid(np.linspace(0, 3, 5), np.linspace(0, 2, 6), indexing="ij")
    grid = np.dstack([u, v, 0.3 * np.sin(1.3 * u) * np.cos(1.1 * v)])
    obj = make_interpolated_surface(grid=grid, doc=doc)
    before = to_array(obj.Twists)
    poles = np.array([[(p.x, p.y, p.z) for p in row]
                      for row in obj.Shape.Faces[0].Surface.getPoles()])
    obj.Twist = "given"
    np.testing.assert_allclose(to_array(obj.GivenTwists), before)
    doc.recompute()
    assert_valid(obj)
    np.testing.assert_allclose(np.array([[(p.x, p.y, p.z) for p in row] for row in
                                         obj.Shape.Faces[0].Surface.getPoles()]), poles,
                               atol=1e-12)
    twists = before.copy()
    twists[1] = (0.5, -0.2, 1.5)
    obj2 = make_interpolated_surface(grid=grid, doc=doc, twists=twists)
    assert obj2.Twist == "given"
    s, t = list(obj2.ParametersU), list(obj2.ParametersV)
    surf = surface_from_part(obj2.Shape.Faces[0].Surface)
    np.testing.assert_allclose(surf.twist(s[-1], t[0]), twists[1], rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(to_array(obj2.Twists), twists)
    with pytest.raises(InputError, match="GivenTwists has 3"):
        make_interpolated_surface(grid=grid, doc=doc, twist="given",
                                  GivenTwists=[V(0, 0, 0)] * 3)
    with pytest.raises(InputError, match=r"\(4, 3\)"):
        make_interpolated_surface(grid=grid, doc=doc, twists=[[0, 0, 0]])
    assert len(doc.Objects) == 2

"""Interpolated surface objects: CSV grid file, sketches as rows, Points objects; recompute,
save/reopen, cross-check against Part.BSplineSurface.interpolate, bad input."""
import math

import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid

from nurbs_wb.core.surface_interpolate import interpolate_surface
from nurbs_wb.core.twist import lambda_spans
from nurbs_wb.errors import FileFormatError, InputError, NurbsError
from nurbs_wb.fc.convert import surface_from_part, surface_to_part
from nurbs_wb.fc.surface_crosscheck import surface_crosscheck
from nurbs_wb.fc.surface_sources import grid_from_rows
from nurbs_wb.io.grid_file import read_grid, write_grid
from nurbs_wb.features.interpolated_surface import (is_interpolated_surface,
                                                    make_interpolated_surface)


def cylinder_grid(R=5, C=6, radius=2.0):
    z = np.linspace(0, 3, R)
    a = np.linspace(0, math.pi / 2, C)
    return np.array([[[radius * math.cos(t), radius * math.sin(t), h] for t in a] for h in z])


def wavy_grid(R=6, C=7):
    x, y = np.linspace(0, 3, R), np.linspace(0, 2, C)
    X, Y = np.meshgrid(x, y, indexing="ij")
    return np.stack([X, Y, 0.3 * np.sin(1.3 * X) * np.cos(1.1 * Y)], axis=-1)


# -- files ----------------------------------------------------------------------------
def test_grid_file_round_trip_and_layouts(tmp_path):
    g = wavy_grid()
    path = tmp_path / "grid.csv"
    write_grid(path, g)
    np.testing.assert_array_equal(read_grid(path), g)
    text = "# indexed, 1-based, shuffled\nrow;col;z;x;y\n" + "\n".join(
        "%d;%d;%r;%r;%r" % (k + 1, l + 1, *map(float, g[k, l, [2, 0, 1]]))
        for k, l in sorted(np.ndindex(g.shape[:2]), key=lambda kl: (kl[1], -kl[0])))
    np.testing.assert_array_equal(read_grid(text=text), g)
    plain = "\n".join("%d %d %r %r %r" % (k, l, *map(float, g[k, l]))
                      for k, l in np.ndindex(g.shape[:2]))
    np.testing.assert_array_equal(read_grid(text=plain + "\n"), g)
    xy = "0 0\n1 0\n\n\n0 1\n1 1.5  # comment\n"
    np.testing.assert_array_equal(read_grid(text=xy)[..., 2], 0.0)


@pytest.mark.parametrize("text, line, fragment", [
    ("0,0,0\n1,0,0\n\n0,1,0\n", 4, "ragged"),
    ("0,0,0\n1,0,0\n2,0,0\n", None, "single grid row"),
    ("0,0,0\n1,0,0\n\n0,1,0\n1,a,0\n", 5, "numbers"),
    ("row,col,x,y,z\n0,0,0,0,0\n0,1,1,0,0\n1,0,0,1,0\n", None, "incomplete"),
    ("row,col,x,y,z\n0,0,0,0,0\n0,0,1,0,0\n", 3, "twice"),
    ("0,0,0,0\n1,0,0,0\n\n0,1,0,0\n1,1,0,0\n", 1, "expected"),
])
def test_bad_grid_files(text, line, fragment):
    with pytest.raises(FileFormatError, match=fragment) as err:
        read_grid(text=text)
    assert err.value.line == line


# -- the object -----------------------------------------------------------------------
def test_surface_from_csv_grid_recomputes_reopens_and_cross_checks(doc, reopen, tmp_path):
    g = cylinder_grid()
    path = tmp_path / "cyl.csv"
    write_grid(path, g)
    obj = make_interpolated_surface(file=path, doc=doc, twist="adini")
    doc.recompute()
    assert_valid(obj)
    assert is_interpolated_surface(obj)
    assert (obj.Rows, obj.Columns) == (5, 6)
    face = obj.Shape.Faces[0]
    for k, l in np.ndindex(g.shape[:2]):
        p = face.Surface.value(obj.ParametersU[k], obj.ParametersV[l])
        assert (p - FreeCAD.Vector(*g[k, l])).Length < 1e-10
    assert len(obj.Twists) == 4 and obj.TwistCorners == ["u0v0", "u1v0", "u0v1", "u1v1"]
    assert max(t.Length for t in obj.Twists) < 1e-9        # a cylinder: translational
    assert 0.0 <= obj.CrossCheckDeviation < 1e-2 and "OCC" in obj.CrossCheckNote
    assert obj.getEditorMode("Twists") == ["ReadOnly"]
    obj.Twist = "improved"
    doc.recompute()
    assert_valid(obj)
    name = obj.Name
    doc2 = reopen(doc)
    obj2 = doc2.getObject(name)
    assert is_interpolated_surface(obj2) and obj2.Twist == "improved"
    obj2.touch()
    doc2.recompute()
    assert_valid(obj2)
    assert obj2.Lambda == pytest.approx(lambda_spans(4, 5), rel=1e-12)   # 4 x 5 spans
    assert "improved" in obj2.getEnumerationsOfProperty("Twist")


def make_row_sketch(doc, z, n_segments=4, name="Row"):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, z), FreeCAD.Rotation())
    xs = np.linspace(0, 4, n_segments + 1)
    ys = 0.3 * np.sin(xs + z)
    for i in range(n_segments):
        sk.addGeometry(Part.LineSegment(FreeCAD.Vector(xs[i], ys[i], 0),
                                        FreeCAD.Vector(xs[i + 1], ys[i + 1], 0)), False)
    return sk


def test_surface_from_sketches_as_rows(doc, reopen_recompute):
    sketches = [make_row_sketch(doc, z, name="Row%d" % i) for i, z in enumerate((0, 1, 2.2, 3))]
    doc.recompute()
    obj = make_interpolated_surface(source=sketches, doc=doc, row_mode="Vertices",
                                    parameterisation="CL", magnitudes="FO")
    doc.recompute()
    assert_valid(obj)
    assert (obj.Rows, obj.Columns) == (4, 5)
    assert obj.GridPoints[5].z == pytest.approx(1.0)
    assert obj.CrossCheckDeviation >= 0
    # the surface follows a moved sketch
    sketches[1].Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, 1.4), FreeCAD.Rotation())
    doc.recompute()
    assert_valid(obj)
    assert obj.GridPoints[5].z == pytest.approx(1.4)
    # resampled rows
    obj.RowMode = "Resample"
    obj.PointsPerRow = 9
    doc.recompute()
    assert_valid(obj)
    assert obj.Columns == 9
    obj2, = reopen_recompute(doc, obj)
    assert obj2.Columns == 9


def test_reversed_row_is_flipped(doc):
    sketches = [make_row_sketch(doc, z, name="R%d" % i) for i, z in enumerate((0, 1, 2))]
    doc.recompute()
    grid0, w0 = grid_from_rows([(s, []) for s in sketches], "Vertices")
    assert not w0
    # rebuild the middle row drawn right to left
    sk = sketches[1]
    pts = [sk.Geometry[i] for i in range(sk.GeometryCount)]
    sk.deleteAllGeometry()
    for seg in reversed(pts):
        sk.addGeometry(Part.LineSegment(seg.EndPoint, seg.StartPoint), False)
    doc.recompute()
    grid1, w1 = grid_from_rows([(s, []) for s in sketches], "Vertices")
    assert w1 and "reversed" in w1[0]
    np.testing.assert_allclose(grid1, grid0, atol=1e-12)


def test_structured_points_object(doc):
    import Points
    g = wavy_grid(5, 6)
    pobj = doc.addObject("Points::Structured", "Grid")
    pobj.Points = Points.Points([FreeCAD.Vector(*p) for p in g.reshape(-1, 3)])
    pobj.Width, pobj.Height = 6, 5
    doc.recompute()
    obj = make_interpolated_surface(source=pobj, doc=doc, twist="bessel")
    doc.recompute()
    assert_valid(obj)
    assert (obj.Rows, obj.Columns) == (5, 6)


def test_bad_input_keeps_last_shape_and_marks_invalid(doc, tmp_path):
    path = tmp_path / "g.csv"
    write_grid(path, wavy_grid())
    obj = make_interpolated_surface(file=path, doc=doc)
    doc.recompute()
    assert_valid(obj)
    area = obj.Shape.Area
    path.write_text("0,0,0\n1,0,0\n\n0,1,0\n")            # ragged
    obj.touch()
    doc.recompute()
    assert not obj.isValid()
    assert obj.Shape.Area == pytest.approx(area)
    with pytest.raises(NurbsError):
        make_interpolated_surface(grid=np.zeros((1, 3, 3)), doc=doc)
    with pytest.raises(InputError, match="valid"):
        make_interpolated_surface(file=path, doc=doc, twist="energy")
    assert len([o for o in doc.Objects if is_interpolated_surface(o)]) == 1


@pytest.mark.parametrize("constrained", [True, False])
def test_crosscheck_small_on_smooth_data(constrained):
    g = wavy_grid(9, 10)
    surf, build = interpolate_surface(g, parameterisation="CL", constrained=constrained)
    chk = surface_crosscheck(g, surf, build)
    assert chk.samples > 100
    assert chk.relative_deviation < 1e-2
    back = surface_from_part(surface_to_part(surf))
    np.testing.assert_allclose(back.poles, surf.poles)


@pytest.mark.parametrize("row_mode", ["Vertices", "Resample"])
def test_one_object_with_several_wires_or_edges_gives_one_row_each(doc, row_mode):
    wires = []
    for z in (0.0, 1.0, 2.5):
        pts = [FreeCAD.Vector(x, 0.2 * x * x, z + 0.1 * x) for x in range(5)]
        wires.append(Part.makePolygon(pts))
    comp = doc.addObject("Part::Feature", "Rows")
    comp.Shape = Part.Compound(wires)  # Part.makeCompound crashes FreeCAD 1.0.0
    lines = doc.addObject("Part::Feature", "Lines")
    lines.Shape = Part.Compound([Part.makeLine((0, 0, z), (4, 1, z)) for z in (0, 1, 2)])
    doc.recompute()
    obj = make_interpolated_surface(source=comp, doc=doc, row_mode=row_mode, points_per_row=5)
    doc.recompute()
    assert_valid(obj)
    assert (obj.Rows, obj.Columns) == (3, 5)
    obj2 = make_interpolated_surface(source=(lines, ["Edge1", "Edge2", "Edge3"]), doc=doc,
                                     row_mode=row_mode, points_per_row=4, degree=(2, 1),
                                     constrained=False)
    doc.recompute()
    assert_valid(obj2)
    assert obj2.Rows == 3

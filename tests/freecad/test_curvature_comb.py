"""Curvature comb display object: data on an interpolated curve and a sketch B-spline,
following the source after a change, save/reopen."""
import math

import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid

from nurbs_wb.fc import comb_data
from nurbs_wb.features.curvature_comb import find_combs, make_curvature_comb


def circle_points(n=7, r=2.0):
    a = np.linspace(0, math.pi, n)
    return [FreeCAD.Vector(r * math.cos(t), r * math.sin(t), 0) for t in a]


def interpolated_feature(doc, pts):
    bs = Part.BSplineCurve()
    bs.interpolate(Points=pts)
    obj = doc.addObject("Part::Feature", "Interp")
    obj.Shape = bs.toShape()
    return obj


def sketch_bspline(doc):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    sk.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, 3), FreeCAD.Rotation())
    poles = [FreeCAD.Vector(*p) for p in ((0, 0, 0), (1, 2, 0), (3, 2, 0), (4, 0, 0), (6, 1, 0))]
    bs = Part.BSplineCurve()
    bs.buildFromPoles(poles, False, 3)
    sk.addGeometry(bs, False)
    doc.recompute()
    return sk


def test_comb_data_on_circle_interpolant(doc):
    obj = interpolated_feature(doc, circle_points())
    doc.recompute()
    comb = make_curvature_comb((obj, ["Edge1"]), scale=0.5, density=50, doc=doc)
    doc.recompute()
    assert_valid(comb)
    assert comb.TypeId == "App::FeaturePython" and not hasattr(comb, "Shape")
    assert list(comb.CombCounts) == [50] and len(comb.CombTips) == 50
    # radius-2 circle: curvature ~0.5, teeth point away from the centre, length 0.5*0.5
    assert 0.5 <= comb.MaxCurvature < 0.6           # OCC end effects (no end tangents)
    p = np.array([[v.x, v.y, v.z] for v in comb.CombPoints])
    t = np.array([[v.x, v.y, v.z] for v in comb.CombTips])
    mid = slice(10, 40)
    assert np.allclose(np.linalg.norm(t[mid], axis=1) - np.linalg.norm(p[mid], axis=1),
                       0.25, atol=0.03)


def test_comb_on_sketch_bspline_uses_global_placement(doc):
    sk = sketch_bspline(doc)
    comb = make_curvature_comb((sk, ["Edge1"]), doc=doc)       # auto scale
    doc.recompute()
    assert_valid(comb)
    z = [v.z for v in comb.CombPoints]
    assert np.allclose(z, 3.0) and comb.MaxCurvature > 0 and comb.Scale > 0
    edge = sk.Shape.Edges[0]
    assert comb.CombPoints[0].distanceToPoint(edge.valueAt(edge.FirstParameter)) < 1e-9
    # longest tooth = 20 % of the bounding-box diagonal
    lengths = [a.distanceToPoint(b) for a, b in zip(comb.CombPoints, comb.CombTips)]
    assert max(lengths) == pytest.approx(0.2 * edge.BoundBox.DiagonalLength, rel=1e-6)


def test_comb_follows_source_and_properties(doc):
    obj = interpolated_feature(doc, circle_points())
    doc.recompute()
    comb = make_curvature_comb((obj, ["Edge1"]), scale=1.0, density=30, doc=doc)
    doc.recompute()
    k_before = comb.MaxCurvature
    bs = Part.BSplineCurve()
    bs.interpolate(Points=circle_points(r=4.0))
    obj.Shape = bs.toShape()
    doc.recompute()
    assert_valid(comb)
    assert comb.MaxCurvature == pytest.approx(k_before / 2, rel=0.02)
    comb.Density = 80
    comb.Scale = -1.0
    doc.recompute()
    assert len(comb.CombPoints) == 80
    p, t = comb.CombPoints[40], comb.CombTips[40]
    assert t.Length < p.Length                              # flipped: towards the centre
    assert find_combs(obj, ["Edge1"]) == [comb]


def test_comb_on_face_iso_curves(doc):
    cyl = doc.addObject("Part::Cylinder", "Cyl")
    cyl.Radius = 2.0
    doc.recompute()
    comb = make_curvature_comb((cyl, ["Face1"]), scale=1.0, density=20, iso_curves=3, doc=doc)
    doc.recompute()
    assert_valid(comb)
    assert list(comb.CombCounts) == [20] * 6        # 3 u-iso circles + 3 v-iso lines
    assert comb.MaxCurvature == pytest.approx(0.5, rel=1e-6)


def test_bad_source_marks_invalid(doc):
    obj = interpolated_feature(doc, circle_points())
    doc.recompute()
    comb = make_curvature_comb((obj, ["Edge1"]), scale=1.0, doc=doc)
    comb.Density = 1          # constraint clamps to 2: stays valid
    doc.recompute()
    assert_valid(comb)
    empty = doc.addObject("Part::Feature", "Empty")
    comb.Source = (empty, [])
    doc.recompute()
    assert not comb.isValid()


def test_save_reopen(doc, reopen):
    obj = interpolated_feature(doc, circle_points())
    doc.recompute()
    comb = make_curvature_comb((obj, ["Edge1"]), scale=0.5, density=40, doc=doc)
    doc.recompute()
    k, name, src_name = comb.MaxCurvature, comb.Name, obj.Name
    d2 = reopen(doc)
    c2 = d2.getObject(name)
    assert c2.MaxCurvature == pytest.approx(k) and len(c2.CombTips) == 40
    c2.Density = 60
    d2.recompute()
    assert_valid(c2)
    assert len(c2.CombTips) == 60
    assert c2.Source[0].Name == src_name and list(c2.Source[1]) == ["Edge1"]


def test_comb_data_pure_functions():
    e = Part.Circle(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 2.0).toShape(0, 2)
    c = comb_data.edge_comb(e, 11, 2.0)
    assert np.allclose(c.curvature, 0.5, rtol=1e-6)
    assert np.allclose(np.linalg.norm(c.tips, axis=1), 3.0, rtol=1e-6)
    line = Part.LineSegment(FreeCAD.Vector(), FreeCAD.Vector(1, 1, 0)).toShape()
    z = comb_data.edge_comb(line, 5, 1.0)
    assert np.allclose(z.curvature, 0) and np.allclose(z.tips, z.points)


def test_demo_part_builds(doc, tmp_path):
    from nurbs_wb.demos import quality
    lines = quality.build(doc, str(tmp_path))
    assert len(lines) == 5 and "positional" in lines[1]
    assert all(o.isValid() for o in doc.Objects)


def test_comb_on_workbench_interpolated_curve(doc):
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    pts = [(2 * math.cos(a), 2 * math.sin(a), 0) for a in np.linspace(0, math.pi, 7)]
    curve = make_interpolated_curve(points=pts, doc=doc)
    doc.recompute()
    comb = make_curvature_comb((curve, ["Edge1"]), scale=1.0, density=40, doc=doc)
    doc.recompute()
    assert_valid(comb)
    assert comb.MaxCurvature == pytest.approx(0.5, rel=0.05)   # W1 + FO on circle data
    before = comb.MaxCurvature
    curve.Parameterisation = "FSimp"                            # poor magnitudes (Table 4.6)
    curve.Magnitudes = "FSimp"
    doc.recompute()
    assert_valid(comb)
    assert abs(comb.MaxCurvature - before) > 1e-3               # the comb followed


def test_edit_comb_scale_is_kept_until_the_teeth_outgrow_the_view():
    from nurbs_wb.fc.comb_data import COMB_GROWTH, CombData, edit_comb_scale, scale_for_size

    def comb(kmax):
        k = np.array([0.0, kmax / 2, kmax])
        return CombData(points=np.zeros((3, 3)), tips=np.zeros((3, 3)), curvature=k)
    size, fraction = 50.0, 0.15
    s0 = edit_comb_scale(None, size, comb(0.2), fraction)
    assert s0 == scale_for_size(size, comb(0.2), fraction) and s0 * 0.2 == fraction * size
    assert edit_comb_scale(s0, size, comb(0.01), fraction) == s0          # straighter: kept
    grown = 0.2 * COMB_GROWTH
    assert edit_comb_scale(s0, size, comb(grown * 0.999), fraction) == s0
    s1 = edit_comb_scale(s0, size, comb(grown * 1.01), fraction)
    assert s1 < s0 and s1 * grown * 1.01 == pytest.approx(fraction * size)
    assert edit_comb_scale(None, size, comb(0.0), fraction) is None       # straight: none yet
    assert edit_comb_scale(s0, size, comb(0.0), fraction) == s0

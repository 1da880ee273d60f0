"""Headless FreeCAD: Bézier/NURBS fundamentals, conics, circles, least squares, the teapot."""
import math
import os

import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid

from nurbs_wb.core import bezier as bz
from nurbs_wb.core import conics
from nurbs_wb.core.approximate import approximate_curve
from nurbs_wb.errors import InputError
from nurbs_wb.fc import bpt_import
from nurbs_wb.fc.convert import bezier_curve_to_part, curve_from_part, curve_to_part, to_vectors
from nurbs_wb.features.approximated_curve import make_approximated_curve
from nurbs_wb.features.bezier_patches import make_bezier_patches, make_teapot, teapot_path
from nurbs_wb.features.control_polygon_curve import (control_polygon_core,
                                                     control_polygon_geometry,
                                                     make_control_polygon_curve,
                                                     make_subdivided_curves)
from nurbs_wb.features.nurbs_curve import (make_circle, make_conic, make_nurbs_curve,
                                           make_report_circle, make_report_conics)

P9 = np.array([[1, .5, .5], [2, 2, 2], [3, 5, 6], [8, 1, 6], [5, 1, 6], [10, 9, 6],
               [16, 5, 7], [2, 3, 4], [15, 16, 17]], dtype=float)
LOCAL = [(3, 4, 0), (5, 3, 0), (7, 2, 0), (4, -5, 0), (-3, 3, 0), (1, 1, 0)]
T = np.linspace(0.0, 1.0, 57)
TEAPOT_AREA = 52.886284366279725
TEAPOT_BOX = (-3.0, -2.0, 0.0, 3.525, 2.0, 3.15)


def part_values(geom, params):
    return np.array([[v.x, v.y, v.z] for v in (geom.value(float(u)) for u in params)])


# -- evaluations equal OCC's -----------------------------------------------------------

def test_bezier_equals_part_bezier():
    scale = np.abs(P9).max()
    occ = part_values(bezier_curve_to_part(P9), T)
    assert np.max(np.abs(bz.bezier_eval(P9, T) - occ)) <= 1e-12 * scale
    assert np.max(np.abs(bz.de_casteljau(P9, T)[0] - occ)) <= 1e-12 * scale
    w = np.array([1, 2, .5, 1, 3, 1, 1, .7, 1])
    occ_w = part_values(bezier_curve_to_part(P9, w), T)
    assert np.max(np.abs(bz.rational_bezier_eval(P9, w, T) - occ_w)) <= 1e-12 * scale


@pytest.mark.parametrize("kind, style", [("BSpline", "ClampedUniform"), ("BSpline", "Uniform"),
                                         ("NURBS", "ClampedUniform"), ("NURBS", "Uniform")])
def test_bspline_and_nurbs_equal_part_bspline(kind, style):
    weights = [1, 2, .5, 1, 3, 1, 1, .7, 1]
    _, core = control_polygon_core(P9, kind, 3, style, weights=weights)
    geom = control_polygon_geometry(P9, kind, 3, style, weights=weights)
    a, b = core.domain
    assert abs(geom.FirstParameter - a) < 1e-15 and abs(geom.LastParameter - b) < 1e-15
    u = a + (b - a) * T
    assert np.max(np.abs(core.evaluate(u) - part_values(geom, u))) <= 1e-12 * np.abs(P9).max()
    d1 = np.array([[v.x, v.y, v.z] for v in (geom.getD1(float(x))[1] for x in u)])
    np.testing.assert_allclose(core.derivative(u, 1), d1, rtol=1e-10, atol=1e-9)


def test_report_circle_exact_and_matches_part_circle():
    geom = curve_to_part(conics.report_circle())
    pts = part_values(geom, np.linspace(0, 1, 401))
    assert np.max(np.abs(np.linalg.norm(pts - [2, 2, 0], axis=1) - 1.0)) <= 1e-12
    circle = Part.Circle(FreeCAD.Vector(2, 2, 0), FreeCAD.Vector(0, 0, 1), 1.0)
    assert abs(geom.length() - circle.length()) < 1e-9
    for ang in np.linspace(0, 2 * math.pi, 13)[:-1]:
        q = circle.value(float(ang))
        assert geom.value(geom.parameter(q)).distanceToPoint(q) < 1e-9
    # the general constructor agrees with Part.Circle point by point (same start direction)
    mine = curve_to_part(conics.circle_curve((1, -1, 2), 3.0, (0, 0, 1), (1, 0, 0)))
    ref = Part.Circle(FreeCAD.Vector(1, -1, 2), FreeCAD.Vector(0, 0, 1), 3.0)
    for u in np.linspace(0, 1, 9):
        p = mine.value(float(u))
        assert ref.value(ref.parameter(p)).distanceToPoint(p) < 1e-12


# -- least squares against OCC's approximate -------------------------------------------

_t = np.linspace(0, 2 * np.pi, 60)
DATA = np.column_stack([np.cos(_t) * (1 + 0.3 * np.sin(3 * _t)), np.sin(_t), 0.2 * _t])


@pytest.mark.parametrize("continuity", ["C0", "C1", "C2"])
def test_lsq_equals_occ_approximate_with_the_same_knots(continuity):
    _, rec = approximate_curve(DATA, 10, degree=3, parameterisation="CL")
    bs = Part.BSplineCurve()
    bs.approximate(Points=to_vectors(DATA), Parameters=[float(u) for u in rec.parameters],
                   DegMin=3, DegMax=3, Continuity=continuity, Tolerance=1e-2)
    occ = curve_from_part(bs)
    mine, rec2 = approximate_curve(DATA, occ.n_poles, degree=3, parameters=rec.parameters, knots=occ.knots,
                                   interpolate_ends=True)
    assert np.max(np.abs(mine.poles - occ.poles)) < 1e-10
    occ_rms = np.sqrt(np.mean(np.linalg.norm(occ.evaluate(rec.parameters) - DATA, axis=1) ** 2))
    assert abs(rec2.rms_residual - occ_rms) < 1e-12


def test_lsq_differs_from_occ_where_settings_differ():
    """OCC picks uniform knots (and adds poles until its tolerance holds); we use averaging
    knots (9.68).  Same pole count, same parameters: the difference is reported."""
    bs = Part.BSplineCurve()
    _, rec = approximate_curve(DATA, 10, degree=3, parameterisation="CL")
    bs.approximate(Points=to_vectors(DATA), Parameters=[float(u) for u in rec.parameters],
                   DegMin=3, DegMax=3, Continuity="C2", Tolerance=1e-1)
    occ = curve_from_part(bs)
    mine, rec2 = approximate_curve(DATA, occ.n_poles, degree=3, parameters=rec.parameters)
    gap = np.max(np.linalg.norm(mine.evaluate(T) - occ.evaluate(T), axis=1))
    occ_res = np.linalg.norm(occ.evaluate(rec.parameters) - DATA, axis=1)
    print("\nLSQ vs OCC approximate (%d poles, C2): max curve distance %.4g; RMS ours %.4g, "
          "OCC %.4g; OCC knots %s" % (occ.n_poles, gap, rec2.rms_residual,
                                      np.sqrt(np.mean(occ_res ** 2)), bs.getKnots()))
    assert gap > 1e-6  # genuinely different knots ...
    assert gap < 0.2   # ... but both are fits of the same data


# -- objects ------------------------------------------------------------------------------

def test_control_polygon_curve_types_and_de_casteljau(doc, reopen_recompute):
    objs = {ct: make_control_polygon_curve(LOCAL, curve_type=ct, degree=3,
                                           weights=[1, 3, 1, 1, 1, 1],
                                           show_de_casteljau=True, t=0.3, doc=doc)
            for ct in ("Bezier", "BSpline", "NURBS")}
    for o in objs.values():
        assert_valid(o)
    bez = objs["Bezier"]
    assert isinstance(bez.Shape.Edges[0].Curve, Part.BezierCurve)
    assert bez.ActualDegree == 5
    assert len(bez.Shape.Edges) == 1                   # the Shape is the curve alone ...
    segments = sum(n - 1 for n in bez.ConstructionCounts)
    assert segments == 5 + 4 + 3 + 2 + 1                # ... the de Casteljau levels are shown
    assert len(bez.ConstructionPoints) == sum(bez.ConstructionCounts)
    assert len(bez.Shape.Vertexes) > 0
    pt, _ = bz.de_casteljau(np.array(LOCAL, float), 0.3)
    assert (bez.PointAtParameter - FreeCAD.Vector(*pt)).Length < 1e-12
    bsp = objs["BSpline"]
    assert isinstance(bsp.Shape.Edges[0].Curve, Part.BSplineCurve)
    assert "de Boor" in bsp.Note
    assert len(bsp.Shape.Edges) == 1
    assert sum(n - 1 for n in bsp.ConstructionCounts) == 3 + 2 + 1  # de Boor (p + 1 poles)
    c = bsp.Shape.Edges[0].Curve
    on_curve = c.value(c.FirstParameter + 0.3 * (c.LastParameter - c.FirstParameter))
    assert (bsp.PointAtParameter - on_curve).Length < 1e-12
    nrb = objs["NURBS"]
    c = nrb.Shape.Edges[0].Curve
    on_curve = c.value(c.FirstParameter + 0.3 * (c.LastParameter - c.FirstParameter))
    assert (nrb.PointAtParameter - on_curve).Length < 1e-12
    assert not bsp.Shape.Edges[0].Curve.isRational()
    assert objs["NURBS"].Shape.Edges[0].Curve.isRational()
    again = dict(zip(objs, reopen_recompute(doc, *objs.values())))
    assert again["Bezier"].ActualDegree == 5


def test_local_versus_global_control(doc):
    """Moving (3,4) to (3,-1): the Bézier curve changes everywhere, the B-spline locally."""
    moved = [(3, -1, 0)] + LOCAL[1:]
    shifts = {}
    for ct in ("Bezier", "BSpline"):
        a = make_control_polygon_curve(LOCAL, curve_type=ct, degree=2, doc=doc)
        b = make_control_polygon_curve(moved, curve_type=ct, degree=2, doc=doc)
        ca, cb = a.Shape.Edges[0].Curve, b.Shape.Edges[0].Curve
        u = np.linspace(ca.FirstParameter, ca.LastParameter, 101)
        shifts[ct] = np.linalg.norm(part_values(ca, u) - part_values(cb, u), axis=1)
    assert np.all(shifts["Bezier"][:-1] > 1e-12)          # global: every point moves
    assert np.all(shifts["BSpline"][60:] < 1e-12)          # local: the far part is untouched


def test_control_polygon_from_sketch(doc):
    import Sketcher  # noqa: F401  (registers the sketch type)
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    for a, b in zip(LOCAL[:-1], LOCAL[1:]):
        sk.addGeometry(Part.LineSegment(FreeCAD.Vector(*a), FreeCAD.Vector(*b)))
    doc.recompute()
    o = make_control_polygon_curve(sk, curve_type="Bezier", doc=doc)
    assert_valid(o)
    poles = o.Shape.Edges[0].Curve.getPoles()
    assert len(poles) == 6 and (poles[3] - FreeCAD.Vector(4, -5, 0)).Length < 1e-12


def test_control_polygon_refuses_bad_data(doc):
    o = make_control_polygon_curve(LOCAL, curve_type="BSpline", degree=3, doc=doc)
    assert_valid(o)
    good = o.Shape.Edges[0].Curve.getPoles()
    o.Degree = 6  # > points - 1
    doc.recompute()
    assert not o.isValid()
    assert o.Shape.Edges[0].Curve.getPoles() == good  # last good shape kept
    o.Degree = 3
    o.CurveType = "NURBS"
    o.Weights = [1, 1, -1, 1, 1, 1]
    doc.recompute()
    assert not o.isValid()
    with pytest.raises(InputError):
        control_polygon_core(LOCAL, "BSpline", 3, "Custom", knots=[0, 1])


def test_nurbs_curve_conics_and_circles(doc, reopen_recompute):
    c = make_report_circle(doc=doc)
    assert_valid(c)
    assert c.IsRational and c.NumberOfPoles == 7
    curve = c.Shape.Edges[0].Curve
    pts = part_values(curve, np.linspace(0, 1, 101))
    assert np.max(np.abs(np.linalg.norm(pts - [2, 2, 0], axis=1) - 1)) < 1e-12
    cons = make_report_conics(doc=doc)
    assert [k.ConicType for k in cons] == ["line", "ellipse", "parabola", "hyperbola"]
    for k in cons:
        assert_valid(k)
    arc = make_circle(centre=(1, 2, 3), radius=2.0, start_deg=30, end_deg=200, normal=(0, 1, 1),
                      xdir=(1, 0, 0), doc=doc)
    assert_valid(arc)
    assert arc.MaxRadiusError < 1e-12
    assert abs(arc.Shape.Length - 2.0 * math.radians(170)) < 1e-9
    again = reopen_recompute(doc, c, arc, *cons)
    assert again[-1].ConicType == "hyperbola"


def test_nurbs_objects_refuse_bad_data(doc):
    n = make_nurbs_curve(conics.REPORT_CIRCLE_POLES, weights=conics.REPORT_CIRCLE_WEIGHTS,
                         knots=conics.REPORT_CIRCLE_KNOTS, degree=2, doc=doc)
    assert_valid(n)
    n.Knots = [0, 0, 0, 1, 1, 1]  # wrong count
    doc.recompute()
    assert not n.isValid()
    n.Knots = list(conics.REPORT_CIRCLE_KNOTS)
    n.Weights = [1, 1]
    doc.recompute()
    assert not n.isValid()
    n.Weights = list(conics.REPORT_CIRCLE_WEIGHTS)
    doc.recompute()
    assert_valid(n)
    k = make_conic(weight=1.0, doc=doc)
    k.Weight = -2.0
    doc.recompute()
    assert not k.isValid()
    ci = make_circle(radius=1.0, doc=doc)
    ci.Radius = 0.0
    doc.recompute()
    assert not ci.isValid()


def test_approximated_curve_inputs_and_outputs(doc, reopen_recompute, tmp_path):
    a = make_approximated_curve(DATA, n_poles=12, degree=3, parameterisation="Cent", doc=doc)
    assert_valid(a)
    _, rec = approximate_curve(DATA, 12, degree=3, parameterisation="Cent")
    assert abs(a.MaxResidual.Value - rec.max_residual) < 1e-14 and a.NumberOfDataPoints == 60
    assert len(a.Residuals) == 60
    csv = tmp_path / "pts.csv"
    csv.write_text("x,y,z\n" + "\n".join("%.17g,%.17g,%.17g" % tuple(p) for p in DATA))
    b = make_approximated_curve(str(csv), n_poles=12, degree=3, parameterisation="Cent", doc=doc)
    assert_valid(b)
    assert abs(b.RMSResidual.Value - rec.rms_residual) < 1e-12
    import Points
    pts = doc.addObject("Points::Feature", "Cloud")
    pts.Points = Points.Points(to_vectors(DATA))
    doc.recompute()
    c = make_approximated_curve(pts, n_poles=12, degree=3, parameterisation="W2b", doc=doc)
    assert_valid(c)
    assert c.MaxResidual < 0.05
    e = make_approximated_curve(DATA, n_poles=60, degree=3, parameterisation="CL", doc=doc)
    assert_valid(e)
    assert e.MaxResidual < 1e-9  # as many poles as points: interpolation
    e.NumberOfPoles = 56
    doc.recompute()
    assert_valid(e)
    assert any("resampled" in w for w in e.Warnings)
    reopen_recompute(doc, a, b, c, e)


def test_approximated_curve_refuses_bad_data(doc, tmp_path):
    a = make_approximated_curve(DATA[:10], n_poles=8, degree=3, doc=doc)
    assert_valid(a)
    a.NumberOfPoles = 11  # more poles than points
    doc.recompute()
    assert not a.isValid()
    a.NumberOfPoles = 8
    a.PointWeights = [1.0, 2.0]
    doc.recompute()
    assert not a.isValid()
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2,3\n4,x,6\n")
    n = len(doc.Objects)
    with pytest.raises(InputError):                       # the factory leaves nothing behind
        make_approximated_curve(str(bad), n_poles=2, degree=1, doc=doc)
    assert len(doc.Objects) == n
    a.PointWeights = []
    a.PointsFile = str(bad)
    a.Points = []
    doc.recompute()
    assert not a.isValid()


# -- the teapot ----------------------------------------------------------------------------

def test_teapot_imports_as_32_faces_with_stable_area_and_box(doc, reopen_recompute):
    tp = make_teapot(doc=doc)
    assert_valid(tp)
    shape = tp.Shape
    assert len(shape.Faces) == 32 and tp.NumberOfPatches == 32
    assert all(isinstance(f.Surface, Part.BezierSurface) for f in shape.Faces)
    assert abs(shape.Area - TEAPOT_AREA) < 1e-9 * TEAPOT_AREA
    bb = shape.BoundBox
    np.testing.assert_allclose([bb.XMin, bb.YMin, bb.ZMin, bb.XMax, bb.YMax, bb.ZMax],
                               TEAPOT_BOX, atol=1e-7)
    assert tp.NumberOfShells == 4      # body, handle, spout, lid
    assert tp.SharedEdges == 52 and tp.CollapsedEdges == 8
    assert tp.MaxC0Gap == 0.0          # shared edges have identical control points
    assert tp.MaxG1AngleDeg < 1e-9     # and the classic data are G1 across them
    assert tp.MaxCurvatureMismatch > 1e-3  # ... but not G2 everywhere
    assert len(tp.ContinuityReport) == 2 + 52
    t2, = reopen_recompute(doc, tp)
    assert abs(t2.Shape.Area - TEAPOT_AREA) < 1e-9 * TEAPOT_AREA


def test_bpt_importer_api(doc, tmp_path):
    obj = bpt_import.insert(teapot_path(), doc.Name)
    assert obj.TypeId == "Part::Feature" and len(obj.Shape.Faces) == 32
    assert abs(obj.Shape.Area - TEAPOT_AREA) < 1e-9 * TEAPOT_AREA
    d = bpt_import.open(teapot_path())
    try:
        assert len(d.Objects) == 1 and len(d.Objects[0].Shape.Faces) == 32
    finally:
        FreeCAD.closeDocument(d.Name)
    one = tmp_path / "one.bpt"
    one.write_text("1\n" + ",".join(str(i) for i in range(1, 17)) + "\n16\n" +
                   "\n".join("%d,%d,%g" % (i % 4, i // 4, 0.1 * (i % 3)) for i in range(16)))
    shell = bpt_import.bpt_shape(str(one))
    assert shell.ShapeType == "Shell" and len(shell.Faces) == 1


def test_bezier_patches_refuses_bad_files(doc, tmp_path):
    bad = tmp_path / "bad.bpt"
    bad.write_text("1\n1,2,3\n")
    n = len(doc.Objects)
    with pytest.raises(InputError, match="line 2"):       # the factory leaves nothing behind
        make_bezier_patches(str(bad), doc=doc)
    assert len(doc.Objects) == n
    obj = make_bezier_patches(teapot_path(), doc=doc)
    obj.FileName = str(bad)                                # an edited object turns invalid
    doc.recompute()
    assert not obj.isValid()
    assert "line 2" in obj.getStatusString()
    obj.FileName = teapot_path()
    doc.recompute()
    assert_valid(obj)
    assert len(obj.Shape.Faces) == 32
    from nurbs_wb.errors import FileFormatError
    with pytest.raises(FileFormatError):
        bpt_import.import_bpt(str(bad), doc)
    assert os.path.isfile(teapot_path())


def test_teaching_demo_builds(doc, tmp_path):
    from nurbs_wb.demos import teaching
    lines = teaching.build(doc, str(tmp_path))
    assert any(line.startswith("Utah teapot: 32 Bezier faces") for line in lines)
    assert any("hyperbola" in line for line in lines)
    for obj in doc.Objects:
        assert_valid(obj)


def test_subdivision_objects_reproduce_the_curve(doc):
    o = make_control_polygon_curve(P9, curve_type="Bezier", t=0.3, doc=doc)
    assert len(o.LeftPoles) == 9 and len(o.RightPoles) == 9
    left, right = make_subdivided_curves(o)
    for part in (left, right):
        assert_valid(part)
    whole = o.Shape.Edges[0].Curve
    s = np.linspace(0, 1, 21)
    np.testing.assert_allclose(part_values(left.Shape.Edges[0].Curve, s),
                               part_values(whole, 0.3 * s), atol=1e-12)
    np.testing.assert_allclose(part_values(right.Shape.Edges[0].Curve, s),
                               part_values(whole, 0.3 + 0.7 * s), atol=1e-12)
    b = make_control_polygon_curve(P9, curve_type="BSpline", doc=doc)
    assert len(b.LeftPoles) == 0
    with pytest.raises(InputError):
        make_subdivided_curves(b)

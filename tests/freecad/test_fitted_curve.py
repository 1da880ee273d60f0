"""Headless FreeCAD: the fitted and the faired curve objects (tolerance measured by OCC on
the Part geometry, every option, save/reopen, clean errors)."""
import numpy as np
import pytest

import FreeCAD
import Part

from nurbs_wb.core.fit_samples import naca4, noisy_ellipse
from nurbs_wb.errors import NurbsError
from nurbs_wb.features.faired_curve import is_faired_curve, make_faired_curve
from nurbs_wb.features.fitted_curve import is_fitted_curve, make_fitted_curve

AIRFOIL = naca4("2412", 201, noise=1e-4)


def occ_distances(obj, points):
    """True distance of each point to the object's edge, measured by OCC."""
    edge = obj.Shape.Edges[0]
    return np.array([edge.distToShape(Part.Vertex(FreeCAD.Vector(*p)))[0] for p in points])


@pytest.mark.parametrize("options", [
    dict(),
    dict(energy="curvature"),
    dict(energy="jerk", degree=4),
    dict(degree=2, parameterisation="Cent"),
    dict(degree=5, ends=("free", "G0")),
    dict(end_tangents=((-1.0, 0.05, 0.0), (1.0, 0.02, 0.0))),
])
def test_fitted_curve_within_tolerance_by_occ(doc, options):
    tol = 1e-3
    obj = make_fitted_curve(points=AIRFOIL, doc=doc, tolerance=tol, **options)
    assert obj.isValid() and is_fitted_curve(obj)
    d = occ_distances(obj, AIRFOIL)
    assert d.max() <= tol * (1 + 1e-7)
    assert abs(d.max() - obj.MaxDeviation) <= 1e-7
    assert obj.NumberOfPoles == len(obj.Shape.Edges[0].Curve.getPoles())
    assert obj.NumberOfDataPoints == len(AIRFOIL) and len(obj.Deviations) == len(AIRFOIL)
    assert obj.Bending > 0 and obj.CurvatureVariation > 0


def test_cross_check_and_fewer_poles_than_occ(doc):
    obj = make_fitted_curve(points=AIRFOIL, doc=doc, tolerance=5e-4)
    assert obj.OCCPoles > 0 and obj.OCCMaxDeviation > 0 and obj.OCCSeconds >= 0
    assert obj.NumberOfPoles < obj.OCCPoles
    obj.CrossCheck = "Off"
    doc.recompute()
    assert obj.isValid() and obj.OCCPoles == -1


def test_closed_fitted_curve_is_periodic(doc):
    E = noisy_ellipse(200, noise=1e-3)
    obj = make_fitted_curve(points=E, doc=doc, tolerance=5e-3, closed=True)
    curve = obj.Shape.Edges[0].Curve
    assert obj.isValid() and curve.isPeriodic() and curve.isClosed()
    assert occ_distances(obj, E).max() <= 5e-3 * (1 + 1e-7)
    assert obj.OCCPoles == -1          # OCC's approximate is open only


def test_fitted_curve_follows_a_sketch(doc):
    import Sketcher
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    for p in AIRFOIL[::8]:
        sk.addGeometry(Part.Point(FreeCAD.Vector(*p)))
    doc.recompute()
    obj = make_fitted_curve(sk, doc=doc, tolerance=1e-3)
    n = obj.NumberOfDataPoints
    sk.addGeometry(Part.Point(FreeCAD.Vector(0.5, 0.3, 0)))
    doc.recompute()
    assert obj.isValid() and obj.NumberOfDataPoints == n + 1
    del Sketcher


@pytest.mark.parametrize("options, message", [
    (dict(tolerance=0.0), "tolerance"),
    (dict(tolerance=1e-3, degree=7, points=AIRFOIL[:5]), "at least 8 points"),
    (dict(tolerance=1e-3, ends="G1"), "tangent"),
    (dict(tolerance=1e-3, energy="nope"), "Energy"),
])
def test_bad_input_leaves_no_object(doc, options, message):
    points = options.pop("points", AIRFOIL)
    before = len(doc.Objects)
    with pytest.raises(NurbsError, match=message):
        make_fitted_curve(points=points, doc=doc, **options)
    assert len(doc.Objects) == before


def test_nan_point_is_a_clear_error(doc):
    bad = AIRFOIL.copy()
    bad[3, 0] = np.nan
    with pytest.raises(NurbsError):
        make_fitted_curve(points=bad, doc=doc, tolerance=1e-3)
    assert not doc.Objects


def test_faired_curve(doc):
    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 21)
    pts = [FreeCAD.Vector(x, 0.3 * np.sin(3 * x) + 0.004 * rng.standard_normal(), 0)
           for x in t]
    bs = Part.BSplineCurve()
    bs.interpolate(pts)
    src = doc.addObject("Part::Feature", "Wiggly")
    src.Shape = bs.toShape()
    obj = make_faired_curve((src, "Edge1"), doc=doc, tolerance=4e-3, continuity="G2")
    assert obj.isValid() and is_faired_curve(obj)
    assert obj.VariationAfter < 0.5 * obj.VariationBefore
    new = obj.Shape.Edges[0]
    samples = [bs.value(u) for u in np.linspace(bs.FirstParameter, bs.LastParameter, 400)]
    d = [new.distToShape(Part.Vertex(p))[0] for p in samples]
    assert max(d) <= 4e-3 * 1.01
    for u_old, u_new in ((bs.FirstParameter, new.FirstParameter),
                         (bs.LastParameter, new.LastParameter)):
        assert (bs.value(u_old) - new.valueAt(u_new)).Length < 1e-9
        t_old, t_new = bs.tangent(u_old)[0], new.tangentAt(u_new)
        assert (t_old - t_new).Length < 1e-7
        assert abs(bs.curvature(u_old) - new.curvatureAt(u_new)) < 1e-6 * (
            1 + bs.curvature(u_old))


def test_fair_refuses_a_circle(doc):
    circle = doc.addObject("Part::Circle", "Circle")
    doc.recompute()
    with pytest.raises(NurbsError, match="rational"):
        make_faired_curve(circle, doc=doc, tolerance=1e-3)
    assert [o.Name for o in doc.Objects] == ["Circle"]


def test_save_reopen_recompute(doc, reopen):
    fit = make_fitted_curve(points=AIRFOIL, doc=doc, tolerance=1e-3, energy="curvature",
                            cross_check="Off")
    src = doc.addObject("Part::Feature", "Src")
    src.Shape = fit.Shape.copy()
    fair = make_faired_curve(src, doc=doc, tolerance=2e-3, continuity=("G1", "G0"),
                             energy="curvature", refine=1)
    before = {o.Name: [tuple(v) for v in o.Shape.Edges[0].Curve.getPoles()]
              for o in (fit, fair)}
    doc2 = reopen(doc)
    for name, poles in before.items():
        obj = doc2.getObject(name)
        assert type(obj.Proxy).__name__ in ("FittedCurve", "FairedCurve")
        obj.touch()
    doc2.recompute()
    fit2, fair2 = doc2.getObject("FittedCurve"), doc2.getObject("FairedCurve")
    assert fit2.isValid() and fair2.isValid()
    assert fit2.Energy == "curvature" and fair2.StartContinuity == "G1" and fair2.Refine == 1
    for obj in (fit2, fair2):
        poles = np.array([tuple(v) for v in obj.Shape.Edges[0].Curve.getPoles()])
        np.testing.assert_allclose(poles, np.array(before[obj.Name]), atol=1e-9)


def test_unreachable_tolerance_keeps_a_draft(doc):
    """An unreachable tolerance is an option the Fit panel can change: the command's
    draft stays, invalid, with the message; without a draft the factory refuses and
    leaves nothing.  The whole Box (8 vertices) fits at the command's tolerance."""
    t = np.linspace(0, 1, 12)
    spike = np.c_[t, np.where(np.arange(12) == 6, 1.0, 0.0), 0 * t].tolist()
    obj = make_fitted_curve(points=spike, doc=doc, tolerance=1e-6, draft=True)
    assert not obj.isValid() and "cannot be reached" in obj.getStatusString()
    obj.Tolerance = 0.5
    doc.recompute()
    assert obj.isValid(), obj.getStatusString()
    with pytest.raises(NurbsError, match="larger tolerance"):
        make_fitted_curve(points=spike, doc=doc, tolerance=1e-6, name="Again")
    assert doc.getObject("Again") is None
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    fit = make_fitted_curve(box, doc=doc, tolerance=1e-3 * box.Shape.BoundBox.DiagonalLength)
    assert fit.isValid() and fit.MaxDeviation <= fit.Tolerance


def test_fit_of_two_points_says_what_is_needed(doc):
    line = doc.addObject("Part::Line", "Line")
    doc.recompute()
    with pytest.raises(NurbsError, match="at least 3 points, got 2; give more points$"):
        make_fitted_curve(line, doc=doc, tolerance=0.01)


def test_least_squares_defaults_fit_the_data(doc):
    from nurbs_wb.features.approximated_curve import make_approximated_curve
    line = doc.addObject("Part::Line", "Line")
    line.X2, line.Y2, line.Z2 = 10.0, 5.0, 0.0
    doc.recompute()
    obj = make_approximated_curve(line, doc=doc)
    assert obj.isValid() and obj.Degree == 1 and obj.NumberOfPoles == 2
    c = obj.Shape.Edges[0].Curve
    assert c.StartPoint.distanceToPoint(FreeCAD.Vector()) < 1e-9
    assert c.EndPoint.distanceToPoint(FreeCAD.Vector(10, 5, 0)) < 1e-9
    three = make_approximated_curve(points=[(0, 0, 0), (1, 1, 0), (2, 0, 0)], doc=doc)
    assert three.isValid() and three.Degree == 2 and three.NumberOfPoles == 3
    many = make_approximated_curve(points=[(x, x * x, 0) for x in range(20)], doc=doc)
    assert many.Degree == 3 and many.NumberOfPoles == 8
    with pytest.raises(NurbsError, match="lower the degree"):
        make_approximated_curve(line, doc=doc, degree=3, name="Cubic")


@pytest.mark.parametrize("kind", ["line", "box"])
def test_fair_a_straight_edge(doc, kind):
    if kind == "line":
        src = doc.addObject("Part::Line", "Line")
        src.X2, src.Y2 = 10.0, 3.0
        doc.recompute()
        source = src
    else:
        src = doc.addObject("Part::Box", "Box")
        doc.recompute()
        source = (src, "Edge1")
    obj = make_faired_curve(source, doc=doc, tolerance=0.01)
    assert obj.isValid(), obj.getStatusString()
    edge = obj.Shape.Edges[0]
    original = src.Shape.Edges[0]
    assert edge.Curve.Degree == 3
    for k in range(11):
        p = edge.valueAt(edge.FirstParameter + k / 10 * (edge.LastParameter
                                                         - edge.FirstParameter))
        assert original.Curve.toShape().distToShape(Part.Vertex(p))[0] < 1e-9
    # no corner: the energies before are defined, and 0 like those after
    assert abs(obj.BendingBefore) < 1e-20 and abs(obj.VariationBefore) < 1e-20
    assert "not defined" not in obj.Summary


def test_fair_a_polyline_edge(doc, reopen):
    """One degree-1 edge with a corner: no energies before (inf, the Summary says why),
    Refine adds knots, and OCC finds the corner within the tolerance."""
    poles = [FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 0, 0), FreeCAD.Vector(10, 10, 0)]
    bs = Part.BSplineCurve()
    bs.buildFromPolesMultsKnots(poles, [2, 1, 2], [0.0, 1.0, 2.0], False, 1)
    src = doc.addObject("Part::Feature", "Polyline")
    src.Shape = bs.toShape()
    tol = 0.1
    obj = make_faired_curve(src, doc=doc, tolerance=tol)
    assert obj.isValid(), obj.getStatusString()
    assert np.isinf(obj.BendingBefore) and np.isinf(obj.VariationBefore)
    assert np.isfinite(obj.BendingAfter) and obj.BendingAfter > 0
    assert "not defined (1 corner" in obj.Summary and not obj.Warnings
    poles0 = obj.NumberOfPoles
    corner = obj.Shape.Edges[0].distToShape(Part.Vertex(poles[1]))[0]
    assert corner <= tol * (1 + 1e-6)
    obj.Refine = 1
    doc.recompute()
    assert obj.isValid() and obj.NumberOfPoles > poles0 and obj.MaxDeviation <= tol
    assert obj.Shape.Edges[0].distToShape(Part.Vertex(poles[1]))[0] <= tol * (1 + 1e-6)
    name = obj.Name
    doc2 = reopen(doc)
    assert np.isinf(doc2.getObject(name).BendingBefore)


def test_fair_a_polygon_wire_of_several_edges(doc):
    """A polygon as a user makes one (Part.makePolygon: one wire of three line edges, and
    a closed one): its edges are joined into one degree-1 B-spline with two corners and
    faired within the tolerance of every vertex; a wire with an arc is refused by name."""
    V = FreeCAD.Vector
    pts = [V(0, 0, 0), V(10, 0, 0), V(10, 10, 0), V(20, 12, 0)]
    src = doc.addObject("Part::Feature", "Polygon")
    src.Shape = Part.makePolygon(pts)
    assert len(src.Shape.Edges) == 3
    tol = 0.2
    obj = make_faired_curve(src, doc=doc, tolerance=tol)
    assert obj.isValid(), obj.getStatusString()
    assert "not defined (2 corners" in obj.Summary
    edge = obj.Shape.Edges[0]
    for p in pts:
        assert edge.distToShape(Part.Vertex(p))[0] <= tol * (1 + 1e-6)
    assert src.Shape.distToShape(edge)[0] <= tol
    mixed = doc.addObject("Part::Feature", "Mixed")
    mixed.Shape = Part.Wire([Part.makeLine(V(0, 0, 0), V(10, 0, 0)),
                             Part.makeCircle(5, V(10, 5, 0), V(0, 0, 1), 270, 360)])
    n = len(doc.Objects)
    with pytest.raises(NurbsError, match="Mixed has arcs or conics"):
        make_faired_curve(mixed, doc=doc, tolerance=tol)
    assert len(doc.Objects) == n


def test_fair_of_a_wiggly_edge_meets_its_tolerance(doc):
    """The Fair command's default tolerance on a wiggly interpolant: the deviation it
    reports (measured densely) is within the tolerance, and OCC agrees."""
    pts = [FreeCAD.Vector(i * 5, (3 if i % 2 else -3) + 0.1 * i, 0) for i in range(10)]
    bs = Part.BSplineCurve()
    bs.interpolate(pts)
    src = doc.addObject("Part::Feature", "Wiggly")
    src.Shape = bs.toShape()
    doc.recompute()
    tol = 1e-3 * src.Shape.BoundBox.DiagonalLength
    obj = make_faired_curve((src, "Edge1"), doc=doc, tolerance=tol)
    assert obj.isValid() and obj.MaxDeviation <= tol and not obj.Warnings
    edge = src.Shape.Edges[0]
    a, b = edge.FirstParameter, edge.LastParameter
    new = obj.Shape.Edges[0]
    worst = max(new.distToShape(Part.Vertex(edge.valueAt(a + (b - a) * k / 2000)))[0]
                for k in range(2001))
    assert worst <= tol * (1 + 1e-6)

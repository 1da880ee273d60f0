"""Headless FreeCAD: edge sources, GCS curve objects and resampled curves."""
import math

import numpy as np
import pytest

import FreeCAD
import Part
from FreeCAD import Vector as V

from conftest import assert_valid
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.fc.edge_source import edge_source
from nurbs_wb.features.gcs_curve import make_gcs_curve
from nurbs_wb.features.resampled_curve import make_resampled_curve


def _feature(doc, shape, name):
    f = doc.addObject("Part::Feature", name)
    f.Shape = shape
    doc.recompute()
    return f


def _edges():
    circle = Part.makeCircle(2.0, V(1, 2, 3), V(0, 1, 1), 10, 200)
    circle.Placement = FreeCAD.Placement(V(5, 0, 0), FreeCAD.Rotation(V(0, 0, 1), 30))
    ellipse = Part.Ellipse(V(0, 0, 0), 3, 1).toShape(0.5, 2.5)
    ellipse.Placement = FreeCAD.Placement(V(1, 1, 1), FreeCAD.Rotation(V(1, 0, 0), 40))
    bs = Part.BSplineCurve()
    bs.interpolate([V(0, 0, 0), V(1, 1, 0), V(2, 0.5, 0), V(3, 2, 0), V(4, 1, 0)])
    bz = Part.BezierCurve()
    bz.setPoles([V(0, 0, 0), V(1, 2, 0), V(3, 2, 0), V(4, 0, 0)])
    line = Part.makeLine(V(0, 0, 0), V(1, 2, 3))
    offset = Part.OffsetCurve(bs, 0.2, V(0, 0, 1)).toShape()
    return {"circle": circle, "ellipse": ellipse, "bspline": bs.toShape(),
            "bezier": bz.toShape(), "line": line, "generic": offset}


@pytest.mark.parametrize("kind", ["circle", "ellipse", "bspline", "bezier", "line", "generic"])
def test_edge_source_matches_the_edge(kind):
    e = _edges()[kind]
    s = edge_source(e)
    assert s.kind == kind
    assert s.length == pytest.approx(e.Length, rel=1e-7)
    for t in np.linspace(e.FirstParameter, e.LastParameter, 5):
        xi = s.length_at_parameter(t)
        p = s.point_at_length(xi)
        assert np.allclose(p, list(e.valueAt(t)), atol=1e-9)
        tg = list(e.tangentAt(t))
        assert np.allclose(s.tangent_at_length(xi), tg, atol=1e-8)
        if kind != "line":
            assert abs(s.curvature_at_length(xi)) == pytest.approx(e.curvatureAt(t), rel=1e-6)


def test_edge_source_arc_length_by_part():
    e = _edges()["ellipse"]
    s = edge_source(e)
    xi = 0.37 * s.length
    t = e.getParameterByLength(xi)
    assert s.parameter_at_length(xi) == pytest.approx(t, abs=1e-7)


def test_gcs_object_and_reopen(doc, reopen):
    g = make_gcs_curve(S=24.0, r=-0.58, k0=0.16, k1=-0.65, tolerance=1e-7, doc=doc)
    doc.recompute()
    assert_valid(g)
    assert 0 < g.AchievedDeviation <= 1e-7
    assert g.Shape.Edges[0].Length == pytest.approx(24.0, abs=1e-6)
    assert g.InflectionLength.Value == pytest.approx(8.868, abs=1e-3)
    assert "ReadOnly" in g.getEditorMode("AchievedDeviation")
    from nurbs_wb.core.gcs import GCS
    ref = GCS(24.0, -0.58, 0.16, -0.65).point_at_length(24.0)
    assert np.allclose(list(g.Shape.Edges[0].valueAt(g.Shape.Edges[0].LastParameter)),
                       ref, atol=1e-7)
    r = make_resampled_curve((g, "Edge1"), spacing="icpd", count=10, doc=doc)
    assert_valid(r)
    assert r.PointCount == 10 and len(r.Points) == 10
    assert r.MaxPositionalError.Value == pytest.approx(6.43e-3, rel=0.05)   # chapter 5 test 2
    g.Kappa1 = -0.5
    g.Placement = FreeCAD.Placement(V(3, 4, 5), FreeCAD.Rotation(V(0, 0, 1), 90))
    doc.recompute()
    assert_valid(g)
    assert_valid(r)
    assert np.allclose(list(r.Points[0]), [3, 4, 5], atol=1e-9)      # follows the placement
    assert np.allclose(list(g.Shape.Edges[0].tangentAt(0.0)), [0, 1, 0], atol=1e-9)
    name_g, name_r, err = g.Name, r.Name, r.MaxPositionalError.Value
    d2 = reopen(doc)
    g2, r2 = d2.getObject(name_g), d2.getObject(name_r)
    d2.recompute()
    assert_valid(g2)
    assert_valid(r2)
    assert r2.MaxPositionalError.Value == pytest.approx(err, rel=1e-9)
    assert r2.Spacing == "icpd"


def test_resample_circle_ellipse_bspline(doc):
    e = _edges()
    circle = _feature(doc, Part.makeCircle(2.0, V(0, 0, 0), V(0, 0, 1), 0, 180), "Arc")
    rc = make_resampled_curve(circle, spacing="cpd", count_mode="winding", doc=doc)
    assert_valid(rc)
    assert rc.PointCount == 6                                    # (5.12) on 180 degrees
    pts = np.array([list(p) for p in rc.Points])
    ang = np.arctan2(pts[:, 1], pts[:, 0])
    assert np.allclose(ang, np.linspace(0, math.pi, 6), atol=1e-9)  # CPD = equal on a circle
    assert len(rc.Shape.Vertexes) >= 6 and len(rc.Shape.Edges) == 1
    ell = _feature(doc, e["ellipse"], "Ell")
    for m in ("distance", "angle", "weighted", "mia", "cpd", "icpd"):
        r = make_resampled_curve((ell, "Edge1"), spacing=m, count=7, doc=doc)
        assert_valid(r)
        assert 0 < r.MaxPositionalError < 0.05
    bs = _feature(doc, e["bspline"], "BS")
    r = make_resampled_curve((bs, ["Edge1"]), spacing="cpd", count_mode="tolerance",
                             tolerance=4e-3, doc=doc)
    assert_valid(r)
    assert r.MaxPositionalError <= 4e-3 and r.PointCount >= 3
    assert r.Condition < 1e-9


def test_resample_sketch_edge(doc):
    sk = doc.addObject("Sketcher::SketchObject", "Sketch")
    import Part as P
    sk.addGeometry(P.ArcOfCircle(P.Circle(V(0, 0, 0), V(0, 0, 1), 3.0), 0.0, 2.0))
    doc.recompute()
    r = make_resampled_curve((sk, "Edge1"), spacing="cpd", count=5, doc=doc)
    assert_valid(r)
    assert r.MaxPositionalError < 1e-3


def test_bad_input_gives_invalid_object_or_no_object(doc):
    n0 = len(doc.Objects)
    line = _feature(doc, _edges()["line"], "L")
    with pytest.raises(InputError, match="spacing"):
        make_resampled_curve(line, spacing="bogus", doc=doc)
    with pytest.raises(InputError, match="no source"):
        make_resampled_curve((None, "Edge1"), doc=doc)
    n1 = len(doc.Objects)
    assert n1 == n0 + 1                                        # only the line feature
    two = _feature(doc, Part.Compound([_edges()["line"], _edges()["bspline"]]), "Two")
    with pytest.raises(InputError, match="2 edges"):
        make_resampled_curve(two, doc=doc)
    assert len(doc.Objects) == n1 + 1
    with pytest.raises(InputError, match="r must be > -1"):
        make_gcs_curve(S=1.0, r=-2.0, k0=0.0, k1=1.0, doc=doc)
    assert len(doc.Objects) == n1 + 1
    # MIA on an inflecting source: refused with a message, nothing left behind
    bs = _feature(doc, _edges()["bspline"], "BS")
    n2 = len(doc.Objects)
    with pytest.raises(NurbsError, match="strictly convex"):
        make_resampled_curve((bs, "Edge1"), spacing="mia", count=7, doc=doc)
    assert len(doc.Objects) == n2
    # ... and an existing curve switched to MIA turns invalid, with the message
    r = make_resampled_curve((bs, "Edge1"), spacing="cpd", count=7, doc=doc)
    r.Spacing = "mia"
    doc.recompute()
    assert not r.isValid()
    assert "Invalid" in r.State
    assert "strictly convex" in r.getStatusString()
    g = make_gcs_curve(S=2.0, r=0.0, k0=0.0, k1=1.0, doc=doc)
    assert_valid(g)
    g.r = -3.0
    doc.recompute()
    assert not g.isValid()


def test_closed_edges_full_circle_and_periodic_bspline():
    circle = Part.makeCircle(2.0)
    s = edge_source(circle)
    assert s.length == pytest.approx(4 * math.pi, rel=1e-12)
    from nurbs_wb.core.spacing import space_points
    r = space_points(s, 9, spacing="cpd")[1]
    assert np.allclose(r.lengths, np.linspace(0, s.length, 9), atol=1e-10)
    bs = Part.BSplineCurve()
    bs.interpolate([V(0, 0, 0), V(2, 1, 0), V(3, 3, 0), V(1, 4, 0), V(-1, 2, 0)],
                   PeriodicFlag=True)
    e = bs.toShape()
    s = edge_source(e)
    assert s.kind == "bspline"
    assert s.length == pytest.approx(e.Length, rel=1e-9)
    r = space_points(s, 12, spacing="cpd")[1]
    assert r.condition < 1e-9

"""Edge analysis (positional and curvature error against a reference edge)."""
import math

import numpy as np
import pytest

import FreeCAD
import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc.edge_analysis import analyse_edge, analyse_object_edge


def circle_pts(n=7, r=1.0):
    return [FreeCAD.Vector(r * math.cos(a), r * math.sin(a), 0)
            for a in np.linspace(0, math.pi, n)]


def occ_edge(pts):
    bs = Part.BSplineCurve()
    bs.interpolate(Points=pts)
    return bs.toShape()


def test_against_exact_circle_and_self():
    edge = occ_edge(circle_pts())
    arc = Part.Circle(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 1.0).toShape(0, math.pi)
    res = analyse_edge(edge, arc)
    assert res.positional.errors[:, 0].max() < 1e-6 and res.positional.errors[:, -1].max() < 1e-6
    assert 1e-5 < res.positional.max < 0.05
    assert res.curvature.max_percent > 0
    assert res.params[0] == pytest.approx(0) and len(res.params) == 7
    assert res.data_lengths[-1] == pytest.approx(math.pi, rel=1e-6)
    # reversed reference edge gives the same numbers
    rev = Part.Circle(FreeCAD.Vector(), FreeCAD.Vector(0, 0, -1), 1.0).toShape(0, math.pi)
    assert analyse_edge(edge, rev).positional.max == pytest.approx(res.positional.max, rel=1e-4)
    # default reference: OCC's own interpolant through the same points -> ~0
    own = analyse_edge(edge)
    assert own.positional.max < 1e-7 and own.reference_name.startswith("OCC")
    assert any("positional" in line for line in own.summary_lines())


def test_object_data_points_with_placement(doc):
    obj = doc.addObject("Part::FeaturePython", "Interp")
    obj.addProperty("App::PropertyVectorList", "DataPoints", "Data", "")
    pts = circle_pts(5)
    obj.DataPoints = pts
    obj.Shape = occ_edge(pts)                  # local coordinates, then placed
    obj.Placement = FreeCAD.Placement(FreeCAD.Vector(0, 0, 2), FreeCAD.Rotation())
    res = analyse_object_edge(obj, "Edge1")
    assert res.data_source == "object property" and len(res.params) == 5
    assert np.allclose(res.data_points[:, 2], 2.0)


def test_non_bspline_edge_is_refused():
    line = Part.LineSegment(FreeCAD.Vector(), FreeCAD.Vector(1, 0, 0)).toShape()
    with pytest.raises(InputError, match="B-spline"):
        analyse_edge(line)


def test_workbench_interpolated_curve_uses_its_data_points(doc):
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    pts = [(math.cos(a), math.sin(a), 0) for a in np.linspace(0, math.pi, 6)]
    curve = make_interpolated_curve(points=pts, doc=doc)
    doc.recompute()
    res = analyse_object_edge(curve, "Edge1")
    assert res.data_source == "object property"
    assert res.params == pytest.approx(list(curve.DataParameters), abs=1e-9)
    arc = doc.addObject("Part::Feature", "Arc")
    arc.Shape = Part.Circle(FreeCAD.Vector(), FreeCAD.Vector(0, 0, 1), 1.0).toShape(0, math.pi)
    exact = analyse_object_edge(curve, "Edge1", reference=(arc, "Edge1"))
    assert 1e-5 < exact.positional.max < 5e-3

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


def test_what_is_not_an_edge_is_refused():
    for shape in (Part.Vertex(FreeCAD.Vector()), Part.makePlane(1, 1), Part.Shape()):
        with pytest.raises(InputError, match="edge"):
            analyse_edge(shape)


def _conic_edges():
    V = FreeCAD.Vector
    bezier = Part.BezierCurve()
    bezier.setPoles([V(0, 0, 0), V(1, 2, 0), V(3, 2, 0), V(4, 0, 0)])
    return {
        "line": (Part.LineSegment(V(0, 0, 0), V(10, 2, 0)).toShape(), lambda t: 0.0),
        "arc": (Part.Edge(Part.Circle(V(1, 2, 0), V(0, 0, 1), 5.0), 0.3, 2.2),
                lambda t: 1 / 5.0),
        "ellipse": (Part.Edge(Part.Ellipse(V(0, 0, 0), 20, 10), 0.0, 2.5),
                    lambda t: 20 * 10 / (20 ** 2 * math.sin(t) ** 2
                                         + 10 ** 2 * math.cos(t) ** 2) ** 1.5),
        "parabola": (Part.Edge(Part.Parabola(), -2.0, 2.0), None),
        "hyperbola": (Part.Edge(Part.Hyperbola(), -1.0, 1.0), None),
        "bezier": (bezier.toShape(), None),
    }


@pytest.mark.parametrize("kind", sorted(_conic_edges()))
def test_lines_arcs_and_conics_are_analysed_exactly(kind):
    """Any edge: its exact (rational) B-spline form, so the curve and its curvature are the
    edge's own (compared with the analytic curvature where there is one)."""
    from nurbs_wb.fc.edge_analysis import SAMPLE_POINTS, edge_bspline
    edge, kappa = _conic_edges()[kind]
    core = edge_bspline(edge)
    lo, hi = core.domain
    s = np.linspace(lo, hi, 41)
    P = core.evaluate(s)
    on = np.array([edge.distToShape(Part.Vertex(FreeCAD.Vector(*p)))[0] for p in P])
    assert on.max() < 1e-9, kind                               # the same curve ...
    d1, d2 = core.derivative(s, 1), core.derivative(s, 2)
    k_core = np.linalg.norm(np.cross(d1, d2), axis=1) / np.linalg.norm(d1, axis=1) ** 3
    u = np.array([edge.Curve.parameter(FreeCAD.Vector(*p)) for p in P])
    k_occ = np.array([edge.curvatureAt(float(x)) for x in u])
    assert np.allclose(k_core, k_occ, rtol=1e-9, atol=1e-12), kind   # ... its curvature
    if kappa is not None:
        assert np.allclose(k_occ, [kappa(x) for x in u], rtol=1e-9, atol=1e-12)
    ends = np.array([[p.x, p.y, p.z] for p in (edge.valueAt(edge.FirstParameter),
                                                edge.valueAt(edge.LastParameter))])
    res = analyse_edge(edge, edge)                             # against itself: zero
    # (4.7) matches arc-length fractions along chord-sampled spans: ~1e-7 of their length
    assert res.positional.max < 1e-6 * edge.Length and res.deviation.max < 1e-9, kind
    assert res.curvature.max_percent < 1e-4, kind
    assert len(res.data_points) == SAMPLE_POINTS
    assert np.allclose(res.data_points[[0, -1]], ends, atol=1e-9)
    default = analyse_edge(edge)                              # against OCC's interpolant
    assert np.isfinite(default.positional.max)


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


def _ellipse_curvature(P, a, b):
    t = np.arctan2(P[:, 1] / b, P[:, 0] / a)
    return a * b / (a ** 2 * np.sin(t) ** 2 + b ** 2 * np.cos(t) ** 2) ** 1.5


def test_full_circle_and_ellipse_primitives_are_analysed(doc):
    """A full ``Part::Circle`` and ``Part::Ellipse`` (closed: the first and last sample
    points coincide at the seam): analysed with the exact curvature, against OCC's periodic
    interpolant, against themselves (zero) and against each other."""
    circ = doc.addObject("Part::Circle", "Circle")
    circ.Radius = 5
    ell = doc.addObject("Part::Ellipse", "Ellipse")
    ell.MajorRadius, ell.MinorRadius = 6, 4
    doc.recompute()
    # against itself the curvature error is the measure's floor (chord-sampled spans,
    # (4.4)-(4.6)): ~1e-13 % on the circle, more where the ellipse's curvature varies
    for obj, kappa, floor in ((circ, lambda P: np.full(len(P), 0.2), 1e-4),
                              (ell, lambda P: _ellipse_curvature(P, 6.0, 4.0), 1e-2)):
        res = analyse_object_edge(obj)
        assert res.params[0] == 0 and res.params[-1] == pytest.approx(2 * math.pi)
        assert np.allclose(res.data_points[0], res.data_points[-1])
        from nurbs_wb.fc.edge_analysis import edge_bspline
        P = edge_bspline(obj.Shape.Edges[0]).evaluate(res.positional.u.ravel())
        assert np.allclose(np.abs(res.curvature.kappa_curve.ravel()), kappa(P), rtol=1e-9)
        assert 0 < res.positional.max < 0.1 * obj.Shape.Edges[0].Length
        own = analyse_object_edge(obj, reference=(obj, "Edge1"))
        assert own.positional.max < 1e-6 * obj.Shape.Edges[0].Length
        assert own.curvature.max_percent < floor and own.deviation.max < 1e-9
    both = analyse_object_edge(circ, reference=(ell, "Edge1"))
    assert both.positional.max == pytest.approx(1.0, abs=1e-6)    # (5, 0)-(6, 0), (0, 5)-(0, 4)
    assert both.curvature.max_percent > 1


def test_closed_interpolant_is_analysed_through_its_closing_span(doc):
    """A closed interpolated curve stores its data points without repeating the first:
    the analysis adds the closing span (back to the first point)."""
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    t = np.linspace(0, 2 * math.pi, 9)[:-1]
    curve = make_interpolated_curve(points=[(5 * math.cos(a), 3 * math.sin(a), 0) for a in t],
                                    closed=True, doc=doc)
    doc.recompute()
    res = analyse_object_edge(curve)
    assert len(res.params) == 9 and res.params[-1] == pytest.approx(1.0)
    assert np.allclose(res.data_points[-1], res.data_points[0])
    assert res.data_lengths[-1] == pytest.approx(res.data_lengths[-1] - res.data_lengths[0])
    assert np.all(np.diff(res.data_lengths) > 0)
    assert res.positional.per_span.shape == (8,) and res.positional.per_span[-1] > 0


def test_a_reference_the_points_do_not_follow_is_refused_in_words(doc):
    line = doc.addObject("Part::Line", "Line")
    line.X2, line.Y2 = 10, 5
    circ = doc.addObject("Part::Circle", "Circle")
    doc.recompute()
    with pytest.raises(InputError, match="not in order along the reference"):
        analyse_object_edge(line, reference=(circ, "Edge1"))


def test_a_straight_reference_has_no_relative_curvature_error_and_plots_zero(doc):
    """A line (against OCC's interpolant, also straight): the summary says in words that the
    relative curvature error is undefined (no "100 %"), the plot draws zero curvature on a
    readable axis (not a 1e-32 round-off scale); a curved reference still gives a number."""
    from nurbs_wb.gui.analysis_panel import curvature_figure
    line = doc.addObject("Part::Line", "Line")
    line.X2, line.Y2 = 10, 5
    arc = doc.addObject("Part::Circle", "Arc")
    arc.Radius, arc.Angle2 = 5, 120
    doc.recompute()
    res = analyse_object_edge(line)
    assert res.curvature.straight
    text = "\n".join(res.summary_lines())
    assert "the reference is straight: the relative curvature error is undefined" in text
    assert "%" not in text and "rho" not in text
    fig = curvature_figure(res)
    curv, pos = fig.axes[:2]
    for ax, top, drawn in ((curv, 1 / line.Shape.Length, 2), (pos, 1e-3 * line.Shape.Length, 1)):
        assert all(not np.any(ln.get_ydata()) for ln in ax.get_lines()[:drawn])
        assert ax.get_ylim() == pytest.approx((0.0, top))
    curved = analyse_object_edge(arc)
    assert not curved.curvature.straight
    text = "\n".join(curved.summary_lines())
    assert "max curvature error: " in text and "5 % of the largest true curvature" in text
    assert "rho" not in text and "|k" not in text
    ylim = curvature_figure(curved).axes[0].get_ylim()
    assert ylim[0] == 0 and ylim[1] > 0.2

"""Headless FreeCAD: a data point that repeats the one before it is handled the same way
from every source of an interpolated curve - typed points, a CSV file, a sketch's points,
a Points object, picked vertices: it is dropped and the warning names it, counting from 1;
the shared end of two connected segments is one point and no warning."""
import FreeCAD
import Part
import pytest

from conftest import assert_valid
from nurbs_wb.features.interpolated_curve import make_interpolated_curve

V = FreeCAD.Vector
PTS = [(0, 0, 0), (10, 6, 0), (10, 6, 0), (20, 8, 0), (30, 5, 0), (40, 0, 0)]
WARNING = "point 3 repeats the point before it and was dropped"


def _typed(doc, tmp_path):
    return make_interpolated_curve(points=PTS, doc=doc)


def _csv(doc, tmp_path):
    path = tmp_path / "points.csv"
    path.write_text("x,y,z\n" + "".join("%g,%g,%g\n" % p for p in PTS))
    return make_interpolated_curve(file=str(path), doc=doc)


def _sketch(doc, tmp_path):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", "Points")
    for p in PTS:
        sk.addGeometry(Part.Point(V(*p)))
    doc.recompute()
    return make_interpolated_curve(sk, doc=doc)


def _points_object(doc, tmp_path):
    import Points
    obj = doc.addObject("Points::Feature", "Cloud")
    obj.Points = Points.Points([V(*p) for p in PTS])
    doc.recompute()
    return make_interpolated_curve(obj, doc=doc)


def _vertex_picks(doc, tmp_path):
    obj = doc.addObject("Part::Feature", "Dots")
    distinct = [p for i, p in enumerate(PTS) if i != 2]
    obj.Shape = Part.Compound([Part.Vertex(V(*p)) for p in distinct])
    doc.recompute()
    subs = ["Vertex1", "Vertex2", "Vertex2", "Vertex3", "Vertex4", "Vertex5"]
    return make_interpolated_curve((obj, subs), doc=doc)


@pytest.mark.parametrize("source", [_typed, _csv, _sketch, _points_object, _vertex_picks])
def test_a_repeated_point_is_dropped_and_named_from_every_source(doc, tmp_path, source):
    curve = source(doc, tmp_path)
    assert_valid(curve)
    assert curve.NumberOfPoints == len(PTS) - 1
    assert WARNING in list(curve.Warnings)


@pytest.mark.parametrize("factory", ["make_fitted_curve", "make_approximated_curve"])
def test_every_curve_object_drops_and_names_a_repeat(doc, tmp_path, factory):
    """The fitted and least-squares curves treat a repeated point as the interpolated
    curve does (they refused the data before)."""
    import nurbs_wb
    path = tmp_path / "points.csv"
    path.write_text("x,y,z\n" + "".join("%g,%g,%g\n" % p for p in PTS))
    options = dict(tolerance=0.05) if factory == "make_fitted_curve" else dict(n_poles=4)
    curve = getattr(nurbs_wb, factory)(file=str(path), doc=doc, **options)
    assert_valid(curve)
    assert curve.NumberOfDataPoints == len(PTS) - 1
    assert WARNING in list(curve.Warnings)


def test_connected_segments_share_their_end_without_a_warning(doc):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", "Polyline")
    corners = [V(0, 0, 0), V(10, 6, 0), V(20, 8, 0), V(30, 5, 0), V(40, 0, 0)]
    for a, b in zip(corners, corners[1:]):
        sk.addGeometry(Part.LineSegment(a, b))
    doc.recompute()
    curve = make_interpolated_curve(sk, doc=doc)
    assert_valid(curve)
    assert curve.NumberOfPoints == 5
    assert not [w for w in curve.Warnings if "repeat" in w]



def test_point_numbers_count_the_points_as_given_when_a_repeat_is_dropped(doc):
    """TangentPoints name the 4th point as given, (20, 8, 0), although the repeated 3rd one is
    dropped before the build; the derivative there follows the typed direction."""
    import numpy as np
    curve = make_interpolated_curve(points=PTS, doc=doc, TangentPoints=[4],
                                    PointTangents=[V(1, -1, 0)])
    assert_valid(curve)
    assert WARNING in list(curve.Warnings)
    k = [tuple(v) for v in curve.DataPoints].index((20.0, 8.0, 0.0))
    d = curve.Shape.Edges[0].derivative1At(curve.DataParameters[k])
    want = np.array([1.0, -1.0, 0.0]) / np.sqrt(2.0)
    assert np.linalg.norm(np.array([d.x, d.y, d.z]) / d.Length - want) < 1e-12


def test_seam_counts_the_points_as_given_when_a_repeat_is_dropped(doc):
    loop = [(0, 0, 0), (10, 0, 0), (10, 0, 0), (14, 8, 0), (5, 12, 0), (-4, 6, 0)]
    curve = make_interpolated_curve(points=loop, doc=doc, closed=True, seam_point=4)
    assert_valid(curve)
    assert tuple(curve.DataPoints[0]) == (14.0, 8.0, 0.0)


def test_a_build_s_new_warnings_reach_the_report_view_once(doc, monkeypatch):
    """Warnings are also reported (one line naming the object) where no panel shows them
    -- an imported file, a script -- and not again by a rebuild that has the same ones."""
    from nurbs_wb.features import base
    said = []
    monkeypatch.setattr(base, "report_warning", said.append)
    curve = make_interpolated_curve(points=PTS, doc=doc)
    assert said == ["%s: %s\n" % (curve.Label, WARNING)]
    curve.Degree = 2
    doc.recompute()
    assert_valid(curve)
    assert len(said) == 1                           # the same warning: not repeated
    curve.TypedPoints = [V(*p) for i, p in enumerate(PTS) if i != 2]
    doc.recompute()
    assert list(curve.Warnings) == [] and len(said) == 1
    curve.TypedPoints = [V(*p) for p in PTS]
    doc.recompute()
    assert len(said) == 2                           # back again: said again

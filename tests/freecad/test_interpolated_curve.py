"""Interpolated curve feature: inputs, recompute, methods, save/reopen,
OCC cross-check, bad input."""
import os
import subprocess
import textwrap

import numpy as np
import pytest

import FreeCAD
import Part
import Points
import Sketcher  # noqa: F401

from conftest import assert_valid

from nurbs_wb.core.knots import KNOT_METHODS
from nurbs_wb.core.magnitudes import MAGNITUDES
from nurbs_wb.core.parameterisation import PARAMETERISATIONS
from nurbs_wb.core.tangents import TANGENT_METHODS
from nurbs_wb.errors import FileFormatError, InputError, MethodDomainError, NurbsError
from nurbs_wb.features.interpolated_curve import (END_TANGENT_MODES, InterpolatedCurve,
                                                  make_interpolated_curve)
from nurbs_wb.fc.points import points_from_object
from nurbs_wb.io.points_file import write_points

V = FreeCAD.Vector
# gentle planar data: every method (W2a included: turning < 36.9 deg) is in its domain
ANG = np.radians(np.array([0.0, 12.0, 22.0, 35.0, 44.0, 58.0, 70.0]))
DATA = np.c_[40 * np.cos(ANG), 30 * np.sin(ANG), 2.0 * np.arange(len(ANG))]


def _vectors(a):
    return [V(*map(float, p)) for p in a]


def _poles(obj):
    return np.array([[p.x, p.y, p.z] for p in obj.Shape.Edges[0].Curve.getPoles()])


def _max_dist_to_points(obj, pts):
    edge = obj.Shape.Edges[0]
    return max(edge.distToShape(Part.Vertex(V(*map(float, p))))[0] for p in pts)


def _sketch_of_points(doc, pts, name="Sketch"):
    sk = doc.addObject("Sketcher::SketchObject", name)
    for p in pts:
        sk.addGeometry(Part.Point(V(float(p[0]), float(p[1]), 0.0)))
    doc.recompute()
    return sk


def _status(obj):
    return obj.getStatusString()


# -- inputs ----------------------------------------------------------------------------

def test_from_sketch_points_and_follow_a_moved_point(doc):
    pts2d = DATA[:, :2]
    sk = _sketch_of_points(doc, pts2d)
    sk.Placement = FreeCAD.Placement(V(0, 0, 10), FreeCAD.Rotation(V(1, 0, 0), 30))
    doc.recompute()
    obj = make_interpolated_curve(sk, doc=doc)
    doc.recompute()
    assert_valid(obj)
    glob = points_from_object(sk)
    assert obj.NumberOfPoints == len(pts2d)
    assert _max_dist_to_points(obj, glob) < 1e-7
    assert abs(obj.Shape.Edges[0].Vertexes[0].Point.z - 10.0) < 1e-9  # placement applied
    assert obj.Shape.Edges[0].Curve.NbPoles == len(pts2d) + 2          # constrained cubic
    sk.movePoint(3, 1, V(33.0, 19.0, 0))
    doc.recompute()
    assert_valid(obj)
    moved = sk.getGlobalPlacement().multVec(V(33.0, 19.0, 0))
    assert (obj.DataPoints[3] - moved).Length < 1e-9
    assert obj.Shape.Edges[0].distToShape(Part.Vertex(moved))[0] < 1e-7


def test_from_sketch_polyline_vertices_and_selected_vertices(doc):
    sk = doc.addObject("Sketcher::SketchObject", "Poly")
    corners = [V(0, 0, 0), V(10, 4, 0), V(20, 3, 0), V(30, 8, 0), V(40, 0, 0)]
    for a, b in zip(corners[:-1], corners[1:]):
        sk.addGeometry(Part.LineSegment(a, b))
    sk.addGeometry(Part.LineSegment(V(0, 20, 0), V(40, 20, 0)), True)  # construction: skipped
    doc.recompute()
    obj = make_interpolated_curve(sk, doc=doc)
    doc.recompute()
    assert_valid(obj)
    assert obj.NumberOfPoints == 5
    names = ["Vertex%d" % (i + 1) for i, v in enumerate(sk.Shape.Vertexes)
             if (v.Point - corners[0]).Length < 1e-9 or (v.Point - corners[2]).Length < 1e-9
             or (v.Point - corners[4]).Length < 1e-9]
    sub = make_interpolated_curve((sk, names), doc=doc, parameterisation="CL",
                                  magnitudes="TCL")
    doc.recompute()
    assert_valid(sub)
    got = [(p.x, p.y) for p in sub.DataPoints]
    want = [(sk.getSubObject(n).Point.x, sk.getSubObject(n).Point.y) for n in names]
    assert got == want                                   # the given order


def test_from_vertices_of_shapes_in_given_order_inside_a_container(doc):
    box = doc.addObject("Part::Box", "Box")
    box.Placement.Base = V(5, 0, 0)
    part = doc.addObject("App::Part", "Container")
    part.addObject(box)
    part.Placement.Base = V(0, 100, 0)
    doc.recompute()
    order = ["Vertex1", "Vertex2", "Vertex4", "Vertex8"]
    obj = make_interpolated_curve((box, order), doc=doc)
    doc.recompute()
    assert_valid(obj)
    want = [box.getSubObject(n).Point + V(0, 100, 0) for n in order]
    for got, w in zip(obj.DataPoints, want):
        assert (got - w).Length < 1e-9


def test_from_points_object_draft_like_object_and_wire(doc):
    cloud = doc.addObject("Points::Feature", "Cloud")
    cloud.Points = Points.Points(_vectors(DATA))
    cloud.Placement.Base = V(0, 0, 50)
    wire_obj = doc.addObject("Part::Feature", "Wire")
    wire_obj.Shape = Part.makePolygon(_vectors(DATA))
    # a Draft Wire/BSpline stores local Points plus a Placement (Draft itself needs
    # the GUI modules, so an object with the same two properties stands in)
    draft = doc.addObject("Part::FeaturePython", "DraftLike")
    draft.addProperty("App::PropertyVectorList", "Points", "Draft", "")
    draft.Points = _vectors(DATA)
    draft.Placement.Base = V(0, -7, 0)
    doc.recompute()
    for src, offset in ((cloud, V(0, 0, 50)), (wire_obj, V()), (draft, V(0, -7, 0))):
        obj = make_interpolated_curve(src, doc=doc)
        doc.recompute()
        assert_valid(obj)
        assert obj.NumberOfPoints == len(DATA), src.Name
        tol = 1e-5 if src is cloud else 1e-9   # Points kernels store float32
        assert (obj.DataPoints[2] - (V(*DATA[2]) + offset)).Length < tol, src.Name


def test_from_csv_files_good_relative_and_malformed(doc, tmp_path):
    good = tmp_path / "good.csv"
    good.write_text("# sample\nx;y;z\n" + "\n".join(";".join(repr(float(v)) for v in p)
                                                    for p in DATA) + "\n")
    obj = make_interpolated_curve(file=str(good), doc=doc)
    doc.recompute()
    assert_valid(obj)
    np.testing.assert_allclose([[p.x, p.y, p.z] for p in obj.DataPoints], DATA)
    doc.saveAs(str(tmp_path / "rel.FCStd"))
    obj.PointsFile = "good.csv"                         # relative to the document
    doc.recompute()
    assert_valid(obj)

    bad = tmp_path / "bad.csv"
    bad.write_text("0,0,0\n1,1,one\n2,0,0\n3,3\n")
    n_before = len(doc.Objects)
    with pytest.raises(FileFormatError) as info:
        make_interpolated_curve(file=str(bad), doc=doc)
    assert "line 2" in str(info.value) and "line 4" in str(info.value)
    assert len(doc.Objects) == n_before                 # no half-made object

    poles = _poles(obj)
    obj.PointsFile = str(bad)
    doc.recompute()
    assert not obj.isValid()
    assert "line 2" in _status(obj) and "line 4" in _status(obj)
    np.testing.assert_array_equal(_poles(obj), poles)   # last good shape kept


# -- methods ----------------------------------------------------------------------------

def _method_cases():
    cases = [dict(parameterisation=p) for p in PARAMETERISATIONS]
    cases += [dict(magnitudes=m) for m in MAGNITUDES]
    cases += [dict(knots=k) for k in KNOT_METHODS]
    cases += [dict(tangent_method=t) for t in TANGENT_METHODS]
    cases += [dict(constrained=False), dict(closed=True), dict(degree=2), dict(degree=5),
              dict(constrained=False, knots="averaged", degree=4)]
    cases += [dict(EndTangentMode=m) for m in END_TANGENT_MODES]
    return cases


@pytest.mark.parametrize("case", _method_cases(), ids=lambda c: ",".join(
    "%s=%s" % kv for kv in c.items()))
def test_every_method_identifier_builds_a_valid_object(doc, case):
    case = dict(case)
    if case.get("parameterisation") == "Custom":
        case["parameters"] = list(np.linspace(0, 1, len(DATA)) ** 1.2)
        case["magnitudes"] = "TCL"          # Custom parameters have no Own magnitudes
        del case["parameterisation"]
    if case.get("magnitudes") == "Custom":
        case["end_magnitudes"] = [60.0, 70.0]
        del case["magnitudes"]
    mode = case.pop("EndTangentMode", None)
    if mode == "Typed":
        case["end_tangents"] = [(0, 1, 0), (-1, 0.2, 0)]
    elif mode == "FromAdjacentEdges":
        line = doc.addObject("Part::Feature", "Lead")
        line.Shape = Part.makeLine(V(*DATA[0]) - V(0, 10, 0), V(*DATA[0]))
        doc.recompute()
        case["start_edge"] = (line, ["Edge1"])
    pts = DATA
    if case.get("closed"):
        a = np.linspace(0, 2 * np.pi, 10, endpoint=False)
        pts = np.c_[30 * np.cos(a), 20 * np.sin(a), 3 * np.sin(2 * a)]
    obj = make_interpolated_curve(points=_vectors(pts), doc=doc, **case)
    doc.recompute()
    assert_valid(obj)
    assert _max_dist_to_points(obj, pts) < 1e-7
    if mode is not None:     # the first release's end-tangent modes, now end conditions
        assert obj.StartFrom == {"FromAdjacentEdges": "Edge"}.get(mode, mode)
    if "closed" in case:
        assert obj.Shape.Edges[0].Curve.isPeriodic()
    assert obj.CrossCheckDeviation >= 0 and obj.CrossCheckMode


@pytest.mark.parametrize("par, mag", [("W1", "FO"), ("CL", "TCL"), ("CA", "TAL"),
                                      ("FSimp", "FSimp"), ("W0", "Own"), ("Cent", "FO")])
def test_crosscheck_round_off_for_constrained_cubic_natural(doc, par, mag):
    obj = make_interpolated_curve(points=_vectors(DATA), doc=doc, parameterisation=par,
                                  magnitudes=mag)
    doc.recompute()
    assert_valid(obj)
    assert obj.CrossCheckMode.startswith("same-system")
    assert 0 <= obj.CrossCheckPoleDifference < 1e-9
    assert obj.CrossCheckRelative < 1e-9
    assert len(obj.CrossCheckPerSpan) == len(DATA) - 1


def test_crosscheck_other_settings_report_a_shape_deviation(doc):
    obj = make_interpolated_curve(points=_vectors(DATA), doc=doc, knots="averaged")
    doc.recompute()
    assert_valid(obj)
    assert obj.CrossCheckMode.startswith("occ-defaults")
    assert obj.CrossCheckPoleDifference == -1.0
    assert 0 < obj.CrossCheckRelative < 0.05


def test_end_tangent_from_adjacent_edge_and_typed(doc):
    lead = doc.addObject("Part::Feature", "Lead")
    lead.Shape = Part.makeLine(V(*DATA[0]) + V(0, -10, 0), V(*DATA[0]))   # arrives along +y
    tail = doc.addObject("Part::Feature", "Tail")
    tail.Shape = Part.makeLine(V(*DATA[-1]) + V(-10, 0, 0), V(*DATA[-1]))  # ends at last pt
    doc.recompute()
    obj = make_interpolated_curve(points=_vectors(DATA), doc=doc,
                                  start_edge=(lead, ["Edge1"]), end_edge=(tail, ["Edge1"]))
    doc.recompute()
    assert_valid(obj)
    edge = obj.Shape.Edges[0]
    t0 = edge.tangentAt(edge.FirstParameter)
    t1 = edge.tangentAt(edge.LastParameter)
    assert (t0 - V(0, 1, 0)).Length < 1e-9
    assert (t1 - V(-1, 0, 0)).Length < 1e-9   # the tail ends at the last point: run it back
    typed = make_interpolated_curve(points=_vectors(DATA), doc=doc,
                                    end_tangents=[(1, 1, 0), (0, 0, 0)])
    doc.recompute()
    assert_valid(typed)
    e = typed.Shape.Edges[0]
    assert (e.tangentAt(e.FirstParameter) - V(1, 1, 0).normalize()).Length < 1e-9
    assert "estimated" in typed.TangentSource               # the zero end was estimated


# -- save / reopen ------------------------------------------------------------------------

def test_save_reopen_recompute_same_poles(doc, reopen, tmp_path):
    sk = _sketch_of_points(doc, DATA[:, :2])
    obj = make_interpolated_curve(sk, doc=doc, parameterisation="CA", magnitudes="TAL")
    doc.recompute()
    assert_valid(obj)
    poles, name = _poles(obj), obj.Name
    doc2 = reopen(doc)
    obj2 = doc2.getObject(name)
    assert isinstance(obj2.Proxy, InterpolatedCurve)
    np.testing.assert_allclose(_poles(obj2), poles, rtol=0, atol=1e-12)  # stored shape
    assert obj2.Parameterisation == "CA"
    assert list(obj2.getEnumerationsOfProperty("Parameterisation")) == list(PARAMETERISATIONS)
    obj2.touch()
    doc2.recompute()
    assert_valid(obj2)
    np.testing.assert_allclose(_poles(obj2), poles, rtol=0, atol=1e-12)


def test_file_opened_without_the_workbench_keeps_its_shape(doc, tmp_path, python_exe):
    obj = make_interpolated_curve(points=_vectors(DATA), doc=doc)
    doc.recompute()
    assert_valid(obj)
    path = str(tmp_path / "nowb.FCStd")
    doc.saveAs(path)
    n_poles = obj.Shape.Edges[0].Curve.NbPoles
    script = textwrap.dedent("""
        import atexit, os, shutil, sys, tempfile
        os.environ["FREECAD_USER_HOME"] = home = tempfile.mkdtemp(prefix="nurbswb-home-")
        atexit.register(shutil.rmtree, home, True)
        sys.path = [p for p in sys.path if "nurbs_wb" not in p and p not in ("", %r)]
        sys.path.append("/usr/lib/freecad-python3/lib")
        import FreeCAD
        d = FreeCAD.openDocument(%r)
        o = d.getObject(%r)
        print("RESULT", o.Shape.isNull(), len(o.Shape.Edges), o.Shape.Edges[0].Curve.NbPoles,
              "nurbs_wb" in sys.modules, isinstance(o.Proxy, FreeCAD.Base.__class__))
    """) % (os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
            path, obj.Name)
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    out = subprocess.run([python_exe, "-c", script], capture_output=True, text=True,
                         cwd=str(tmp_path), env=env, timeout=120)
    line = [ln for ln in out.stdout.splitlines() if ln.startswith("RESULT")]
    assert line, out.stdout + out.stderr
    # shape kept, and the workbench really was not importable there
    assert line[0].split()[1:5] == ["False", "1", str(n_poles), "False"]


# -- bad input ----------------------------------------------------------------------------

BAD_FACTORY_INPUTS = [
    (dict(points=[(0, 0, 0)]), InputError, "at least 2 points"),
    (dict(points=[(1, 0, 0), (1, 0, 0), (1, 0, 0)]), InputError, "coincide"),
    (dict(points=[(0, 0, 0), (1, float("nan"), 0), (2, 1, 0)]), InputError, "NaN"),
    (dict(points=[(0, 0, 0), (10, 10, 0), (20, 0, 0), (30, 10, 0)], parameterisation="W2a",
          strict=True), MethodDomainError, "W2a"),
    (dict(points=DATA, parameters=[0, 0.5, 1]), NurbsError, "parameter"),
    (dict(points=DATA, end_tangents=[(0, 0, 0), (0, 0, 0)]), InputError, "Typed"),
    (dict(points=DATA, StartFrom="Edge", EndFrom="Edge"), InputError, "neither"),
    (dict(points=DATA, parameterisation="Nope"), InputError, "Parameterisation"),
    (dict(points=DATA, smoothing=3), InputError, "unknown option"),
    (dict(), InputError, "no points"),
    (dict(points=DATA[:3], degree=5, constrained=False), InputError, ""),
]


@pytest.mark.parametrize("kwargs, exc, fragment", BAD_FACTORY_INPUTS)
def test_bad_input_raises_and_leaves_no_object(doc, kwargs, exc, fragment):
    kwargs = dict(kwargs)
    if "points" in kwargs:
        kwargs["points"] = _vectors(np.asarray(kwargs["points"], dtype=float))
    n_before = len(doc.Objects)
    with pytest.raises(exc) as info:
        make_interpolated_curve(doc=doc, **kwargs)
    assert fragment in str(info.value)
    assert len(doc.Objects) == n_before


def test_bad_input_after_a_good_build_keeps_the_last_shape(doc):
    obj = make_interpolated_curve(points=_vectors(DATA), doc=doc, strict=True)
    doc.recompute()
    assert_valid(obj)
    poles, params = _poles(obj), list(obj.DataParameters)
    far = doc.addObject("Part::Feature", "Far")
    far.Shape = Part.makeLine(V(500, 0, 0), V(600, 0, 0))
    doc.recompute()
    breakers = [
        ("TypedPoints", _vectors(DATA[:1]), "at least 2 points"),
        ("Parameterisation", "W2a", None),   # fine on gentle data: stays valid
        ("TypedPoints", _vectors([(0, 0, 0), (10, 10, 0), (20, 0, 0), (30, 10, 0)]), "W2a"),
        ("CustomParameters", [0.0, 1.0], None),
        ("Parameterisation", "Custom", "parameter"),
        ("Parameterisation", "W1", None),
        ("StartFrom", "Edge", "no StartEdge"),
        ("StartEdge", (far, ["Edge1"]), None),             # not used while Estimated
        ("StartFrom", "Edge", "away from the adjacent edge"),
    ]
    obj.TypedPoints = _vectors(DATA)
    for prop, value, fragment in breakers:
        setattr(obj, prop, value)
        doc.recompute()
        if fragment is None:
            assert_valid(obj)
            poles, params = _poles(obj), list(obj.DataParameters)
            continue
        assert not obj.isValid(), prop
        assert fragment in _status(obj), (prop, _status(obj))
        assert obj.Shape.Edges and _poles(obj).shape == poles.shape
        np.testing.assert_array_equal(_poles(obj), poles)
        assert list(obj.DataParameters) == params        # outputs untouched too
        obj.TypedPoints = _vectors(DATA)
        obj.Parameterisation = "W1"
        obj.StartFrom = "Estimated"
        doc.recompute()
        assert_valid(obj)


def test_api_facade(doc):
    import nurbs_wb.api as api
    bs = api.bspline_curve_from_points(_vectors(DATA), parameterisation="CL", magnitudes="TCL")
    assert isinstance(bs, Part.BSplineCurve) and bs.NbPoles == len(DATA) + 2
    curve, build = api.interpolate_curve(DATA)
    check = api.occ_crosscheck(DATA, curve, build)
    assert check.mode == "same-system" and check.pole_difference < 1e-12
    obj = api.make_interpolated_curve(points=_vectors(DATA), doc=doc)
    assert obj.Shape.Edges


@pytest.mark.parametrize("options", [dict(), dict(knots="averaged"), dict(constrained=False),
                                     dict(closed=True, parameterisation="CL")])
def test_crosscheck_deviation_agrees_with_bruteforce_quality_measure(options):
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.quality import curve_to_curve_deviation
    from nurbs_wb.fc.convert import curve_from_part
    from nurbs_wb.fc.curves import occ_crosscheck
    pts = DATA
    if options.get("closed"):
        a = np.linspace(0, 2 * np.pi, 9, endpoint=False)
        pts = np.c_[30 * np.cos(a), 20 * np.sin(a), 3 * np.sin(2 * a)]
    curve, build = interpolate_curve(pts, **options)
    check = occ_crosscheck(pts, curve, build)
    ref = curve_to_curve_deviation(curve, curve_from_part(check.occ_curve),
                                   samples_per_span=64)
    assert check.max_deviation == pytest.approx(ref.max, rel=1e-3, abs=1e-12)
    assert len(check.per_span) == len(curve.span_parameters()) - 1


def test_sketch_reading_rules(doc):
    """Geometry order, segments chained whichever way they were drawn, arcs' end points,
    points always, construction curves and full circles skipped."""
    sk = doc.addObject("Sketcher::SketchObject", "Rules")
    sk.addGeometry(Part.LineSegment(V(10, 0, 0), V(0, 0, 0)))      # drawn backwards
    sk.addGeometry(Part.LineSegment(V(10, 0, 0), V(20, 5, 0)))
    sk.addGeometry(Part.LineSegment(V(30, 0, 0), V(20, 5, 0)))     # drawn backwards
    arc = Part.ArcOfCircle(Part.Circle(V(40, 0, 0), V(0, 0, 1), 10), 3.14159265358979, 4.0)
    sk.addGeometry(arc)
    sk.addGeometry(Part.LineSegment(V(0, 50, 0), V(9, 50, 0)), True)  # construction
    sk.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), 3))            # full circle
    sk.addGeometry(Part.Point(V(60, 0, 0)))
    doc.recompute()
    pts = points_from_object(sk)
    np.testing.assert_allclose(pts[:4], [[0, 0, 0], [10, 0, 0], [20, 5, 0], [30, 0, 0]],
                               atol=1e-9)
    np.testing.assert_allclose(pts[4], [40 + 10 * np.cos(4.0), 10 * np.sin(4.0), 0], atol=1e-9)
    np.testing.assert_allclose(pts[5], [60, 0, 0])
    assert len(pts) == 6
    assert len(points_from_object(sk, include_construction=True)) == 8


def test_demo_part_builds(doc, tmp_path):
    from nurbs_wb.demos import curves
    lines = curves.build(doc, str(tmp_path))
    assert any("same-system" in line for line in lines)
    assert all(o.isValid() for o in doc.Objects)
    assert os.path.isfile(tmp_path / "curve_data" / "curve_points.csv")


def test_points_file_edited_on_disk_is_picked_up_by_recompute(doc, tmp_path):
    path = tmp_path / "edit.csv"
    write_points(path, DATA)
    obj = make_interpolated_curve(file=str(path), doc=doc)
    doc.recompute()
    assert_valid(obj)
    moved = DATA.copy()
    moved[3, 1] += 1.0
    write_points(path, moved)
    os.utime(path, ns=(1, 10 ** 18))                 # a surely different time stamp
    doc.recompute()
    assert_valid(obj)
    assert abs(obj.DataPoints[3].y - moved[3, 1]) < 1e-12
    path.write_text("0,0,0\n1,x,1\n")
    os.utime(path, ns=(1, 2 * 10 ** 18))
    doc.recompute()
    assert not obj.isValid() and "line 2" in _status(obj)


def test_coincident_source_points_are_named(doc):
    import pytest
    from nurbs_wb.errors import InputError
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    sk = doc.addObject("Sketcher::SketchObject", "Twice")
    for _ in range(2):
        sk.addGeometry(Part.Point(FreeCAD.Vector(1, 2, 0)))
    doc.recompute()
    with pytest.raises(InputError, match="coincide"):
        make_interpolated_curve(sk, doc=doc)
    assert [o.Name for o in doc.Objects] == ["Twice"]

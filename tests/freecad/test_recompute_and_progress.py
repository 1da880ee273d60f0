"""Headless FreeCAD: what a recompute rebuilds, outputs written only when they change, the
cross-check after the recompute, and progress / cancel of long jobs (simulated cancel)."""
import numpy as np
import pytest

import FreeCAD
import Part
import Points
from FreeCAD import Vector as V

from conftest import assert_valid
from nurbs_wb.errors import Cancelled
from nurbs_wb.fc import jobs
from nurbs_wb.features import deferred
from nurbs_wb.features.crosscheck import PENDING, run_crosschecks
from nurbs_wb.features.curvature_comb import make_curvature_comb
from nurbs_wb.features.interpolated_curve import make_interpolated_curve
from nurbs_wb.features.interpolated_surface import make_interpolated_surface
from nurbs_wb.features.resampled_curve import make_resampled_curve


def spiral(n):
    t = np.linspace(0, 6 * np.pi, n)
    return np.c_[np.cos(t) * (1 + 0.1 * t), np.sin(t) * (1 + 0.1 * t), 0.05 * t]


def points_object(doc, P, name="Pts"):
    pts = doc.addObject("Points::Feature", name)
    pts.Points = Points.Points([V(*p) for p in P])
    doc.recompute()
    return pts


class Counting:
    """Counts the builds of one proxy (wraps its ``build``)."""

    def __init__(self, obj):
        self.n = 0
        proxy = obj.Proxy
        original = proxy.build

        def build(o):
            self.n += 1
            return original(o)
        proxy.build = build


class ChangeLog:
    """Document observer: the properties changed per object."""

    def __init__(self):
        self.changes = []

    def slotChangedObject(self, obj, prop):
        self.changes.append((obj.Name, prop))

    def count(self, name, prop):
        return self.changes.count((name, prop))


@pytest.fixture
def changes():
    log = ChangeLog()
    FreeCAD.addDocumentObserver(log)
    yield log
    FreeCAD.removeDocumentObserver(log)


# -- what a recompute rebuilds -------------------------------------------------------------

def test_a_new_object_is_built_once_and_an_untouched_input_rebuilds_nothing(doc):
    pts = points_object(doc, spiral(40))
    obj = make_interpolated_curve(pts, doc=doc)
    builds = Counting(obj)
    doc.recompute()
    obj.touch()
    doc.recompute()
    assert builds.n == 0 and obj.isValid()
    obj.Parameterisation = "CL"
    doc.recompute()
    assert builds.n == 1
    assert_valid(obj)


def test_an_unchanged_points_object_reads_the_same_seconds_later(doc):
    """FreeCAD's dump of a Points property is a zip whose entries carry the time of the dump
    (2 s resolution): the input fingerprint hashes the entries' content, so a recompute in
    another second rebuilds nothing (it rebuilt once every two seconds)."""
    import time
    from nurbs_wb.features.base import input_fingerprint, same_inputs
    pts = points_object(doc, spiral(40))
    obj = make_interpolated_curve(pts, doc=doc)
    builds = Counting(obj)
    first_dump = bytes(pts.dumpPropertyContent("Points", Compression=0))
    first = input_fingerprint(obj)
    time.sleep(2.1)
    assert bytes(pts.dumpPropertyContent("Points", Compression=0)) != first_dump
    assert same_inputs(input_fingerprint(obj), first)
    obj.touch()
    doc.recompute()
    assert builds.n == 0 and obj.isValid()


def test_a_changed_linked_source_placement_or_file_rebuilds(doc, tmp_path):
    pts = points_object(doc, spiral(30))
    obj = make_interpolated_curve(pts, doc=doc)
    builds = Counting(obj)
    first = obj.Shape.Edges[0].Curve.getPoles()
    pts.Points = Points.Points([V(*p) for p in spiral(30) * 2.0])
    doc.recompute()
    assert builds.n == 1
    assert np.allclose(np.array(obj.Shape.Edges[0].Curve.getPoles()), 2 * np.array(first))
    part = doc.addObject("App::Part", "Part")
    part.addObject(pts)
    doc.recompute()
    n = builds.n
    part.Placement = FreeCAD.Placement(V(5, 0, 0), FreeCAD.Rotation())
    obj.touch()       # FreeCAD does not recompute a link's user when its container moves
    doc.recompute()
    assert builds.n == n + 1
    assert abs(obj.Shape.Edges[0].Curve.getPoles()[0].x - 2 * first[0].x - 5) < 1e-9
    path = tmp_path / "pts.csv"
    np.savetxt(str(path), spiral(12), delimiter=",")
    fobj = make_interpolated_curve(file=str(path), doc=doc)
    fbuilds = Counting(fobj)
    np.savetxt(str(path), spiral(14), delimiter=",")
    fobj.touch()
    doc.recompute()
    assert fbuilds.n == 1 and fobj.NumberOfPoints == 14


def test_display_only_changes_do_not_rebuild(doc):
    curve = make_interpolated_curve(points=[V(*p) for p in spiral(30)], doc=doc)
    comb = make_curvature_comb(curve, doc=doc)
    builds, cbuilds = Counting(curve), Counting(comb)
    tips = np.array([[v.x, v.y, v.z] for v in comb.CombTips])
    pts = np.array([[v.x, v.y, v.z] for v in comb.CombPoints])
    comb.Scale = 2 * comb.Scale
    curve.CrossCheck = "OnDemand"
    doc.recompute()
    assert (builds.n, cbuilds.n) == (0, 0)
    new_tips = np.array([[v.x, v.y, v.z] for v in comb.CombTips])
    assert np.allclose(new_tips - pts, 2 * (tips - pts), atol=1e-12)
    comb.Density = comb.Density + 10
    doc.recompute()
    assert cbuilds.n == 1 and len(comb.CombPoints) == len(pts) + 10


def test_outputs_are_written_only_when_they_change(doc, changes):
    pts = points_object(doc, spiral(200))
    obj = make_interpolated_curve(pts, doc=doc)
    assert len(obj.DataPoints) == 200
    obj.Parameterisation = "CL"
    doc.recompute()
    assert changes.count(obj.Name, "DataPoints") == 1      # the first build only
    assert changes.count(obj.Name, "DataParameters") == 2
    assert changes.count(obj.Name, "NumberOfPoints") == 1
    # an output changed from outside (undo, a script) is written again
    obj.DataPoints = []
    obj.Parameterisation = "W1"
    doc.recompute()
    assert len(obj.DataPoints) == 200
    assert np.allclose([[v.x, v.y, v.z] for v in obj.DataPoints],
                       [[v.x, v.y, v.z] for v in pts.Points.Points])


# -- the cross-check after the recompute -----------------------------------------------------

def test_crosscheck_runs_after_the_recompute_and_says_so(doc, tmp_path):
    obj = make_interpolated_curve(points=[V(*p) for p in spiral(40)], doc=doc,
                                  parameterisation="CL")
    assert obj.CrossCheckState.startswith("computed") and obj.CrossCheckPoleDifference >= 0
    obj.Parameterisation = "Cent"
    doc.recompute()
    assert obj.CrossCheckState == PENDING and deferred.is_pending(obj)
    assert obj.CrossCheckDeviation == -1.0 and obj.CrossCheckMode == "not computed"
    assert "Touched" not in obj.State
    assert run_crosschecks(doc) == 1
    assert obj.CrossCheckState.startswith("computed after the recompute")
    assert obj.CrossCheckMode.startswith("same-system") and obj.CrossCheckPoleDifference < 1e-9
    assert "Touched" not in obj.State                       # results do not touch
    # WithRecompute: part of the recompute; OnDemand: only when asked
    obj.CrossCheck = "WithRecompute"
    obj.Parameterisation = "CL"
    doc.recompute()
    assert obj.CrossCheckState.startswith("computed with the recompute")
    obj.CrossCheck = "OnDemand"
    obj.Parameterisation = "Cent"
    doc.recompute()
    assert obj.CrossCheckState.startswith("not computed") and not deferred.is_pending(obj)
    assert run_crosschecks(obj) == 1 and obj.CrossCheckDeviation >= 0
    # a pending check is computed before the document is saved
    obj.CrossCheck = "AfterRecompute"
    obj.Parameterisation = "CL"
    doc.recompute()
    assert obj.CrossCheckState == PENDING
    doc.saveAs(str(tmp_path / "saved.FCStd"))
    assert obj.CrossCheckState.startswith("computed")


def test_a_newer_build_drops_the_queued_check(doc):
    obj = make_interpolated_curve(points=[V(*p) for p in spiral(40)], doc=doc)
    obj.Parameterisation = "CL"
    doc.recompute()
    obj.Parameterisation = "Cent"
    doc.recompute()
    assert run_crosschecks(doc) == 1
    assert obj.CrossCheckMode.startswith("same-system")


@pytest.mark.parametrize("options", [dict(), dict(parameterisation="CL", knots="averaged"),
                                     dict(constrained=False), dict(closed=True),
                                     dict(parameterisation="Cent", magnitudes="TCL")])
def test_curve_crosscheck_agrees_with_a_ten_times_denser_reference(doc, options):
    """The cross-check's deviation against an independent measurement (k-d tree starts,
    Newton projections) with ten times the samples: within 1 % or 1e-12 of the data size."""
    from nurbs_wb.core.quality import curve_to_curve_deviation
    from nurbs_wb.fc.convert import curve_from_part
    from nurbs_wb.fc.curves import CROSSCHECK_SAMPLES
    P = spiral(25)
    if options.get("closed"):
        a = np.linspace(0, 2 * np.pi, 12, endpoint=False)
        P = np.c_[30 * np.cos(a), 20 * np.sin(a), 3 * np.sin(2 * a)]
    obj = make_interpolated_curve(points=[V(*p) for p in P], doc=doc, **options)
    ours = curve_from_part(obj.Shape.Edges[0].Curve)
    check = obj.Proxy._state()["result"].check
    ref = curve_to_curve_deviation(ours, curve_from_part(check.occ_curve),
                                   samples_per_span=10 * CROSSCHECK_SAMPLES)
    size = np.linalg.norm(np.ptp(P, axis=0))
    assert abs(obj.CrossCheckDeviation.Value - ref.max) <= max(0.01 * ref.max, 1e-12 * size)


@pytest.mark.parametrize("options", [dict(), dict(twist="adini", parameterisation="CL"),
                                     dict(constrained=False)])
def test_surface_crosscheck_agrees_with_a_ten_times_denser_reference(doc, options):
    from nurbs_wb.core.quality import surface_to_surface_deviation
    from nurbs_wb.fc.convert import surface_from_part
    u = np.linspace(0, 4, 9)
    X, Y = np.meshgrid(u, np.linspace(0, 3, 8), indexing="ij")
    G = np.dstack([X + 0.1 * Y, Y, 0.5 * np.sin(1.3 * X) * np.cos(Y)])
    obj = make_interpolated_surface(grid=G, doc=doc, **options)
    check = obj.Proxy._state()["result"].check
    ours = surface_from_part(obj.Shape.Faces[0].Surface)
    n = int(np.ceil(np.sqrt(10 * check.samples)))
    ref = surface_to_surface_deviation(ours, surface_from_part(check.occ_surface), n=n,
                                       symmetric=False)
    size = np.linalg.norm(np.ptp(G.reshape(-1, 3), axis=0))
    assert abs(obj.CrossCheckDeviation.Value - ref.max) <= max(0.01 * ref.max, 1e-12 * size)


# -- progress and cancel -----------------------------------------------------------------------

class Recording(jobs.ConsolePresenter):
    """Records the reports; cancels after ``cancel_after`` of them (None: never)."""

    def __init__(self, cancel_after=None):
        self.cancel_after, self.seen, self.titles = cancel_after, [], []

    def begin(self, title):
        self.titles.append(title)
        super().begin(title)

    def report(self, fraction, text):
        self.seen.append(fraction)

    def cancelled(self):
        return self.cancel_after is not None and len(self.seen) >= self.cancel_after


@pytest.fixture
def presenter():
    def install(cancel_after=None):
        p = Recording(cancel_after)
        jobs.set_presenter(p)
        return p
    yield install
    jobs.set_presenter(None)


def bspline_edge(doc):
    b = Part.BSplineCurve()
    b.buildFromPoles([V(0, 0, 0), V(18, 24, 0), V(36, -10, 0), V(54, 26, 0), V(70, 4, 0)])
    f = doc.addObject("Part::Feature", "Edge5")
    f.Shape = b.toShape()
    doc.recompute()
    return f


def _snapshot(doc):
    """Every object's state, point list and shape (its bounding box and vertices)."""
    def shape(o):
        sh = getattr(o, "Shape", None)
        if sh is None or sh.isNull():
            return None
        b = sh.BoundBox
        return ((b.XMin, b.YMin, b.ZMin, b.XMax, b.YMax, b.ZMax),
                [tuple(v.Point) for v in sh.Vertexes])
    return {o.Name: (list(o.State), [tuple(p) for p in getattr(o, "Points", []) if
                                     hasattr(p, "x")], shape(o)) for o in doc.Objects}


def test_progress_reaches_one_on_completion(doc, presenter):
    shown = presenter()
    edge = bspline_edge(doc)
    obj = make_resampled_curve(edge, doc=doc, spacing="distance", count_mode="tolerance",
                               tolerance=0.5)
    assert_valid(obj)
    assert shown.seen and shown.seen[-1] == 1.0
    assert all(a <= b for a, b in zip(shown.seen, shown.seen[1:]))
    assert any("Resampling" in t for t in shown.titles)
    assert not jobs.busy()


def test_cancelled_creation_leaves_no_object(doc, presenter):
    edge = bspline_edge(doc)
    before = sorted(o.Name for o in doc.Objects)
    presenter(cancel_after=2)
    with pytest.raises(Cancelled):
        make_resampled_curve(edge, doc=doc, spacing="distance", count_mode="tolerance",
                             tolerance=0.01)
    presenter(cancel_after=0)
    X, Y = np.meshgrid(np.arange(6.0), np.arange(5.0), indexing="ij")
    with pytest.raises(Cancelled):
        make_interpolated_surface(grid=np.dstack([X, Y, np.zeros((6, 5))]), doc=doc)
    assert sorted(o.Name for o in doc.Objects) == before
    assert not jobs.busy()


def test_cancelled_property_edit_restores_the_property_and_the_document(doc, presenter):
    edge = bspline_edge(doc)
    obj = make_resampled_curve(edge, doc=doc, spacing="distance", count=12)
    doc.recompute()
    before = _snapshot(doc)
    outputs = (obj.PointCount, obj.MaxPositionalError, [tuple(v) for v in obj.Points])
    poles = obj.Shape.Edges[0].Curve.getPoles()
    presenter(cancel_after=2)
    obj.CountMode = "tolerance"
    obj.PositionalTolerance = 0.001
    doc.recompute()
    assert obj.CountMode == "fixed" and obj.PositionalTolerance == 0.0
    assert_valid(obj)
    assert (obj.PointCount, obj.MaxPositionalError, [tuple(v) for v in obj.Points]) == outputs
    assert obj.Shape.Edges[0].Curve.getPoles() == poles
    assert _snapshot(doc) == before
    # without a cancel the same edit goes through
    presenter()
    obj.CountMode = "tolerance"
    obj.PositionalTolerance = 0.05
    doc.recompute()
    assert_valid(obj)
    assert obj.CountMode == "tolerance" and obj.MaxPositionalError <= 0.05


def test_nested_jobs_report_into_the_outer_one(presenter):
    shown = presenter()
    inner = []

    def outer(progress):
        progress.update(0.5)
        inner.append(jobs.run_job(lambda p: (p.update(0.5), 7)[1], "inner"))
        return 3
    assert jobs.run_job(outer, "outer") == 3 and inner == [7]
    assert shown.titles == ["outer"] and shown.seen[-1] == 1.0

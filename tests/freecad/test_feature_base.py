"""Headless FreeCAD: the feature skeleton (nurbs_wb.features.base) and the factory shape.

Every ``make_*`` has the shape ``make_x(source=None, *, doc=None, name=..., **options)``,
takes the first release's positional forms with a ``DeprecationWarning`` (same object), and
leaves the document as it was on bad input; a restored object keeps, renames or (with a
warning) resets its enumeration values and carries renamed properties over.
"""
import importlib
import inspect
import warnings

import numpy as np
import pytest

import FreeCAD
import Part

from conftest import assert_valid
from nurbs_wb.core import conics
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.features import base
from nurbs_wb.features.bezier_patches import teapot_path

#: every factory of the workbench: (module, function)
FACTORIES = (
    ("interpolated_curve", "make_interpolated_curve"),
    ("interpolated_surface", "make_interpolated_surface"),
    ("approximated_curve", "make_approximated_curve"),
    ("bezier_patches", "make_bezier_patches"), ("bezier_patches", "make_teapot"),
    ("control_polygon_curve", "make_control_polygon_curve"),
    ("control_polygon_curve", "make_subdivided_curves"),
    ("curvature_comb", "make_curvature_comb"), ("gcs_curve", "make_gcs_curve"),
    ("nsided_fill", "make_nsided_fill"), ("nurbs_curve", "make_nurbs_curve"),
    ("nurbs_curve", "make_report_circle"), ("nurbs_curve", "make_conic"),
    ("nurbs_curve", "make_report_conics"), ("nurbs_curve", "make_circle"),
    ("resampled_curve", "make_resampled_curve"),
)
PTS = [(0, 0, 0), (3, 4, 1), (7, 5, 2), (11, 2, 1), (14, -1, 0), (18, 0, 1)]


def _factory(module, name):
    return getattr(importlib.import_module("nurbs_wb.features." + module), name)


@pytest.mark.parametrize("module,name", FACTORIES)
def test_every_factory_has_the_one_shape(module, name):
    params = list(inspect.signature(_factory(module, name)).parameters.values())
    assert params[0].name == "source" and params[0].default is None
    assert params[0].kind == inspect.Parameter.POSITIONAL_OR_KEYWORD
    rest = {p.name: p for p in params[1:]}
    assert all(p.kind in (p.KEYWORD_ONLY, p.VAR_KEYWORD) for p in rest.values()), name
    assert rest["doc"].default is None and "name" in rest


def _line(doc, name="Line"):
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.makeLine(FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 3, 0))
    return obj


def _bad_calls(doc, tmp_path):
    """One bad input per factory: (factory, call)."""
    from nurbs_wb.features.control_polygon_curve import make_subdivided_curves
    from nurbs_wb.features.curvature_comb import make_curvature_comb
    from nurbs_wb.features.gcs_curve import make_gcs_curve
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    from nurbs_wb.features.nurbs_curve import make_circle, make_conic, make_nurbs_curve
    from nurbs_wb.features.resampled_curve import make_resampled_curve
    import nurbs_wb.features.approximated_curve as ac
    import nurbs_wb.features.bezier_patches as bp
    import nurbs_wb.features.control_polygon_curve as cp
    import nurbs_wb.features.interpolated_curve as ic
    import nurbs_wb.features.interpolated_surface as isf
    bad = tmp_path / "bad.csv"
    bad.write_text("1,2,3\n4,x,6\n")
    line = _line(doc)
    doc.recompute()
    bezier = cp.make_control_polygon_curve(PTS, curve_type="BSpline", doc=doc, name="BS")
    return [
        lambda: ic.make_interpolated_curve(points=PTS[:1], doc=doc),
        lambda: isf.make_interpolated_surface(grid=np.zeros((2, 1, 3)), doc=doc),
        lambda: ac.make_approximated_curve(str(bad), doc=doc),
        lambda: bp.make_bezier_patches(str(bad), doc=doc),
        lambda: cp.make_control_polygon_curve(PTS, curve_type="BSpline", degree=7, doc=doc),
        lambda: make_subdivided_curves(bezier, doc=doc),
        lambda: make_curvature_comb((line, ["Face1"]), doc=doc),
        lambda: make_gcs_curve(S=1.0, r=-2.0, doc=doc),
        lambda: make_nsided_fill([(line, "Edge1")], doc=doc),
        lambda: make_nurbs_curve(PTS, knots=[0, 1], doc=doc),
        lambda: make_conic(PTS[:2], doc=doc),
        lambda: make_circle(radius=0.0, doc=doc),
        lambda: make_resampled_curve((line, "Edge1"), spacing="mia", doc=doc),
    ]


def test_bad_input_leaves_the_document_as_it_was(doc, tmp_path):
    calls = _bad_calls(doc, tmp_path)
    n = len(doc.Objects)
    for k, call in enumerate(calls):
        with pytest.raises(NurbsError):
            call()
        assert len(doc.Objects) == n, k


def _same_shape(a, b):
    assert len(a.Shape.Edges) == len(b.Shape.Edges)
    assert len(a.Shape.Faces) == len(b.Shape.Faces)
    for ea, eb in zip(a.Shape.Edges, b.Shape.Edges):
        if not ea.Degenerated and hasattr(ea.Curve, "getPoles"):
            assert np.allclose(ea.Curve.getPoles(), eb.Curve.getPoles(), rtol=0, atol=1e-12)
    assert abs(a.Shape.Area - b.Shape.Area) <= 1e-9 * max(1.0, a.Shape.Area)


def _legacy_pairs(doc):
    """(old call, new call) pairs of the first release's positional forms."""
    from nurbs_wb.features.approximated_curve import make_approximated_curve as ac
    from nurbs_wb.features.bezier_patches import make_bezier_patches as bp, make_teapot
    from nurbs_wb.features.control_polygon_curve import make_control_polygon_curve as cp
    from nurbs_wb.features.curvature_comb import make_curvature_comb as comb
    from nurbs_wb.features.gcs_curve import make_gcs_curve as gcs
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve as ic
    from nurbs_wb.features.nurbs_curve import (make_circle, make_conic, make_nurbs_curve,
                                               make_report_circle)
    from nurbs_wb.features.resampled_curve import make_resampled_curve as rc
    line = _line(doc)
    doc.recompute()
    data = np.array([[t, np.sin(t), 0.0] for t in np.linspace(0, 6, 30)])
    P, W, K = (conics.REPORT_CIRCLE_POLES, conics.REPORT_CIRCLE_WEIGHTS,
               conics.REPORT_CIRCLE_KNOTS)
    return [
        (lambda: ic(None, PTS, doc=doc), lambda: ic(points=PTS, doc=doc)),
        (lambda: ac(data, 10, 3, "Cent", doc=doc),
         lambda: ac(data, n_poles=10, degree=3, parameterisation="Cent", doc=doc)),
        (lambda: cp(PTS, "NURBS", 2, doc=doc),
         lambda: cp(PTS, curve_type="NURBS", degree=2, doc=doc)),
        (lambda: make_nurbs_curve(P, W, K, 2, doc=doc),
         lambda: make_nurbs_curve(P, weights=W, knots=K, degree=2, doc=doc)),
        (lambda: make_conic(None, 1.5, doc), lambda: make_conic(weight=1.5, doc=doc)),
        (lambda: make_circle((1, 2, 3), 2.0, 30, 200, doc=doc),
         lambda: make_circle(centre=(1, 2, 3), radius=2.0, start_deg=30, end_deg=200,
                             doc=doc)),
        (lambda: make_circle(center=(1, 2, 3), doc=doc),
         lambda: make_circle(centre=(1, 2, 3), doc=doc)),
        (lambda: make_report_circle(doc), lambda: make_report_circle(doc=doc)),
        (lambda: gcs(10.0, 2.0, 0.4, -0.4, doc=doc),
         lambda: gcs(S=10.0, r=2.0, k0=0.4, k1=-0.4, doc=doc)),
        (lambda: rc((line, "Edge1"), "distance", "fixed", 6, doc=doc),
         lambda: rc((line, "Edge1"), spacing="distance", count=6, doc=doc)),
        (lambda: comb(line, ["Edge1"], 2.0, doc=doc),
         lambda: comb((line, ["Edge1"]), scale=2.0, doc=doc)),
        (lambda: bp(teapot_path(), doc), lambda: bp(teapot_path(), doc=doc)),
        (lambda: make_teapot(doc), lambda: make_teapot(doc=doc)),
    ]


def test_old_call_forms_warn_and_build_the_same_object(doc):
    for k, (old, new) in enumerate(_legacy_pairs(doc)):
        with pytest.warns(DeprecationWarning, match="next release"):
            a = old()
        with warnings.catch_warnings():
            warnings.simplefilter("error", DeprecationWarning)
            b = new()
        assert_valid(a)
        assert_valid(b)
        if hasattr(a, "Shape"):
            _same_shape(a, b)
        else:
            assert a.CombTips == b.CombTips, k


def test_factory_argument_errors():
    from nurbs_wb.features.nurbs_curve import make_circle, make_conic
    warnings.simplefilter("ignore", DeprecationWarning)     # the old forms warn first
    with pytest.raises(TypeError, match="multiple values"):
        make_conic(None, 1.5, weight=2.0)
    with pytest.raises(TypeError, match="at most"):
        make_circle((0, 0, 0), 1, 0, 360, (0, 0, 1), (1, 0, 0), None, "C", "extra")
    with pytest.raises(TypeError, match="multiple values"):
        make_circle(center=(0, 0, 0), centre=(1, 1, 1))


def test_unknown_option_names_the_valid_ones(doc):
    from nurbs_wb.features.nurbs_curve import make_nurbs_curve
    with pytest.raises(InputError, match="unknown option 'smoothing'; valid: weights, knots, "
                                         "degree, or a property name"):
        make_nurbs_curve(PTS, smoothing=1, doc=doc)
    assert len(doc.Objects) == 0


class _Methods(base.FeatureProxy):
    """A feature whose method names changed since the file was saved."""

    PROPERTIES = (("App::PropertyEnumeration", "Method", "Test", "a method"),
                  ("App::PropertyEnumeration", "Other", "Test", "another"),
                  ("App::PropertyFloat", "Gain", "Test", "renamed from Factor"),
                  ("App::PropertyFloat", "Result", "Result", "an output"))
    OUTPUTS = ("Result",)
    DEFAULTS = dict(Method="averaged", Other="a", Gain=1.0)
    ENUMERATIONS = {"Method": ("averaged", "natural"), "Other": ("a", "b")}
    RENAMED_VALUES = {"Method": {"averaging": "averaged"}}
    RENAMED_PROPERTIES = {"Factor": "Gain"}

    def build(self, obj):
        return 2.0 * obj.Gain

    def assign(self, obj, result):
        obj.Result = result


def _as_saved_by_an_older_version(doc):
    obj = _Methods.create(doc, "Old")
    base.set_enumeration(obj, "Method", ("averaging", "natural"), "averaging")
    base.set_enumeration(obj, "Other", ("a", "gone"), "gone")
    obj.removeProperty("Gain")
    obj.addProperty("App::PropertyFloat", "Factor", "Test", "the old name")
    obj.Factor = 3.5
    return obj


def test_restore_migrates_renamed_values_and_properties(doc):
    obj = _as_saved_by_an_older_version(doc)
    obj.Proxy.onDocumentRestored(obj)
    assert obj.Method == "averaged"                              # renamed, not reset
    assert list(obj.getEnumerationsOfProperty("Method")) == ["averaged", "natural"]
    assert obj.Other == "a"                                      # no longer a choice: default
    assert "Factor" not in obj.PropertiesList and obj.Gain == 3.5
    obj.touch()
    doc.recompute()
    assert_valid(obj)
    assert obj.Result == 7.0
    assert obj.getEditorMode("Result") == ["ReadOnly"]


def test_restore_from_a_file_keeps_and_renames_values(doc, reopen):
    obj = _as_saved_by_an_older_version(doc)
    name = obj.Name
    d2 = reopen(doc)
    again = d2.getObject(name)
    assert isinstance(again.Proxy, _Methods)
    assert again.Method == "averaged" and again.Other == "a" and again.Gain == 3.5


def test_create_removes_the_object_on_any_error(doc):
    class Broken(_Methods):
        def build(self, obj):
            raise ZeroDivisionError("boom")
    with pytest.raises(NurbsError, match="cannot be built: boom"):
        Broken.create(doc, "Broken")
    assert len(doc.Objects) == 0
    ok = _Methods.create(doc, "Ok", options=dict(Gain=4.0), label="Good one")
    assert ok.Result == 8.0 and ok.Label == "Good one" and "Touched" not in ok.State
    with pytest.raises(InputError, match="Result is a result"):
        _Methods.create(doc, "Bad", options=dict(Result=1.0))
    with pytest.raises(InputError, match="unknown Method 'x'; valid: averaged, natural"):
        _Methods.create(doc, "Bad", options=dict(Method="x"))
    assert [o.Name for o in doc.Objects] == ["Ok"]


def test_create_recomputes_inputs_made_just_before(doc):
    import Sketcher  # noqa: F401
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    sk = doc.addObject("Sketcher::SketchObject", "Triangle")
    corners = [FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 0, 0), FreeCAD.Vector(4, 8, 0)]
    for a, b in zip(corners, corners[1:] + corners[:1]):
        sk.addGeometry(Part.LineSegment(a, b))
    assert len(sk.Shape.Edges) == 0                     # not recomputed yet
    fill = make_nsided_fill([(sk, "Edge%d" % i) for i in (1, 2, 3)], doc=doc)
    assert_valid(fill)
    assert fill.NumberOfSides == 3 and "Touched" not in sk.State


def test_crosscheck_record_keeps_the_dict_access_for_one_release():
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.fc.crosscheck import CrossCheckRecord
    from nurbs_wb.fc.curves import occ_crosscheck
    Q = np.array(PTS, dtype=float)
    curve, build = interpolate_curve(Q, parameterisation="CL", magnitudes="TCL")
    check = occ_crosscheck(Q, curve, build)
    assert isinstance(check, CrossCheckRecord) and check.mode == "same-system"
    with pytest.warns(DeprecationWarning, match="check.max_deviation"):
        assert check["max_deviation"] == check.max_deviation
    with pytest.warns(DeprecationWarning):
        assert check["occ_curve"] is check.occ_geometry is check.occ_curve
    failed = CrossCheckRecord.failed("no")
    assert failed.mode == "occ-failed" and np.isnan(failed.max_deviation)

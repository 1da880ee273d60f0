"""Headless FreeCAD: the blend curve object (features/blend_curve.py; docs/methods.md#blend):
G1/G2/G3 with lines, arcs and B-splines measured with OCC, end choice, save/reopen, bad
input leaves no object."""
import itertools
import math

import numpy as np
import pytest

import FreeCAD
import Part

from conftest import assert_valid, part_feature as _feature, reopened

from nurbs_wb.core.join_continuity import arc_length_jet
from nurbs_wb.errors import InputError
from nurbs_wb.features.blend_curve import make_blend_curve

V = FreeCAD.Vector


def _xyz(v):
    return np.array([v.x, v.y, v.z], dtype=float)


def occ_jet(edge, u):
    return (_xyz(edge.valueAt(u)),) + arc_length_jet(
        _xyz(edge.derivative1At(u)), _xyz(edge.derivative2At(u)), _xyz(edge.derivative3At(u)))


def edges(doc):
    line = _feature(doc, "Line", Part.makeLine(V(-20, -5, 0), V(0, 0, 0)))
    arc = _feature(doc, "Arc", Part.Edge(Part.ArcOfCircle(
        Part.Circle(V(0, -10, 0), V(0, 0, 1), 10), 0.6, math.pi / 2)))    # ends at (0, 0)
    bs = Part.BSplineCurve()
    bs.interpolate([V(-30, 4, 0), V(-20, 1, 1), V(-10, 2, 0), V(0, 0, 0)])
    spline = _feature(doc, "Spline", bs.toShape())                         # ends at (0, 0)
    return {"line": line, "arc": arc, "spline": spline}


def moved(doc, obj, name):
    """A copy of ``obj`` moved and turned, entered at its first vertex."""
    shape = obj.Shape.copy()
    shape.rotate(V(0, 0, 0), V(0, 0, 1), 160)
    shape.translate(V(40, 25, 3))
    return _feature(doc, name, shape)


@pytest.mark.parametrize("first, second", list(itertools.product(["line", "arc", "spline"],
                                                                 repeat=2)))
@pytest.mark.parametrize("k", [(1, 1), (2, 2), (3, 3), (3, 1)])
def test_blend_continuity_measured_with_occ(doc, first, second, k):
    e = edges(doc)
    a, b = e[first], moved(doc, e[second], "Second")
    obj = make_blend_curve([(a, "Edge1"), (b, "Edge1")], doc=doc, continuity=k,
                           start_vertex="Last")
    assert_valid(obj)
    blend = obj.Shape.Edges[0]
    assert obj.DegreeUsed == k[0] + k[1] + 1
    L = blend.Length
    ea, eb = a.Shape.Edges[0], b.Shape.Edges[0]
    # the blend leaves a's last vertex continuing it, enters b at the vertex nearest to it
    pa = occ_jet(ea, ea.LastParameter)
    pb_first, pb_last = occ_jet(eb, eb.FirstParameter), occ_jet(eb, eb.LastParameter)
    q0, q1 = occ_jet(blend, blend.FirstParameter), occ_jet(blend, blend.LastParameter)
    pb = pb_first if np.linalg.norm(pb_first[0] - q1[0]) < np.linalg.norm(pb_last[0] - q1[0]) \
        else (pb_last[0], -pb_last[1], pb_last[2], -pb_last[3])
    for (p, T, K, dK), (q, S, M, dM), order in ((pa, q0, k[0]), (q1, pb, k[1])):
        assert np.linalg.norm(p - q) < 1e-12 * L
        assert math.atan2(np.linalg.norm(np.cross(T, S)), float(T @ S)) < 1e-10
        if order >= 2:
            assert np.linalg.norm(K - M) / max(np.linalg.norm(K), 1 / L) < 1e-9
        if order >= 3:
            assert np.linalg.norm(dK - dM) / max(np.linalg.norm(dK), 1 / L ** 2) < 1e-9
    assert obj.Continuity[0].startswith("start: G%d" % k[0])
    assert obj.Continuity[1].startswith("end: G%d" % k[1])
    assert obj.CurvatureVariation >= 0 and abs(obj.BlendLength - L) < 1e-9 * L


def test_vertices_magnitudes_and_degree(doc):
    e = edges(doc)
    b = moved(doc, e["arc"], "Second")
    base = make_blend_curve([(e["line"], "Edge1"), (b, "Edge1")], doc=doc)
    assert base.StartVertex == "Auto" and base.DegreeUsed == 5
    first = make_blend_curve([(e["line"], "Edge1"), (b, "Edge1")], doc=doc, start_vertex="First")
    p = first.Shape.Edges[0].valueAt(first.Shape.Edges[0].FirstParameter)
    assert (p - V(-20, -5, 0)).Length < 1e-12
    typed = make_blend_curve([(e["line"], "Edge1"), (b, "Edge1")], doc=doc,
                             end_magnitudes=(10.0, 20.0))
    assert typed.Magnitudes == "Custom" and list(typed.EndSpeeds) == [10.0, 20.0]
    fair = make_blend_curve([(e["line"], "Edge1"), (b, "Edge1")], doc=doc,
                            magnitudes="MinVariation")
    assert fair.CurvatureVariation <= base.CurvatureVariation + 1e-12
    high = make_blend_curve([(e["line"], "Edge1"), (b, "Edge1")], doc=doc, degree=8)
    assert high.DegreeUsed == 8 and high.Continuity[0].startswith("start: G2")


def test_blend_saves_and_reopens(doc, tmp_path):
    e = edges(doc)
    b = moved(doc, e["spline"], "Second")
    obj = make_blend_curve([(e["arc"], "Edge1"), (b, "Edge1")], doc=doc, name="Blend",
                           continuity=(3, 2), magnitudes="Own", start_vertex="Last")
    poles = [_xyz(p) for p in obj.Shape.Edges[0].Curve.getPoles()]
    with reopened(doc, tmp_path / "blend.FCStd") as doc2:
        o = doc2.getObject("Blend")
        assert (o.StartContinuity, o.EndContinuity, o.Magnitudes) == ("G3", "G2", "Own")
        assert o.StartEdge[0].Name == "Arc" and o.EndEdge[0].Name == "Second"
        o.touch()
        doc2.recompute()
        assert_valid(o)
        np.testing.assert_allclose([_xyz(p) for p in o.Shape.Edges[0].Curve.getPoles()], poles,
                                   rtol=0, atol=1e-10)


@pytest.mark.parametrize("options, fragment", [
    (dict(continuity=(3, 3), degree=6), "raise the degree to 7"),
    (dict(continuity=(4, 1)), "G1, G2 or G3"),
    (dict(magnitudes="Custom"), "two end speeds"),
    (dict(same_vertex=True), "same vertex"),
])
def test_bad_blends_give_a_message_and_no_object(doc, options, fragment):
    e = edges(doc)
    b = moved(doc, e["arc"], "Second")
    options = dict(options)
    source = [(e["line"], "Edge1"), (b, "Edge1")]
    if options.pop("same_vertex", False):
        source = [(e["line"], "Edge1"), (e["line"], "Edge1")]
        options.update(start_vertex="Last", end_vertex="Last")
    n = len(doc.Objects)
    with pytest.raises(InputError) as info:
        make_blend_curve(source, doc=doc, **options)
    assert fragment in str(info.value), str(info.value)
    assert len(doc.Objects) == n
    with pytest.raises(InputError, match="two edges"):
        make_blend_curve([(e["line"], "Edge1")], doc=doc)
    assert len(doc.Objects) == n

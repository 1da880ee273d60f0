"""Headless FreeCAD: the parametric N-sided fill (docs/methods.md#fill-nsided) on B-spline
boundary edges."""
import math

import numpy as np
import pytest
from conftest import assert_valid

import FreeCAD
import Part

from nurbs_wb.features.nsided_fill import make_nsided_fill


def _lift(x, y):
    return 0.3 * x * x - 0.2 * y * y + 0.15 * x * y + 0.1 * x


def _boundary_feature(doc, N, multi_span=False, reverse=(), shuffle=False, name="Boundary"):
    """A Part::Feature holding N B-spline edges around a lifted, bulged N-gon."""
    edges = []
    for k in range(N):
        a0, a1 = 2 * math.pi * k / N, 2 * math.pi * (k + 1) / N
        ts = np.linspace(0, 1, 7 if multi_span else 4)
        pts = []
        for t in ts:
            ang = a0 + (a1 - a0) * t
            r = 10.0 * (1 + 0.08 * math.sin(math.pi * t))
            x, y = r * math.cos(ang), r * math.sin(ang)
            pts.append(FreeCAD.Vector(x, y, _lift(x / 10, y / 10) * 10))
        bs = Part.BSplineCurve()
        if multi_span:
            bs.interpolate(Points=pts)                      # several spans: approximated
        else:
            bs.buildFromPolesMultsKnots(pts, [4, 4], [0.0, 1.0], False, 3)   # one cubic span
        if k in reverse:
            bs.reverse()
        edges.append(bs.toShape())
    if shuffle:
        edges = edges[1::2] + edges[0::2]
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = Part.Compound(edges)
    doc.recompute()
    return obj


def _edge_links(obj):
    return [(obj, "Edge%d" % (i + 1)) for i in range(len(obj.Shape.Edges))]


@pytest.mark.parametrize("N", [3, 5])
def test_fill_exact_bspline_boundary(doc, reopen_recompute, N):
    src = _boundary_feature(doc, N, reverse=(1,), shuffle=True)
    fill = make_nsided_fill(_edge_links(src), doc=doc)
    assert_valid(fill)
    assert fill.NumberOfSides == N and len(fill.Shape.Faces) == N
    assert fill.Shape.ShapeType == "Shell" and fill.Shape.isValid()
    assert all(type(f.Surface).__name__ == "BezierSurface" for f in fill.Shape.Faces)
    assert fill.MaxInternalG1AngleDeg < 1e-5
    assert fill.InitialMaxG1AngleDeg > 0.1
    assert fill.MaxInternalC0Gap < 1e-12
    assert max(fill.BoundaryApproximation) == 0.0          # single-span cubics: exact
    assert fill.MaxBoundaryDeviation < 1e-7
    assert abs(np.prod(fill.Alphas) - 1) < 1e-12 and abs(fill.Determinant - 2) < 1e-12
    assert "no G2 solution" in fill.G2Diagnostic
    assert fill.getEditorMode("MaxInternalG1AngleDeg") == ["ReadOnly"]
    # internal edges are shared by the sewn shell: N spokes
    shared = [e for e in fill.Shape.Edges if len(fill.Shape.ancestorsOfType(e, Part.Face)) == 2]
    assert len(shared) == N
    f2, = reopen_recompute(doc, fill)
    assert f2.MaxInternalG1AngleDeg < 1e-5 and len(f2.Shape.Faces) == N


def test_fill_multi_span_boundary_is_approximated(doc):
    src = _boundary_feature(doc, 5, multi_span=True)
    fill = make_nsided_fill(_edge_links(src), doc=doc)
    assert_valid(fill)
    assert 0 < max(fill.BoundaryApproximation) < 0.05
    assert fill.MaxBoundaryDeviation < 0.05
    assert fill.MaxInternalG1AngleDeg < 1e-5
    assert any("approximated" in w for w in fill.Warnings)


def test_options_centre_and_split(doc):
    src = _boundary_feature(doc, 3)
    fill = make_nsided_fill(_edge_links(src), centre=(0.5, -0.3, 0.2), split=[0.4, 0.6, 0.5],
                            doc=doc)
    assert_valid(fill)
    assert (fill.UsedCentre - FreeCAD.Vector(0.5, -0.3, 0.2)).Length < 1e-12
    assert np.allclose(fill.UsedSplitParameters, [0.4, 0.6, 0.5])
    assert fill.MaxBoundaryDeviation < 1e-7 and fill.MaxInternalG1AngleDeg < 1e-5
    fill.SplitParameters = [0.5, 0.5]                       # wrong count: invalid, shape kept
    doc.recompute()
    assert not fill.isValid()
    assert len(fill.Shape.Faces) == 3


def test_bad_loops_are_refused(doc):
    from nurbs_wb.errors import InputError, MethodDomainError, NurbsError
    src = _boundary_feature(doc, 5)
    links = _edge_links(src)
    src4 = _boundary_feature(doc, 4, name="Quad")
    n = len(doc.Objects)
    for bad, kw in ((links[:4], {}), (links[:2], {}),
                    (_edge_links(src4), dict(centre=(1.0, 0.5, 0.0)))):
        with pytest.raises(NurbsError):                   # refused, nothing left behind
            make_nsided_fill(bad, doc=doc, name="Bad", **kw)
        assert len(doc.Objects) == n
    quad = make_nsided_fill(_edge_links(src4), doc=doc, name="Even")
    quad.UseCentre, quad.Centre = True, FreeCAD.Vector(1.0, 0.5, 0.0)
    doc.recompute()
    assert not quad.isValid()                             # an edited fill turns invalid
    from nurbs_wb.features.nsided_fill import build_fill
    with pytest.raises(InputError, match="closed loop"):
        build_fill(links[:4])
    with pytest.raises(MethodDomainError, match="even N"):
        build_fill(_edge_links(src4), centre=np.array([1.0, 0.5, 0.0]))
    # the symmetric quad with the default centre is the solvable C1 case
    ok = make_nsided_fill(_edge_links(src4), doc=doc, name="C1Quad")
    assert_valid(ok)
    assert ok.MaxInternalG1AngleDeg < 1e-5


def test_chapter7_study_compares_with_surface_filling(doc):
    from nurbs_wb.studies.chapter7 import compare, g1_algorithm_rows
    ours, occ = compare(doc, 3)
    assert ours["faces"] == 3 and occ["faces"] == 1
    assert ours["g1"] < 1e-5 and ours["c0"] < 1e-12 and ours["gap"] < 1e-9
    assert occ["pieces"] > 0 and occ["g1"] < 1e-6          # C1 inside one B-spline surface
    assert occ["gap"] > ours["gap"]                        # GeomPlate approximates the edges
    rows = {r["N"]: r for r in g1_algorithm_rows((3, 4, 5))}
    assert rows[3]["after_deg"] < 1e-5 < rows[3]["before_deg"]
    assert "even N" in rows[4]["error"] and abs(rows[4]["det"]) < 1e-12
    assert rows[5]["det"] == pytest.approx(2.0)

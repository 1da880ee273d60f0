"""Objects whose W parameterisation is undefined on some segments build with the W0RP
fallback (docs/methods.md#decision-w-fallback), list the segments in the read-only
``FallbackSegments`` and a warning, and refuse with ``Strict``; drafts (``draft=True``) keep
an object that cannot be built, invalid, for a task panel to fix."""
import numpy as np
import pytest

import FreeCAD
import Part
import Sketcher  # noqa: F401

from conftest import assert_valid

from nurbs_wb.errors import InputError, MethodDomainError
from nurbs_wb.features.interpolated_curve import make_interpolated_curve
from nurbs_wb.features.interpolated_surface import make_interpolated_surface

V = FreeCAD.Vector
HAIRPIN = ((0, 0), (10, 0), (5, 1))


def hairpin_sketch(doc):
    sk = doc.addObject("Sketcher::SketchObject", "Hairpin")
    for x, y in HAIRPIN:
        sk.addGeometry(Part.Point(V(x, y, 0)))
    doc.recompute()
    return sk


def hairpin_grid():
    return np.array([[(x, y, z) for x, y in HAIRPIN] for z in (0.0, 1.0, 2.0, 3.0)])


def _through(obj, pts, tol=1e-7):
    edge = obj.Shape.Edges[0]
    return max(edge.distToShape(Part.Vertex(V(*map(float, p))))[0] for p in pts) < tol


def test_sketch_hairpin_builds_with_the_fallback_recorded(doc, reopen):
    sk = hairpin_sketch(doc)
    obj = make_interpolated_curve(sk, doc=doc)
    assert_valid(obj)
    assert obj.Parameterisation == "W1" and obj.Strict is False
    assert list(obj.FallbackSegments) == [1]               # counted from 1
    assert obj.getEditorMode("FallbackSegments") == ["ReadOnly"]
    assert any("W0RP" in w and "segment 1" in w for w in obj.Warnings), obj.Warnings
    assert _through(obj, [(x, y, 0) for x, y in HAIRPIN])
    # Strict restores the refusal: invalid, the last good shape and outputs kept
    poles = [tuple(p) for p in obj.Shape.Edges[0].Curve.getPoles()]
    obj.Strict = True
    doc.recompute()
    assert not obj.isValid()
    assert "W1" in obj.getStatusString()
    assert [tuple(p) for p in obj.Shape.Edges[0].Curve.getPoles()] == poles
    assert list(obj.FallbackSegments) == [1]
    # a point-only method needs no fallback, Strict or not
    obj.Parameterisation = "CL"
    doc.recompute()
    assert_valid(obj)
    assert list(obj.FallbackSegments) == []
    obj.Strict, obj.Parameterisation = False, "W1"
    doc.recompute()
    name = obj.Name
    again = reopen(doc).getObject(name)
    assert list(again.FallbackSegments) == [1] and again.Strict is False


def test_whole_box_builds_a_curve_and_strict_refuses(doc):
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    obj = make_interpolated_curve(box, doc=doc)
    assert_valid(obj)
    assert len(obj.FallbackSegments) > 0
    assert all(1 <= k <= obj.NumberOfPoints - 1 for k in obj.FallbackSegments)
    assert _through(obj, [(v.x, v.y, v.z) for v in obj.DataPoints])
    n = len(doc.Objects)
    with pytest.raises(MethodDomainError, match="W1"):
        make_interpolated_curve(box, doc=doc, strict=True)
    assert len(doc.Objects) == n                            # nothing left behind


def test_surface_fallback_and_strict(doc):
    obj = make_interpolated_surface(grid=hairpin_grid(), doc=doc)
    assert_valid(obj)
    assert list(obj.FallbackSegments) == ["row %d, segment 1" % i for i in range(1, 5)]
    assert obj.getEditorMode("FallbackSegments") == ["ReadOnly"]
    obj.Strict = True
    doc.recompute()
    assert not obj.isValid() and "W1" in obj.getStatusString()
    obj.Strict = False
    doc.recompute()
    assert_valid(obj)


def test_surface_of_a_whole_box(doc):
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    obj = make_interpolated_surface(box, doc=doc)
    assert_valid(obj)
    assert obj.FallbackSegments, obj.Warnings


def test_a_draft_keeps_the_object_invalid_and_bad_options_still_remove_it(doc):
    sk = hairpin_sketch(doc)
    draft = make_interpolated_curve(sk, doc=doc, strict=True, draft=True)
    assert draft in doc.Objects
    assert not draft.isValid() and "W1" in draft.getStatusString()
    draft.Parameterisation = "CL"
    doc.recompute()
    assert_valid(draft)
    n = len(doc.Objects)
    with pytest.raises(InputError, match="unknown option"):
        make_interpolated_curve(sk, doc=doc, draft=True, smoothing=2)
    assert len(doc.Objects) == n
    ok = make_interpolated_curve(sk, doc=doc, draft=True)     # a draft that builds is normal
    assert_valid(ok)
    assert "Touched" not in ok.State


def hairpin_sections(doc):
    """Four section edges placed at a hairpin across them."""
    base = [(0, -2, 0), (0, 0, 1.5), (0, 2, 0.3), (0, 3, 1.0)]
    out = []
    for k, t in enumerate(((0, 0, 0), (10, 0, 0), (5, 0, 1), (8, 0, 3))):
        bs = Part.BSplineCurve()
        bs.interpolate([V(x + t[0], y + t[1], z + t[2]) for x, y, z in base])
        obj = doc.addObject("Part::Feature", "Section%d" % k)
        obj.Shape = bs.toShape()
        out.append(obj)
    doc.recompute()
    return out


def strict_refuses_until(obj, method):
    """Strict: the W1 object is refused; Parameterisation = ``method`` builds it again,
    without fallback."""
    obj.Strict = True
    obj.Document.recompute()
    assert not obj.isValid() and "W1" in obj.getStatusString()
    obj.Parameterisation = method
    obj.Document.recompute()
    assert_valid(obj)
    assert list(obj.FallbackSegments) == []


def test_section_surface_fallback_and_strict(doc):
    from nurbs_wb.features.section_surface import make_section_surface
    sections = hairpin_sections(doc)
    obj = make_section_surface(sections, doc=doc)
    assert_valid(obj)
    assert list(obj.FallbackSegments) == ["sections 1-2", "sections 2-3"]
    assert obj.getEditorMode("FallbackSegments") == ["ReadOnly"]
    assert any("between sections 1-2, 2-3" in w for w in obj.Warnings)
    # FO fails on every pole column alike: one warning names them all
    fo = [w for w in obj.Warnings if "FO gave non-positive" in w]
    assert len(fo) == 1 and fo[0].startswith("columns 1-6: ") and "6 of 6" in fo[0], fo
    for sec in sections:                                  # still through every section
        e = sec.Shape.Edges[0]
        for t in np.linspace(e.FirstParameter, e.LastParameter, 9):
            assert obj.Shape.distToShape(Part.Vertex(e.valueAt(t)))[0] < 1e-9
    strict_refuses_until(obj, "CL")
    n = len(doc.Objects)
    with pytest.raises(MethodDomainError):
        make_section_surface(sections, doc=doc, strict=True)
    assert len(doc.Objects) == n


def test_network_surface_fallback_and_strict(doc):
    from nurbs_wb.features.network_surface import make_network_surface

    def edge(name, pts):
        bs = Part.BSplineCurve()
        bs.interpolate([V(*p) for p in pts])
        obj = doc.addObject("Part::Feature", name)
        obj.Shape = bs.toShape()
        return obj
    zs = (0.0, 1.0, 2.0)
    a = np.radians(np.linspace(0.0, 250.0, 26))
    u = [edge("U%d" % k, [(5 * np.cos(t), 5 * np.sin(t), z) for t in a])
         for k, z in enumerate(zs)]
    v = [edge("V%d" % k, [(5 * np.cos(t), 5 * np.sin(t), z) for z in zs])
         for k, t in enumerate(np.radians([0.0, 200.0, 250.0]))]
    doc.recompute()
    obj = make_network_surface(u, v_curves=v, doc=doc, parameterisation="W1")
    assert_valid(obj)
    assert list(obj.FallbackSegments) == ["V0 and V1"]
    assert obj.getEditorMode("FallbackSegments") == ["ReadOnly"]
    assert obj.CurveRelative < 1e-7
    strict_refuses_until(obj, "curves")


def test_least_squares_curve_fallback_strict_and_repeated_points(doc):
    from nurbs_wb.features.approximated_curve import make_approximated_curve
    pts = [(0, 0, 0), (10, 0, 0), (5, 1, 0), (0, 3, 0), (4, 6, 0), (9, 5, 0), (12, 8, 0)]
    obj = make_approximated_curve(points=pts, doc=doc, n_poles=5, parameterisation="W1")
    assert_valid(obj)
    assert obj.Strict is False and list(obj.FallbackSegments) == [1]
    assert obj.getEditorMode("FallbackSegments") == ["ReadOnly"]
    assert any("W0RP" in w and "segment 1" in w for w in obj.Warnings), obj.Warnings
    obj.Strict = True
    doc.recompute()
    assert not obj.isValid() and "W1" in obj.getStatusString()
    obj.Parameterisation = "CL"
    doc.recompute()
    assert_valid(obj)
    assert list(obj.FallbackSegments) == []
    # a repeated point is dropped and named, as from the interpolated curve's sources
    twice = pts[:3] + [pts[2]] + pts[3:]
    again = make_approximated_curve(points=twice, doc=doc, n_poles=5)
    assert_valid(again)
    assert again.NumberOfDataPoints == len(pts)
    assert any("point 4 repeats the point before it" in w for w in again.Warnings)
    # the first release's form (points as the source) still works; nothing given: a message
    assert_valid(make_approximated_curve(pts, doc=doc, n_poles=5))
    n = len(doc.Objects)
    with pytest.raises(InputError, match="no data points"):
        make_approximated_curve(doc=doc)
    assert len(doc.Objects) == n


def test_resampled_curve_fallback_and_strict(doc):
    import math
    from nurbs_wb.features.resampled_curve import make_resampled_curve
    arc = doc.addObject("Part::Feature", "Arc")
    arc.Shape = Part.Edge(Part.Circle(V(), V(0, 0, 1), 10), 0, math.radians(270))
    doc.recompute()
    # two points on a 270 degree arc: the exact tangents turn 135 degrees from the chord
    obj = make_resampled_curve((arc, "Edge1"), doc=doc, count=2)
    assert_valid(obj)
    assert obj.Parameterisation == "W1" and list(obj.FallbackSegments) == [1]
    assert any("W0RP" in w for w in obj.Warnings), obj.Warnings
    obj.Strict = True
    doc.recompute()
    assert not obj.isValid() and "W1" in obj.getStatusString()
    obj.Count = 4                  # 90 degrees per segment: W1 is defined everywhere
    doc.recompute()
    assert_valid(obj)
    assert list(obj.FallbackSegments) == []

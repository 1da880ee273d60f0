"""Headless FreeCAD: the section surface object (sections on the Part surface by OCC
projection, Loft options, neighbouring faces, recompute on change, save/reopen, refusals)."""
import math

import numpy as np
import pytest

import FreeCAD
import Part
from conftest import assert_valid

from nurbs_wb.errors import NurbsError
from nurbs_wb.features.section_surface import is_section_surface, make_section_surface
from nurbs_wb.fc.curve_checks import curve_deviations

V = FreeCAD.Vector


def _sketch(doc, name, z, r, ellipse=False, angle=0.0):
    sk = doc.addObject("Sketcher::SketchObject", name)
    sk.Placement = FreeCAD.Placement(V(0, 0, z), FreeCAD.Rotation(V(0, 0, 1), angle))
    if ellipse:
        sk.addGeometry(Part.Ellipse(V(r, 0, 0), V(0, 0.6 * r, 0), V(0, 0, 0)))
    else:
        sk.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), r))
    return sk


def _open_wire(doc, name, k):
    pts = [V(x, 2.0 * k, math.sin(x + k)) for x in np.linspace(0, 6, 6 + k)]
    c = Part.BSplineCurve()
    c.interpolate(pts)
    return doc.addObject("Part::Feature", name), c


def _open_sections(doc, n=4):
    out = []
    for k in range(n):
        obj, c = _open_wire(doc, "W%d" % k, k)
        obj.Shape = c.toShape()
        out.append(obj)
    doc.recompute()
    return out


def _relative(obj, sources):
    edges = [s.Shape.Edges[0] for s in sources]
    dev = curve_deviations(obj.Shape.Faces[0].Surface, edges)
    size = max(e.BoundBox.DiagonalLength for e in edges)
    return dev.max() / size


def test_sections_lie_on_the_surface_by_occ(doc):
    secs = _open_sections(doc)
    obj = make_section_surface(secs, doc=doc)
    assert_valid(obj)
    assert is_section_surface(obj)
    assert _relative(obj, secs) < 1e-9 and obj.SectionRelative < 1e-9
    assert obj.PolesU == 6 and obj.DegreeUsed == 3


@pytest.mark.parametrize("options", [dict(ruled=True), dict(constrained=False),
                                     dict(parameterisation="CL", magnitudes="TCL",
                                          knots="averaged")])
def test_loft_options_keep_the_sections(doc, options):
    secs = _open_sections(doc)
    obj = make_section_surface(secs, doc=doc, **options)
    assert obj.isValid() and _relative(obj, secs) < 1e-9


def test_rational_sketch_circles_with_seams_and_a_solid(doc):
    sk = [_sketch(doc, "C0", 0, 2), _sketch(doc, "C1", 1.5, 1.4, angle=70),
          _sketch(doc, "C2", 3, 2.2, angle=-40)]
    doc.recompute()
    obj = make_section_surface(sk, doc=doc, solid=True)
    assert obj.isValid() and obj.Shape.ShapeType == "Solid" and obj.Shape.isValid()
    assert obj.ReseamedSections == [1, 2]
    loft = Part.makeLoft([s.Shape.Wires[0] for s in sk], True, False, False)
    assert obj.Shape.Volume == pytest.approx(loft.Volume, rel=0.02)
    occ = _relative(obj, sk)                       # OCC's own projection
    assert occ < 1e-9
    assert obj.SectionRelative == pytest.approx(occ, abs=1e-13)   # the fast check agrees


def test_closed_across_makes_a_ring_solid(doc):
    sk = []
    for k, a in enumerate(np.linspace(0, 2 * math.pi, 7)[:-1]):
        s = doc.addObject("Sketcher::SketchObject", "R%d" % k)
        s.Placement = FreeCAD.Placement(V(4 * math.cos(a), 4 * math.sin(a), 0),
                                        FreeCAD.Rotation(V(0, 0, 1), math.degrees(a))
                                        .multiply(FreeCAD.Rotation(V(1, 0, 0), 90)))
        s.addGeometry(Part.Circle(V(0, 0, 0), V(0, 0, 1), 1 + 0.2 * (k % 2)))
        sk.append(s)
    doc.recompute()
    obj = make_section_surface(sk, doc=doc, closed=True, solid=True)
    assert obj.isValid() and obj.Shape.ShapeType == "Solid"
    assert obj.Shape.Volume == pytest.approx(2 * math.pi * 4 * math.pi * 1.1 ** 2, rel=0.05)


def test_start_face_makes_the_surface_tangent(doc):
    plane = doc.addObject("Part::Feature", "Plane")
    base = Part.BSplineSurface()
    base.interpolate([[V(x, y, 0.05 * x * x) for x in np.linspace(0, 6, 7)]
                      for y in np.linspace(-3, 0, 4)])
    plane.Shape = base.toShape()
    secs = _open_sections(doc)
    # the first section: the neighbour's boundary edge y = 0
    edge0 = doc.addObject("Part::Feature", "Edge0")
    edge0.Shape = [e for e in plane.Shape.Faces[0].Edges
                   if abs(e.BoundBox.YMin) < 1e-9 and abs(e.BoundBox.YMax) < 1e-9][0]
    doc.recompute()
    obj = make_section_surface([edge0] + secs[1:], doc=doc, start_face=(plane, "Face1"),
                               magnitudes="TCL")
    assert obj.isValid() and 0 <= obj.StartAngle < 1e-3 and obj.EndAngle == -1.0
    free = make_section_surface([edge0] + secs[1:], doc=doc, name="Free")
    assert free.StartAngle == -1.0
    from nurbs_wb.fc.neighbour_faces import normal_angles
    from nurbs_wb.fc.curve_checks import edge_samples
    off = normal_angles(free.Shape.Faces[0], plane.Shape.Faces[0], edge_samples(edge0.Shape))
    assert off.max() > 1.0            # without the face it is not tangent: the test can fail


def test_recompute_follows_a_moved_section_and_reopens(doc, reopen_recompute):
    sk = [_sketch(doc, "C0", 0, 2), _sketch(doc, "C1", 1.5, 1.4), _sketch(doc, "C2", 3, 2.2)]
    doc.recompute()
    obj = make_section_surface(sk, doc=doc)
    before = obj.Shape.Faces[0].Surface.getPoles()
    sk[1].Placement = FreeCAD.Placement(V(0.5, 0, 1.5), FreeCAD.Rotation())
    doc.recompute()
    assert obj.isValid()
    assert obj.Shape.Faces[0].Surface.getPoles() != before
    assert _relative(obj, sk) < 1e-9
    poles = obj.Shape.Faces[0].Surface.getPoles()
    again, = reopen_recompute(doc, obj)
    assert is_section_surface(again) and again.Parameterisation == "W1"
    np.testing.assert_allclose(np.array(again.Shape.Faces[0].Surface.getPoles()),
                               np.array(poles), atol=1e-12)


def test_bad_input_is_refused_and_nothing_is_left(doc):
    secs = _open_sections(doc, 2)
    n = len(doc.Objects)
    with pytest.raises(NurbsError, match="at least 2 sections"):
        make_section_surface(secs[:1], doc=doc)
    with pytest.raises(NurbsError, match="closed sections"):
        make_section_surface(secs, doc=doc, solid=True)
    with pytest.raises(NurbsError, match="unknown"):
        make_section_surface(secs, doc=doc, parameterisation="XY")
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    with pytest.raises(NurbsError, match="wires"):
        make_section_surface([box, secs[0]], doc=doc)
    assert len(doc.Objects) == n + 1          # only the box


def test_the_check_is_not_fooled_by_a_surface_folding_back(doc):
    """A W1 section surface through a hairpin folds back near its sections: a projection
    onto the whole surface started from the nearest point of a grid stops on the wrong
    sheet (about 4e-3 of the size here: what SectionRelative said before), the check
    against each section's iso-curve finds the sections on the surface (round-off), as
    OCC's exact distance to the face does."""
    import sys
    import os
    sys.path.insert(0, os.path.dirname(__file__))
    from test_w_fallback_objects import hairpin_sections
    sections = hairpin_sections(doc)
    obj = make_section_surface(sections, doc=doc)
    assert_valid(obj)
    exact = max(obj.Shape.distToShape(Part.Vertex(p))[0]
                for s in sections for p in s.Shape.Edges[0].discretize(60))
    assert exact < 1e-12
    assert obj.SectionRelative < 1e-12
    from nurbs_wb.fc.convert import surface_from_part
    face = obj.Shape.Faces[0].Surface
    edges = [s.Shape.Edges[0] for s in sections]
    grid_started = curve_deviations(face, edges, core=surface_from_part(face)).max()
    assert grid_started / max(e.BoundBox.DiagonalLength for e in edges) > 1e-3


def test_nearly_coincident_sections_warn_of_spread(doc):
    """Sections 1 and 2 10^-5 apart (W1, averaged knots, TCL): the object's Warnings say
    the poles spread, name the pair and the fixes; natural knots build without it."""
    zx = [(0, 0), (0, 1e-5), (1, 0.3), (2, 0), (3, 0)]
    secs = []
    for k, (z, x) in enumerate(zx):
        obj = doc.addObject("Part::Feature", "S%d" % k)
        obj.Shape = Part.LineSegment(V(x, 0, z), V(x, 1, z)).toShape()
        secs.append(obj)
    doc.recompute()
    obj = make_section_surface(secs, doc=doc, parameterisation="W1", knots="averaged",
                               magnitudes="TCL")
    assert obj.isValid(), obj.getStatusString()
    spread = [w for w in obj.Warnings if "poles spread" in w]
    assert len(spread) == 1 and "sections 1 and 2 are very close" in spread[0]
    assert "Constrained off" in spread[0] and "use natural knots" in spread[0]
    obj.Knots = "natural"
    doc.recompute()
    assert obj.isValid() and not any("poles spread" in w for w in obj.Warnings)

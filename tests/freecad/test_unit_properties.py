"""Headless FreeCAD: lengths, deviations and angles are unit properties
(``App::PropertyDistance``/``App::PropertyAngle``, values in mm and degrees) that read back
with their units, also after save/reopen; a document whose objects stored them as plain
floats gets the unit types on restore with the same values (and expressions); the
cross-check says in words what it compared, with small deviations written readably.
"""
import math

import numpy as np
import pytest

import FreeCAD
import Part

from conftest import assert_valid
from nurbs_wb.features import base

LENGTH, ANGLE = FreeCAD.Units.Length, FreeCAD.Units.Angle
PTS = [(0, 0, 0), (3, 4, 1), (7, 5, 2), (11, 2, 1), (14, -1, 0), (18, 0, 1)]


def _ngon(doc, n=3):
    edges = []
    for k in range(n):
        a0, a1 = 2 * math.pi * k / n, 2 * math.pi * (k + 1) / n
        pts = [FreeCAD.Vector(10 * math.cos(a), 10 * math.sin(a), math.sin(3 * a))
               for a in np.linspace(a0, a1, 4)]
        bs = Part.BSplineCurve()
        bs.buildFromPolesMultsKnots(pts, [4, 4], [0.0, 1.0], False, 3)
        edges.append(bs.toShape())
    obj = doc.addObject("Part::Feature", "Hole")
    obj.Shape = Part.Compound(edges)
    doc.recompute()
    return [(obj, "Edge%d" % (i + 1)) for i in range(n)]


def _objects(doc):
    """One object of every kind with unit properties: {object: {property: unit}}."""
    import nurbs_wb
    from nurbs_wb.features.bezier_patches import make_teapot
    curve = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc)
    grid = [[(x, y, 0.1 * x * y) for x in range(4)] for y in range(4)]
    surface = nurbs_wb.make_interpolated_surface(grid=grid, doc=doc)
    gcs = nurbs_wb.make_gcs_curve(S=24.0, r=-0.58, k0=0.16, k1=-0.65, doc=doc)
    resampled = nurbs_wb.make_resampled_curve((gcs, "Edge1"), spacing="cpd", count=9, doc=doc)
    approx = nurbs_wb.make_approximated_curve(PTS, n_poles=4, doc=doc)
    circle = nurbs_wb.make_circle(radius=2.5, doc=doc)
    fill = nurbs_wb.make_nsided_fill(_ngon(doc), doc=doc)
    teapot = make_teapot(doc=doc)
    left = doc.addObject("Part::Feature", "Left")
    left.Shape = Part.makeLine(FreeCAD.Vector(-10, 0, 0), FreeCAD.Vector(0, 0, 0))
    right = doc.addObject("Part::Feature", "Right")
    right.Shape = Part.makeLine(FreeCAD.Vector(10, 5, 0), FreeCAD.Vector(20, 5, 0))
    doc.recompute()
    blend = nurbs_wb.make_blend_curve([(left, "Edge1"), (right, "Edge1")], doc=doc)
    return {
        blend: {"BlendLength": LENGTH},
        curve: {"CrossCheckDeviation": LENGTH},
        surface: {"CrossCheckDeviation": LENGTH},
        gcs: {"AchievedDeviation": LENGTH, "InflectionLength": LENGTH, "S": LENGTH,
              "Winding": ANGLE},
        resampled: {"PositionalTolerance": LENGTH, "MaxPositionalError": LENGTH},
        approx: {"MaxResidual": LENGTH, "RMSResidual": LENGTH},
        circle: {"Radius": LENGTH, "MaxRadiusError": LENGTH, "StartAngle": ANGLE},
        fill: {"MaxInternalC0Gap": LENGTH, "MaxBoundaryDeviation": LENGTH,
               "MaxInternalG1AngleDeg": ANGLE, "InitialMaxG1AngleDeg": ANGLE},
        teapot: {"MaxC0Gap": LENGTH, "MaxG1AngleDeg": ANGLE},
    }


def _read(objects):
    return {(o.Name, p): getattr(o, p) for o, props in objects.items() for p in props}


def test_unit_properties_read_back_with_their_units(doc, reopen):
    objects = _objects(doc)
    for obj, props in objects.items():
        assert_valid(obj)
        for prop, unit in props.items():
            value = getattr(obj, prop)
            assert isinstance(value, FreeCAD.Units.Quantity), (obj.Name, prop)
            assert value.Unit == unit, (obj.Name, prop, value.Unit)
    circle = [o for o in objects if o.Name.startswith("NurbsCircle")][0]
    assert circle.Radius.Value == 2.5 and circle.Radius.UserString.endswith("mm")
    assert circle.MaxRadiusError.Value < 1e-12
    values = {k: v.Value for k, v in _read(objects).items()}
    doc2 = reopen(doc)
    for (name, prop), value in values.items():
        got = getattr(doc2.getObject(name), prop)
        # FreeCAD writes floats with 16 decimals (fixed point): 6.31e-15 comes back 6.3e-15
        assert isinstance(got, FreeCAD.Units.Quantity), (name, prop)
        assert abs(got.Value - value) <= 1e-15 * (1 + abs(value)), (name, prop)


def test_a_plain_float_of_an_older_document_becomes_a_unit_property(doc, reopen):
    import nurbs_wb
    circle = nurbs_wb.make_circle(radius=2.0, doc=doc)
    # as the first release saved it: Radius and MaxRadiusError were plain floats
    for name, group in (("Radius", "Circle"), ("MaxRadiusError", "Result")):
        value = float(getattr(circle, name))
        circle.removeProperty(name)
        circle.addProperty("App::PropertyFloat", name, group, "old")
        setattr(circle, name, value)
    circle.setExpression("Radius", "1.5 + 1.5")
    doc.recompute()
    assert circle.getTypeIdOfProperty("Radius") == "App::PropertyFloat"
    name = circle.Name
    doc2 = reopen(doc)
    c2 = doc2.getObject(name)
    assert c2.getTypeIdOfProperty("Radius") == "App::PropertyDistance"
    assert c2.getTypeIdOfProperty("MaxRadiusError") == "App::PropertyDistance"
    assert c2.getEditorMode("MaxRadiusError") == ["ReadOnly"]
    assert dict(c2.ExpressionEngine)["Radius"] == "1.5 + 1.5"
    doc2.recompute()
    assert_valid(c2)
    assert c2.Radius.Value == 3.0 and c2.Radius.Unit == LENGTH


def test_retype_keeps_other_types_alone(doc):
    obj = doc.addObject("App::FeaturePython", "Thing")
    obj.addProperty("App::PropertyFloat", "Gap", "G", "")
    obj.addProperty("App::PropertyInteger", "Count", "G", "")
    obj.Gap, obj.Count = 0.25, 3
    table = (("App::PropertyDistance", "Gap", "G", "a gap"),
             ("App::PropertyFloat", "Count", "G", "not a float any more"),
             ("App::PropertyAngle", "Missing", "G", "not there"))
    assert base.retype_properties(obj, table) == ["Gap"]
    assert obj.Gap.Value == 0.25 and obj.getTypeIdOfProperty("Count") == "App::PropertyInteger"


def test_the_saved_release_document_gets_unit_types(tmp_path):
    import os
    import shutil
    fixtures = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fixtures")
    for f in ("release_objects.FCStd", "release_points.csv", "release_grid.csv"):
        shutil.copy(os.path.join(fixtures, f), str(tmp_path / f))
    d = FreeCAD.openDocument(str(tmp_path / "release_objects.FCStd"))
    try:
        typed = {(o.Name, p): o.getTypeIdOfProperty(p) for o in d.Objects
                 for p in o.PropertiesList if p in ("CrossCheckDeviation", "MaxResidual",
                                                   "Radius", "MaxInternalG1AngleDeg")}
        assert typed and all(t in base.UNIT_TYPES for t in typed.values()), typed
    finally:
        FreeCAD.closeDocument(d.Name)


def test_the_crosscheck_says_what_it_compared(doc):
    import nurbs_wb
    same = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc)
    assert same.CrossCheckMeasured and same.CrossCheckMode.startswith("same-system")
    assert "agrees to" in same.CrossCheckSummary and "round-off" in same.CrossCheckSummary
    # the deviation is round-off: written with its exponent, not as 0.00 mm
    assert "e-" in same.CrossCheckSummary.split("agrees to ")[1].split(" mm")[0]
    other = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc, closed=True,
                                             parameterisation="CL")
    assert other.CrossCheckMode.startswith("occ-defaults")
    assert "a different curve" in other.CrossCheckSummary
    assert "A difference is expected" in other.CrossCheckSummary
    grid = [[(x, y, 0.1 * x * y) for x in range(4)] for y in range(4)]
    surface = nurbs_wb.make_interpolated_surface(grid=grid, doc=doc)
    assert "a different surface" in surface.CrossCheckSummary


@pytest.mark.parametrize("mode, dev, rel, words", [
    ("occ-failed", float("nan"), float("nan"), "No comparison"),
    ("same-system", 0.5, 0.01, "should not happen"),
])
def test_crosscheck_summary_other_cases(mode, dev, rel, words):
    from nurbs_wb.fc.crosscheck import crosscheck_summary
    assert words in crosscheck_summary(mode, dev, rel, None, "refused", "curve")

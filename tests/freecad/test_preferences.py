"""Headless FreeCAD: the preferences (nurbs_wb.features.preferences) change the defaults of
new objects - parameterisation, magnitudes, knots, twist, spacing, comb scale, cross-check
on/off - while options given to a factory win, values a property does not offer are
ignored, and objects restored from a file keep their own values."""
import pytest

from conftest import assert_valid
from nurbs_wb.features import preferences

PTS = [(0, 0, 0), (3, 4, 1), (7, 5, 2), (11, 2, 1), (14, -1, 0), (18, 0, 1)]
GRID = [[(x, y, 0.1 * x * y) for x in range(4)] for y in range(4)]


@pytest.fixture
def prefs():
    """Set settings for one test; all are forgotten afterwards."""
    preferences.reset_settings()
    yield preferences.set_setting
    preferences.reset_settings()


def test_unset_settings_are_the_built_in_defaults(prefs):
    assert {n: preferences.setting(n) for n in preferences.SETTINGS} == {
        n: default for n, (_, default, _) in preferences.SETTINGS.items()}


def test_settings_change_new_curves_and_surfaces(doc, prefs):
    import nurbs_wb
    for name, value in (("Parameterisation", "CL"), ("Magnitudes", "TCL"),
                        ("Knots", "averaged"), ("Twist", "bessel"), ("CrossCheck", False)):
        prefs(name, value)
    curve = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc)
    assert_valid(curve)
    assert (curve.Parameterisation, curve.Magnitudes, curve.Knots) == ("CL", "TCL", "averaged")
    assert curve.CrossCheck == "OnDemand" and not curve.CrossCheckMeasured
    assert curve.CrossCheckSummary.startswith("Not measured")
    surface = nurbs_wb.make_interpolated_surface(grid=GRID, doc=doc)
    assert_valid(surface)
    assert (surface.Parameterisation, surface.Twist, surface.CrossCheck) == ("CL", "bessel",
                                                                              "OnDemand")
    import FreeCAD
    import Part
    rows = []
    for y in range(4):
        row = doc.addObject("Part::Feature", "Row%d" % y)
        bs = Part.BSplineCurve()
        bs.interpolate([FreeCAD.Vector(x, y, 0.1 * x * y) for x in range(5)])
        row.Shape = bs.toShape()
        rows.append(row)
    doc.recompute()
    section = nurbs_wb.make_section_surface(rows, doc=doc)
    assert_valid(section)
    assert (section.Parameterisation, section.Magnitudes, section.Knots) == ("CL", "TCL",
                                                                             "averaged")
    # an option given to the factory wins over the preference
    cent = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc, parameterisation="Cent",
                                            CrossCheck="WithRecompute")
    assert cent.Parameterisation == "Cent" and cent.CrossCheckMeasured


def test_spacing_and_comb_scale(doc, prefs):
    import nurbs_wb
    prefs("Spacing", "distance")
    prefs("CombScale", 50.0)
    gcs = nurbs_wb.make_gcs_curve(S=24.0, r=-0.58, k0=0.16, k1=-0.65, doc=doc)
    resampled = nurbs_wb.make_resampled_curve((gcs, "Edge1"), count=9, doc=doc)
    assert resampled.Spacing == "distance"
    comb = nurbs_wb.make_curvature_comb((gcs, ["Edge1"]), doc=doc)
    size = gcs.Shape.BoundBox.DiagonalLength
    assert comb.Scale * comb.MaxCurvature == pytest.approx(0.5 * size, rel=1e-9)


def test_a_value_the_property_does_not_offer_is_ignored(doc, prefs):
    import nurbs_wb
    prefs("Parameterisation", "NoSuchMethod")
    prefs("Twist", "bessel")                       # curves have no twist: not applied to them
    curve = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc)
    assert curve.Parameterisation == "W1" and "Twist" not in curve.PropertiesList


def test_restored_objects_keep_their_values(doc, reopen, prefs):
    import nurbs_wb
    curve = nurbs_wb.make_interpolated_curve(points=PTS, doc=doc)
    name = curve.Name
    prefs("Parameterisation", "CL")
    prefs("CrossCheck", False)
    doc2 = reopen(doc)
    again = doc2.getObject(name)
    assert again.Parameterisation == "W1" and again.CrossCheck == "AfterRecompute"

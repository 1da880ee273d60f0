"""The registry drives every enumeration: feature properties, their tooltips, the task
panels' combo boxes (the lists they are built from) and the migration of renamed values.

(The README's list and the core's constants: tests/core/test_methods.py.)
"""
import numpy as np
import pytest

import FreeCAD
from conftest import assert_valid

from nurbs_wb.core import methods
from nurbs_wb.errors import InputError
from nurbs_wb.features import (approximated_curve, interpolated_curve, interpolated_surface,
                               resampled_curve)
from nurbs_wb.gui import curve_taskpanel, spacing_taskpanel, surface_taskpanel
from nurbs_wb.gui.taskpanel_base import combo_item_texts

PTS = np.array([[0, 0, 0], [10, 5, 0], [20, 7, 2], [30, 5, 0], [40, 0, 1.0]])
GRID = np.stack([PTS + [0, 10 * k, (k - 2) ** 2] for k in range(5)])


def _objects(doc):
    from nurbs_wb.features.gcs_curve import make_gcs_curve
    curve = interpolated_curve.make_interpolated_curve(points=PTS, doc=doc)
    surface = interpolated_surface.make_interpolated_surface(grid=GRID, doc=doc)
    approx = approximated_curve.make_approximated_curve(PTS, n_poles=4, doc=doc)
    spiral = make_gcs_curve(S=10.0, r=2.0, k0=0.4, k1=-0.4, doc=doc)
    resampled = resampled_curve.make_resampled_curve((spiral, "Edge1"), doc=doc)
    doc.recompute()
    return {"curve": (curve, interpolated_curve), "surface": (surface, interpolated_surface),
            "approx": (approx, approximated_curve), "resample": (resampled, resampled_curve)}


def test_feature_enumerations_and_tooltips_are_the_registry(doc):
    for scope, (obj, module) in _objects(doc).items():
        assert_valid(obj)
        assert module.METHOD_PROPERTIES, scope
        for prop, kind in module.METHOD_PROPERTIES.items():
            want = methods.ids(kind, scope)
            assert tuple(obj.getEnumerationsOfProperty(prop)) == want, (scope, prop)
            if hasattr(module, "ENUMERATIONS"):
                assert tuple(module.ENUMERATIONS[prop]) == want
            tip = obj.getDocumentationOfProperty(prop)
            assert all(m.text in tip for m in methods.records(kind, scope)), (scope, prop)


def test_the_panels_show_the_registry_choices_with_their_texts(doc):
    objs = _objects(doc)
    for panel, scope in ((curve_taskpanel, "curve"), (surface_taskpanel, "surface"),
                         (spacing_taskpanel, "resample")):
        obj, module = objs[scope]
        shown = [prop for prop, _ in panel.COMBOS if prop in module.METHOD_PROPERTIES]
        assert shown, panel.__name__
        for prop in shown:
            kind = module.METHOD_PROPERTIES[prop]
            items = list(obj.getEnumerationsOfProperty(prop))     # what add_combos shows
            assert items == list(methods.ids(kind, scope))
            assert combo_item_texts(obj, prop) == [methods.get(kind, i).text for i in items]
    assert combo_item_texts(objs["curve"][0], "StartCondition") is None


def test_a_renamed_knot_rule_is_migrated_when_a_document_is_reopened(doc, reopen):
    obj = approximated_curve.make_approximated_curve(PTS, n_poles=4, doc=doc)
    obj.KnotMethod = ["auto", "averaging", "resampled"]          # as saved by 0.1.0
    obj.KnotMethod = "averaging"
    name = obj.Name
    doc2 = reopen(doc)
    obj2 = doc2.getObject(name)
    assert obj2.KnotMethod == "averaged-ls"
    assert tuple(obj2.getEnumerationsOfProperty("KnotMethod")) == methods.ids("knots",
                                                                                "approx")
    obj2.touch()
    doc2.recompute()
    assert_valid(obj2)


def test_the_knot_rule_option_of_least_squares_objects(doc):
    obj = approximated_curve.make_approximated_curve(PTS, n_poles=4, knots="resampled",
                                                     doc=doc)
    assert obj.KnotMethod == "resampled"
    with pytest.warns(DeprecationWarning, match="knots=|is now called"):
        old = approximated_curve.make_approximated_curve(PTS, n_poles=4,
                                                         knot_method="averaging", doc=doc)
    assert old.KnotMethod == "averaged-ls"
    with pytest.raises(InputError, match="valid: auto, averaged-ls, resampled"):
        approximated_curve.make_approximated_curve(PTS, n_poles=4, knots="natural", doc=doc)


def test_old_spellings_of_the_document_side():
    from nurbs_wb.fc import surface_sources
    from nurbs_wb.io import grid_file
    with pytest.warns(DeprecationWarning, match="io.grid_file.read_grid"):
        assert surface_sources.read_grid is grid_file.read_grid
    doc = FreeCAD.newDocument("NurbsWBCircle")
    try:
        from nurbs_wb.features.nurbs_curve import make_circle
        with pytest.warns(DeprecationWarning, match="centre"):
            c = make_circle(center=(1, 2, 3), radius=2.0, doc=doc)
        doc.recompute()
        assert (c.Center.x, c.Center.y, c.Center.z) == (1, 2, 3)
    finally:
        FreeCAD.closeDocument(doc.Name)

"""Headless FreeCAD: documents saved by an earlier release open and recompute identically.

``fixtures/release_objects.FCStd`` holds one object of every parametric kind (made by
``fixtures/make_release_fixture.py`` with the release before the feature base class);
``release_objects.json`` holds what that release computed.  Reopened with the current code,
every proxy class still imports under its saved ``module.Class``, every enumeration keeps its
saved (mostly non-default) value, and every recompute is valid and gives the same poles,
weights and knots to 1e-12 relative and the same outputs.  The OCC cross-check deviations
are measurements by sampling, now refined (docs/methods.md#decision-crosscheck-measure): a
saved value is a sampled maximum, so the new one may only be larger (the densely sampled
reference it must agree with is tested in test_interpolated_curve/_surface).
"""
import importlib
import json
import os
import shutil
import sys

import numpy as np
import pytest

import FreeCAD

FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "fixtures")
DOC_FILE, JSON_FILE = "release_objects.FCStd", "release_objects.json"
DATA_FILES = ("release_points.csv", "release_grid.csv")
sys.path.insert(0, FIXTURES)
from make_release_fixture import geometry_record, output_record  # noqa: E402

POLE_RTOL = 1e-12
#: outputs measured by OCC or by sampling: another OCC version moves them in the last digits
OUTPUT_RTOL = 1e-9
#: the cross-check deviations (sampled maxima, see the module docstring)
CROSSCHECK_MEASURES = ("CrossCheckDeviation", "CrossCheckRelative", "CrossCheckPerSpan")

with open(os.path.join(FIXTURES, JSON_FILE)) as _f:
    RECORD = json.load(_f)


@pytest.fixture(scope="module")
def restored(tmp_path_factory):
    """The fixture document (copied with its data files), reopened and recomputed:
    ``(doc, enumerations as restored, before any recompute)``."""
    folder = tmp_path_factory.mktemp("release")
    for f in (DOC_FILE,) + DATA_FILES:
        shutil.copy(os.path.join(FIXTURES, f), str(folder / f))
    doc = FreeCAD.openDocument(str(folder / DOC_FILE))
    on_open = {name: {p: getattr(doc.getObject(name), p) for p in
                      _kept(doc.getObject(name), rec["enumerations"]) + list(MIGRATED)
                      if p in doc.getObject(name).PropertiesList}
               for name, rec in RECORD.items()}
    teapot = doc.getObject("Teapot")
    if not os.path.isfile(teapot.FileName):      # saved as an absolute path on another machine
        from nurbs_wb.features.bezier_patches import teapot_path
        teapot.FileName = teapot_path()
    for obj in doc.Objects:
        obj.touch()
    doc.recompute()
    from nurbs_wb.features.crosscheck import run_crosschecks
    run_crosschecks(doc)            # the checks that run after the recompute
    yield doc, on_open
    FreeCAD.closeDocument(doc.Name)


def _scale(geometry):
    poles = [p for e in geometry["edges"] for p in e.get("poles", e.get("points", []))]
    poles += [p for f in geometry["faces"] for row in f["poles"] for p in row]
    return max(1.0, float(np.max(np.abs(poles)))) if poles else 1.0


def shown_geometry(obj):
    """What the object shows: its Shape and, for a teaching curve, its construction, which
    the first release put into the Shape (line edges) and which is display-only now
    (``ConstructionPoints``/``ConstructionCounts``, docs/design.md#conv-view-providers)."""
    import Part
    counts = list(getattr(obj, "ConstructionCounts", []))
    if not counts:
        return obj.Shape
    pts, edges, i = list(obj.ConstructionPoints), list(obj.Shape.Edges), 0
    for n in counts:
        poly, i = pts[i:i + n], i + n
        edges += [Part.LineSegment(a, b).toShape() for a, b in zip(poly[:-1], poly[1:])
                  if (b - a).Length > 1e-12]
    return Part.Compound(edges)


def _close(got, want, tol):
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, (got.shape, want.shape)
    assert np.max(np.abs(got - want), initial=0.0) <= tol, np.max(np.abs(got - want))


def _not_below(got, want, rtol, atol):
    """``got`` (a refined maximum) is at least the sampled maximum ``want``, within ``rtol``
    relative or ``atol``."""
    got, want = np.asarray(got, dtype=float), np.asarray(want, dtype=float)
    assert got.shape == want.shape, (got.shape, want.shape)
    assert np.all(got >= want * (1.0 - rtol) - atol), (got, want)


@pytest.mark.parametrize("name", sorted(RECORD))
def test_proxy_class_still_imports(restored, name):
    doc, _ = restored
    module, cls = RECORD[name]["proxy"].rsplit(".", 1)
    assert isinstance(doc.getObject(name).Proxy, getattr(importlib.import_module(module), cls))


#: the end conditions the first release's EndTangentMode migrated to (per saved object whose
#: ends were not the default Estimated ones)
MIGRATED = ("StartCondition", "StartFrom", "EndCondition", "EndFrom")
MIGRATED_END_TANGENTS = {"Typed": ("Typed", "Typed"), "AdjacentEdge": ("Edge", "Estimated")}


def _kept(obj, saved):
    """The saved enumerations the object still has (a property its proxy migrated into
    new ones, ``REMOVED_PROPERTIES``, is checked by the migration test)."""
    removed = getattr(obj.Proxy, "REMOVED_PROPERTIES", ())
    return [p for p in saved if p not in removed]


@pytest.mark.parametrize("name", sorted(n for n, r in RECORD.items()
                                        if "EndTangentMode" in r["enumerations"]))
def test_end_tangent_modes_migrate_to_end_conditions(restored, name):
    doc, on_open = restored
    obj = doc.getObject(name)
    start, end = MIGRATED_END_TANGENTS.get(name, ("Estimated", "Estimated"))
    want = dict(StartCondition="Tangent", StartFrom=start, EndCondition="Tangent", EndFrom=end)
    assert {p: on_open[name][p] for p in MIGRATED} == want
    assert "EndTangentMode" not in obj.PropertiesList
    assert "StartTangentEdge" not in obj.PropertiesList
    if start == "Edge":
        assert obj.StartEdge is not None and obj.StartEdge[0].Name == "Lead"


@pytest.mark.parametrize("name", sorted(RECORD))
def test_enumerations_keep_their_saved_values(restored, name):
    doc, on_open = restored
    obj = doc.getObject(name)
    saved = {p: v for p, v in RECORD[name]["enumerations"].items()
             if p in _kept(obj, RECORD[name]["enumerations"])}
    # a value whose method was renamed since (RENAMED_VALUES) comes back under its new name
    renamed = obj.Proxy.RENAMED_VALUES
    saved = {p: renamed.get(p, {}).get(v, v) for p, v in saved.items()}
    assert {p: on_open[name][p] for p in saved} == saved
    assert {p: getattr(obj, p) for p in saved} == saved


@pytest.mark.parametrize("name", sorted(RECORD))
def test_recompute_gives_the_saved_geometry(restored, name):
    doc, _ = restored
    obj, rec = doc.getObject(name), RECORD[name]
    assert obj.isValid(), "%s: %s" % (name, obj.getStatusString())
    assert obj.TypeId == rec["type_id"]
    if rec["geometry"] is None:
        return
    got, want = geometry_record(shown_geometry(obj)), rec["geometry"]
    tol = POLE_RTOL * _scale(want)
    assert len(got["edges"]) == len(want["edges"]) and len(got["faces"]) == len(want["faces"])
    for g, w in zip(got["edges"] + got["faces"], want["edges"] + want["faces"]):
        assert g["type"] == w["type"]
        for key in ("poles", "points"):
            if key in w:
                _close(g[key], w[key], tol if key == "poles" else OUTPUT_RTOL * _scale(want))
        for key in ("weights", "knots", "uknots", "vknots"):
            if key in w:
                _close(g[key], w[key], POLE_RTOL * max(1.0, np.max(np.abs(w[key]))))
        if "mults" in w:
            assert g["mults"] == w["mults"]


@pytest.mark.parametrize("name", sorted(RECORD))
def test_recompute_gives_the_saved_outputs(restored, name):
    doc, _ = restored
    obj, rec = doc.getObject(name), RECORD[name]
    got = output_record(obj)
    scale = _scale(rec["geometry"]) if rec["geometry"] else 1.0
    for prop, want in rec["outputs"].items():
        value = got[prop]
        if isinstance(want, str):
            # messages may be reworded and hold round-off: their first word is the verdict
            assert value.split(" ")[:1] == want.split(" ")[:1], prop
        elif isinstance(want, bool):
            assert value is want, prop
        elif prop in CROSSCHECK_MEASURES:
            _not_below(value, want, 0.01, 1e-12 * scale)
        else:
            _close(value, want, OUTPUT_RTOL * max(scale, np.max(np.abs(want), initial=1.0)))

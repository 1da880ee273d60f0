"""Headless FreeCAD: File > Open / Import of point files (nurbs_wb.features.points_import):
registered beside FreeCAD's own CSV importer, a Points object or an interpolated curve by
the import option, the Points object when no curve can be built, and a file that cannot
be read reported in one line with nothing added."""
import FreeCAD
import pytest

from conftest import assert_valid
from nurbs_wb.features import points_import, preferences

ROWS = [(0, 0, 0), (10, 6, 0), (20, 8, 0), (30, 5, 0), (40, 0, 0)]


@pytest.fixture
def point_file(tmp_path):
    path = tmp_path / "profile.csv"
    path.write_text("x,y,z\n" + "".join("%g,%g,%g\n" % p for p in ROWS))
    return str(path)


@pytest.fixture
def option():
    preferences.reset_settings()
    yield lambda kind: preferences.set_setting("PointFileImport", kind)
    preferences.reset_settings()


def test_registered_for_open_and_import():
    import os
    import nurbs_wb
    for ext in ("csv", "txt", "xyz"):
        assert points_import.__name__ in FreeCAD.getImportType(ext), ext
    with open(os.path.join(nurbs_wb.ROOT_DIR, "Init.py")) as f:
        init = f.read()
    # Init.py stays tiny (it does not import the module): it spells the same filter
    assert '"%s"' % points_import.FILE_TYPES in init


def test_default_import_is_a_points_object(doc, point_file, option):
    obj = points_import.insert(point_file, doc.Name)
    assert obj.TypeId == "Points::Feature" and obj.Label == "profile"
    assert [tuple(p) for p in obj.Points.Points] == [tuple(map(float, p)) for p in ROWS]


def test_curve_option_makes_an_interpolated_curve(doc, point_file, option):
    option("Curve")
    obj = points_import.insert(point_file, doc.Name)
    assert_valid(obj)
    assert obj.Proxy.Type == "NurbsWB::InterpolatedCurve" and obj.Label == "profile"
    assert obj.NumberOfPoints == len(ROWS) and obj.PointsFile


def test_open_makes_a_document_named_after_the_file(point_file, option):
    doc = points_import.open(point_file)
    try:
        assert doc.Label.startswith("profile") and len(doc.Objects) == 1
    finally:
        FreeCAD.closeDocument(doc.Name)


def test_points_when_no_curve_can_be_built(doc, tmp_path, option):
    option("Curve")
    path = tmp_path / "one.csv"
    path.write_text("1, 2, 3\n")
    obj = points_import.insert(str(path), doc.Name)
    assert obj.TypeId == "Points::Feature" and len(doc.Objects) == 1


def test_a_bad_file_adds_nothing(doc, tmp_path, option):
    path = tmp_path / "bad.csv"
    path.write_text("1, 2, 3\n4, five, 6\n")
    assert points_import.insert(str(path), doc.Name) is None
    assert doc.Objects == []

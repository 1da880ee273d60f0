"""Report generator: collects study sections; a missing study is reported, not fatal."""
import os

import pytest

from nurbs_wb.studies import report


def test_module_list():
    assert report.STUDY_MODULES[0] == "nurbs_wb.studies.chapter4"
    for name in ("chapter5", "chapter6", "chapter7", "course_demos"):
        assert "nurbs_wb.studies." + name in report.STUDY_MODULES


def test_write_report_with_a_missing_study(tmp_path, monkeypatch):
    from nurbs_wb.studies import chapter4
    monkeypatch.setattr(chapter4, "CASES", (1,))
    res = report.write_report(str(tmp_path / "rep"),
                              modules=["nurbs_wb.studies.chapter4", "nurbs_wb.studies.nope"])
    assert [s["status"] for s in res] == ["ok", "not available"]
    assert "nope" in res[1]["error"]
    assert os.fspath(res) == str(res) == res.path == str(tmp_path / "rep" / "index.html")
    page = open(res.path, encoding="utf-8").read()
    assert "Chapter 4" in page and "not available: ModuleNotFoundError" in page
    assert "<img src='chapter4_case1_error.png'>" in page
    assert (tmp_path / "rep" / "chapter4_case1_error.png").exists()


@pytest.mark.parametrize("name,row", [
    ("section_surfaces", dict(case="c", method="m", deviation=1e-16, poles="2 x 3", ms=1.0,
                              error="")),
    ("network_surfaces", dict(network="n", method="m", deviation=1e-16, poles="2 x 3", ms=1.0,
                              crease=None, error=""))])
def test_comparison_studies_give_report_sections(monkeypatch, name, row):
    import importlib
    mod = importlib.import_module("nurbs_wb.studies." + name)
    monkeypatch.setattr(mod, "comparison_rows", lambda *a, **k: [row, dict(row, error="boom")])
    if hasattr(mod, "face_rows"):               # the boundary-face table needs FreeCAD
        monkeypatch.setattr(mod, "face_rows", lambda: [dict(
            faces="f", which=(0,), angles=[1e-12, 1.0, 1.0, 1.0], deviation=1e-16,
            poles="2 x 3", ms=1.0)])
    sec = mod.report_section("unused")
    assert sec["title"] and "<table>" in sec["html"] and "1.00e-16" in sec["html"]
    assert "boom" in sec["html"] and "boom" in mod.format_rows(mod.comparison_rows())
    if hasattr(mod, "face_rows"):
        assert "1e-12" in sec["html"] and "1 (no face)" in sec["html"]

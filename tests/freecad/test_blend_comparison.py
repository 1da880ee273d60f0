"""The blend comparison study runs (nurbs_wb/studies/blend_comparison.py): our blends reach
the continuity asked for on every pair of edges, the peers that are present are measured by
the same judge, and FreeCAD's own Surface BlendCurve is reported absent before 0.21.
Run with ``-s`` to see the table."""
import FreeCAD

from nurbs_wb.studies import blend_comparison as study


def test_the_comparison_table():
    result = study.table(repeats=1)
    print("\n" + "\n".join(study.format_table(result)))
    rows = result["rows"]
    ours = [r for r in rows if r["tool"].startswith("ours")]
    assert len(ours) == len(study.case_edges()) * len(study.CONTINUITIES) * len(study.OURS)
    for r in ours:
        assert "error" not in r, r
        assert r["continuity"] == r["asked"], r
        assert r["variation"] >= 0 and r["length"] > 0
    for r in ours:            # MinVariation's measure never exceeds FO's on the same case
        if r["tool"] == "ours MinVariation":
            fo = next(x for x in ours if x["tool"] == "ours FO" and x["case"] == r["case"]
                      and x["asked"] == r["asked"])
            assert r["variation"] * r["length"] ** 3 <= fo["variation"] * fo["length"] ** 3 \
                * (1 + 1e-6)
    version = tuple(int(v) for v in FreeCAD.Version()[:2])
    note = result["tools"]["FreeCAD Surface BlendCurve"]
    if version < (0, 21):
        assert note.startswith("absent")
    else:
        assert [r for r in rows if r["tool"] == "FreeCAD Surface BlendCurve"]


def test_report_section(monkeypatch):
    monkeypatch.setattr(study, "table", lambda **kw: {
        "tools": {"ours FO": "", "peer": "absent"},
        "rows": [dict(case="c", asked="G2/G2", tool="ours FO", continuity="G2/G2",
                      variation=0.5, length=3.0, ms=1.0),
                 dict(case="c", asked="G2/G2", tool="peer", error="boom")]})
    sec = study.report_section("unused")
    assert sec["title"] and "<table>" in sec["html"] and "boom" in sec["html"]
    assert "G2/G2" in sec["html"] and "absent" in sec["html"]

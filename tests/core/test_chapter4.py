"""Thesis Chapter 4 study: every row of Tables 4.1a/4.1b on cases 1, 2 and 4."""
import io
import json
from contextlib import redirect_stdout

import pytest

from nurbs_wb.studies import chapter4 as ch4

KEYS = {"parameterisation", "magnitudes", "positional_error", "curvature_error_percent",
        "parameters", "tau0", "tau1"}


@pytest.fixture(scope="module")
def results():
    out = {}
    for n in (1, 2):
        out[n] = {(r["parameterisation"], r["magnitudes"]): r for r in ch4.run_case(n)}
    return out


def same(a, b, tol=1e-12):
    assert a["positional_error"] == pytest.approx(b["positional_error"], rel=tol, abs=1e-15)
    assert a["curvature_error_percent"] == pytest.approx(b["curvature_error_percent"], rel=tol)
    assert a["parameters"] == pytest.approx(b["parameters"], abs=1e-12)
    assert (a["tau0"], a["tau1"]) == pytest.approx((b["tau0"], b["tau1"]), rel=tol)


def test_rows_are_tables_4_1a_and_4_1b():
    assert len(ch4.ROWS) == 22 and len(set(ch4.ROWS)) == 22
    assert ("CO", "Own") in ch4.ROWS and ("W2b", "FO") in ch4.ROWS and ("CA", "TAL") in ch4.ROWS


def test_all_rows_run_on_circle_cases(results):
    for n in (1, 2):
        assert len(results[n]) == 22
        for r in results[n].values():
            assert KEYS <= set(r) and "error" not in r, r
            assert 0 < r["positional_error"] < 0.05 and r["curvature_error_percent"] > 0
            assert r["parameters"][0] == 0 and r["parameters"][-1] == pytest.approx(1.0)
            assert len(r["parameters"]) == 6


def test_case1_identities(results):
    r = results[1]
    for p in ("CL", "Cent", "Geom", "Harm"):           # even spacing: all equal ES
        same(r[(p, "TCL")], r[("ES", "TCL")])
    same(r[("CO", "Own")], r[("W0", "Own")])           # on circles (docs/methods.md#param-co)
    for w in ("W0RP", "W0RC"):
        same(r[(w, "Own")], r[("W0", "Own")])
    for w in ("W0RP", "W0RC", "W1", "W2a", "W2b", "W2c"):   # same parameters -> same FO
        same(r[(w, "FO")], r[("W0", "FO")], tol=1e-9)
    assert r[("ES", "TCL")]["parameters"] == pytest.approx([0, .2, .4, .6, .8, 1])


def test_case2_identities(results):
    r = results[2]
    same(r[("CO", "Own")], r[("W0", "Own")], tol=1e-9)      # circle data: CO = W0
    for m in ("Own", "FO"):
        same(r[("W0RP", m)], r[("W0", m)])              # convex planar: RP = W0
        same(r[("W0RC", m)], r[("W0", m)])              # circle: theta = phi
        same(r[("W2c", m)], r[("W2a", m)])              # planar convex: z = cos(theta+phi)
    assert r[("FSimp", "FSimp")]["parameters"] == pytest.approx(r[("CL", "TCL")]["parameters"])


def test_chapter4_conclusion_w0_w1_beat_cl(results):
    for n in (1, 2):
        cl = results[n][("CL", "TCL")]["positional_error"]
        for w in ("W0", "W1"):
            assert results[n][(w, "Own")]["positional_error"] < cl
            assert results[n][(w, "FO")]["positional_error"] < cl


def test_case4_gcs_runs_all_rows():
    pytest.importorskip("nurbs_wb.core.spacing")
    rows = {(r["parameterisation"], r["magnitudes"]): r for r in ch4.run_case(4)}
    assert len(rows) == 22
    ok = [r for r in rows.values() if "error" not in r]
    assert len(ok) >= 20                               # W2a may leave its domain
    for r in ok:
        assert KEYS <= set(r) and len(r["parameters"]) == 10
    cl = rows[("CL", "TCL")]["positional_error"]
    assert rows[("W1", "FO")]["positional_error"] < cl
    assert rows[("W0", "Own")]["positional_error"] < cl


def test_cli_json_has_the_keys():
    buf = io.StringIO()
    with redirect_stdout(buf):
        assert ch4.main(["--case", "1", "--json"]) == 0
    rows = json.loads(buf.getvalue())
    assert len(rows) == 22 and all(KEYS <= set(r) for r in rows)
    buf = io.StringIO()
    with redirect_stdout(buf):
        ch4.main(["--case", "2"])
    assert "W1" in buf.getvalue() and "pos.error" in buf.getvalue()


def test_report_section(tmp_path, monkeypatch):
    monkeypatch.setattr(ch4, "CASES", (1,))
    sec = ch4.report_section(str(tmp_path))
    assert sec["title"] and "<table" in sec["html"]
    for name in ("chapter4_case1_error.png", "chapter4_case1_curvature.png",
                 "chapter4_case1_parameters.png"):
        assert (tmp_path / name).stat().st_size > 1000 and name in sec["html"]

"""The method registry (nurbs_wb/core/methods.py) and everything that reads it.

The feature enumerations and task-panel choices are checked at the FreeCAD level
(tests/freecad/test_method_enumerations.py); here: the records themselves, the core's
constants and dispatch, the studies and the README's method list.
"""
import os
import re

import numpy as np
import pytest

from nurbs_wb.core import methods
from nurbs_wb.errors import InputError, MethodDomainError

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def test_records_are_complete_and_consistent():
    keys = [(m.kind, m.id) for m in methods.METHODS]
    assert len(keys) == len(set(keys))
    mags = methods.ids("mag")
    for m in methods.METHODS:
        assert m.kind in methods.KINDS and m.label and "spec" not in m.label
        assert m.anchor == "docs/methods.md#%s-%s" % (m.kind, m.id.lower())
        assert set(m.needs) <= set(methods.NEEDS), m
        assert set(m.scopes) <= set(methods.SCOPES) and m.scopes, m
        assert m.pairing is None or m.pairing in mags + ("Own",), m
        assert not m.equations or re.fullmatch(r"\(\d+\.\d+\)(-\(\d+\.\d+\))?(, \(\d+\.\d+\))*",
                                               m.equations), m.equations
        if m.impl:
            assert callable(m.function) or m.kind == "tangent", m
        if m.domain_impl:
            assert callable(m.domain), m
        assert m.text.startswith(m.label)
    # every kind has its family signature (see the module docstring)
    assert {m.family for m in methods.records("param")} == {"point", "segment", "custom"}
    assert {m.family for m in methods.records("knots")} == {"interpolation", "least-squares"}
    assert all(m.needs_tangents for m in methods.records("param") if m.family == "segment")


def test_core_constants_are_the_registry():
    from nurbs_wb.core import approximate, knots, magnitudes, parameterisation as par, spacing
    from nurbs_wb.core import tangents, twist
    assert par.PARAMETERISATIONS == methods.ids("param")
    assert par.SEGMENT_METHODS == ("FSimp", "W0", "W0RP", "W0RC", "W1", "W2a", "W2b", "W2c")
    assert par.TANGENT_METHODS_NEEDED == par.SEGMENT_METHODS
    assert magnitudes.MAGNITUDES == methods.ids("mag") == ("TCL", "TAL", "FSimp", "Own", "FO",
                                                          "Custom")
    assert magnitudes.OWN_PAIRING == {"ES": "TCL", "CL": "TCL", "Cent": "TCL", "Geom": "TCL",
                                      "Harm": "TCL", "CA": "TAL"}
    assert knots.KNOT_METHODS == methods.ids("knots", "curve") == ("natural", "averaged",
                                                                  "uniform")
    assert approximate.KNOT_METHODS == methods.ids("knots", "approx") == (
        "auto", "averaged-ls", "resampled")
    assert tangents.TANGENT_METHODS == methods.ids("tangent") == ("circle", "bessel")
    assert twist.TWIST_METHODS == methods.ids("twist")
    assert spacing.SPACING_METHODS == methods.ids("spacing")


def test_lookup_errors_aliases_and_scopes():
    with pytest.raises(InputError, match="unknown parameterisation 'XX'; valid: ES, CL"):
        methods.get("param", "XX")
    with pytest.raises(InputError, match="valid: auto, averaged-ls, resampled"):
        methods.get("knots", "natural", scope="approx")
    with pytest.raises(InputError, match="valid: natural, averaged, uniform"):
        methods.get("knots", "averaged-ls", scope="curve")
    with pytest.warns(DeprecationWarning, match="'averaging' is now called 'averaged-ls'"):
        assert methods.get("knots", "averaging").id == "averaged-ls"
    assert methods.current_id("knots", "averaging") == "averaged-ls"
    assert methods.current_id("knots", "natural") == "natural"
    assert methods.renamed_ids("knots") == {"averaging": "averaged-ls"}
    assert methods.renamed_ids("param") == {}
    assert "Custom" not in methods.ids("param", "resample")
    assert "Custom" not in methods.ids("mag", "surface")
    with pytest.raises(KeyError):
        methods.records("colour")
    text = methods.choices_text("param", "curve")
    assert text.startswith("ES = equally spaced (2.18); CL = chord length (2.19)")


def test_domain_tests_are_the_ones_the_dispatch_applies():
    """A method's domain test raises exactly where its dispatch raises."""
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.parameterisation import segment_magnitudes
    w1 = methods.get("param", "W1")
    with pytest.raises(MethodDomainError, match="makes 90 deg or more with the chord"):
        w1.domain(np.ones(1), np.full(1, 0.9), np.full(1, -0.1), np.ones(1))
    with pytest.raises(MethodDomainError, match="makes 90 deg or more with the chord"):
        segment_magnitudes("W1", 1.0, 0.9, -0.1, 0.0)
    hairpin = np.array([[0, 0, 0], [1, 0, 0], [-1, 0.1, 0], [-2, 0.3, 0.0]])   # turns back
    with pytest.raises(MethodDomainError, match="CO is unstable"):
        methods.get("param", "CO").domain(hairpin)
    with pytest.raises(MethodDomainError, match="CO is unstable"):
        interpolate_curve(hairpin, parameterisation="CO")
    from nurbs_wb.core.gcs import GCS
    from nurbs_wb.core.spacing import space_points
    inflecting = GCS(24.0, -0.58, 0.16, -0.65)
    with pytest.raises(MethodDomainError, match="inflects"):
        methods.get("spacing", "mia").domain(inflecting)
    with pytest.raises(MethodDomainError, match="inflects"):
        space_points(inflecting, 8, spacing="mia")


def test_a_new_parameterisation_is_one_record_and_its_function(monkeypatch):
    """Adding a method = its registry record + its function: the dispatch of curves,
    surfaces and least squares picks it up with nothing else changed."""
    from nurbs_wb.core.approximate import approximate_curve
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.surface_interpolate import interpolate_surface
    import nurbs_wb.core.parameterisation as par

    def square_chord_params(points, closed=False):        # a toy rule, for the test only
        return par.params_from_intervals(par.row_norms(par.chords(points, closed)) ** 2)
    monkeypatch.setattr(par, "square_chord_params", square_chord_params, raising=False)
    rec = methods.Method("param", "SqCL", "squared chord lengths", "",
                         family="point", pairing="TCL",
                         impl="nurbs_wb.core.parameterisation:square_chord_params")
    monkeypatch.setattr(methods, "METHODS", methods.METHODS + (rec,))
    monkeypatch.setitem(methods._BY_KEY, ("param", "SqCL"), rec)
    Q = np.array([[0, 0, 0], [1, 0.2, 0], [3, 0.1, 0.5], [4, 1, 0], [6, 1.5, 0.2]])
    c = np.linalg.norm(np.diff(Q, axis=0), axis=1) ** 2
    expect = np.r_[0, np.cumsum(c)] / c.sum()
    _, record = interpolate_curve(Q, parameterisation="SqCL", magnitudes="Own")
    np.testing.assert_allclose(record.parameters, expect, rtol=0, atol=1e-15)
    assert record.tau0 == pytest.approx(np.sqrt(c).sum())          # Own = its TCL pairing
    _, rec2 = approximate_curve(Q, 4, parameterisation="SqCL")
    np.testing.assert_allclose(rec2.parameters, expect, rtol=0, atol=1e-15)
    grid = np.stack([Q + [0, k, 0.1 * k * k] for k in range(4)])
    _, srec = interpolate_surface(grid, parameterisation="SqCL", magnitudes="TCL")
    np.testing.assert_allclose(srec.parameters_v, expect, rtol=0, atol=1e-15)
    assert "SqCL" in methods.ids("param", "curve")


def _readme_lists():
    """``{label: [identifiers]}`` of the README's "Method identifiers" bullet list."""
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as f:
        text = f.read()
    block = text.split("Method identifiers", 1)[1].split("\n\n", 2)[1]
    out = {}
    for part in re.split(r";\s*(?:\n\*\s*)?|\n\*\s*", block.lstrip("* ").rstrip(".\n")):
        if ":" in part:
            label, names = part.split(":", 1)
            out[" ".join(label.lstrip("* ").split())] = re.findall(r"`([^`]+)`", names)
    return out


def test_the_readme_lists_the_registry():
    lists = _readme_lists()
    assert lists == {
        "parameterisations": list(methods.ids("param")),
        "derivative magnitudes": list(methods.ids("mag")),
        "knots": list(methods.ids("knots", "curve")),
        "least-squares knots": list(methods.ids("knots", "approx")),
        "tangent estimators for point-only data": list(methods.ids("tangent")),
        "twists": list(methods.ids("twist")),
        "spacing": list(methods.ids("spacing")),
        "fairness energies": list(methods.ids("energy")),
        "blend speeds": list(methods.ids("blend")),
    }


def test_the_studies_read_the_registry():
    from nurbs_wb.studies import chapter4, chapter5, chapter6
    for p, m in chapter4.ROWS:
        rec = methods.get("param", p)
        assert m in (rec.pairing, "FO") and (m != "FO" or rec.family == "segment")
    assert {p for p, _ in chapter4.ROWS} == set(methods.ids("param")) - {"Custom"}
    assert chapter5.METHODS == methods.ids("spacing")
    assert chapter6.METHODS[:-1] == methods.ids("twist")


def test_method_anchors_resolve_in_the_docs():
    """Every record's anchor is an id in docs/methods.md (when the docs are present)."""
    path = os.path.join(ROOT, "docs", "methods.md")
    if not os.path.isfile(path):
        pytest.skip("docs/methods.md is not in this tree")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    missing = [m.anchor for m in methods.METHODS
               if not re.search(r'(id="|\{#|name=")%s\b' % re.escape(m.anchor.split("#")[1]),
                                text)]
    assert not missing, missing

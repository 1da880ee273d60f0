"""Twist methods (thesis §2.6, Ch.6; docs/methods.md#twists): constants, exactness, signs,
Chapter 6 set-up."""
import math
from fractions import Fraction

import numpy as np
import pytest

from nurbs_wb.core import twist as tw
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core.surface_interpolate import ConstrainedLayout, interpolate_surface
from nurbs_wb.errors import InputError
from nurbs_wb.studies import chapter6


def test_f_s_values_of_table_b1():
    assert tw.f_s(2, exact=True) == 0
    assert [tw.f_s(s, exact=True) for s in range(3, 7)] == [
        Fraction(1, 4), Fraction(4, 15), Fraction(15, 56), Fraction(56, 209)]
    for s in range(3, 12):     # recursion (6.16) == closed form (6.19)
        assert tw.f_s(s, exact=True) == 1 / (4 - tw.f_s(s - 1, exact=True))
        assert tw.f_s_closed_form(s) == pytest.approx(tw.f_s(s), rel=1e-14)
    assert tw.f_s(math.inf) == pytest.approx(2 - math.sqrt(3), rel=1e-15)
    assert tw.f_s(40) == pytest.approx(2 - math.sqrt(3), rel=1e-15)
    with pytest.raises(InputError):
        tw.f_s(1)


def test_lambda_values_of_thesis_6_18():
    assert tw.lambda_s(2, exact=True) == Fraction(39, 64)
    expected = {2: 0.609375, 3: 0.598889, 4: 0.598135, 5: 0.598080, 6: 0.5980765,
                7: 0.5980762}
    for s, val in expected.items():
        digits = len(str(val).split(".")[1])
        assert round(tw.lambda_s(s), digits) == val
    assert tw.lambda_s(math.inf) == pytest.approx(0.5 * (3 * math.sqrt(3) - 4), rel=1e-15)
    assert round(tw.lambda_s(math.inf), 6) == 0.598076
    assert abs(tw.lambda_s(4) - tw.LAMBDA_LIMIT) / tw.LAMBDA_LIMIT < 1e-4   # "< 0.01 %"
    assert tw.lambda_spans(5, 5) == tw.lambda_s(5)
    assert tw.lambda_spans(3, 4, limit=True) == tw.LAMBDA_LIMIT


def biquadratic_data(su, sv, seed=2, power=1.0):
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(3, 3, 3))

    def S(u, v, du=0, dv=0):
        out = 0.0
        for i in range(du, 3):
            for j in range(dv, 3):
                ci = math.perm(i, du) * np.asarray(u, float) ** (i - du)
                cj = math.perm(j, dv) * np.asarray(v, float) ** (j - dv)
                out = out + np.multiply.outer(ci * cj, A[i, j])
        return out
    s = np.linspace(0, 1, su + 1) ** power
    t = np.linspace(0, 1, sv + 1) ** power
    uu, vv = np.meshgrid(s, t, indexing="ij")
    Du = np.stack([S(np.zeros(sv + 1), t, 1, 0), S(np.ones(sv + 1), t, 1, 0)])
    Dv = np.stack([S(s, np.zeros(su + 1), 0, 1), S(s, np.ones(su + 1), 0, 1)], axis=1)
    T = np.array([S(float(a), float(b), 1, 1) for a, b in tw.CORNERS])
    return S(uu, vv), (s, t), (Du, Dv), T


@pytest.mark.parametrize("spans", range(2, 8))
def test_improved_recovers_true_twists_of_biquadratic_data(spans):
    Q, params, cross, T = biquadratic_data(spans, spans)
    _, build = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="improved")
    assert build.lam == tw.lambda_s(spans)
    assert np.abs(build.twists - T).max() <= 1e-12 * np.abs(T).max()
    # ... while Adini is not exact there, and Bessel (parabolic) is
    assert np.abs(build.adini_twists - T).max() > 1e-3
    _, bes = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="bessel")
    assert np.abs(bes.twists - T).max() <= 1e-11 * max(1.0, np.abs(T).max())


@pytest.mark.parametrize("su, sv", [(1, 3), (2, 3), (3, 5), (2, 7)])
def test_improved_exact_on_rectangular_span_counts(su, sv):
    """The generalisation λ = 1 - (1+α_u)(1+α_v)/4 is exact too
    (docs/methods.md#decision-twist-lambda-rectangular)."""
    Q, params, cross, T = biquadratic_data(su, sv, seed=5)
    _, build = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="improved")
    assert np.abs(build.twists - T).max() <= 1e-11 * max(1.0, np.abs(T).max())


def test_single_patch_improved_equals_adini():
    Q, params, cross, T = biquadratic_data(1, 1, seed=3)
    _, imp = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="improved")
    _, ada = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="adini")
    np.testing.assert_array_equal(imp.twists, ada.twists)
    assert np.abs(ada.twists - T).max() > 1e-3


def test_improved_beats_adini_on_non_uniform_biquadratic_data():
    Q, params, cross, T = biquadratic_data(5, 5, seed=4, power=1.3)
    _, imp = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="improved")
    e_imp = np.linalg.norm(imp.twists - T, axis=1)
    e_ada = np.linalg.norm(imp.adini_twists - T, axis=1)
    assert np.all(e_imp < e_ada / 5)


@pytest.mark.parametrize("R, C", [(2, 2), (3, 3), (6, 6), (4, 7)])
def test_sign_of_each_corner_scalar_response(R, C):
    s = np.linspace(0, 1, R) ** 1.1
    t = np.linspace(0, 1, C)
    G = ConstrainedLayout(s, t, (3, 3), make_knots(s, 3), make_knots(t, 3)).twist_influence()
    signs = np.sign(np.diag(G))
    # positive at (0,0) and (1,1), negative at (1,0) and (0,1)
    # (docs/thesis_errata.md#erratum-twist-gamma-sign)
    assert list(signs) == [1, -1, -1, 1]


def test_adini_formula_matches_coons_patch_twist():
    """(2.50): the Adini twist is the uv-derivative of the corner Coons patch."""
    Q, params, cross, _ = biquadratic_data(3, 4, seed=7, power=1.2)
    s, t = params
    surf, build = interpolate_surface(Q, parameters=params, cross_derivatives=cross, twist="zero")
    h = 1e-5

    def coons(c, up, vp):
        (k0, k1), (l0, l1), _, _ = tw.corner_spans(len(s), len(t))[c]
        U = lambda a: s[k0] + a * (s[k1] - s[k0])
        V = lambda b: t[l0] + b * (t[l1] - t[l0])
        e = lambda a, b: surf.evaluate(U(a), V(b))
        return ((1 - vp) * e(up, 0) + vp * e(up, 1) + (1 - up) * e(0, vp) + up * e(1, vp)
                - ((1 - up) * (1 - vp) * e(0, 0) + up * (1 - vp) * e(1, 0)
                   + (1 - up) * vp * e(0, 1) + up * vp * e(1, 1)))
    for c, (a, b) in enumerate(tw.CORNERS):
        (k0, k1), (l0, l1), _, _ = tw.corner_spans(len(s), len(t))[c]
        a0, b0 = min(max(a, h), 1 - h), min(max(b, h), 1 - h)
        fd = (coons(c, a0 + h, b0 + h) - coons(c, a0 + h, b0 - h) - coons(c, a0 - h, b0 + h)
              + coons(c, a0 - h, b0 - h)) / (4 * h * h)
        fd /= (s[k1] - s[k0]) * (t[l1] - t[l0])
        np.testing.assert_allclose(build.adini_twists[c], fd, rtol=1e-4, atol=1e-4)


@pytest.mark.parametrize("name", ["plane", "cylinder"])
@pytest.mark.parametrize("config", ["a", "d"])
def test_plane_and_cylinder_in_natural_orientation_have_zero_error(name, config):
    func = chapter6.plane if name == "plane" else chapter6.cylinder
    res = chapter6.corner_errors(func, config)
    for m in chapter6.METHODS:
        assert np.all(res[m] < 1e-13), (m, res[m])
    np.testing.assert_allclose(res["true_twists"], 0.0, atol=1e-12)


def test_chapter6_improved_beats_adini_on_natural_sphere_and_torus():
    for func in (chapter6.sphere, chapter6.torus, chapter6.cone):
        res = chapter6.corner_errors(func, "b")
        assert np.all(res["improved"] < res["adini"])
        assert np.all(res["adini"] < res["zero"])


def test_unknown_method():
    with pytest.raises(InputError, match="valid"):
        tw.check_twist_method("selesnick")


def test_chapter6_report_section_writes_table_and_plot(tmp_path):
    sec = chapter6.report_section(str(tmp_path))
    assert sec["title"].startswith("Chapter 6")
    assert "<table" in sec["html"] and "chapter6_errors.png" in sec["html"]
    assert (tmp_path / "chapter6_errors.png").stat().st_size > 1000
    rows = chapter6.run()
    assert len(rows) == 4 * 6 * 4
    assert "adini/improved" in chapter6.format_table(rows)

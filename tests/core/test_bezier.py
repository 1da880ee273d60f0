"""Bézier curves and surfaces: de Casteljau vs Bernstein, subdivision, elevation, surfaces."""
import numpy as np
import pytest

from nurbs_wb.core import bezier as bz
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.errors import InputError

P9 = np.array([[1, .5, .5], [2, 2, 2], [3, 5, 6], [8, 1, 6], [5, 1, 6], [10, 9, 6],
               [16, 5, 7], [2, 3, 4], [15, 16, 17]], dtype=float)  # report's 3-D example
T = np.linspace(0.0, 1.0, 101)


def test_de_casteljau_equals_bernstein():
    pt, levels = bz.de_casteljau(P9, T)
    ref = bz.bezier_eval(P9, T)
    scale = np.abs(P9).max()
    assert np.max(np.abs(pt - ref)) <= 1e-14 * scale
    assert len(levels) == 9 and levels[0].shape == (101, 9, 3) and levels[8].shape == (101, 1, 3)


def test_de_casteljau_scalar_levels():
    pt, levels = bz.de_casteljau(P9, 0.3)
    assert pt.shape == (3,)
    assert [lv.shape[0] for lv in levels] == list(range(9, 0, -1))
    np.testing.assert_allclose(levels[1][0], 0.7 * P9[0] + 0.3 * P9[1], atol=1e-15)


def test_partition_of_unity_and_endpoints():
    B = bz.bernstein_all(8, T)
    np.testing.assert_allclose(B.sum(axis=1), 1.0, atol=1e-14)
    np.testing.assert_allclose(bz.bezier_eval(P9, 0.0), P9[0], atol=1e-15)
    np.testing.assert_allclose(bz.bezier_eval(P9, 1.0), P9[-1], atol=1e-15)


@pytest.mark.parametrize("t", [0.0, 0.25, 0.5, 0.9, 1.0])
def test_subdivision_reproduces_curve(t):
    left, right = bz.bezier_split(P9, t)
    s = np.linspace(0, 1, 41)
    np.testing.assert_allclose(bz.bezier_eval(left, s), bz.bezier_eval(P9, t * s), atol=1e-12)
    np.testing.assert_allclose(bz.bezier_eval(right, s),
                               bz.bezier_eval(P9, t + (1 - t) * s), atol=1e-12)


def test_degree_elevation_leaves_curve_unchanged():
    for times in (1, 3):
        Q = bz.bezier_elevate(P9, times)
        assert Q.shape == (9 + times, 3)
        np.testing.assert_allclose(bz.bezier_eval(Q, T), bz.bezier_eval(P9, T), atol=1e-12)


def test_derivatives_match_hodograph_and_bspline():
    D = bz.bezier_derivatives(P9, T, 3)
    for k in (1, 2, 3):
        np.testing.assert_allclose(D[:, k], bz.bezier_eval(bz.bezier_hodograph(P9, k), T),
                                   rtol=1e-11, atol=1e-9)
    bs = bz.bezier_to_bspline(P9)
    np.testing.assert_allclose(bs.derivatives(T, 3), D, rtol=1e-11, atol=1e-8)


def test_rational_matches_bspline_and_line_case():
    w = np.array([1, 2, .5, 1, 3, 1, 1, .7, 1])
    ref = BSplineCurve(8, [0] * 9 + [1] * 9, P9, w)
    np.testing.assert_allclose(bz.rational_bezier_eval(P9, w, T), ref.evaluate(T), atol=1e-12)
    np.testing.assert_allclose(bz.rational_bezier_derivatives(P9, w, T, 2),
                               ref.derivatives(T, 2), rtol=1e-10, atol=1e-8)
    P = np.array([[0, 1.], [2, 3], [4, 1]])
    line = bz.rational_bezier_eval(P, [1, 0, 1], T)
    np.testing.assert_allclose(line[:, 1], 1.0, atol=1e-15)  # w1 = 0 -> chord P0 P2
    with pytest.raises(InputError):
        bz.rational_bezier_eval(P, [1, -1, 1], T)


NET = np.random.default_rng(3).normal(size=(4, 5, 3))


def test_surface_eval_and_matrix_form():
    u, v = np.meshgrid(np.linspace(0, 1, 7), np.linspace(0, 1, 9), indexing="ij")
    S = bz.bezier_surface_eval(NET, u, v)
    ref = np.array([[bz.bezier_eval(np.array([bz.bezier_eval(NET[:, j], uu) for j in range(5)]), vv)
                     for vv in v[0]] for uu in u[:, 0]])
    np.testing.assert_allclose(S, ref, atol=1e-13)
    np.testing.assert_allclose(bz.bezier_surface_grid(NET, u[:, 0], v[0]), S, atol=1e-14)
    net4 = NET[:, :4]
    np.testing.assert_allclose(bz.bicubic_matrix_eval(net4, u, v),
                               bz.bezier_surface_eval(net4, u, v), atol=1e-13)
    np.testing.assert_array_equal(bz.CUBIC_BEZIER_MATRIX,
                                  [[-1, 3, -3, 1], [3, -6, 3, 0], [-3, 3, 0, 0], [1, 0, 0, 0]])


def test_surface_derivatives_by_finite_differences():
    u, v = np.array([0.2, 0.7]), np.array([0.4, 0.9])
    S, Su, Sv, Suu, Suv, Svv = bz.bezier_surface_derivatives(NET, u, v, 2)
    h = 1e-5
    f = lambda a, b: bz.bezier_surface_eval(NET, a, b)  # noqa: E731
    np.testing.assert_allclose(Su, (f(u + h, v) - f(u - h, v)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(Sv, (f(u, v + h) - f(u, v - h)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(Suu, (f(u + h, v) - 2 * S + f(u - h, v)) / h ** 2, atol=1e-4)
    np.testing.assert_allclose(Svv, (f(u, v + h) - 2 * S + f(u, v - h)) / h ** 2, atol=1e-4)
    np.testing.assert_allclose(
        Suv, (f(u + h, v + h) - f(u + h, v - h) - f(u - h, v + h) + f(u - h, v - h)) / (4 * h * h),
        atol=1e-4)
    n = bz.bezier_surface_normal(NET, u, v)
    np.testing.assert_allclose(np.linalg.norm(n, axis=-1), 1.0)
    np.testing.assert_allclose(np.einsum("nd,nd->n", n, Su), 0.0, atol=1e-12)


def test_normal_on_collapsed_edge():
    # a quarter "dome" whose u=0 edge collapses to the apex (0, 0, 1)
    net = np.zeros((4, 4, 3))
    for i, r in enumerate([0.0, 0.5, 1.0, 1.0]):
        for j, a in enumerate(np.linspace(0, np.pi / 2, 4)):
            net[i, j] = [r * np.cos(a), r * np.sin(a), [1.0, 1.0, 0.5, 0.0][i]]
    n = bz.bezier_surface_normal(net, np.zeros(4), np.linspace(0, 1, 4))
    assert np.all(np.isfinite(n))
    np.testing.assert_allclose(np.abs(n[:, 2]), 1.0, atol=1e-9)


def test_surface_split_elevate_boundaries():
    s = np.linspace(0, 1, 11)
    a, b = bz.bezier_surface_split(NET, 0.3, "u")
    uu, vv = np.meshgrid(s, s, indexing="ij")
    np.testing.assert_allclose(bz.bezier_surface_eval(a, uu, vv),
                               bz.bezier_surface_eval(NET, 0.3 * uu, vv), atol=1e-12)
    c, d = bz.bezier_surface_split(NET, 0.6, "v")
    np.testing.assert_allclose(bz.bezier_surface_eval(d, uu, vv),
                               bz.bezier_surface_eval(NET, uu, 0.6 + 0.4 * vv), atol=1e-12)
    quads = bz.bezier_surface_split4(NET, 0.5, 0.5)
    np.testing.assert_allclose(bz.bezier_surface_eval(quads[1][0], uu, vv),
                               bz.bezier_surface_eval(NET, 0.5 + 0.5 * uu, 0.5 * vv), atol=1e-12)
    E = bz.bezier_surface_elevate(NET, 2, 1)
    assert E.shape == (6, 6, 3)
    np.testing.assert_allclose(bz.bezier_surface_eval(E, uu, vv),
                               bz.bezier_surface_eval(NET, uu, vv), atol=1e-12)
    edges = bz.bezier_surface_boundaries(NET)
    np.testing.assert_allclose(bz.bezier_eval(edges["u1"], s), bz.bezier_surface_eval(NET, 1.0, s),
                               atol=1e-13)
    np.testing.assert_allclose(bz.bezier_eval(edges["v0"], s), bz.bezier_surface_eval(NET, s, 0.0),
                               atol=1e-13)
    with pytest.raises(InputError):
        bz.bezier_surface_boundary(NET, "x")


def test_rational_surface_reduces_to_polynomial():
    u, v = np.meshgrid(np.linspace(0, 1, 5), np.linspace(0, 1, 5))
    np.testing.assert_allclose(bz.rational_bezier_surface_eval(NET, np.full((4, 5), 2.0), u, v),
                               bz.bezier_surface_eval(NET, u, v), atol=1e-13)


def test_bad_input():
    with pytest.raises(InputError):
        bz.bezier_eval([[np.nan, 0]], 0.5)
    with pytest.raises(InputError):
        bz.bezier_surface_eval(np.zeros((1, 4, 3)), 0.5, 0.5)
    with pytest.raises(InputError):
        bz.bezier_split(P9, 1.5)


@pytest.mark.parametrize("rational", [False, True])
def test_de_boor_equals_bspline_evaluation(rational):
    knots = np.array([0, 0, 0, 0, .2, .5, .5, .8, 1, 1, 1, 1.0])
    w = np.array([1, 2, .5, 1, 3, 1, 1, .7]) if rational else None
    curve = BSplineCurve(3, knots, P9[:8], w)
    for u in (0.0, 0.1, 0.2, 0.5, 0.65, 0.999, 1.0):
        pt, levels = bz.de_boor(3, knots, P9[:8], u, w)
        np.testing.assert_allclose(pt, curve.evaluate(u), atol=1e-12)
        assert [len(lv) for lv in levels] == [4, 3, 2, 1]
    # on a single Bézier segment de Boor is de Casteljau
    bez_knots = np.array([0, 0, 0, 0, 1, 1, 1, 1.0])
    for lv_a, lv_b in zip(bz.de_boor(3, bez_knots, P9[:4], 0.3)[1], bz.de_casteljau(P9[:4], 0.3)[1]):
        np.testing.assert_allclose(lv_a, lv_b, atol=1e-14)
    with pytest.raises(InputError):
        bz.de_boor(3, knots, P9[:8], 1.5)

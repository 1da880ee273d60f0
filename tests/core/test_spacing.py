"""Spacing methods of thesis Chapter 5 (docs/methods.md#spacing)."""
import numpy as np
import pytest

from nurbs_wb.core import spacing as _sp      # private solvers, compared below
from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.curve_source import AnalyticCurve, CircleArc, PointString, SplineSource
from nurbs_wb.core.gcs import GCS
from nurbs_wb.core.spacing import (SPACING_METHODS, cpd_sums, length_at_winding,
                                   mia_residuals, space_points)
from nurbs_wb.errors import InputError, MethodDomainError

T51 = GCS(1.393465, -0.952602, 0.000002, 20.587628)
T52 = GCS(24.0, -0.58, 0.16, -0.65)


def _ellipse(a=3.0, b=1.0):
    return AnalyticCurve(lambda t: np.stack([a * np.cos(t), b * np.sin(t)], 1),
                         lambda t: np.stack([-a * np.sin(t), b * np.cos(t)], 1),
                         lambda t: np.stack([-a * np.cos(t), -b * np.sin(t)], 1),
                         0.0, 0.8 * np.pi)


def _s_spline():
    P = np.array([[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, -1, 0], [4, -1, 0], [5, 0, 0]], float)
    return SplineSource(BSplineCurve(3, clamped_knots(3, [1 / 3, 2 / 3]), P))


def _spread(v):
    return (v.max() - v.min()) / v.mean()


@pytest.mark.parametrize("src,n", [(T51, 8), (T52, 10), (_ellipse(), 9), (_s_spline(), 7)])
def test_cpd_sums_are_equal(src, n):
    r = space_points(src, n, spacing="cpd")[1]
    s = cpd_sums(src, r.lengths)
    assert s.size == n - 1
    assert _spread(s) < 1e-9
    assert r.condition < 1e-9
    # recompute d_k + e_k directly from the returned points and tangents
    c = np.diff(r.points, axis=0)
    d = np.linalg.norm(np.cross(c, r.tangents[1:]), axis=1)
    e = np.linalg.norm(np.cross(c, r.tangents[:-1]), axis=1)
    assert _spread(d + e) < 1e-9


def test_icpd_condition_with_reflection_and_differs_on_inflecting_curve():
    r = space_points(T52, 10, spacing="icpd")[1]
    assert _spread(cpd_sums(T52, r.lengths, inflecting=True)) < 1e-9
    c = space_points(T52, 10, spacing="cpd")[1]
    assert np.max(np.abs(r.lengths - c.lengths)) > 1e-3


@pytest.mark.parametrize("src", [T51, _ellipse()])
def test_icpd_equals_cpd_without_inflections(src):
    a, b = space_points(src, 8, spacing="cpd")[1], space_points(src, 8, spacing="icpd")[1]
    assert np.allclose(a.lengths, b.lengths, rtol=0, atol=1e-12)


def test_on_a_circle_cpd_distance_angle_coincide():
    c = CircleArc((1.0, -2.0), 2.5, 0.3, 4.0)
    ref = np.linspace(0, c.length, 9)
    for m in SPACING_METHODS:
        r = space_points(c, 9, spacing=m)[1]
        assert np.allclose(r.lengths, ref, atol=1e-11), m
    g = GCS(3.0, 0.4, 0.8, 0.8)     # the GCS circle special case
    r = space_points(g, 7, spacing="cpd")[1]
    assert np.allclose(r.lengths, np.linspace(0, 3.0, 7), atol=1e-11)


@pytest.mark.parametrize("m", [m for m in SPACING_METHODS if m != "mia"])
def test_end_points_fixed_and_increasing(m):
    for src in (T51, T52):
        r = space_points(src, 9, spacing=m)[1]
        assert r.lengths[0] == 0.0 and r.lengths[-1] == src.length
        assert np.allclose(r.points[[0, -1]], src.point_at_length([0.0, src.length]))
        assert np.all(np.diff(r.lengths) > 0)
        assert np.allclose(np.linalg.norm(r.tangents, axis=1), 1.0)


def test_mia_tangent_parallel_to_neighbour_chord():
    for src, n in ((T51, 8), (_ellipse(), 10)):
        r = space_points(src, n, spacing="mia")[1]
        assert r.lengths[0] == 0.0 and r.lengths[-1] == src.length
        assert np.max(mia_residuals(r.points, r.tangents)) < 1e-10
        assert r.condition < 1e-10


def test_mia_on_full_ellipse_quarter_matches_equal_parameter_steps():
    # Smith (1971): equal steps of the ellipse parameter maximise the inscribed area.
    a, b = 3.0, 1.0
    e = AnalyticCurve(lambda t: np.stack([a * np.cos(t), b * np.sin(t)], 1),
                      lambda t: np.stack([-a * np.sin(t), b * np.cos(t)], 1),
                      lambda t: np.stack([-a * np.cos(t), -b * np.sin(t)], 1), 0.0, np.pi)
    r = space_points(e, 7, spacing="mia")[1]
    assert np.allclose(e.parameter_at_length(r.lengths), np.linspace(0, np.pi, 7), atol=1e-10)


@pytest.mark.parametrize("src", [T52, _s_spline()])
def test_mia_refuses_non_convex(src):
    with pytest.raises(MethodDomainError, match="strictly convex"):
        space_points(src, 8, spacing="mia")[1]


def test_mia_refuses_straight_line():
    line = AnalyticCurve(lambda t: np.stack([t, 2 * t], 1), lambda t: np.stack([1 + 0 * t, 2 + 0 * t], 1),
                         lambda t: np.zeros((np.size(t), 2)), 0.0, 1.0)
    with pytest.raises(MethodDomainError):
        space_points(line, 5, spacing="mia")[1]
    r = space_points(line, 5, spacing="cpd")[1]            # degenerates to distance with a warning
    assert np.allclose(r.lengths, np.linspace(0, line.length, 5)) and r.warnings


def test_angle_is_monotone_through_inflections_and_equal_in_absolute_turning():
    r = space_points(T52, 10, spacing="angle")[1]
    w = T52.winding_at_length(r.lengths)
    assert np.allclose(np.diff(w), T52.total_winding / 9, rtol=1e-10)
    assert np.all(np.diff(r.lengths) > 0)
    xi = np.linspace(0, T52.length, 50)
    assert np.allclose(length_at_winding(T52, T52.winding_at_length(xi)), xi, atol=1e-10)


def test_weighted_is_formula_5_5():
    for src in (T51, T52):
        d = space_points(src, 8, spacing="distance")[1].lengths
        a = space_points(src, 8, spacing="angle")[1].lengths
        w = space_points(src, 8, spacing="weighted")[1].lengths
        assert np.allclose(w, d / 3 + 2 * a / 3, atol=1e-14)


def _damped():
    x = np.linspace(0, 12, 121)
    q = np.sqrt(3) / 2
    y = 1 - np.exp(-x / 2) * np.cos(q * x) + 19 / np.sqrt(3) * np.exp(-x / 2) * np.sin(q * x)
    dy = (0.5 * np.exp(-x / 2) * np.cos(q * x) + q * np.exp(-x / 2) * np.sin(q * x)
          + 19 / np.sqrt(3) * np.exp(-x / 2) * (-0.5 * np.sin(q * x) + q * np.cos(q * x)))
    return x, np.stack([x, y], 1), np.stack([np.ones_like(x), dy], 1)


@pytest.mark.parametrize("m", ["distance", "angle", "weighted", "cpd", "icpd"])
def test_point_string_results_are_samples(m):
    x, P, T = _damped()
    ps = PointString(P, tangents=T)
    r = space_points(ps, 15, spacing=m)[1]
    assert r.indices[0] == 0 and r.indices[-1] == 120 and np.all(np.diff(r.indices) > 0)
    assert np.array_equal(r.points, ps.samples[r.indices])
    Tn = T / np.linalg.norm(T, axis=1)[:, None]
    assert np.allclose(r.tangents[:, :2], Tn[r.indices], atol=1e-14)
    with pytest.raises(MethodDomainError):
        space_points(ps, 15, spacing="mia")[1]


def test_bad_input():
    with pytest.raises(InputError, match="unknown spacing method"):
        space_points(T51, 8, spacing="chord")[1]
    with pytest.raises(InputError, match="integer >= 2"):
        space_points(T51, 1, spacing="cpd")[1]
    x, P, T = _damped()
    with pytest.raises(InputError, match="cannot choose"):
        space_points(PointString(P[:10]), 11, spacing="distance")


@pytest.mark.parametrize("sweep", [np.pi, 2 * np.pi, -np.pi, -2 * np.pi + 0.1])
def test_closed_and_half_circles_all_methods_equal_steps(sweep):
    c = CircleArc((0, 0), 1.5, 0.3, sweep)
    for m in ("mia", "cpd", "icpd", "angle"):
        r = space_points(c, 9, spacing=m)[1]
        assert np.allclose(r.lengths, np.linspace(0, c.length, 9), atol=1e-11), m
        assert not r.warnings


def test_mia_on_closed_ellipse_is_smith_equal_parameter_steps():
    a, b = 3.0, 1.0
    e = AnalyticCurve(lambda t: np.stack([a * np.cos(t), b * np.sin(t)], 1),
                      lambda t: np.stack([-a * np.sin(t), b * np.cos(t)], 1),
                      lambda t: np.stack([-a * np.cos(t), -b * np.sin(t)], 1), 0.0, 2 * np.pi)
    r = space_points(e, 13, spacing="mia")[1]
    assert np.allclose(e.parameter_at_length(r.lengths), np.linspace(0, 2 * np.pi, 13),
                       atol=1e-10)
    assert space_points(e, 13, spacing="cpd")[1].condition < 1e-9


def test_point_string_has_no_spurious_inflection_at_an_end():
    """y = sin x from x = 0: curvature is zero at the start point, which is no inflection."""
    import numpy as np
    from nurbs_wb.core.curve_source import PointString
    x = np.linspace(0.0, 6.0, 401)
    src = PointString(np.c_[x, np.sin(x), 0 * x])
    infl = src.inflection_lengths()
    assert infl.size == 1
    # the inflection at x = pi, measured along the curve
    xs = np.linspace(0, np.pi, 20001)
    ref = np.sum(np.hypot(np.diff(xs), np.diff(np.sin(xs))))
    assert abs(infl[0] - ref) < 1e-3


# ---------------------------------------------------------------- Newton vs shooting


@pytest.mark.parametrize("src,n,infl", [(T51, 8, False), (T52, 10, False), (T52, 10, True),
                                        (T52, 150, False), (T52, 150, True)])
def test_cpd_newton_equals_shooting(src, n, infl):
    refl = _sp._reflections(src) if infl else []
    start = src.parameter_at_length(_sp._sqrt_curvature_lengths(src, n)[0])
    u, it, first = _sp._cpd_newton(src, n, refl, start)
    assert u is not None and first and it < 30          # the fast path is taken
    fast = _sp._cpd(src, n, infl)[0]
    slow = _sp._cpd(src, n, infl, newton=False)[0]
    assert np.allclose(fast, src.length_at_parameter(u), rtol=0, atol=1e-12)
    assert np.max(np.abs(fast - slow)) < 1e-9
    r = space_points(src, n, spacing="icpd" if infl else "cpd")[1]
    assert np.array_equal(r.lengths[1:-1], fast[1:-1]) and not r.warnings


@pytest.mark.parametrize("src,n", [(T51, 8), (T51, 150), (_ellipse(), 40)])
def test_mia_newton_equals_gauss_seidel(src, n):
    fast, it, _ = _sp._mia(src, n)
    slow = _sp._mia(src, n, newton=False)[0]
    assert it < 30
    assert np.max(np.abs(fast - slow)) < 1e-9


@pytest.mark.parametrize("src", [T52, _s_spline(), _ellipse(), CircleArc((0, 0), 2.0, 0.1, 2.0)])
def test_newton_jacobian_matches_finite_differences(src):
    u = src.parameter_at_length(np.linspace(0.05, 0.95, 7) * src.length)
    P, T, dP, dT = src.jet_at_parameter(u)
    t0, t1 = src.domain
    h = 1e-6 * (t1 - t0)
    Pa, Ta = src.frame_at_parameter(u - h)
    Pb, Tb = src.frame_at_parameter(u + h)
    assert np.allclose(dP, (Pb - Pa) / (2 * h), atol=1e-6 * np.abs(dP).max())
    assert np.allclose(dT, (Tb - Ta) / (2 * h), atol=1e-6 * np.abs(dT).max() + 1e-12)
    refl = _sp._reflections(src)
    g, a, b = _sp._cpd_sums_and_slopes(P, T, dP, dT, u, refl)
    assert np.allclose(g, _sp._g(P[:-1], T[:-1], u[:-1], P[1:], T[1:], u[1:], refl))
    # ∂g_k/∂u_k: move the even points (span starts 0, 2, 4; their ends stay put);
    # ∂g_k/∂u_{k+1}: move the odd points (span ends 1, 3, 5; their starts stay put)
    for slope, moved in ((a, np.arange(0, u.size - 1, 2)), (b, np.arange(1, u.size, 2))):
        spans = moved - (moved % 2)
        up, um = u.copy(), u.copy()
        up[moved] += h
        um[moved] -= h
        fd = (_sp._g(*_sp._frames_pair(src, up), refl)
              - _sp._g(*_sp._frames_pair(src, um), refl))[spans] / (2 * h)
        assert np.allclose(slope[spans], fd, atol=1e-6 * np.abs(slope).max())


def test_cpd_on_inflecting_spiral_with_8_points_meets_the_condition():
    # shooting alone cannot reach the last span here (relative spread 0.1); Newton can
    r = space_points(T52, 8, spacing="cpd")[1]
    assert r.condition < 1e-9 and not r.warnings
    assert np.all(np.diff(r.lengths) > 0)


def test_many_points_are_solved_by_newton():
    for m, src in (("cpd", T52), ("icpd", T52), ("mia", T51)):
        r = space_points(src, 1000, spacing=m)[1]
        assert r.iterations < 40, m
        assert r.condition < 1e-9 and not r.warnings


def test_shooting_fallback_warns_when_it_fails(monkeypatch):
    monkeypatch.setattr(_sp, "_cpd_newton", lambda *a: (None, 1, False))
    r = space_points(T52, 8, spacing="cpd")[1]          # shooting alone: the last span misses D
    assert r.warnings and "did not converge" in r.warnings[0]
    assert r.condition > 1e-3
    ok = space_points(T51, 8, spacing="cpd")[1]         # shooting alone works here: no warning
    assert ok.condition < 1e-9 and not ok.warnings

"""Exact compatibility: knot refinement, degree elevation, pieces, seams, joins."""
import numpy as np
import pytest

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.conics import arc_curve, circle_curve
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.errors import InputError


def _random_curve(seed, degree=3, n=8, rational=False):
    rng = np.random.default_rng(seed)
    knots = clamped_knots(degree, np.sort(rng.random(n - degree - 1)))
    w = 0.5 + rng.random(n) if rational else None
    return BSplineCurve(degree, knots, rng.random((n, 3)) * 10, w)


def _dense(curve, n=997):
    a, b = curve.domain
    return curve.evaluate(np.linspace(a, b, n))


def _same(c1, c2, tol=1e-12):
    """Same shape on a common parameter (domains mapped affinely)."""
    a1, b1 = c1.domain
    a2, b2 = c2.domain
    t = np.linspace(0, 1, 1001)
    d = np.abs(c1.evaluate(a1 + t * (b1 - a1)) - c2.evaluate(a2 + t * (b2 - a2))).max()
    size = np.ptp(c1.poles, axis=0).max()
    assert d <= tol * size, d / size


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("degree", [1, 2, 3, 5])
def test_refinement_keeps_the_curve(degree, rational):
    c = _random_curve(degree, degree, 9, rational)
    new = np.sort(np.concatenate([np.random.default_rng(1).random(7), c.knots[degree + 1:-degree - 1][:1]]))
    r = cp.with_knots(c, new)
    assert r.n_poles == c.n_poles + len(new)
    assert np.all(np.diff(r.knots) >= 0)
    _same(c, r)


def test_refinement_inserting_to_multiplicity_p_interpolates_a_pole():
    c = _random_curve(3)
    r = cp.with_knots(c, [0.4, 0.4, 0.4])
    k = int(np.flatnonzero(r.knots == 0.4)[0]) - 1
    np.testing.assert_allclose(r.poles[k], c.evaluate(0.4), atol=1e-13)


def test_refinement_is_vectorised_over_trailing_shapes():
    c1, c2 = _random_curve(1), BSplineCurve(3, _random_curve(1).knots, _random_curve(2).poles)
    P = np.stack([c1.poles, c2.poles], axis=1)                  # (n, 2, 3)
    U, Q = cp.refine_knots(3, c1.knots, P, [0.1, 0.7, 0.7])
    for i, c in enumerate((c1, c2)):
        _same(c, BSplineCurve(3, U, Q[:, i]))


def test_refinement_outside_the_domain_is_refused():
    with pytest.raises(InputError, match="outside the domain"):
        cp.with_knots(_random_curve(0), [1.5])


@pytest.mark.parametrize("rational", [False, True])
@pytest.mark.parametrize("degree,t", [(1, 2), (2, 1), (3, 1), (3, 3), (5, 2)])
def test_degree_elevation_keeps_the_curve(degree, t, rational):
    c = _random_curve(degree + t, degree, 10, rational)
    e = cp.elevate_degree(c, t)
    assert e.degree == degree + t
    distinct = len(np.unique(c.knots)) - 2
    assert e.n_poles == c.n_poles + t * (distinct + 1)
    _same(c, e)


def test_elevated_circle_stays_a_circle():
    c = circle_curve((1, 2, 3), 2.5)
    e = cp.elevate_degree(c, 2)
    r = np.linalg.norm(_dense(e) - [1, 2, 3], axis=1)
    assert np.abs(r - 2.5).max() < 1e-12


def test_periodic_curve_clamped_and_seam_moved():
    pts = [[np.cos(a) * 3, np.sin(a) * 2, 0.2 * np.sin(3 * a)]
           for a in np.linspace(0, 2 * np.pi, 9)[:-1]]
    per, _ = interpolate_curve(pts, closed=True)
    cl = cp.clamped(per)
    assert not cl.periodic and cl.domain == per.domain
    u = np.linspace(*per.domain, 301)
    np.testing.assert_allclose(cl.evaluate(u), per.evaluate(u), atol=1e-12)
    a, b = cl.domain
    u0 = a + 0.37 * (b - a)
    rot = cp.seam_rotated(cl, u0)
    np.testing.assert_allclose(rot.evaluate(a), per.evaluate(u0), atol=1e-12)
    # same points, shifted parameter
    v = np.linspace(a, b, 301)
    shifted = a + np.mod(v - u0, b - a)
    np.testing.assert_allclose(rot.evaluate(shifted), per.evaluate(v), atol=1e-12)


def test_segment_and_join_give_the_curve_back():
    c = _random_curve(4, 3, 9, rational=True)
    parts = [cp.segment(c, 0.0, 0.3), cp.segment(c, 0.3, 0.65), cp.segment(c, 0.65, 1.0)]
    j = cp.joined(parts, lengths=[0.3, 0.35, 0.35])
    np.testing.assert_allclose(j.evaluate(np.linspace(0, 1, 501)),
                               c.evaluate(np.linspace(0, 1, 501)), atol=1e-12)


def test_join_of_a_line_and_an_arc_mixes_rational_and_polynomial_pieces():
    line = BSplineCurve(1, [0, 0, 1, 1], [[-1, -1, 0], [1, -1, 0]])
    arc = arc_curve((1, 0, 0), 1.0, -90, 90)
    j = cp.joined([line, arc])
    assert j.degree == 2 and j.is_rational
    L = 2.0 / (2.0 + np.pi)
    np.testing.assert_allclose(j.evaluate(L), [1, -1, 0], atol=1e-14)
    pts = j.evaluate(np.linspace(L, 1, 101))
    assert np.abs(np.linalg.norm(pts - [1, 0, 0], axis=1) - 1).max() < 1e-13


def test_piecewise_reparameterisation_moves_parameters_and_keeps_the_shape():
    c = _random_curve(7)
    own, common = [0, 0.2, 0.5, 1], [0, 0.4, 0.6, 1]
    r = cp.reparameterised_piecewise(c, own, common)
    for o, n in zip(own, common):
        np.testing.assert_allclose(r.evaluate(n), c.evaluate(o), atol=1e-12)
    v = np.linspace(0, 1, 401)
    np.testing.assert_allclose(r.evaluate(np.interp(v, own, common)), c.evaluate(v),
                               atol=1e-12)


def test_make_compatible_preserves_every_curve_to_1e12():
    curves = [_random_curve(1, 2, 6), _random_curve(2, 3, 9, rational=True),
              circle_curve((0, 0, 1), 4.0), _random_curve(3, 4, 7)]
    curves[0] = cp.rescaled(curves[0], -2.0, 5.0)
    out = cp.make_compatible(curves)
    U = out[0].knots
    assert all(c.degree == 4 and np.array_equal(c.knots, U) for c in out)
    assert all(c.domain == (0.0, 1.0) for c in out)
    for a, b in zip(curves, out):
        _same(a, b, 1e-12)


def test_knots_a_hair_apart_are_merged_into_one():
    rng = np.random.default_rng(5)
    a = BSplineCurve(3, clamped_knots(3, [0.3]), rng.random((5, 3)))
    b = BSplineCurve(3, clamped_knots(3, [0.3 + 1e-14]), rng.random((5, 3)))
    out = cp.make_compatible([a, b])
    assert len(out[0].knots) == 9
    _same(a, out[0]), _same(b, out[1])


@pytest.mark.parametrize("degree", [2, 3, 4])
def test_periodic_piece_on_any_window(degree):
    from nurbs_wb.core.interpolate import interpolate_periodic
    pts = [[np.cos(a), np.sin(2 * a), a * 0] for a in np.linspace(0, 2 * np.pi, 8)[:-1]]
    s = np.linspace(0, 1, 8)
    per = interpolate_periodic(pts, s, degree=degree)
    U, P = cp.periodic_segment_rows(degree, per.knots, per.poles, 0.0, 1.0)
    c = BSplineCurve(degree, U, P)
    assert c.domain == (0.0, 1.0)
    np.testing.assert_allclose(c.evaluate(s), np.vstack([pts, pts[:1]]), atol=1e-12)


def test_elevating_rows_side_by_side_equals_one_by_one():
    c1, c2 = _random_curve(1), _random_curve(2)
    c2 = BSplineCurve(3, c1.knots, c2.poles)
    V, Q = cp.elevate_rows(3, c1.knots, np.stack([c1.poles, c2.poles], axis=1), 2)
    for i, c in enumerate((c1, c2)):
        e = cp.elevate_degree(c, 2)
        np.testing.assert_array_equal(V, e.knots)
        np.testing.assert_allclose(Q[:, i], e.poles, atol=1e-12)


def test_too_many_poles_are_refused_before_refining():
    curves = [_random_curve(k, 3, 30) for k in range(4)]
    with pytest.raises(InputError, match="more than the limit 50"):
        cp.make_compatible(curves, max_poles=50)

"""BSplineSurface: evaluation, partials, twist, normals and curvatures (thesis (1.13)-(1.19))."""
import math

import numpy as np
import pytest

from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.errors import InputError


def random_surface(seed=0, p=3, q=2, nu=6, nv=5):
    rng = np.random.default_rng(seed)
    ku = np.concatenate([np.zeros(p + 1), np.sort(rng.uniform(0, 1, nu - p - 1)), np.ones(p + 1)])
    kv = np.concatenate([np.zeros(q + 1), np.sort(rng.uniform(0, 1, nv - q - 1)), np.ones(q + 1)])
    return BSplineSurface(p, q, ku, kv, rng.normal(size=(nu, nv, 3)))


def quarter_cylinder(radius=2.0, height=3.0):
    """Exact rational quarter cylinder: u = angle (quadratic arc), v = height (linear)."""
    w = math.sqrt(0.5)
    arc = radius * np.array([[1, 0], [1, 1], [0, 1]], float)
    poles = np.zeros((3, 2, 3))
    poles[:, :, :2] = arc[:, None, :]
    poles[:, 1, 2] = height
    weights = np.array([[1, 1], [w, w], [1, 1]])
    return BSplineSurface(2, 1, [0, 0, 0, 1, 1, 1], [0, 0, 1, 1], poles, weights)


@pytest.mark.parametrize("rational", [False, True])
def test_partials_match_finite_differences(rational):
    s = random_surface()
    if rational:
        w = np.random.default_rng(3).uniform(0.5, 2.0, size=s.n_poles)
        s = BSplineSurface(s.degree_u, s.degree_v, s.knots_u, s.knots_v, s.poles, w)
    u, v, h = np.array([0.31, 0.77]), np.array([0.42, 0.13]), 1e-5
    d = s.derivatives(u, v, 2)
    f = s.evaluate
    su = (f(u + h, v) - f(u - h, v)) / (2 * h)
    sv = (f(u, v + h) - f(u, v - h)) / (2 * h)
    suu = (f(u + h, v) - 2 * f(u, v) + f(u - h, v)) / h ** 2
    suv = (f(u + h, v + h) - f(u + h, v - h) - f(u - h, v + h) + f(u - h, v - h)) / (4 * h * h)
    for got, want, tol in ((d[:, 1, 0], su, 1e-7), (d[:, 0, 1], sv, 1e-7),
                           (d[:, 2, 0], suu, 1e-3), (d[:, 1, 1], suv, 1e-4)):
        np.testing.assert_allclose(got, want, atol=tol * max(1.0, np.abs(want).max()))
    np.testing.assert_allclose(s.twist(u, v), d[:, 1, 1])


def test_rational_cylinder_geometry():
    cyl = quarter_cylinder(2.0, 3.0)
    u, v = np.linspace(0, 1, 7), np.linspace(0, 1, 7)[::-1]
    pts = cyl.evaluate(u, v)
    np.testing.assert_allclose(np.hypot(pts[:, 0], pts[:, 1]), 2.0, atol=1e-14)
    np.testing.assert_allclose(pts[:, 2], 3.0 * v, atol=1e-14)
    n = cyl.normal(u, v)
    np.testing.assert_allclose(np.abs(np.einsum("nd,nd->n", n, pts * [1, 1, 0] / 2.0)), 1.0,
                               atol=1e-12)
    np.testing.assert_allclose(cyl.gaussian_curvature(u, v), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.abs(cyl.normal_curvature(u, v, (1.0, 0.0))), 0.5, atol=1e-12)
    np.testing.assert_allclose(cyl.normal_curvature(u, v, (0.0, 1.0)), 0.0, atol=1e-12)
    assert cyl.domain == ((0.0, 1.0), (0.0, 1.0))


def test_grid_evaluation_and_shapes():
    s = random_surface(1)
    us, vs = np.linspace(0, 1, 5), np.linspace(0, 1, 4)
    uu, vv = np.meshgrid(us, vs, indexing="ij")
    np.testing.assert_allclose(s.evaluate_grid(us, vs), s.evaluate(uu, vv), atol=1e-13)
    assert s.evaluate(0.5, 0.5).shape == (3,)
    assert s.evaluate(uu, vv).shape == (5, 4, 3)
    iso = s.iso_curve("u", 0.3)
    np.testing.assert_allclose(iso.evaluate(vs), s.evaluate(np.full(4, 0.3), vs), atol=1e-13)


def test_bad_surface_input():
    with pytest.raises(InputError):
        BSplineSurface(3, 3, [0, 0, 0, 0, 1, 1, 1, 1], [0, 0, 0, 0, 1, 1, 1, 1], np.zeros((4, 3)))
    with pytest.raises(InputError):
        BSplineSurface(3, 3, [0, 0, 0, 0, 1, 1, 1], [0, 0, 0, 0, 1, 1, 1, 1], np.zeros((4, 4, 3)))

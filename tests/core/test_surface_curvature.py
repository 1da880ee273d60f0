"""Curvature of surfaces (docs/methods.md#analysis-curvature) against the analytic values on a
sphere, a cylinder and a torus: rational B-spline surfaces of revolution and OCC's elementary
parameterisations, to 1e-9 relative (1e-9 of 1/size absolute where the true value is 0)."""
import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.conics import arc_curve, circle_curve
from nurbs_wb.core.surface_curvature import curvatures, elementary_derivatives
from nurbs_wb.errors import InputError

R, r, H = 10.0, 3.0, 7.0


def revolve(profile):
    """Exact NURBS surface of revolution about z of a profile in the xz-plane (x > 0)."""
    circ = circle_curve()
    P = np.zeros((circ.n_poles, profile.n_poles, 3))
    for i, c in enumerate(circ.poles):
        for j, q in enumerate(profile.poles):
            P[i, j] = (q[0] * c[0], q[0] * c[1], q[2])
    wc = circ.weights
    wp = np.ones(profile.n_poles) if profile.weights is None else profile.weights
    return BSplineSurface(2, profile.degree, circ.knots, profile.knots, P, np.outer(wc, wp))


def surfaces():
    sphere = revolve(arc_curve((0, 0, 0), R, -90, 90, normal=(0, -1, 0), xdir=(1, 0, 0)))
    cyl = revolve(BSplineCurve(1, clamped_knots(1, []), [[R, 0, 0], [R, 0, H]]))
    torus = revolve(arc_curve((R, 0, 0), r, 0, 360, normal=(0, -1, 0), xdir=(1, 0, 0)))
    return {"sphere": sphere, "cylinder": cyl, "torus": torus}


def truth(kind, P):
    """(K, |H|, max|k|) at points P on the surface."""
    if kind == "sphere":
        one = np.ones(len(P))
        return one / R ** 2, one / R, one / R
    if kind == "cylinder":
        z = np.zeros(len(P))
        return z, z + 0.5 / R, z + 1 / R
    cosv = (np.hypot(P[:, 0], P[:, 1]) - R) / r
    k2 = cosv / (R + r * cosv)
    return k2 / r, np.abs(0.5 * (1 / r + k2)), np.full(len(P), 1 / r)


def _check(kind, rec, P):
    K, Habs, kmax = truth(kind, P)
    for got, want, unit in ((rec.gaussian, K, 1 / R ** 2), (np.abs(rec.mean), Habs, 1 / R),
                            (rec.max_abs, kmax, 1 / R)):
        zero = want == 0
        assert np.all(np.abs(got[~zero] - want[~zero]) <= 1e-9 * np.abs(want[~zero]))
        assert np.all(np.abs(got[zero]) <= 1e-9 * unit)


@pytest.mark.parametrize("kind", ["sphere", "cylinder", "torus"])
def test_rational_bspline_curvature_is_analytic(kind):
    s = surfaces()[kind]
    rng = np.random.default_rng(0)
    u = rng.uniform(0, 1, 500)
    v = rng.uniform(0.05, 0.95, 500)          # away from the sphere's poles
    D = s.derivatives(u, v, 2)
    _check(kind, curvatures(D, R), D[:, 0, 0])


@pytest.mark.parametrize("kind", ["sphere", "cylinder", "torus"])
def test_elementary_surface_curvature_is_analytic(kind):
    rng = np.random.default_rng(1)
    u = rng.uniform(0, 2 * np.pi, 400)
    v = rng.uniform(-1.4, 1.4, 400) if kind == "sphere" else rng.uniform(0, 6, 400)
    frame = dict(centre=(1.0, -2.0, 0.5), axis=(0.3, 0.2, 1.0), xdir=(1.0, 0.0, 0.0))
    D = elementary_derivatives(kind, u, v, radius=R, minor_radius=r, **frame)
    rec = curvatures(D, R)
    # map the points back to the canonical frame for the analytic values
    from nurbs_wb.core.surface_curvature import _frame
    X, Y, Z = _frame(frame["axis"], frame["xdir"])
    P = (D[:, 0, 0] - frame["centre"]) @ np.stack([X, Y, Z], 1)
    _check(kind, rec, P)
    # H < 0 where the surface bends away from its normal (outward sphere normal: H = -1/R)
    if kind == "sphere":
        outward = np.einsum("ij,ij->i", rec.normal, D[:, 0, 0] - frame["centre"]) > 0
        assert np.allclose(rec.mean[outward], -1 / R) and np.allclose(rec.mean[~outward], 1 / R)


def test_plane_and_cone():
    D = elementary_derivatives("plane", [0.3, 2.0], [1.0, -4.0])
    rec = curvatures(D)
    assert np.all(rec.gaussian == 0) and np.all(rec.max_abs == 0)
    a = 0.4
    D = elementary_derivatives("cone", [0.1, 1.0], [0.0, 2.0], radius=2.0, semi_angle=a)
    rec = curvatures(D)
    rho = 2.0 + np.array([0.0, 2.0]) * np.sin(a)
    assert np.allclose(rec.gaussian, 0, atol=1e-15)
    assert np.allclose(rec.max_abs, np.cos(a) / rho, rtol=1e-12)


def test_degenerate_points_give_nan_and_bad_input_is_refused():
    D = elementary_derivatives("sphere", [0.0], [np.pi / 2], radius=R)    # the pole
    rec = curvatures(D, R)
    assert not rec.regular[0] and np.isnan(rec.gaussian[0])
    with pytest.raises(InputError):
        curvatures(np.zeros((4, 2, 2, 3)))
    with pytest.raises(InputError):
        elementary_derivatives("klein bottle", [0.0], [0.0])
    with pytest.raises(InputError):
        rec.values("twist")

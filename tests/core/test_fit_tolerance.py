"""Tolerance fitting: every point within the tolerance (true distance), locally minimal
pole count, every option, clean errors."""
import numpy as np
import pytest

from nurbs_wb.core import methods
from nurbs_wb.core.fit_samples import digitised_spiral, naca4, noisy_ellipse
from nurbs_wb.core.fit_system import SplineSpace
from nurbs_wb.core.fit_tolerance import (FitState, Fitter, end_conditions, fit_curve,
                                         initial_parameters, try_remove)
from dense_checks import dense_distances
from nurbs_wb.core.foot_points import nearest_points
from nurbs_wb.core.progress import Progress
from nurbs_wb.errors import Cancelled, InputError, NurbsError

AIRFOIL = naca4("2412", 301, noise=1e-4)
ELLIPSE = noisy_ellipse(160, noise=1e-3, outliers=3, outlier_size=0.01)




def test_every_point_within_tolerance_by_true_distance():
    curve, rec = fit_curve(AIRFOIL, 5e-4)
    d = dense_distances(AIRFOIL, curve)
    assert d.max() <= 5e-4 * (1 + 1e-9)
    assert rec.max_deviation <= 5e-4
    np.testing.assert_allclose(rec.distances, d, atol=1e-9)
    assert rec.certified and rec.n_poles == curve.n_poles


def test_pole_count_is_locally_minimal():
    """Removing any knot and refitting with every pole free breaks the tolerance."""
    tol = 5e-4
    curve, rec = fit_curve(AIRFOIL, tol)
    Q = AIRFOIL
    fitter = Fitter(Q, end_conditions(None, None, None, False), 3, False, tol)
    space = SplineSpace(3, curve.span_parameters())
    state = FitState(space, curve.poles, rec.parameters, rec.distances)
    assert space.n_spans >= 2
    for j in range(1, space.breaks.size - 1):
        trial = try_remove(fitter, state, j, tol, window=space.n_poles)
        assert trial.whole and trial.state is None and trial.worst > tol, j


def test_fewer_poles_than_a_uniform_least_squares_fit():
    """The adaptive knots need fewer poles than uniform ones at the same tolerance."""
    tol = 5e-4
    curve, rec = fit_curve(AIRFOIL, tol)
    Q = AIRFOIL
    fitter = Fitter(Q, end_conditions(None, None, None, False), 3, False, tol)
    u = initial_parameters(Q, "CL", False)
    space = SplineSpace(3, np.linspace(0, 1, rec.n_poles - 2))
    _, _, d = fitter.refit(space, u)
    assert d.max() > tol


@pytest.mark.parametrize("degree", [2, 3, 4, 5, 6, 7])
def test_degrees(degree):
    curve, rec = fit_curve(AIRFOIL[::3], 1e-3, degree=degree)
    assert curve.degree == degree
    assert dense_distances(AIRFOIL[::3], curve).max() <= 1e-3 * (1 + 1e-9)
    # simple interior knots: C^(p-1)
    _, mults = np.unique(curve.knots, return_counts=True)
    assert np.all(mults[1:-1] == 1)


@pytest.mark.parametrize("par", [m.id for m in methods.records("param", "approx")
                                 if m.family != "custom"])
def test_every_parameterisation(par):
    Q = naca4("0012", 61, noise=5e-5)
    curve, rec = fit_curve(Q, 1e-3, parameterisation=par)
    assert rec.parameterisation == par
    assert dense_distances(Q, curve).max() <= 1e-3 * (1 + 1e-9)


def test_given_parameters():
    Q = AIRFOIL[::3]
    u = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(Q, axis=0), axis=1))])
    curve, rec = fit_curve(Q, 1e-3, parameters=5 + 2 * u)
    assert rec.parameterisation == "Custom"
    assert dense_distances(Q, curve).max() <= 1e-3 * (1 + 1e-9)


def test_end_conditions():
    Q = AIRFOIL[::2]
    t0, t1 = np.array([-1.0, 0.05, 0.0]), np.array([1.0, 0.02, 0.0])
    k0 = np.array([0.0, 3.0, 0.0])
    curve, rec = fit_curve(Q, 1e-3, end_tangents=(t0, t1), end_curvatures=(k0, None))
    assert rec.ends == ("G2", "G1")
    a, b = curve.domain
    np.testing.assert_allclose(curve.evaluate(a), Q[0], atol=1e-12)
    np.testing.assert_allclose(curve.evaluate(b), Q[-1], atol=1e-12)
    for u, t in ((a, t0), (b, t1)):
        d = curve.derivative(u)
        assert np.linalg.norm(np.cross(d, t)) <= 1e-9 * np.linalg.norm(d)
        assert d @ t > 0
    d = curve.derivatives(np.array([a]), 2)[0]
    T = d[1] / np.linalg.norm(d[1])
    kvec = (d[2] - (d[2] @ T) * T) / (d[1] @ d[1])
    np.testing.assert_allclose(kvec, k0 - (k0 @ T) * T, atol=1e-7)
    assert dense_distances(Q, curve).max() <= 1e-3 * (1 + 1e-9)


def test_free_ends():
    Q = AIRFOIL[::2]
    curve, rec = fit_curve(Q, 1e-3, ends="free")
    assert rec.ends == ("free", "free")
    assert dense_distances(Q, curve).max() <= 1e-3 * (1 + 1e-9)
    assert np.linalg.norm(curve.evaluate(curve.domain[0]) - Q[0]) <= 1e-3


@pytest.mark.parametrize("degree", [2, 3, 5])
def test_closed_fit_is_periodic_and_smooth_at_the_seam(degree):
    curve, rec = fit_curve(ELLIPSE, 5e-3, closed=True, degree=degree)
    assert curve.periodic and rec.closed
    assert dense_distances(ELLIPSE, curve).max() <= 5e-3 * (1 + 1e-9)
    a, b = curve.domain
    da = curve.derivatives(np.array([a]), degree - 1)[0]
    db = curve.derivatives(np.array([b]), degree - 1)[0]
    scale = np.abs(da).max(axis=1) + 1.0
    assert np.all(np.abs(da - db).max(axis=1) <= 1e-9 * scale)


def test_digitised_spiral_keeps_every_turn():
    Q = digitised_spiral(400, turns=2.5, noise=1e-4)
    curve, rec = fit_curve(Q, 2e-3)
    assert dense_distances(Q, curve).max() <= 2e-3 * (1 + 1e-9)
    # parameters follow the data order: no point captured by another turn
    assert np.all(np.diff(rec.parameters) > -1e-6)


def test_progress_and_cancel():
    seen = []
    fit_curve(AIRFOIL, 1e-3, progress=Progress(report=lambda f, t: seen.append(f), interval=0))
    assert seen and seen[-1] == 1.0 and np.all(np.diff(seen) >= 0)
    calls = []

    def cancelled():
        calls.append(1)
        return len(calls) > 5

    with pytest.raises(Cancelled):
        fit_curve(AIRFOIL, 1e-3, progress=Progress(cancelled=cancelled))


@pytest.mark.parametrize("tol", [0.0, -1.0, float("nan"), "x"])
def test_bad_tolerance(tol):
    with pytest.raises(InputError, match="tolerance"):
        fit_curve(AIRFOIL, tol)


def test_bad_inputs():
    with pytest.raises(InputError, match="at least 4 points"):
        fit_curve(AIRFOIL[:3], 1e-3)
    with pytest.raises(InputError, match="at least 6 points"):
        fit_curve(AIRFOIL[:5], 1e-3, degree=5)
    bad = AIRFOIL.copy()
    bad[7, 1] = np.nan
    with pytest.raises(InputError, match="NaN"):
        fit_curve(bad, 1e-3)
    with pytest.raises(InputError, match="degree"):
        fit_curve(AIRFOIL, 1e-3, degree=8)
    with pytest.raises(InputError, match="end tangent"):
        fit_curve(AIRFOIL, 1e-3, ends="G1")
    with pytest.raises(InputError, match="closed fit has no ends"):
        fit_curve(ELLIPSE, 1e-3, closed=True, ends="G1")
    with pytest.raises(InputError, match="parameterisation"):
        fit_curve(AIRFOIL, 1e-3, parameterisation="nope")


def test_unreachable_tolerance_is_a_clear_error():
    """A spike between two points at degree 7 with a tolerance far below its height."""
    t = np.linspace(0, 1, 12)
    Q = np.c_[t, np.where(np.arange(12) == 6, 1.0, 0.0), 0 * t]
    try:
        curve, rec = fit_curve(Q, 1e-9, degree=7)
    except NurbsError as exc:
        assert "cannot be reached" in str(exc)
    else:                         # or it fits: then within the tolerance
        assert dense_distances(Q, curve).max() <= 1e-9 * (1 + 1e-6)

"""Spline spaces and banded constrained systems against dense references."""
import numpy as np
import pytest

from nurbs_wb.core.basis import basis_matrix
from nurbs_wb.core.fit_system import EqualityConstraints, QuadraticSystem, SplineSpace
from nurbs_wb.errors import InputError

rng = np.random.default_rng(7)
SPACES = [SplineSpace(3, np.linspace(0, 1, 9)), SplineSpace(2, [0.0, 0.2, 0.3, 0.7, 1.0]),
          SplineSpace(3, np.linspace(0, 1, 8, endpoint=False) + 0.05, periodic=True),
          SplineSpace(4, np.sort(rng.random(9)), periodic=True)]


def dense_rows(space, u, order=0):
    idx, co = space.rows(u, order)
    A = np.zeros((len(u), space.n_poles))
    for j in range(idx.shape[1]):
        np.add.at(A, (np.arange(len(u)), idx[:, j]), co[:, j])
    return A


def objective_matrix(space, parts, free):
    """Dense Hessian and gradient of the same objective, by finite differences of a
    quadratic (exact up to round-off)."""
    fr = np.asarray(free)
    nf = 3 * fr.size

    def f(x):
        return parts(x)
    x0 = np.zeros(nf)
    g = np.array([(f(e) - f(-e)) / 2 for e in np.eye(nf)])
    H = np.array([[(f(a + b) - f(a - b) - f(b - a) + f(-a - b)) / 4 for b in np.eye(nf)]
                  for a in np.eye(nf)])
    return H, g, f(x0)


@pytest.mark.parametrize("k", range(len(SPACES)))
@pytest.mark.parametrize("window", [False, True])
def test_least_squares_rank_one_and_energy_match_dense(k, window):
    space = SPACES[k]
    n = space.n_poles
    u = np.sort(rng.random(70))
    Q = rng.random((70, 3))
    V = rng.standard_normal((70, 3))
    w = rng.random(70)
    t = rng.random(70)
    fixed = rng.random((n, 3))
    free = np.arange(2, n - 1) if window else np.arange(n)
    if window and space.periodic:
        free = np.mod(np.arange(n - 3) + n - 2, n)          # a run through the seam
    system = QuadraticSystem(space, None if not window else free, fixed)
    idx, co = system.add_least_squares(u, Q, w)
    system.add_rank_one(idx, co, V, -0.3 * w, t)
    system.add_energy(2, 0.01)
    P = system.solve()
    A = dense_rows(space, u)
    gu, gw = space.gauss_sites(2)
    G2 = dense_rows(space, gu, 2)

    def parts(x):
        X = fixed.copy()
        X[free] = x.reshape(-1, 3)
        R = A @ X
        return (0.5 * np.sum(w[:, None] * (R - Q) ** 2)
                - 0.15 * np.sum(w * (np.einsum("kd,kd->k", V, R) - t) ** 2)
                + 0.005 * np.sum(gw[:, None] * (G2 @ X) ** 2))
    H, g, _ = objective_matrix(space, parts, free)
    x = np.linalg.solve(H, -g)
    np.testing.assert_allclose(P[free].ravel(), x, atol=1e-9 * max(1, np.abs(x).max()))
    if window:
        rest = np.setdiff1d(np.arange(n), free)
        np.testing.assert_array_equal(P[rest], fixed[rest])


def test_energy_gram_is_exact():
    space = SPACES[0]
    P = rng.random((space.n_poles, 3))
    curve = space.curve(P)
    gu, gw = space.gauss_sites(2)
    E = np.sum(gw * np.einsum("kd,kd->k", curve.derivative(gu, 2), curve.derivative(gu, 2)))
    x = np.linspace(0, 1, 200001)
    d2 = curve.derivative(x, 2)
    trapezoid = getattr(np, "trapezoid", None) or np.trapz
    ref = trapezoid(np.einsum("kd,kd->k", d2, d2), x)
    assert abs(E - ref) <= 1e-6 * ref


def test_constraints_hold_exactly():
    space = SPACES[0]
    u = np.linspace(0, 1, 50)
    Q = np.c_[u, np.sin(3 * u), u ** 2]
    C = EqualityConstraints()
    i0, c0 = space.rows([0.0])
    i1, c1 = space.rows([1.0], 1)
    C.add_vector(i0[0], c0[0], [0.5, 0.5, 0.5])
    C.add(i1[0], c1[0], [0.0, 1.0, 0.0], 2.0)
    system = QuadraticSystem(space)
    system.add_least_squares(u, Q)
    P = system.solve(C)
    curve = space.curve(P)
    np.testing.assert_allclose(curve.evaluate(0.0), [0.5, 0.5, 0.5], atol=1e-13)
    assert abs(curve.derivative(1.0)[1] - 2.0) < 1e-11


def test_periodic_space_is_smooth_at_the_seam():
    space = SPACES[2]
    curve = space.curve(rng.random((space.n_poles, 3)))
    a, b = curve.domain
    np.testing.assert_allclose(curve.derivatives(np.array([a]), 2)[0],
                               curve.derivatives(np.array([b]), 2)[0], atol=1e-10)


def test_basis_rows_agree_with_basis_matrix():
    space = SPACES[1]
    u = np.linspace(0, 1, 33)
    np.testing.assert_allclose(dense_rows(space, u, 1),
                               basis_matrix(2, space.knots, u, 1)[1], atol=1e-12)


def test_bad_spaces():
    with pytest.raises(InputError):
        SplineSpace(3, [0.0, 0.5, 0.5, 1.0])
    with pytest.raises(InputError):
        SplineSpace(3, [0.1, 0.4, 1.0])
    with pytest.raises(InputError):
        SplineSpace(3, [0.0, 0.5], periodic=True)

"""G1/G2 ends of a tolerance fit beyond the easy cases: degrees 4 and 5, few points, G2 at
both ends, typed vectors and vectors taken from the G0 fit (as the Fit panel fills them).

Cases from benchmarks/stress_fit_ends.py that failed before the end speed became a free
variable of the solve (a raw "contradict" or singular-system error, an unreachable
tolerance, a loop).  Each fit is checked independently: every point within the tolerance
on 40,001 curve samples, the end points, unit tangents and curvature vectors, no loop (no
self-crossing, no fold, no more than 1.2 x the length of the data polyline and of the G0
fit)."""
import numpy as np
import pytest

from dense_checks import curve_length, dense_distances, loops
from nurbs_wb.core.fit_samples import end_shape
from nurbs_wb.core.fit_system import (EqualityConstraints, QuadraticSystem, SplineSpace,
                                      least_quartic)
from nurbs_wb.core.fit_tolerance import fit_curve

SIZE = 50.0
NOISE = 2e-3 * SIZE


def end_vectors(curve):
    """Unit tangents and curvature vectors of ``curve`` at its two ends (rows)."""
    a, b = curve.domain
    D = curve.derivatives(np.array([a, b]), 2)
    T = D[:, 1] / np.linalg.norm(D[:, 1], axis=1)[:, None]
    K = (D[:, 2] - np.einsum("kd,kd->k", D[:, 2], T)[:, None] * T) / \
        np.einsum("kd,kd->k", D[:, 1], D[:, 1])[:, None]
    return T, K


CASES = [  # shape, degree, points, noise seed (None: clean), tolerance / size, source, ends
    ("arc", 3, 7, None, 5e-3, "typed", ("G2", "G2")),       # was: ends "contradict"
    ("S", 3, 5, 1, 5e-3, "typed", ("G0", "G2")),            # was: singular system
    ("S", 4, 12, 1, 5e-3, "typed", ("G2", "G2")),           # was: ends "contradict"
    ("hairpin", 3, 12, 1, 1e-3, "data", ("G2", "G2")),      # was: singular system
    ("spiral", 5, 12, 1, 5e-3, "typed", ("G2", "G0")),      # was: tolerance not reached
    ("spiral", 4, 12, 2, 1e-3, "data", ("G0", "G2")),       # was: tolerance not reached
    ("hairpin", 4, 8, None, 5e-3, "data", ("G2", "G2")),    # was: tolerance not reached
    ("arc", 3, 30, 2, 1e-3, "typed", ("G0", "G2")),         # was: a loop
    ("hairpin", 5, 9, 1, 1e-3, "data", ("G2", "G2")),       # was: a loop
    ("spiral", 4, 60, None, 5e-3, "typed", ("G2", "G0")),   # was: a loop
]


@pytest.mark.parametrize("shape,degree,count,seed,tol,source,ends", CASES)
def test_g1_g2_fit_meets_tolerance_and_ends_without_loops(shape, degree, count, seed, tol,
                                                          source, ends):
    tol *= SIZE
    Q, T, K = end_shape(shape, count, 0.0 if seed is None else NOISE, seed or 0, SIZE)
    g0, _ = fit_curve(Q, tol, degree=degree)
    if source == "data":
        T, K = end_vectors(g0)
    tangents = [T[i] if ends[i] in ("G1", "G2") else None for i in (0, 1)]
    curvatures = [K[i] if ends[i] == "G2" else None for i in (0, 1)]
    curve, rec = fit_curve(Q, tol, degree=degree, ends=ends, end_tangents=tangents,
                           end_curvatures=curvatures)
    assert curve.degree == degree and rec.max_deviation <= tol
    assert dense_distances(Q, curve, 40001).max() <= tol * (1 + 1e-6)
    a, b = curve.domain
    np.testing.assert_allclose(curve.evaluate(np.array([a, b])), Q[[0, -1]],
                               atol=1e-9 * SIZE)
    T1, K1 = end_vectors(curve)
    for i in (0, 1):
        if ends[i] in ("G1", "G2"):
            assert np.linalg.norm(T1[i] - T[i]) < 1e-9
        if ends[i] == "G2":
            assert np.linalg.norm(K1[i] - K[i]) <= 1e-6 * max(np.linalg.norm(K[i]),
                                                              1.0 / SIZE)
    assert not loops(Q, curve)
    polyline = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    assert curve_length(curve) <= 1.2 * max(polyline, curve_length(g0))


def test_free_end_speed_is_the_best_one():
    """The free speed of a G2 end minimises the least-squares error: no fixed speed on a
    fine grid does better, and the speed meets its lower bound when the data pulls the
    tangent the other way."""
    space = SplineSpace(3, np.linspace(0.0, 1.0, 5))
    u = np.linspace(0.0, 1.0, 40)
    Q = np.c_[np.cos(2 * u), np.sin(2 * u), 0 * u]
    t, k = np.array([0.0, 1.0, 0.0]), np.array([-0.8, 0.0, 0.0])

    def solve(speed, tangent, least=0.05):
        system = QuadraticSystem(space)
        system.add_least_squares(u, Q)
        C = EqualityConstraints()
        i0, c0 = space.rows([0.0])
        i1, c1 = space.rows([0.0], 1)
        i2, c2 = space.rows([0.0], 2)
        C.add_vector(i0[0], c0[0], Q[0])
        n = np.array([1.0, 0.0, 0.0]) if abs(tangent[0]) < 0.5 else np.array([0., 1., 0.])
        n = n - (n @ tangent) * tangent
        n /= np.linalg.norm(n)
        m = np.cross(tangent, n)
        if speed is None:
            C.free_speed(0, least)
            C.add_vector(i1[0], c1[0], tangent, speed=(0, 1))
            for v in (n, m):
                C.add(i2[0], c2[0], v, 0.0, (0, 2, float(v @ k)))
        else:
            C.add_vector(i1[0], c1[0], speed * tangent)
            for v in (n, m):
                C.add(i2[0], c2[0], v, speed ** 2 * float(v @ k))
        curve = space.curve(system.solve(C))
        r = curve.evaluate(u) - Q
        return float((r * r).sum()), float(curve.derivative(0.0) @ tangent)

    best, speed = solve(None, t)
    grid = [solve(s, t)[0] for s in np.linspace(0.5, 4.0, 71)]
    assert speed > 0.5 and best <= min(grid) * (1 + 1e-9)
    # a tangent against the data: the least speed
    _, speed = solve(None, -t, least=0.3)
    assert abs(speed - 0.3) < 1e-9


def test_least_quartic():
    # (s - 2)^2 (s + 1)^2 has its minima at -1 and 2; s >= 0 gives 2, s >= 3 the bound
    c = np.polynomial.polynomial.polyfromroots([2, 2, -1, -1])
    assert abs(least_quartic(c, 0.0) - 2.0) < 1e-9
    assert least_quartic(c, 3.0) == 3.0

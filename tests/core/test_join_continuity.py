"""Arc-length jets and join measures (docs/methods.md#continuity-report)."""
import numpy as np
import pytest

from nurbs_wb.core.join_continuity import (arc_length_jet, join_measures, reversed_jet,
                                           tangent_angle)
from nurbs_wb.errors import InputError


def test_jet_of_a_helix_is_the_frenet_frame():
    """r(u) = (a cos ku, a sin ku, b ku) at any speed: kappa = a/(a^2+b^2), torsion
    b/(a^2+b^2), dK/ds = -kappa^2 T + kappa tau B."""
    a, b, k, u = 2.0, 0.7, 1.3, 0.4
    c = a * a + b * b
    r1 = np.array([-a * k * np.sin(k * u), a * k * np.cos(k * u), b * k])
    r2 = np.array([-a * k * k * np.cos(k * u), -a * k * k * np.sin(k * u), 0.0])
    r3 = np.array([a * k ** 3 * np.sin(k * u), -a * k ** 3 * np.cos(k * u), 0.0])
    T, K, dK = arc_length_jet(r1, r2, r3)
    kappa, tors = a / c, b / c
    N = -np.array([np.cos(k * u), np.sin(k * u), 0.0])
    B = np.cross(T, N)
    assert np.allclose(T, r1 / np.linalg.norm(r1), atol=1e-15)
    assert np.allclose(K, kappa * N, atol=1e-15)
    assert np.allclose(dK, -kappa ** 2 * T + kappa * tors * B, atol=1e-15)
    # a non-uniform speed gives the same jet: r(g(v)) with g = v + v^2 at v where g = u
    v = (-1 + np.sqrt(1 + 4 * u)) / 2
    g1, g2 = 1 + 2 * v, 2.0
    s1 = r1 * g1
    s2 = r2 * g1 ** 2 + r1 * g2
    s3 = r3 * g1 ** 3 + 3 * r2 * g1 * g2
    for x, y in zip(arc_length_jet(s1, s2, s3), (T, K, dK)):
        assert np.allclose(x, y, atol=1e-14)
    rT, rK, rdK = reversed_jet((T, K, dK))
    assert np.allclose(rT, -T) and np.allclose(rK, K) and np.allclose(rdK, -dK)


def test_atan2_angle_is_accurate_where_acos_is_not():
    eps = 1e-11
    a, b = np.array([1.0, 0, 0]), np.array([np.cos(eps), np.sin(eps), 0])
    assert abs(tangent_angle(a, b) - eps) < 1e-20
    assert abs(np.arccos(np.clip(a @ b, -1, 1)) - eps) > 1e-12       # acos cannot see it


def test_join_measures_and_their_order():
    T = np.array([1.0, 0, 0])
    K = np.array([0.0, 0.5, 0])
    dK = np.array([-0.25, 0.0, 0.1])
    rec = join_measures([0, 0, 0], (T, K, dK), [0, 0, 0], (T, K, dK), 10.0)
    assert rec.continuity == "G3" and rec.gap == 0 and rec.angle == 0
    assert join_measures([0, 0, 0], (T, K, dK), [0, 0, 0], (T, K, 2 * dK), 10.0).continuity == "G2"
    assert join_measures([0, 0, 0], (T, K), [0, 0, 0], (T, 2 * K), 10.0).continuity == "G1"
    bent = np.array([np.cos(1e-6), np.sin(1e-6), 0])
    assert join_measures([0, 0, 0], (T,), [0, 0, 0], (bent,), 10.0).continuity == "G0"
    assert join_measures([0, 0, 0], (T,), [1e-3, 0, 0], (T,), 10.0).continuity == "none"
    lines = join_measures([0, 0, 0], (T, 0 * K), [0, 0, 0], (T, 0 * K + 1e-13), 10.0)
    assert lines.curvature < 1e-11 and "G2" in lines.text()


def test_zero_tangent_has_no_jet():
    with pytest.raises(InputError, match="zero tangent"):
        arc_length_jet([0.0, 0, 0], [1.0, 0, 0])

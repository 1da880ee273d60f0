"""End-derivative magnitudes (docs/methods.md#magnitudes): TCL, TAL, FSimp, Own, FO, Custom."""
import numpy as np
import pytest

from nurbs_wb.core.interpolate import interpolate_curve, interpolate_with_parameters
from nurbs_wb.core.magnitudes import MAGNITUDES, OWN_PAIRING
from nurbs_wb.core.parameterisation import SEGMENT_METHODS, parameterise
from nurbs_wb.errors import InputError, SingularSystemError

SEMI = np.linspace(0, np.pi, 6)                                 # thesis case 1 (4.10)
CASE2 = np.pi * (np.exp(np.arange(6) / 5) - 1) / (np.e - 1)     # thesis case 2 (4.12)


def circle(a):
    return np.c_[np.cos(a), np.sin(a), 0 * a], np.c_[-np.sin(a), np.cos(a), 0 * a]


def wavy(n=9):
    t = np.linspace(0, 3, n)
    Q = np.c_[t, np.sin(2 * t), 0.3 * np.cos(t)]
    T = np.c_[np.ones(n), 2 * np.cos(2 * t), -0.3 * np.sin(t)]
    return Q, T / np.linalg.norm(T, axis=1)[:, None]


def test_tcl_tal_fsimp_values():
    Q, T = circle(CASE2)
    chord = np.linalg.norm(np.diff(Q, axis=0), axis=1)
    _, b = interpolate_curve(Q, parameterisation="CL", magnitudes="TCL", tangents=T)
    assert b.tau0 == pytest.approx(chord.sum()) and b.tau1 == pytest.approx(chord.sum())
    _, b = interpolate_curve(Q, parameterisation="CA", magnitudes="TAL", tangents=T)
    assert b.tau0 == pytest.approx(np.pi, abs=1e-12)          # CA arcs are exact on a circle
    _, b = interpolate_curve(Q, parameterisation="FSimp", magnitudes="FSimp", tangents=T)
    d = np.diff(b.parameters)
    assert b.tau0 == pytest.approx(1.2 * chord[0] / d[0])
    assert b.tau1 == pytest.approx(1.2 * chord[-1] / d[-1])


def test_own_values():
    Q, T = wavy()
    for m in SEGMENT_METHODS:
        r = parameterise(Q, parameterisation=m, tangents=T)
        _, b = interpolate_curve(Q, parameterisation=m, magnitudes="Own", tangents=T)
        assert (b.tau0, b.tau1) == pytest.approx((r.tau0, r.tau1))
    for m, pair in OWN_PAIRING.items():
        _, own = interpolate_curve(Q, parameterisation=m, magnitudes="Own", tangents=T)
        _, ref = interpolate_curve(Q, parameterisation=m, magnitudes=pair, tangents=T)
        assert (own.tau0, own.tau1) == pytest.approx((ref.tau0, ref.tau1))
    with pytest.raises(InputError, match="no own derivative magnitudes"):
        interpolate_curve(Q, parameters=np.linspace(0, 1, 9), magnitudes="Own", tangents=T)


def test_co_own_is_w0_on_circle():
    Q, T = circle(CASE2)
    _, co = interpolate_curve(Q, parameterisation="CO", magnitudes="Own", end_tangents=T[[0, -1]])
    _, w0 = interpolate_curve(Q, parameterisation="W0", magnitudes="Own", tangents=T)
    assert np.allclose(co.parameters, w0.parameters, atol=1e-13)
    assert (co.tau0, co.tau1) == pytest.approx((w0.tau0, w0.tau1), abs=1e-12)


@pytest.mark.parametrize("param", ["W1", "W0", "CL"])
@pytest.mark.parametrize("degree", [3, 4, 5])
def test_fo_forces_orthogonality_at_ends(param, degree):
    Q, T = wavy(10)
    curve, b = interpolate_curve(Q, degree=degree, parameterisation=param, magnitudes="FO",
                                 tangents=T)
    d = curve.derivatives(np.array([0.0, 1.0]), 2)
    scale = np.abs(d[:, 2]).max()
    assert abs(d[0, 2] @ T[0]) < 1e-10 * scale and abs(d[1, 2] @ T[-1]) < 1e-10 * scale
    assert b.tau0 > 0 and b.tau1 > 0


def test_fo_equals_literal_three_auxiliary_splines():
    """(3.31)-(3.37) done by hand with separate interpolations."""
    Q, T = wavy(8)
    curve, b = interpolate_curve(Q, parameterisation="W1", magnitudes="FO", tangents=T)
    c = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    t0, t1 = T[0], T[-1]
    D = {}
    for phi, psi in ((1, 1), (0, 1), (1, 0)):
        aux = interpolate_with_parameters(Q, b.parameters, degree=3, knots="natural",
                                          end_derivatives=np.array([phi * c * t0,
                                                                    psi * c * t1]))
        dd = aux.derivatives(np.array([0.0, 1.0]), 2)[:, 2]
        D[phi, psi] = (dd[0] @ t0, dd[1] @ t1)
    A = np.array([[D[1, 1][e] - D[0, 1][e], D[1, 1][e] - D[1, 0][e]] for e in (0, 1)])
    dphi, dpsi = np.linalg.solve(A, -np.array(D[1, 1]))
    assert b.tau0 == pytest.approx((1 + dphi) * c, rel=1e-10)
    assert b.tau1 == pytest.approx((1 + dpsi) * c, rel=1e-10)
    # affine structure (3.33): C(phi, psi) = (phi+psi-1)C(1,1) + (1-psi)C(1,0) + (1-phi)C(0,1)
    ref = interpolate_with_parameters(Q, b.parameters, degree=3, knots="natural",
                                      end_derivatives=np.array([b.tau0 * t0, b.tau1 * t1]))
    assert np.allclose(curve.poles, ref.poles, atol=1e-12)


def test_custom_magnitudes():
    Q, T = wavy()
    _, b = interpolate_curve(Q, end_magnitudes=(2.0, 5.0), tangents=T)
    assert b.magnitudes == "Custom" and (b.tau0, b.tau1) == (2.0, 5.0)
    assert np.allclose(b.end_derivatives, [2 * T[0], 5 * T[-1]])
    # Custom without values takes the lengths of end_tangents
    _, b = interpolate_curve(Q, magnitudes="Custom", end_tangents=[3 * T[0], 0.5 * T[-1]])
    assert (b.tau0, b.tau1) == pytest.approx((3.0, 0.5))
    for bad in [(1.0, -1.0), (np.nan, 1.0), (1.0,)]:
        with pytest.raises(InputError, match="end_magnitudes"):
            interpolate_curve(Q, end_magnitudes=bad, tangents=T)
    with pytest.raises(InputError, match="Custom magnitudes need"):
        interpolate_curve(Q, magnitudes="Custom", tangents=T)
    with pytest.raises(InputError, match="TCL, TAL, FSimp, Own, FO, Custom"):
        interpolate_curve(Q, magnitudes="Chord")
    assert MAGNITUDES == ("TCL", "TAL", "FSimp", "Own", "FO", "Custom")


def test_fo_falls_back_to_own_when_non_positive():
    rng = np.random.default_rng(0)          # random data with wild end tangents
    n = rng.integers(3, 6)
    Q = np.cumsum(rng.normal(size=(n, 3)), axis=0)
    T = rng.normal(size=(2, 3))
    curve, b = interpolate_curve(Q, parameterisation="CL", magnitudes="FO", end_tangents=T)
    assert any("FO gave non-positive" in w for w in b.warnings)
    chord = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    assert (b.tau0, b.tau1) == pytest.approx((chord, chord))   # CL's own = TCL
    assert np.abs(curve.evaluate(b.parameters) - Q).max() < 1e-12 * np.abs(Q).max()


def test_fo_of_a_stack_equals_curve_by_curve():
    """One factorisation and one multi-RHS solve for many curves sharing parameters."""
    from nurbs_wb.core.interpolate import curve_system
    from nurbs_wb.core.magnitudes import (end_derivative_basis, fo_magnitudes,
                                          fo_magnitudes_many, poles_from_basis, total_chord)
    Q, T = wavy()
    stack = np.array([Q * (1 + 0.1 * b) + [0, 0.05 * b * b, 0] for b in range(5)])
    s = np.linspace(0.0, 1.0, len(Q)) ** 1.1
    system, U = curve_system(s)
    PQ, G0, G1 = end_derivative_basis(system, stack)
    assert PQ.shape == (5, 3, len(Q) + 2)
    t0 = np.repeat(T[:1], 5, axis=0)
    t1 = np.repeat(T[-1:], 5, axis=0)
    tau0, tau1 = fo_magnitudes_many((PQ, G0, G1), U, 3,
                                    [total_chord(q) for q in stack], t0, t1)
    for b, q in enumerate(stack):
        one = end_derivative_basis(system, q)
        assert np.allclose(one[0], PQ[b], rtol=0, atol=1e-14)
        a0, a1 = fo_magnitudes(one, U, 3, q, T[0], T[-1])
        assert np.isclose(a0, tau0[b], rtol=1e-13) and np.isclose(a1, tau1[b], rtol=1e-13)
        poles = poles_from_basis((PQ, G0, G1), tau0[:, None] * t0, tau1[:, None] * t1)[b]
        direct = system.solve(np.concatenate([q[:1], [a0 * T[0]], q[1:-1], [a1 * T[-1]],
                                              q[-1:]]))
        assert np.allclose(poles, direct, rtol=0, atol=1e-13)


def test_fo_many_flags_singular_curves_with_nan():
    from nurbs_wb.core.interpolate import curve_system
    from nurbs_wb.core.magnitudes import fo_magnitudes, fo_magnitudes_many
    Q, T = wavy(6)
    system, U = curve_system(np.linspace(0.0, 1.0, 6))
    n = system.n
    # C'' independent of the end magnitudes (all responses zero): the 2x2 is singular
    zero = (np.zeros((2, 3, n)), np.zeros(n), np.zeros(n))
    tau0, tau1 = fo_magnitudes_many(zero, U, 3, [2.0, 1.0], T[[0, 0]], T[[-1, -1]])
    assert np.all(np.isnan(tau0)) and np.all(np.isnan(tau1))
    with pytest.raises(SingularSystemError, match="FO"):
        fo_magnitudes((zero[0][0], zero[1], zero[2]), U, 3, Q, T[0], T[-1])

"""Every hand-fused fast path agrees with the plain reference implementation beside it.

Fast path (module)                              reference (same module)
basis.basis_functions                           basis_functions_reference, basis_derivatives
interpolate._natural_cubic_band                 band_from_rows(*interpolate.system_rows(...))
parameterisation._w1_newton                     _w1_bracketed (test_curve_parameterisation)
parameterisation.segment_cosines                segment_cosines_reference
tangents.estimate_tangents (coordinate rows)    estimate_tangents_reference
magnitudes.fo_magnitudes_many / end_derivative_basis
                                                fo_magnitudes_reference, system.solve
surface_interpolate.ConstrainedLayout.zero_twist_poles / add_twists
                                                ConstrainedLayout.poles
"""
import numpy as np
import pytest

from nurbs_wb.core import basis
from nurbs_wb.core.banded import band_from_rows
from nurbs_wb.core.bspline import clamped_knots

RNG = np.random.default_rng(7)


def _curve(n=17, closed=False, wobble=0.0):
    a = np.linspace(0, 2 * np.pi if closed else 4.0, n, endpoint=not closed)
    a = a + wobble * RNG.uniform(-0.1, 0.1, n) * (not closed)
    return np.c_[np.cos(a) * (1 + 0.3 * np.sin(2 * a)), np.sin(a), 0.2 * np.abs(a) ** 0.5]


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5])
@pytest.mark.parametrize("kind", ["clamped", "repeated", "unwrapped"])
def test_basis_fast_path_equals_the_triangle_and_the_derivative_routine(p, kind):
    if kind == "clamped":
        U = clamped_knots(p, np.sort(RNG.uniform(0, 1, 6)))
    elif kind == "repeated":
        U = clamped_knots(p, np.repeat([0.25, 0.5], p))
    else:
        U = np.arange(-p, 8 + p + 1) / 8.0                # uniform, extended (periodic form)
    a, b = U[p], U[len(U) - p - 1]
    u = np.r_[a, b, U[p + 1:len(U) - p - 1], RNG.uniform(a, b, 200)]
    f_fast, v_fast = basis.basis_functions(p, U, u)
    f_ref, v_ref = basis.basis_functions_reference(p, U, u)
    f_der, ders = basis.basis_derivatives(p, U, u, 2)
    assert np.array_equal(f_fast, f_ref) and np.array_equal(f_fast, f_der)
    assert np.allclose(v_fast, v_ref, rtol=0, atol=1e-14)
    assert np.allclose(v_fast, ders[:, 0], rtol=0, atol=1e-14)
    assert np.allclose(v_fast.sum(axis=1), 1.0, rtol=0, atol=1e-14)    # partition of unity
    dense = basis.basis_matrix(p, U, u, 1)
    rows = np.arange(len(u))[:, None]
    cols = f_fast[:, None] + np.arange(p + 1)
    assert np.allclose(dense[0][rows, cols], v_fast, rtol=0, atol=1e-14)
    assert np.allclose(dense[1][rows, cols], ders[:, 1], rtol=0, atol=1e-12)


@pytest.mark.parametrize("N", [2, 3, 4, 7, 40])
def test_natural_cubic_band_equals_the_general_rows(N):
    from nurbs_wb.core.interpolate import _natural_cubic_band, system_rows
    from nurbs_wb.core.knots import make_knots
    s = np.r_[0, np.cumsum(RNG.uniform(0.2, 1.0, N - 1))]
    s /= s[-1]
    U = make_knots(s, 3, "natural", True)
    kl, ku, ab = band_from_rows(*system_rows(s, 3, U, True))
    fused = _natural_cubic_band(s, U)
    assert (kl, ku) == (1, 1)
    assert np.allclose(fused, ab, rtol=0, atol=1e-15)


@pytest.mark.parametrize("closed", [False, True])
def test_segment_cosines_on_coordinate_rows_equal_the_plain_form(closed):
    from nurbs_wb.core.parameterisation import (chord_rows, segment_cosines,
                                                segment_cosines_reference)
    from nurbs_wb.core.tangents import estimate_tangents
    Q = _curve(13, closed)
    T = estimate_tangents(Q, closed=closed)
    D, c2 = chord_rows(Q, closed)
    fused = segment_cosines(D, T, closed, c2)
    plain = segment_cosines_reference(Q, T, closed)
    for a, b in zip(fused, plain):
        assert np.allclose(a, b, rtol=0, atol=1e-15)
    stack = segment_cosines(np.stack([D, D], axis=1), np.stack([T, T]), closed,
                            np.stack([c2, c2]))
    assert np.allclose(stack[1][1], plain[1], rtol=0, atol=1e-15)


@pytest.mark.parametrize("method", ["circle", "bessel"])
@pytest.mark.parametrize("closed", [False, True])
def test_fused_tangent_estimate_equals_the_per_point_form(method, closed):
    from nurbs_wb.core.tangents import (estimate_tangents, estimate_tangents_reference,
                                        estimate_tangents_with_warnings)
    Q = _curve(15, closed, wobble=1.0)
    fused = estimate_tangents(Q, tangent_method=method, closed=closed)
    plain = estimate_tangents_reference(Q, method, closed)
    assert np.allclose(fused, plain, rtol=0, atol=1e-14)
    back = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 0.0], [1, 1, 0]])   # doubles back
    T, warnings = estimate_tangents_with_warnings(back, tangent_method=method)
    assert np.allclose(T, estimate_tangents_reference(back, method), rtol=0, atol=1e-14)
    assert len(warnings) == 1 and warnings[0].where == ""


@pytest.mark.parametrize("N", [5, 12, 700])
def test_fo_from_the_end_derivative_basis_equals_the_three_auxiliary_splines(N):
    from nurbs_wb.core import magnitudes as mag
    from nurbs_wb.core.interpolate import assemble_rhs, curve_system
    from nurbs_wb.core.parameterisation import parameterise
    from nurbs_wb.core.tangents import estimate_tangents
    Q = _curve(N)
    T = estimate_tangents(Q)
    s = parameterise(Q, parameterisation="CL").parameters
    system, U = curve_system(s, degree=3, knots="natural")
    b = mag.end_derivative_basis(system, Q)
    fused = mag.fo_magnitudes(b, U, 3, Q, T[0], T[-1])
    plain = mag.fo_magnitudes_reference(Q, s, "natural", 3, T[0], T[-1])
    assert np.allclose(fused, plain, rtol=1e-11, atol=0)
    D = np.array([fused[0] * T[0], fused[1] * T[-1]])
    assert np.allclose(mag.poles_from_basis(b, D[0], D[1]),
                       system.solve(assemble_rhs(Q, D)), rtol=0, atol=1e-12)
    stack = np.stack([Q, 2 * Q + 1])
    many = mag.fo_magnitudes_many(mag.end_derivative_basis(system, stack), U, 3,
                                  np.array([mag.total_chord(Q), mag.total_chord(2 * Q)]),
                                  np.stack([T[0], T[0]]), np.stack([T[-1], T[-1]]))
    assert np.allclose(many[0], [fused[0], 2 * fused[0]], rtol=1e-11, atol=0)


def test_zero_twist_solve_and_added_twists_equal_the_full_solve():
    from nurbs_wb.core.surface_interpolate import (ConstrainedLayout, _cross_derivatives,
                                                   reconcile_parameters)
    from nurbs_wb.core.knots import make_knots
    Q = np.stack([_curve(7) + [0, 0.4 * k, 0.1 * k * k] for k in range(6)])
    s, t, _ = reconcile_parameters(Q, parameterisation="CL")
    ku, kv = make_knots(s, 3, "natural", True), make_knots(t, 3, "natural", True)
    layout = ConstrainedLayout(s, t, (3, 3), ku, kv)
    Du, Dv, _, column_basis = _cross_derivatives(
        Q, s, t, (3, 3), "CL", "FO", "natural", "circle", None,
        ((layout.Mu, ku), (layout.Mv, kv)))
    zero = np.zeros((4, 3))
    fast = layout.zero_twist_poles(Q, Du, Dv, column_basis)
    assert np.allclose(fast, layout.poles(Q, Du, Dv, zero), rtol=0, atol=1e-12)
    twists = RNG.normal(size=(4, 3))
    assert np.allclose(layout.add_twists(fast, twists), layout.poles(Q, Du, Dv, twists),
                       rtol=0, atol=1e-12)

"""interpolate_curve and its building blocks: interpolation, end derivatives, periodic, errors."""
import numpy as np
import pytest
from scipy.interpolate import make_interp_spline

from nurbs_wb.core.interpolate import (
    CurveRecord, assemble_rhs, curve_system, drop_repeated_points, interpolate_curve,
    interpolate_with_parameters, periodic_system)
from nurbs_wb.core.knots import KNOT_METHODS
from nurbs_wb.core.magnitudes import MAGNITUDES
from nurbs_wb.core.parameterisation import PARAMETERISATIONS
from nurbs_wb.core.tangents import estimate_tangents
from nurbs_wb.errors import InputError, MethodDomainError, NurbsError, SingularSystemError

METHODS = [m for m in PARAMETERISATIONS if m != "Custom"]


def spiral(n=11, closed=False):
    a = np.linspace(0, 2 * np.pi if closed else 1.6 * np.pi, n, endpoint=not closed)
    r = 1 + 0.25 * np.sin(3 * a) if closed else 1 + 0.1 * a
    return np.c_[r * np.cos(a), r * np.sin(a), 0.2 * np.sin(a)]


def rel_err(curve, u, Q):
    return np.abs(curve.evaluate(u) - Q).max() / np.abs(Q).max()


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mag", [m for m in MAGNITUDES if m != "Custom"])
def test_constrained_all_methods_pass_through_points(method, mag):
    Q = spiral()
    curve, b = interpolate_curve(Q, parameterisation=method, magnitudes=mag)
    assert rel_err(curve, b.parameters, Q) < 1e-10
    d = curve.derivative(np.array([0.0, 1.0]), 1)
    assert np.allclose(d, b.end_derivatives, rtol=1e-10, atol=1e-12 * np.abs(d).max())
    assert np.allclose(b.end_derivatives, [b.tau0 * b.tangents[0], b.tau1 * b.tangents[-1]])


@pytest.mark.parametrize("degree", [2, 3, 4, 5, 6])
@pytest.mark.parametrize("knots", KNOT_METHODS)
@pytest.mark.parametrize("constrained", [True, False])
@pytest.mark.parametrize("method", ["W1", "CL", "ES", "CA"])
def test_every_degree_and_knot_choice(degree, knots, constrained, method):
    Q = spiral(13)
    if knots == "uniform":
        method = "ES"      # uniform knots are only safe with near-uniform parameters
    curve, b = interpolate_curve(Q, degree=degree, parameterisation=method, knots=knots,
                                 constrained=constrained)
    assert curve.degree == degree and b.knot_method == knots
    assert rel_err(curve, b.parameters, Q) < 1e-10
    if constrained:
        assert np.allclose(curve.derivative(np.array([0.0, 1.0])), b.end_derivatives,
                           rtol=1e-9, atol=1e-9)
    else:
        assert b.magnitudes is None and b.end_derivatives is None


def test_degree_one_unconstrained_is_the_polyline():
    Q = spiral(6)
    curve, b = interpolate_curve(Q, degree=1, parameterisation="CL", constrained=False)
    assert np.allclose(curve.poles, Q)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_closed_periodic_passes_through_points_and_is_smooth_at_seam(method, degree):
    Q = spiral(12, closed=True)
    curve, b = interpolate_curve(Q, degree=degree, parameterisation=method, closed=True)
    assert curve.periodic and b.closed and not b.constrained and b.parameters.shape == (13,)
    assert rel_err(curve, b.parameters[1:], np.roll(Q, -1, axis=0)) < 1e-10
    lo, hi = curve.domain
    assert hi - lo == pytest.approx(1.0)
    assert np.allclose(curve.poles[-degree:], curve.poles[:degree]) if degree else True
    for k in range(0, degree):                     # C^{p-1} at the seam (C2 for cubics)
        d_lo, d_hi = curve.derivative(lo, k), curve.derivative(hi, k)
        assert np.abs(d_lo - d_hi).max() <= 1e-9 * max(1.0, np.abs(d_lo).max()), k
    if degree == 3:                                # numerically: one-sided differences agree
        h = 1e-5
        left = curve.derivative(hi - h, 2)
        right = curve.derivative(lo + h, 2)
        assert np.abs(left - right).max() < 1e-3 * np.abs(left).max()


def test_closed_drops_repeated_last_point_and_uses_cyclic_tangents():
    Q = spiral(10, closed=True)
    a = np.linspace(0, 2 * np.pi, 10, endpoint=False)
    c1, b1 = interpolate_curve(np.vstack([Q, Q[:1]]), closed=True)
    c2, b2 = interpolate_curve(Q, closed=True)
    assert any("dropped" in w for w in b1.warnings)
    assert np.allclose(c1.poles, c2.poles)
    assert np.allclose(b2.tangents, estimate_tangents(Q, tangent_method="circle", closed=True))
    # exact circle tangents on a circle: W0 and CO parameters are uniform
    C = np.c_[np.cos(a), np.sin(a), 0 * a]
    _, bc = interpolate_curve(C, parameterisation="W1", closed=True)
    assert np.allclose(bc.parameters, np.linspace(0, 1, 11))


def test_polynomial_reproduced_with_custom_params_and_exact_end_derivatives():
    coef = np.array([[1.0, -2.0, 0.5], [0.3, 1.0, -1.0], [2.0, 0.1, 0.7], [-1.5, 0.4, 0.2]])

    def f(u, k=0):
        powers = np.array([[1, u, u * u, u ** 3], [0, 1, 2 * u, 3 * u * u]][k])
        return powers @ coef
    u = np.array([0.0, 0.13, 0.3, 0.38, 0.6, 0.77, 1.0])
    Q = np.array([f(x) for x in u])
    D = np.array([f(0.0, 1), f(1.0, 1)])
    curve, b = interpolate_curve(Q, parameters=u * 3 + 2, magnitudes="Custom", end_tangents=D)
    assert b.parameterisation == "Custom" and np.allclose(b.parameters, u)
    uu = np.linspace(0, 1, 101)
    assert np.abs(curve.evaluate(uu) - np.array([f(x) for x in uu])).max() < 1e-13


def test_equals_scipy_make_interp_spline():
    Q = spiral(15)
    for method, mag in (("CL", "TCL"), ("W1", "FO"), ("CA", "TAL")):
        curve, b = interpolate_curve(Q, parameterisation=method, magnitudes=mag)
        d0, d1 = b.end_derivatives
        ref = make_interp_spline(b.parameters, Q, k=3, t=b.knots, bc_type=([(1, d0)], [(1, d1)]))
        assert np.abs(ref.c - curve.poles).max() < 1e-12 * np.abs(curve.poles).max()
        uc, bu = interpolate_curve(Q, parameterisation=method, constrained=False)
        ref = make_interp_spline(bu.parameters, Q, k=3)
        assert np.allclose(ref.t, bu.knots)
        assert np.abs(ref.c - uc.poles).max() < 1e-12 * np.abs(uc.poles).max()


def test_build_record():
    Q = spiral()
    curve, b = interpolate_curve(Q)
    assert isinstance(b, CurveRecord)
    assert (b.parameterisation, b.magnitudes, b.knot_method, b.degree) == ("W1", "FO", "natural", 3)
    assert b.constrained and not b.closed and b.tangent_source == "estimated:circle"
    assert np.array_equal(b.knots, curve.knots) and b.parameters.shape == (11,)
    assert b.end_derivatives.shape == (2, 3) and b.tangents.shape == (11, 3)
    _, b = interpolate_curve(Q, parameterisation="CL", constrained=False)
    assert b.tangents is None and b.tangent_source is None


def test_given_tangents_override_and_nan_rows_are_estimated():
    Q = spiral()
    est = estimate_tangents(Q, tangent_method="bessel")
    T = np.full((11, 3), np.nan)
    T[4] = 2.0 * (est[4] + [0.0, 0.0, 0.1])
    _, b = interpolate_curve(Q, tangents=T, tangent_method="bessel")
    assert b.tangent_source == "given+estimated:bessel"
    assert np.allclose(b.tangents[4], T[4] / np.linalg.norm(T[4]))
    assert np.allclose(b.tangents[5], est[5])
    _, b = interpolate_curve(Q, tangents=est * 3.0, end_tangents=[[1, 0, 0], [np.nan] * 3])
    assert b.tangent_source == "given"
    assert np.allclose(b.tangents[0], [1, 0, 0]) and np.allclose(b.tangents[-1], est[-1])


def test_curve_system_many_rhs_and_layout():
    Q = spiral(9)
    s = np.linspace(0, 1, 9)
    sys_, U = curve_system(s, degree=3, knots="natural", constrained=True)
    assert sys_.n == 11 and len(U) == 15
    D1 = np.array([[1.0, 0, 0], [0, 1.0, 0]])
    D2 = np.array([[0, 2.0, 0], [0, 0, 3.0]])
    rhs = np.concatenate([assemble_rhs(Q, D1), assemble_rhs(2 * Q, D2)], axis=1)
    X = sys_.solve(rhs)
    assert np.allclose(X[:, :3], interpolate_with_parameters(Q, s, degree=3, knots=U, end_derivatives=D1).poles)
    assert np.allclose(X[:, 3:], interpolate_with_parameters(2 * Q, s, degree=3, knots=U,
                                                               end_derivatives=D2).poles)
    assert np.array_equal(assemble_rhs(Q, D1)[[1, -2]], D1)
    dense = sys_.to_dense()
    assert np.allclose(dense[1, :2], [-3 / U[4], 3 / U[4]])     # thesis (2.6) row 2
    assert np.allclose(dense[-2, -2:], [-3 / (1 - U[-5]), 3 / (1 - U[-5])])
    psys, PU = periodic_system(np.linspace(0, 1, 10), degree=3)
    assert psys.n == 9 and len(PU) == 9 + 3 + 4


def test_singular_knots_are_reported():
    Q = spiral(8)
    with pytest.raises(SingularSystemError):
        interpolate_with_parameters(Q, np.r_[0, 0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 1.0],
                                    degree=3, knots="uniform")


def bad_inputs():
    Q = spiral(6)
    dup = Q.copy()
    dup[2] = dup[1]
    nan = Q.copy()
    nan[2, 1] = np.nan
    inf = Q.copy()
    inf[0, 0] = np.inf
    zero_t = np.tile([1.0, 0, 0], (6, 1))
    zero_t[1] = 0                          # the 2nd row, counting from 1
    return [
        (dict(points=Q[:3], degree=3, constrained=False), "at least 4 points"),
        (dict(points=Q[:1]), "at least 2 points"),
        (dict(points=Q[:3], degree=3, closed=True), "at least 4 distinct points"),
        (dict(points=dup), "points 2 and 3 coincide"),
        (dict(points=nan), "NaN or inf"),
        (dict(points=inf), "NaN or inf"),
        (dict(points=Q, tangents=zero_t), "tangents row 2 is a zero vector"),
        (dict(points=Q, end_tangents=[[0, 0, 0], [1, 0, 0]]), "end_tangents row 1 is a zero"),
        (dict(points=Q[:, 0]), "shape"),
        (dict(points=np.zeros((5, 4))), "shape"),
        (dict(points=Q, tangents=np.ones((5, 3))), "tangents must have 6 rows"),
        (dict(points=Q, end_tangents=np.ones((3, 3))), "end_tangents must have 2 rows"),
        (dict(points=[["a", 1, 2]] * 4), "numeric"),
        (dict(points=Q, degree=0), "positive integer"),
        (dict(points=Q, degree=2.5), "positive integer"),
        (dict(points=Q, parameterisation="Chord"), "valid: ES, CL, Cent"),
        (dict(points=Q, knots="open"), "natural, averaged, uniform"),
        (dict(points=Q, tangent_method="spline"), "circle, bessel"),
        (dict(points=Q, parameterisation="Custom"), "Custom parameterisation needs"),
        (dict(points=Q, parameters=[0, 1, 2, 3, 3, 4]), "strictly increasing"),
    ]


@pytest.mark.parametrize("kwargs,match", bad_inputs())
def test_bad_input_rejected(kwargs, match):
    with pytest.raises(NurbsError, match=match) as info:
        interpolate_curve(**kwargs)
    assert isinstance(info.value, InputError)


def test_method_domain_errors_propagate():
    a = np.linspace(0, np.pi, 5)
    Q = np.c_[np.cos(a), np.sin(a), 0 * a]
    T = np.tile([1.0, 0.0, 0.0], (5, 1))           # tangents far from the data: W2a fails
    with pytest.raises(MethodDomainError, match="W2a fails on segment"):
        interpolate_curve(Q, parameterisation="W2a", tangents=T)


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_periodic_minimum_point_count(degree):
    n = max(3, degree + 1)
    a = np.linspace(0, 2 * np.pi, n, endpoint=False) + 0.1 * np.arange(n) ** 2 / n
    Q = np.c_[np.cos(a), np.sin(a), 0.2 * np.sin(2 * a)]
    curve, b = interpolate_curve(Q, degree=degree, parameterisation="CL", closed=True)
    assert rel_err(curve, b.parameters[1:], np.roll(Q, -1, axis=0)) < 1e-10
    lo, hi = curve.domain
    for k in range(degree):
        assert np.allclose(curve.derivative(lo, k), curve.derivative(hi, k), atol=1e-9)


def test_low_level_parameter_checks():
    Q = spiral(5)
    with pytest.raises(InputError, match="from 0 to 1"):
        interpolate_with_parameters(Q, [0, 1, 2, 3, 4])
    with pytest.raises(InputError, match="strictly increasing"):
        interpolate_with_parameters(Q, [0, 0.5, 0.5, 0.7, 1])
    c = interpolate_with_parameters(Q, np.linspace(0, 1, 5))
    assert rel_err(c, np.linspace(0, 1, 5), Q) < 1e-12


def test_closed_custom_parameters_and_given_knot_vector():
    Q = spiral(8, closed=True)
    u = np.r_[0, np.cumsum(np.arange(1, 9))]                     # 9 values: N + 1
    curve, b = interpolate_curve(Q, parameters=u, closed=True)
    assert np.allclose(b.parameters, u / u[-1])
    assert rel_err(curve, b.parameters[1:], np.roll(Q, -1, axis=0)) < 1e-10
    with pytest.raises(InputError, match="expected 9"):
        interpolate_curve(Q, parameters=u[:-1], closed=True)
    Q = spiral(9)
    _, ref = interpolate_curve(Q, knots="averaged")
    curve, b = interpolate_curve(Q, knots=ref.knots)
    assert b.knot_method == "given" and np.array_equal(curve.knots, ref.knots)
    assert rel_err(curve, b.parameters, Q) < 1e-10


# -- fast paths of the banded systems (performance work; results must not change) -------
def _general_constrained_system(s, degree=3):
    from nurbs_wb.core.banded import BandedSystem
    from nurbs_wb.core.basis import basis_functions, collocation_rows
    from nurbs_wb.core.knots import make_knots
    U = make_knots(s, degree, "natural", True)
    first, coeffs = basis_functions(degree, U, s)
    f_d, c_d = collocation_rows(degree, U, s[[0, -1]], np.array([1, 1]))
    first = np.concatenate([first[:1], f_d[:1], first[1:-1], f_d[1:], first[-1:]])
    coeffs = np.concatenate([coeffs[:1], c_d[:1], coeffs[1:-1], c_d[1:], coeffs[-1:]])
    return BandedSystem(first, coeffs)


@pytest.mark.parametrize("N", [2, 3, 4, 7, 60])
def test_natural_cubic_band_is_the_general_matrix(N):
    from nurbs_wb.core.interpolate import curve_system
    rng = np.random.default_rng(N)
    s = np.concatenate([[0.0], np.cumsum(rng.uniform(0.1, 2.0, N - 1))])
    s /= s[-1]
    s[-1] = 1.0
    fast, _ = curve_system(s)
    general = _general_constrained_system(s)
    assert (fast.kl, fast.ku) == (1, 1) and fast._tri
    assert np.array_equal(fast.to_dense(), general.to_dense())     # bit for bit
    rhs = rng.normal(size=(N + 2, 4))
    assert np.allclose(fast.solve(rhs), np.linalg.solve(general.to_dense(), rhs),
                       rtol=1e-12, atol=1e-12)
    assert np.allclose(fast.matvec(fast.solve(rhs)), rhs, atol=1e-12)


def test_band_from_rows_matches_dense_and_rejects_outside_entries():
    from nurbs_wb.core.banded import BandedSystem
    rng = np.random.default_rng(3)
    n, w = 9, 4
    first = np.clip(np.arange(n) - 1, 0, n - w)
    coeffs = rng.uniform(0.5, 1.0, (n, w)) + 2.0 * (np.arange(w)[None] == 1)
    dense = np.zeros((n, n))
    for i in range(n):
        dense[i, first[i]:first[i] + w] = coeffs[i]
    sys_ = BandedSystem(first, coeffs)
    assert np.array_equal(sys_.to_dense(), dense)
    b = rng.normal(size=n)
    assert np.allclose(sys_.solve(b), np.linalg.solve(dense, b), rtol=1e-10, atol=1e-12)
    bad = first.copy()
    bad[-1] = n - w + 1                       # a non-zero in column n
    with pytest.raises(ValueError):
        BandedSystem(bad, coeffs)
    with pytest.raises(SingularSystemError):
        BandedSystem(first, np.where(np.arange(n)[:, None] == 4, 0.0, coeffs))


def test_unit_responses_of_long_system_equal_full_solve():
    from nurbs_wb.core.interpolate import curve_system
    rng = np.random.default_rng(5)
    for spread in (1.0, 1e-3):
        s = np.concatenate([[0.0], np.cumsum(rng.uniform(spread, 1.0, 4999))])
        s /= s[-1]
        s[-1] = 1.0
        system, _ = curve_system(s)
        n = system.n
        E = np.zeros((n, 2))
        E[1, 0] = E[n - 2, 1] = 1.0
        full = system.solve(E)
        assert system._local_response(1) is not None          # the short-block path ran
        assert np.allclose(system.unit_responses([1, n - 2]), full, rtol=0, atol=1e-16)
        mid = np.zeros((n, 1))
        mid[n // 2] = 1.0
        assert np.allclose(system.unit_responses([n // 2]), system.solve(mid), rtol=0,
                           atol=1e-15)


def test_long_w1_fo_curve_interpolates_and_matches_small_block_basis():
    t = np.linspace(0.0, 40.0, 3000)
    Q = np.c_[np.cos(t), np.sin(t), 0.05 * t + 0.02 * np.sin(5 * t)]
    curve, build = interpolate_curve(Q)
    assert rel_err(curve, build.parameters, Q) < 1e-10
    d = curve.derivative(np.array([0.0, 1.0]), 1)
    assert np.allclose(d, build.end_derivatives, rtol=1e-10, atol=1e-12)
    # FO (3.31): the second derivative is orthogonal to the tangent at both ends
    d2 = curve.derivative(np.array([0.0, 1.0]), 2)
    T = build.tangents[[0, -1]]
    assert np.all(np.abs(np.einsum("ij,ij->i", d2, T)) <= 1e-8 * np.abs(d2).max())


def test_drop_repeated_points_names_them_from_1():
    pts, warnings = drop_repeated_points([(0, 0), (0, 0), (1, 0), (1, 0), (1, 0), (2, 1)])
    assert len(pts) == 3
    assert warnings == ["points 2, 4, 5 repeat the point before them and were dropped"]
    assert drop_repeated_points([(0, 0), (1, 0)])[1] == []
    with pytest.raises(InputError, match="all 3 points coincide"):
        drop_repeated_points([(1, 1), (1, 1), (1, 1)])

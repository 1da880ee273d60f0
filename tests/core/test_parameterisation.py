"""Parameterisations (docs/methods.md#parameterisations): reference a/c, b/c table, W1 check
values, CO, CA, caps."""
import numpy as np
import pytest

from nurbs_wb.core.parameterisation import (
    PARAMETERISATIONS, SEGMENT_METHODS, ca_arc_lengths, parameterise, segment_magnitudes,
    w1_root)
from nurbs_wb.errors import InputError, MethodDomainError, NurbsError


def config(theta, phi, rho):
    """Chord = x axis, c = 1 -> (c, x, y, z) (docs/methods.md#param-reference-values)."""
    th, ph, rh = np.radians([theta, phi, rho])
    t0 = np.array([np.cos(th), np.sin(th), 0.0])
    t1 = np.array([np.cos(ph), -np.sin(ph), 0.0])
    R = np.array([[1, 0, 0], [0, np.cos(rh), -np.sin(rh)], [0, np.sin(rh), np.cos(rh)]])
    t1 = R @ t1
    return 1.0, t0[0], t1[0], float(t0 @ t1)


W_VARIANTS = ("W0", "W0RP", "W0RC", "W1", "W2a", "W2b", "W2c")
TABLE = {  # reference a/c, b/c values (docs/methods.md#param-reference-values)
    (20, 40, 0): ["1.197090/0.849794", "1.197090/0.849794", "1.019173/1.057270",
                  "1.119956/0.973440", "0.975587/1.196735", "1.064178/1.305407",
                  "0.975587/1.196735"],
    (20, 40, 180): ["1.116022/0.624708", "1.197090/0.849794", "1.019173/1.057270",
                    "1.119956/0.973440", "1.211328/1.485914", "1.064178/1.305407",
                    "0.975587/1.196735"],
    (20, 40, 90): ["1.144187/0.737247", "1.197090/0.849794", "1.019173/1.057270",
                   "1.119956/0.973440", "1.064178/1.305407", "1.064178/1.305407",
                   "0.975587/1.196735"],
    (30, 30, 0): ["1.039230", "1.039230", "1.039230", "1.046007", "1.051408", "1.154701",
                  "1.051408"],
    (70, 20, 0): ["0.750000/1.409539", "0.632385/1.354633", "1.000000/1.019173",
                  "0.880454/1.303406", "2.339044/0.851342", "2.000000/1.064178",
                  "1.707791/0.908697"],
}


@pytest.mark.parametrize("cfg", sorted(TABLE))
@pytest.mark.parametrize("col", range(7))
def test_reference_table(cfg, col):
    method = W_VARIANTS[col]
    expect = [float(v) for v in TABLE[cfg][col].split("/")]
    if len(expect) == 1:
        expect *= 2
    a, b = segment_magnitudes(method, *config(*cfg))
    assert abs(float(a) - expect[0]) < 1e-6 and abs(float(b) - expect[1]) < 1e-6


@pytest.mark.parametrize("theta,phi,a_ref,b_ref", [
    (0, 0, 1.0, 1.0), (30, 30, 1.046007, 1.046007), (60, 60, 1.186141, 1.186141),
    (45, 10, 0.926199, 1.159775), (80, 20, 0.849116, 1.361085)])
def test_w1_check_values(theta, phi, a_ref, b_ref):
    a, b = segment_magnitudes("W1", *config(theta, phi, 0))
    assert abs(float(a) - a_ref) < 1e-6 and abs(float(b) - b_ref) < 1e-6


def test_w1_root_solves_both_equations_vectorised():
    rng = np.random.default_rng(0)
    th = rng.uniform(0, np.radians(89), 2000)
    ph = rng.uniform(0, np.radians(89), 2000)
    c = rng.uniform(0.1, 10, 2000)
    x, y = np.cos(th), np.cos(ph)
    a, b = segment_magnitudes("W1", c, x, y, np.zeros_like(x))
    assert np.all((a > 0) & (a < np.sqrt(2) * c) & (b > 0))
    # (3.22)-(3.23): 2c^2 - a^2 - c b y = 0, 2c^2 - b^2 - c a x = 0
    assert np.abs(2 * c**2 - a**2 - c * b * y).max() < 1e-12 * (c**2).max()
    assert np.abs(2 * c**2 - b**2 - c * a * x).max() < 1e-12 * (c**2).max()
    # vectorised result equals the scalar one
    for k in (0, 7, 1999):
        assert abs(w1_root(x[k], y[k]) - a[k] / c[k]) < 1e-14


def test_w1_independent_of_z():
    a1 = segment_magnitudes("W1", *config(20, 40, 0))
    a2 = segment_magnitudes("W1", *config(20, 40, 137))
    assert np.allclose(a1, a2, atol=1e-14)


def test_caps_at_60_degrees():
    # beyond 60 deg the capped methods no longer change with theta
    for m in ("W0RP", "W0RC", "W2c", "W2b"):
        assert np.allclose(segment_magnitudes(m, *config(65, 20, 0)),
                           segment_magnitudes(m, *config(80, 20, 0)))
        assert not np.allclose(segment_magnitudes(m, *config(50, 20, 0)),
                               segment_magnitudes(m, *config(59, 20, 0)))
    # W0 clamps x, y but keeps z: changing theta past 60 deg still changes z
    assert not np.allclose(segment_magnitudes("W0", *config(65, 20, 0)),
                           segment_magnitudes("W0", *config(80, 20, 0)))
    # W1 and W2a have no cap
    for m in ("W1", "W2a"):
        assert not np.allclose(segment_magnitudes(m, *config(65, 20, 0)),
                               segment_magnitudes(m, *config(80, 20, 0)))


def test_w2a_no_real_solution_raises_naming_segment():
    # equal tangents at 45 deg: x = y = 0.707 < 0.8 and z = 1 -> radicand < 0
    c, x, y, z = config(45, -45, 0)
    with pytest.raises(MethodDomainError, match="W2a fails on segment 1"):
        segment_magnitudes("W2a", [c, 1.0], [x, 0.9], [y, 0.9], [z, 1.0])
    # W2b, W2c and W1 handle the same segment
    for m in ("W2b", "W2c", "W1"):
        a, b = segment_magnitudes(m, c, x, y, z)
        assert a > 0 and b > 0


def test_w1_rejects_backward_tangent():
    with pytest.raises(MethodDomainError, match="W1"):
        segment_magnitudes("W1", 1.0, 0.9, -0.1, 0.0)


def test_unknown_segment_method():
    with pytest.raises(InputError, match="W1"):
        segment_magnitudes("CL", 1.0, 1.0, 1.0, 1.0)


def circle_points(angles):
    a = np.asarray(angles, dtype=float)
    return np.c_[np.cos(a), np.sin(a), 0 * a], np.c_[-np.sin(a), np.cos(a), 0 * a]


CASE2 = np.pi * (np.exp(np.arange(6) / 5) - 1) / (np.e - 1)   # thesis (4.12)


def test_point_only_formulas():
    rng = np.random.default_rng(1)
    Q = np.cumsum(rng.uniform(0.1, 2, (9, 3)), axis=0)
    c = np.linalg.norm(np.diff(Q, axis=0), axis=1)
    es = np.linspace(0, 1, 9)
    cl = np.r_[0, np.cumsum(c)] / c.sum()
    ce = np.r_[0, np.cumsum(np.sqrt(c))] / np.sqrt(c).sum()
    assert np.allclose(parameterise(Q, parameterisation="ES").parameters, es)
    assert np.allclose(parameterise(Q, parameterisation="CL").parameters, cl)
    assert np.allclose(parameterise(Q, parameterisation="Cent").parameters, ce)
    assert np.allclose(parameterise(Q, parameterisation="Geom").parameters, np.cbrt(es * cl * ce))
    harm = parameterise(Q, parameterisation="Harm").parameters
    assert harm[0] == 0 and np.allclose(harm[1:], 3 / (1 / es[1:] + 1 / cl[1:] + 1 / ce[1:]))


def test_ca_exact_on_circle_and_guarded_on_lines():
    Q, _ = circle_points(CASE2)
    assert np.allclose(ca_arc_lengths(Q), np.diff(CASE2), atol=1e-13)
    assert np.allclose(parameterise(Q, parameterisation="CA").parameters, CASE2 / np.pi, atol=1e-13)
    # collinear data: l_k = c_k, i.e. CA = CL
    L = np.c_[np.array([0, 1, 3, 3.5, 6.0]), np.zeros(5), np.zeros(5)]
    assert np.allclose(parameterise(L, parameterisation="CA").parameters, parameterise(L, parameterisation="CL").parameters)
    # a nearly straight triple (angle below delta = 0.0002 rad) is guarded too
    bent = L.copy()
    bent[2, 1] = 1e-5
    assert np.allclose(parameterise(bent, parameterisation="CA").parameters, parameterise(bent, parameterisation="CL").parameters)


def test_co_on_circle():
    Q, T = circle_points(np.linspace(0, np.pi, 6))
    assert np.allclose(parameterise(Q, parameterisation="CO").parameters, np.linspace(0, 1, 6), atol=1e-14)
    Q, T = circle_points(CASE2)          # uneven spacing: CO = W0 with exact tangents
    co = parameterise(Q, parameterisation="CO", tangents=T)
    w0 = parameterise(Q, parameterisation="W0", tangents=T)
    assert np.allclose(co.parameters, w0.parameters, atol=1e-13)
    assert np.allclose([co.tau0, co.tau1], [w0.tau0, w0.tau1], atol=1e-12)


def test_co_domain_error():
    # d_2 . e_1 = 0 at the second point (a 135 deg turn): unstable (Table 3.2)
    Q = np.array([[0, 0, 0], [1, 0, 0], [0.5, 0.5, 0], [0, 2, 0.0]])
    with pytest.raises(MethodDomainError, match="CO is unstable at point 2"):
        parameterise(Q, parameterisation="CO")


def test_segment_methods_params_and_own_magnitudes():
    Q, T = circle_points(CASE2)
    for m in SEGMENT_METHODS:
        r = parameterise(Q, parameterisation=m, tangents=T)
        d = np.diff(r.parameters)
        assert r.parameters[0] == 0 and r.parameters[-1] == 1 and np.all(d > 0)
        # C1 rule (3.2): a_k / Delta_k = b_{k-1} / Delta_{k-1}
        assert np.allclose(r.a[1:] / d[1:], r.b[:-1] / d[:-1])
        assert r.tau0 == pytest.approx(r.a[0] / d[0]) and r.tau1 == pytest.approx(r.b[-1] / d[-1])
    fs = parameterise(Q, parameterisation="FSimp", tangents=T)
    assert np.allclose(fs.parameters, parameterise(Q, parameterisation="CL").parameters)
    c = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    assert fs.tau0 == pytest.approx(1.2 * c) and fs.tau1 == pytest.approx(1.2 * c)


def test_closed_parameterisations():
    Q, T = circle_points(np.linspace(0, 2 * np.pi, 8, endpoint=False))
    for m in PARAMETERISATIONS:
        if m == "Custom":
            continue
        r = parameterise(Q, parameterisation=m, tangents=T, closed=True)
        assert r.parameters.shape == (9,)
        assert np.allclose(r.parameters, np.linspace(0, 1, 9), atol=1e-13), m
    R = np.array([[0, 0, 0], [2, 0, 0], [2, 1, 0], [0, 1, 0.0]])
    assert np.allclose(parameterise(R, parameterisation="CL", closed=True).parameters, [0, 1 / 3, 1 / 2, 5 / 6, 1])


def test_custom_and_errors():
    Q = np.eye(3)
    assert np.allclose(parameterise(Q, parameterisation="Custom", parameters=[2, 3, 6]).parameters, [0, 0.25, 1])
    with pytest.raises(InputError):
        parameterise(Q, parameterisation="Custom")
    with pytest.raises(InputError, match="strictly increasing"):
        parameterise(Q, parameterisation="Custom", parameters=[0, 0, 1])
    with pytest.raises(InputError, match="expected 3"):
        parameterise(Q, parameterisation="Custom", parameters=[0, 1])
    with pytest.raises(InputError, match="valid: ES, CL"):
        parameterise(Q, parameterisation="Chord")
    with pytest.raises(NurbsError, match="tangent"):
        parameterise(Q, parameterisation="W1")


# ------------------------------------------------------------------ tangents
from nurbs_wb.core.tangents import (TANGENT_METHODS, estimate_tangents,  # noqa: E402
                                    estimate_tangents_with_warnings)


def tilted(P):
    R = np.linalg.qr(np.random.default_rng(3).normal(size=(3, 3)))[0]
    return P @ R.T, R


def test_circle_tangents_exact_on_circle_including_ends():
    Q, T = circle_points(CASE2)
    Qt, R = tilted(Q)
    assert np.allclose(estimate_tangents(Qt, tangent_method="circle"), T @ R.T, atol=1e-13)
    a = np.sort(np.random.default_rng(4).uniform(0, 2 * np.pi, 9))
    Q, T = circle_points(a)
    assert np.allclose(estimate_tangents(Q, tangent_method="circle", closed=True), T, atol=1e-13)
    assert np.allclose(estimate_tangents(Q, tangent_method="bessel", closed=True), T, atol=0.1)


def test_tangents_on_lines_and_degenerate_data():
    L = np.c_[[0, 1, 3, 3.5, 6.0], np.zeros(5), np.zeros(5)]
    for m in TANGENT_METHODS:
        assert np.allclose(estimate_tangents(L, tangent_method=m), [[1, 0, 0]] * 5)
        assert np.allclose(estimate_tangents(L[:2], tangent_method=m), [[1, 0, 0]] * 2)
    hairpin = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 0.0], [0, 1, 0]])
    t, w = estimate_tangents_with_warnings(hairpin[:3], tangent_method="circle")
    assert np.all(np.isfinite(t)) and np.allclose(np.linalg.norm(t, axis=1), 1)
    assert w and "point 2" in w[0]           # the second point, counting from 1
    with pytest.raises(InputError, match="circle, bessel"):
        estimate_tangents(L, tangent_method="spline")


def test_co_own_uses_end_circles_only():
    Q = np.c_[np.linspace(0, 3, 9), np.sin(np.linspace(0, 3, 9)), np.zeros(9)]
    r1 = parameterise(Q, parameterisation="CO")
    r2 = parameterise(Q, parameterisation="CO", tangents=estimate_tangents(Q, tangent_method="circle"))
    assert (r1.tau0, r1.tau1) == pytest.approx((r2.tau0, r2.tau1), rel=1e-14)


# -- stacks of curves (one vectorised call; used by the surface code) -------------------
def _wavy_stack(B=4, N=9):
    t = np.linspace(0.0, 2.0, N)
    return np.array([np.c_[np.cos(t + 0.1 * b), np.sin(t) * (1 + 0.05 * b), 0.1 * t * b]
                     for b in range(B)])


@pytest.mark.parametrize("method", ["circle", "bessel"])
@pytest.mark.parametrize("closed", [False, True])
def test_tangents_of_a_stack_equal_curve_by_curve(method, closed):
    G = _wavy_stack()
    G[2, 4] = G[2, 2]                       # curve 2 doubles back at point 3
    T, w = estimate_tangents_with_warnings(G, tangent_method=method, closed=closed,
                                          label="row")
    assert T.shape == G.shape
    for b in range(len(G)):
        Tb, wb = estimate_tangents_with_warnings(G[b], tangent_method=method, closed=closed)
        assert np.allclose(T[b], Tb, rtol=0, atol=1e-15)
        assert ["row %d: %s" % (b + 1, x) for x in wb] == \
            [x for x in w if x.startswith("row %d:" % (b + 1))]
    assert any(x.startswith("row 3: tangent undefined") for x in w)     # counting from 1


def test_parameterise_a_stack_equals_curve_by_curve():
    from nurbs_wb.core.parameterisation import PARAMETERISATIONS
    G = _wavy_stack()
    T = estimate_tangents(G, tangent_method="circle")
    for method in PARAMETERISATIONS:
        if method == "Custom":
            continue
        rs = parameterise(G, parameterisation=method, tangents=T)
        assert rs.parameters.shape == G.shape[:2]
        for b in range(len(G)):
            r = parameterise(G[b], parameterisation=method, tangents=T[b])
            assert np.allclose(rs.parameters[b], r.parameters, rtol=0, atol=1e-15), method
            if r.tau0 is not None:
                assert np.isclose(rs.tau0[b], r.tau0, rtol=1e-13)
                assert np.isclose(rs.tau1[b], r.tau1, rtol=1e-13)


def test_domain_error_in_a_stack_names_curve_and_segment():
    G = _wavy_stack()
    T = estimate_tangents(G, tangent_method="circle")
    T[0, 4] = -T[0, 4]                       # phi > 90 deg on curve 1, segment 4 (from 1)
    with pytest.raises(MethodDomainError, match="curve 1, segment 4"):
        parameterise(G, parameterisation="W1", tangents=T)


def test_w1_plain_newton_and_bracketed_roots_agree():
    from nurbs_wb.core.parameterisation import _w1_bracketed, _w1_newton, w1_root
    rng = np.random.default_rng(2)
    x = np.cos(rng.uniform(0.0, 1.2, 5000))
    y = np.cos(rng.uniform(0.0, 1.2, 5000))
    xy2, const = x * y * y, 4.0 - 2.0 * y * y
    a_newton, a_bracket = _w1_newton(xy2, const), _w1_bracketed(xy2, const)
    assert a_newton is not None
    assert np.allclose(a_newton, a_bracket, rtol=0, atol=4e-15)
    a = w1_root(x, y)
    g = a ** 4 - 4 * a ** 2 + a * x * y * y + 4 - 2 * y * y      # (3.24), c = 1
    assert np.abs(g).max() < 1e-13 and np.all((a > 0) & (a < np.sqrt(2)))
    # wide angles (theta up to 144 deg): the bracketed fallback must give the root too
    x = np.cos(rng.uniform(0.0, 0.8 * np.pi, 5000))
    y = np.cos(rng.uniform(0.0, 0.49 * np.pi, 5000))
    a = w1_root(x, y)
    g = a ** 4 - 4 * a ** 2 + a * x * y * y + 4 - 2 * y * y
    assert np.abs(g).max() < 1e-12 and np.all((a > 0) & (a < np.sqrt(2)))


def test_ca_arc_lengths_finite_where_the_data_return_to_a_point():
    from nurbs_wb.core.parameterisation import ca_arc_lengths
    Q = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0.5, 0], [1, 0, 0], [0, 1, 0]])  # Q3 = Q1
    arc = ca_arc_lengths(Q)
    assert np.all(np.isfinite(arc)) and np.all(arc > 0)
    assert np.isclose(arc[1], np.linalg.norm(Q[2] - Q[1]))    # guarded span: the chord

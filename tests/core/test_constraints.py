"""End conditions (free, tangent, tangent + curvature) and point constraints
(docs/methods.md#constraints): knots, exact reproduction, constraints honoured, magnitudes."""
import numpy as np
import pytest

from nurbs_wb.core import constraints as C
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core.magnitudes import end_second_derivative_rows  # noqa: F401
from nurbs_wb.errors import InputError, SingularSystemError


def spiral(n=11):
    a = np.linspace(0, 1.6 * np.pi, n)
    r = 1 + 0.1 * a
    return np.c_[r * np.cos(a), r * np.sin(a), 0.2 * np.sin(a)]


@pytest.mark.parametrize("n", [5, 8, 13])
@pytest.mark.parametrize("degree", [2, 3, 4, 5, 6, 7])
@pytest.mark.parametrize("rule", ["natural", "averaged", "uniform"])
def test_one_row_per_end_and_none_are_the_thesis_knots(n, degree, rule):
    rng = np.random.default_rng(n + degree)
    s = np.r_[0.0, np.sort(rng.random(n - 2)), 1.0]
    for constrained in (True, False):
        orders = np.zeros(n, int)
        orders[[0, -1]] = int(constrained)
        try:
            want = make_knots(s, degree, rule, constrained)
        except (InputError, SingularSystemError) as exc:
            with pytest.raises(type(exc)):
                C.constrained_knots(s, degree, orders, rule)
            continue
        np.testing.assert_array_equal(C.constrained_knots(s, degree, orders, rule), want)


def test_each_row_adds_one_knot_and_coincidences_are_spread():
    s = np.linspace(0, 1, 6)
    U = C.constrained_knots(s, 3, [2, 0, 1, 1, 0, 2], "natural")
    inner = U[4:-4]
    assert len(inner) == 6 + 6 - 4 and np.all(np.diff(inner) > 0)
    assert np.all((inner > 0) & (inner < 1))
    # two rows at s_2 = 0.4 spread to its thirds; the extra start knot in the first span
    assert np.allclose(inner[:4], [0.1, 0.2, 0.4 - 0.2 / 3, 0.4 + 0.2 / 3])


def cubic_with_normal_end_curvature(a=3.0):
    """C(u) = (u, a (u^2/2 - u^3/3), 0): C'(0) = C'(1) = (1, 0, 0), C'' orthogonal to C' at
    both ends, curvature vectors (0, a, 0) and (0, -a, 0)."""
    return lambda u: np.c_[u, a * (u ** 2 / 2 - u ** 3 / 3), 0 * u]


@pytest.mark.parametrize("knots", ["natural", "averaged", "uniform"])
def test_g2_ends_reproduce_a_cubic_with_known_end_curvature(knots):
    f, a = cubic_with_normal_end_curvature(), 3.0
    Q = f(np.linspace(0, 1, 9))
    start = C.EndCondition(2, tangent=[1, 0, 0], magnitude=1.0, curvature=[0, a, 0])
    end = C.EndCondition(2, tangent=[1, 0, 0], magnitude=1.0, curvature=[0, -a, 0])
    curve, rec = interpolate_curve(Q, parameterisation="ES", knots=knots,
                                   start_condition=start, end_condition=end)
    u = np.linspace(0, 1, 301)
    assert np.abs(curve.evaluate(u) - f(u)).max() < 1e-12
    assert curve.n_poles == len(Q) + 4 and rec.constraints.start.order == 2
    assert rec.tau0 == rec.tau1 == 1.0 and rec.magnitudes == "Custom"


def test_g2_ends_reproduce_a_quintic_in_3d():
    """A quintic with C'' orthogonal to C' at both ends is reproduced by degree 5."""
    def f(u):
        return np.c_[u, u ** 2 * (1 - u) ** 2 * (1 + u), 0.5 * u ** 3 * (1 - u) ** 2 + u ** 2 / 2
                     - u ** 3 / 3]
    u = np.linspace(0, 1, 11)
    jet = {}
    for t in (0.0, 1.0):                       # exact derivatives of the polynomial
        c = np.polynomial.polynomial
        comps = [np.array([0, 1.0]), c.polymul(c.polymul([0, 0, 1], c.polypow([1, -1], 2)),
                                               [1, 1]),
                 c.polyadd(0.5 * c.polymul([0, 0, 0, 1], c.polypow([1, -1], 2)),
                           [0, 0, 0.5, -1 / 3])]
        d1 = np.array([c.polyval(t, c.polyder(p)) for p in comps])
        d2 = np.array([c.polyval(t, c.polyder(p, 2)) for p in comps])
        jet[t] = (d1, d2)
    assert abs(jet[0.0][0] @ jet[0.0][1]) < 1e-14 and abs(jet[1.0][0] @ jet[1.0][1]) < 1e-14
    conds = [C.EndCondition(2, jet[t][0], float(np.linalg.norm(jet[t][0])),
                            jet[t][1] / float(jet[t][0] @ jet[t][0])) for t in (0.0, 1.0)]
    curve, _ = interpolate_curve(f(u), degree=5, parameterisation="ES", start_condition=conds[0],
                                 end_condition=conds[1])
    uu = np.linspace(0, 1, 301)
    assert np.abs(curve.evaluate(uu) - f(uu)).max() < 1e-12


def _rel(a, b):
    return np.abs(np.asarray(a) - np.asarray(b)).max() / max(np.abs(b).max(), 1e-300)


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
@pytest.mark.parametrize("knots", ["natural", "averaged"])
@pytest.mark.parametrize("method", ["W1", "CL", "CA"])
def test_interior_tangents_and_curvatures_are_honoured(degree, knots, method):
    Q = spiral(12)
    pcs = [(3, [0, 1, 0.2]), (4, [-1, 0.5, 0], 2.5), (7, [0.2, -1, 0], None, [1.0, 0.1, 0]),
           (8, [0.5, -1, 0.1])]
    curve, rec = interpolate_curve(Q, degree=degree, knots=knots, parameterisation=method,
                                   point_constraints=pcs)
    s = rec.parameters
    d = curve.derivatives(s, 2)
    assert _rel(d[:, 0], Q) < 1e-12
    assert len(rec.constraints.points) == 4
    for pc in rec.constraints.points:
        assert _rel(d[pc.index, 1], pc.magnitude * pc.tangent) < 1e-12
        if pc.curvature is not None:
            assert _rel(d[pc.index, 2], pc.magnitude ** 2 * pc.curvature) < 1e-12
            assert abs(pc.curvature @ pc.tangent) < 1e-14
    assert rec.constraints.points[1].magnitude == 2.5
    # the knots keep the curve C^(p-1): derivative p-1 continuous at every interior knot
    inner = np.unique(curve.knots[degree + 1:-degree - 1])
    left = curve.derivatives(inner - 1e-13, degree - 1)[:, -1]
    right = curve.derivatives(inner + 1e-13, degree - 1)[:, -1]
    assert np.abs(left - right).max() < 1e-6 * np.abs(left).max()


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
def test_closed_curves_take_point_constraints(degree):
    k = np.arange(12)
    t = 2 * np.pi * k / 12 + 0.1 * np.sin(k)
    Q = np.c_[5 * np.cos(t), 2 * np.sin(t), 0.3 * np.sin(2 * t)]
    pcs = [(0, [0, 1, 0]), (5, [-1, -0.2, 0], None, [0.1, -0.3, 0]), (9, [0.5, -1, 0], 4.0)]
    curve, rec = interpolate_curve(Q, closed=True, degree=degree, point_constraints=pcs)
    s = rec.parameters[:-1].copy()
    s[s < curve.domain[0]] += 1.0
    d = curve.derivatives(s, 2)
    assert _rel(d[:, 0], Q) < 1e-12
    for pc in rec.constraints.points:
        assert _rel(d[pc.index, 1], pc.magnitude * pc.tangent) < 1e-12
        if pc.curvature is not None:
            assert _rel(d[pc.index, 2], pc.magnitude ** 2 * pc.curvature) < 1e-12
    a = curve.domain[0]
    d0, d1 = (curve.derivatives(np.array([x]), degree - 1)[0] for x in (a, a + 1.0))
    assert np.abs(d0 - d1).max() < 1e-10 * np.abs(d0).max()


def test_interior_magnitudes_are_the_w_familys_own_or_the_chord_speed():
    Q = spiral(10)
    _, plain = interpolate_curve(Q, parameterisation="W1")
    t = plain.tangents[4]
    turned = [t[0] * np.cos(0.2) - t[1] * np.sin(0.2), t[0] * np.sin(0.2) + t[1] * np.cos(0.2),
              t[2]]
    _, w1 = interpolate_curve(Q, parameterisation="W1", point_constraints=[(4, turned)])
    # the imposed tangent changes a_4, b_3; the magnitude is a_4 / Delta_4 = b_3 / Delta_3
    from nurbs_wb.core.parameterisation import parameterise
    T = w1.tangents
    res = parameterise(Q, parameterisation="W1", tangents=T)
    d = np.diff(res.parameters)
    tau = w1.constraints.points[0].magnitude
    assert abs(tau - res.a[4] / d[4]) < 1e-12 * tau and abs(tau - res.b[3] / d[3]) < 1e-12 * tau
    _, cl = interpolate_curve(Q, parameterisation="CL", point_constraints=[(4, [0, 1, 0])])
    total = np.linalg.norm(np.diff(Q, axis=0), axis=1).sum()
    assert abs(cl.constraints.points[0].magnitude - total) < 1e-12 * total   # TCL for CL


def test_plain_conditions_give_the_thesis_curves_exactly():
    Q = spiral()
    for kw, plain in (({}, {}), (dict(start_condition="tangent", end_condition="tangent"), {}),
                      (dict(start_condition="free", end_condition="free"),
                       dict(constrained=False))):
        a, ra = interpolate_curve(Q, **kw)
        b, rb = interpolate_curve(Q, **plain)
        np.testing.assert_array_equal(a.poles, b.poles)
        assert ra.constraints is None


@pytest.mark.parametrize("mag", ["FO", "TCL", "Own", "FSimp", "TAL"])
def test_curvature_ends_keep_the_tangent_curves_magnitudes(mag):
    Q = spiral()
    _, g1 = interpolate_curve(Q, magnitudes=mag)
    curve, g2 = interpolate_curve(Q, magnitudes=mag, start_condition="curvature",
                                  end_condition="curvature")
    assert abs(g2.tau0 - g1.tau0) < 1e-12 * g1.tau0 and abs(g2.tau1 - g1.tau1) < 1e-12 * g1.tau1
    d = curve.derivatives(np.array([0.0, 1.0]), 2)
    for end, c in ((0, g2.constraints.start), (1, g2.constraints.end)):
        assert abs(d[end, 2] @ c.tangent) < 1e-12 * np.linalg.norm(d[end, 2])  # C''.t = 0
        assert _rel(d[end, 2], c.magnitude ** 2 * c.curvature) < 1e-12


def test_estimated_end_curvature_is_the_circle_through_three_points():
    a = np.linspace(0.2, 2.0, 8)
    Q = np.c_[3 * np.cos(a), 3 * np.sin(a), 0 * a]
    curve, rec = interpolate_curve(Q, start_condition="curvature", end_condition="curvature")
    for c in (rec.constraints.start, rec.constraints.end):
        assert abs(np.linalg.norm(c.curvature) - 1 / 3.0) < 1e-12
    assert abs(curve.curvature(0.0) - 1 / 3.0) < 1e-12 and abs(curve.curvature(1.0) - 1 / 3) < 1e-12


@pytest.mark.parametrize("ends", [("free", "tangent"), ("tangent", "free"),
                                  ("free", "curvature"), ("curvature", "free")])
def test_fo_next_to_a_free_end_forces_orthogonality_at_the_other(ends):
    Q = spiral()
    curve, rec = interpolate_curve(Q, start_condition=ends[0], end_condition=ends[1])
    assert (rec.tau0 is None) == (ends[0] == "free") and (rec.tau1 is None) == (ends[1] == "free")
    k = 0 if ends[0] != "free" else 1
    g1, _ = interpolate_curve(Q, start_condition=ends[0].replace("curvature", "tangent"),
                              end_condition=ends[1].replace("curvature", "tangent"))
    d2 = g1.derivatives(np.array([float(k)]), 2)[0]
    t = (rec.constraints.start if k == 0 else rec.constraints.end).tangent
    assert abs(d2[2] @ t) < 1e-10 * np.linalg.norm(d2[2])
    assert curve.n_poles == len(Q) + (2 if "curvature" in ends else 1)


def test_typed_curvature_loses_its_tangential_part_with_a_warning():
    Q = spiral()
    _, rec = interpolate_curve(Q, start_condition=C.EndCondition(2, [1, 0, 0], None, [1, 1, 0]))
    assert np.allclose(rec.constraints.start.curvature, [0, 1, 0])
    assert any("along the tangent" in w for w in rec.warnings)


@pytest.mark.parametrize("kw, message", [
    (dict(start_condition=C.EndCondition(2, [0, 0, 0], None, [0, 1, 0])), "curvature needs"),
    (dict(start_condition="curvature", degree=1), "degree >= 2"),
    (dict(start_condition="sideways"), "unknown start condition"),
    (dict(point_constraints=[(0, [1, 0, 0])]), "end conditions"),
    (dict(point_constraints=[(3, [1, 0, 0]), (3, [0, 1, 0])]), "two constraints"),
    (dict(point_constraints=[(30, [1, 0, 0])]), "not a data point"),
    (dict(point_constraints=[(3, [0, 0, 0])]), "zero"),
    (dict(point_constraints=[(3, [1, 0, 0], -1.0)]), "positive"),
    (dict(closed=True, start_condition="tangent"), "no ends"),
])
def test_bad_conditions_are_refused_with_a_message(kw, message):
    with pytest.raises(InputError, match=message):
        interpolate_curve(spiral(), **kw)


def test_hermite_interpolant_is_usable_on_its_own():
    """The function set for direct editing: change one magnitude, rebuild."""
    Q = spiral(8)
    s = np.linspace(0, 1, 8)
    t = np.array([0.0, 1.0, 0.0])
    for tau in (1.0, 3.0):
        curve, U = C.hermite_interpolant(Q, s, {(3, 1): tau * t}, degree=3)
        assert _rel(curve.derivative(s[3]), tau * t) < 1e-12
        assert len(U) == len(Q) + 1 + 4
    with pytest.raises(InputError, match="none of order 1"):
        C.hermite_interpolant(Q, s, {(3, 2): t})


def test_curvature_rows_on_many_points_are_scaled_not_singular():
    """With 50 000 points a curvature row's coefficients are ~1e9 times a point row's; the
    rows are scaled before the pivot test (it used to call such a system singular).  C''
    evaluates pole differences of ~1e-5 of the poles (Delta^2 ~ 4e-10), so 1e-8 is the
    honest round-off bound here (1e-12 at modelling sizes, the tests above)."""
    a = np.linspace(0, 40 * np.pi, 50000)
    Q = np.c_[np.cos(a) * (1 + 0.1 * a), np.sin(a) * (1 + 0.1 * a), 0.1 * a]
    curve, rec = interpolate_curve(Q, parameterisation="CL", start_condition="curvature",
                                   end_condition="curvature",
                                   point_constraints=[(20000, (0.0, 1.0, 0.0))])
    d = curve.derivatives(np.array([0.0, 1.0]), 2)
    for end, c in ((0, rec.constraints.start), (1, rec.constraints.end)):
        assert _rel(d[end, 1], c.magnitude * c.tangent) < 1e-12
        assert _rel(d[end, 2], c.magnitude ** 2 * c.curvature) < 1e-8
    assert _rel(curve.evaluate(rec.parameters), Q) < 1e-12

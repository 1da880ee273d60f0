"""GCS (thesis §4.2, docs/methods.md#gcs) and the curve sources of nurbs_wb.core.curve_source."""
import mpmath as mp
import numpy as np
import pytest
from scipy.integrate import quad

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.curve_source import AnalyticCurve, CircleArc, PointString, SplineSource
from nurbs_wb.core.gcs import GCS
from nurbs_wb.errors import InputError

TABLE_5_1 = (1.393465, -0.952602, 0.000002, 20.587628)
TABLE_5_2 = (24.0, -0.58, 0.16, -0.65)
CASE_4 = (10.0, 2.0, 0.4, -0.4)
SPIRALS = [TABLE_5_1, TABLE_5_2, CASE_4, (3.141, 1.0, 1.0, 0.3), (3.141, 0.0, 1.0, 2.0)]


def _theta_mp(S, r, k0, k1):
    S, r, k0, k1 = (mp.mpf(v) for v in (S, r, k0, k1))
    if r == 0:
        return lambda x: ((k1 - k0) * x ** 2 / 2 + k0 * S * x) / S
    return lambda x: S / r ** 2 * ((1 + r) * (k0 - k1) * mp.log(1 + r * x / S)
                                    + r * ((1 + r) * k1 - k0) * x / S)


@pytest.mark.parametrize("p", SPIRALS)
def test_theta_is_integral_of_kappa(p):
    g = GCS(*p)
    for x in np.linspace(0, g.S, 5)[1:]:
        ref, _ = quad(lambda s: float(g.kappa(s)), 0, x, epsabs=1e-13, epsrel=1e-13, limit=200)
        assert abs(float(g.theta(x)) - ref) < 1e-11


@pytest.mark.parametrize("p", SPIRALS)
def test_positions_match_high_precision_reference(p):
    mp.mp.dps = 20
    g = GCS(*p)
    th = _theta_mp(*p)
    xs = np.array([0.13, 0.5, 0.77, 1.0]) * g.S
    pts = g.point_at_length(xs)
    for x, q in zip(xs, pts):
        X = mp.quad(lambda s: mp.cos(th(s)), [0, x])
        Y = mp.quad(lambda s: mp.sin(th(s)), [0, x])
        assert abs(float(X) - q[0]) < 1e-12 and abs(float(Y) - q[1]) < 1e-12
    assert np.allclose(g.point_at_length(0.0), 0.0)


def test_small_r_is_continuous_with_r_zero():
    a, b = GCS(3.141, 0.0, 1.0, 0.3), GCS(3.141, 1e-9, 1.0, 0.3)
    xs = np.linspace(0, 3.141, 9)
    assert np.allclose(a.theta(xs), b.theta(xs), atol=1e-8)


def test_winding_angles_of_the_chapter5_spirals():
    assert np.degrees(GCS(*TABLE_5_1).winding()) == pytest.approx(180.0, abs=1e-3)
    g = GCS(*TABLE_5_2)
    assert g.inflection_length() == pytest.approx(8.868, abs=1e-3)
    assert np.degrees(g.section_windings_signed()) == pytest.approx([43.9, -223.7], abs=0.05)
    g = GCS(*CASE_4)
    assert g.inflection_length() == pytest.approx(2.5)
    assert np.degrees(g.winding()) == pytest.approx(-80.69, abs=0.005)
    assert np.degrees(g.total_winding) == pytest.approx(24.797 + 105.488, abs=0.005)


@pytest.mark.parametrize("k1,deg", [(0.3, 102.65), (0.5, 124.74), (1.0, 179.97)])
def test_table_5_3_windings_from_closed_form(k1, deg):
    assert np.degrees(GCS(3.141, 1.0, 1.0, k1).winding()) == pytest.approx(deg, abs=0.01)


def test_generic_winding_table_matches_closed_form():
    g = GCS(*TABLE_5_2)
    xs = np.linspace(0, g.S, 37)
    exact = g.winding_at_length(xs)
    generic = super(GCS, g)._windings.__func__(g, xs)  # table-based base implementation
    assert np.allclose(exact, generic, atol=1e-9)


def test_circle_special_case():
    g = GCS(2.0, 0.3, 0.5, 0.5)
    c = CircleArc((0, 2.0), 2.0, -np.pi / 2, 1.0)
    xs = np.linspace(0, 2.0, 7)
    assert np.allclose(g.point_at_length(xs), c.point_at_length(xs), atol=1e-14)
    assert np.allclose(g.tangent_at_length(xs), c.tangent_at_length(xs), atol=1e-14)
    assert g.total_winding == pytest.approx(1.0)


def test_bad_gcs_input():
    with pytest.raises(InputError, match="r must be > -1"):
        GCS(1.0, -1.5, 0.0, 1.0)
    with pytest.raises(InputError, match="S must be positive"):
        GCS(0.0, 0.0, 0.0, 1.0)


def _ellipse(a=3.0, b=1.0):
    return AnalyticCurve(lambda t: np.stack([a * np.cos(t), b * np.sin(t)], 1),
                         lambda t: np.stack([-a * np.sin(t), b * np.cos(t)], 1),
                         lambda t: np.stack([-a * np.cos(t), -b * np.sin(t)], 1), 0, np.pi)


def test_analytic_curve_arc_length_and_inverse():
    from scipy.special import ellipe
    e = _ellipse()
    assert e.length == pytest.approx(2 * 3.0 * ellipe(1 - 1 / 9.0), rel=1e-14)
    xi = np.linspace(0, e.length, 23)
    assert np.allclose(e.length_at_parameter(e.parameter_at_length(xi)), xi, atol=1e-13)
    assert e.curvature_at_length(0.0) == pytest.approx(3.0)
    assert e.total_winding == pytest.approx(np.pi, abs=1e-12)
    assert np.allclose(np.linalg.norm(e.tangent_at_length(xi), axis=1), 1.0)


def test_spline_source_inflection_and_winding():
    P = np.array([[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, -1, 0], [4, -1, 0], [5, 0, 0]], float)
    c = BSplineCurve(3, clamped_knots(3, [1 / 3, 2 / 3]), P)
    s = SplineSource(c)
    assert s.length == pytest.approx(c.arc_length(per_span_points=30), rel=1e-12)
    (xi_i,) = s.inflection_lengths()
    assert abs(s.curvature_at_length(xi_i)) < 1e-10
    xs = np.linspace(0, s.length, 20001)
    T = s.tangent_at_length(xs)
    ref = np.abs(np.diff(np.unwrap(np.arctan2(T[:, 1], T[:, 0])))).sum()
    assert s.total_winding == pytest.approx(ref, abs=1e-7)
    assert s.angle_at_length(s.length) == pytest.approx(0.0, abs=1e-12)


def test_point_string_samples_and_snapping():
    x = np.linspace(0, 12, 121)
    y = (1 - np.exp(-x / 2) * np.cos(np.sqrt(3) / 2 * x)
         + 19 / np.sqrt(3) * np.exp(-x / 2) * np.sin(np.sqrt(3) / 2 * x))
    ps = PointString(np.stack([x, y], 1))
    assert ps.length > np.linalg.norm(np.diff(ps.samples, axis=0), axis=1).sum()
    assert np.allclose(ps.point_at_length(ps.sample_lengths), ps.samples, atol=1e-12)
    xs = ps.samples[ps.nearest_samples(ps.inflection_lengths())][:, 0]
    assert xs == pytest.approx([2.5, 6.2, 9.8], abs=0.051)
    with pytest.raises(InputError, match="coincident"):
        PointString([[0, 0], [1, 0], [1, 0], [2, 0]])

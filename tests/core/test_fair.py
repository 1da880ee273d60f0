"""Fairness energies, smoothing within a tolerance, fair interpolation, Fair."""
import numpy as np
import pytest

from nurbs_wb.core.fair_curve import fair_curve
from nurbs_wb.core.fair_energy import curve_energies, parametric_energy
from nurbs_wb.core.fair_interpolation import fair_interpolate
from nurbs_wb.core.fair_smoothing import smooth_curve
from nurbs_wb.core.fit_samples import naca4, noisy_ellipse
from nurbs_wb.core.fit_tolerance import fit_curve
from dense_checks import dense_distances
from nurbs_wb.core.foot_points import nearest_points
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.errors import InputError

AIRFOIL = naca4("2412", 201, noise=1e-4)




# -- energies -------------------------------------------------------------------------
def test_circle_energies():
    """A dense periodic interpolant of a circle of radius R: int k^2 ds = 2 pi / R,
    int (dk/ds)^2 ds = 0, length 2 pi R."""
    R = 2.5
    t = np.linspace(0, 2 * np.pi, 400, endpoint=False)
    c, _ = interpolate_curve(np.c_[R * np.cos(t), R * np.sin(t), 0 * t], closed=True,
                             parameterisation="CL")
    e = curve_energies(c)
    assert abs(e.bending - 2 * np.pi / R) < 1e-6
    assert abs(e.length - 2 * np.pi * R) < 1e-6
    assert e.variation < 1e-4


def test_parametric_energy_of_a_parabola():
    """C(u) = (u, u^2): int |C''|^2 du = 4 exactly; C''' = 0."""
    from nurbs_wb.core.bspline import BSplineCurve
    c = BSplineCurve(2, [0, 0, 0, 1, 1, 1], [[0, 0, 0], [0.5, 0, 0], [1, 1, 0]])
    assert abs(parametric_energy(c, 2) - 4.0) < 1e-12
    c3 = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[0, 0, 0], [1, 2, 0], [2, -1, 0], [3, 1, 0]])
    e = curve_energies(c3)
    assert e.bending > 0 and e.variation > 0


# -- smoothing -----------------------------------------------------------------------
@pytest.mark.parametrize("geometric", [False, True])
@pytest.mark.parametrize("energy", ["curvature", "jerk"])
def test_smoothing_is_within_tolerance(energy, geometric):
    tol = 1e-3
    curve, rec = smooth_curve(AIRFOIL, tol, energy=energy, geometric=geometric)
    assert dense_distances(AIRFOIL, curve).max() <= tol * (1 + 1e-9)
    assert rec.max_deviation <= tol
    if not geometric:             # the same functional throughout: it can only go down
        assert rec.objective <= rec.start_objective
    else:                         # the round of least measured energy, never above the start
        e = rec.energies.bending if energy == "curvature" else rec.energies.variation
        assert e == pytest.approx(min(rec.round_energies), rel=1e-9)
        assert e <= rec.round_energies[0]
        assert rec.round_energies[rec.best_round] == min(rec.round_energies)


def splprep_within(points, tol, closed):
    """scipy's FITPACK ``splprep`` (cubic) with the largest smoothing factor (bisection)
    whose true max deviation is within ``tol`` -> (curve, max deviation)."""
    from scipy.interpolate import splprep
    from nurbs_wb.core.bspline import BSplineCurve
    X = np.vstack([points, points[:1]]) if closed else points
    lo, hi, best = 0.0, len(points) * tol ** 2, None
    for _ in range(25):
        s = 0.5 * (lo + hi)
        (t, c, k), _ = splprep(list(X[:, :2].T), s=s, k=3, per=int(closed), quiet=2)
        n = len(t) - k - 1
        curve = BSplineCurve(k, t, np.c_[c[0][:n], c[1][:n], np.zeros(n)], periodic=closed)
        d = nearest_points(points, curve)[1].max()
        if d <= tol:
            lo, best = s, (curve, d)
        else:
            hi = s
    return best


@pytest.mark.parametrize("data, tol, closed, energy", [
    (AIRFOIL, 1e-3, False, "curvature"),
    (noisy_ellipse(200, noise=1e-3), 5e-3, True, "curvature"),
    (noisy_ellipse(200, noise=1e-3), 5e-3, True, "jerk")])
def test_fairer_than_fitpack_at_its_max_deviation(data, tol, closed, energy):
    """At splprep's own max deviation, less int k^2 ds (curvature) or int (dk/ds)^2 ds
    (jerk) than splprep's curve."""
    ref, d = splprep_within(data, tol, closed)
    curve, rec = smooth_curve(data, d, energy=energy, closed=closed)
    assert dense_distances(data, curve).max() <= d * (1 + 1e-9)
    key = "bending" if energy == "curvature" else "variation"
    assert getattr(rec.energies, key) < getattr(curve_energies(ref), key)


@pytest.mark.parametrize("energy", ["curvature", "jerk"])
def test_energy_falls_as_the_tolerance_grows_with_fixed_knots(energy):
    """Fixed knots and parameters: a convex problem whose feasible set grows with the
    tolerance, so its least energy falls."""
    knots = fit_curve(AIRFOIL, 4e-4)[0].span_parameters()
    values = []
    for tol in (2e-3, 3e-3, 4.5e-3, 7e-3):
        curve, rec = smooth_curve(AIRFOIL, tol, energy=energy, knots=knots, geometric=False,
                                  correct_parameters=False)
        assert dense_distances(AIRFOIL, curve).max() <= tol * (1 + 1e-9)
        assert rec.n_poles == knots.size + 2
        values.append(rec.objective)
    assert np.all(np.diff(values) < 0), values


def test_smoothing_closed_and_end_conditions():
    E = noisy_ellipse(200, noise=1e-3)
    curve, rec = smooth_curve(E, 5e-3, closed=True)
    assert curve.periodic and dense_distances(E, curve).max() <= 5e-3 * (1 + 1e-9)
    t0 = np.array([-1.0, 0.0, 0.0])
    curve, rec = smooth_curve(AIRFOIL, 1e-3, end_tangents=(t0, None))
    d = curve.derivative(0.0)
    assert abs(d[1]) <= 1e-9 * abs(d[0]) and d[0] < 0
    np.testing.assert_allclose(curve.evaluate(1.0), AIRFOIL[-1], atol=1e-12)


def test_smoothing_bad_input():
    with pytest.raises(InputError, match="energy"):
        smooth_curve(AIRFOIL, 1e-3, energy="nope")
    with pytest.raises(InputError, match="degree >= 3"):
        smooth_curve(AIRFOIL, 1e-3, energy="jerk", degree=2)
    with pytest.raises(InputError, match="tolerance"):
        smooth_curve(AIRFOIL, 0.0)
    with pytest.raises(InputError, match="beyond the tolerance"):
        smooth_curve(AIRFOIL, 1e-4, knots=[0.5])


# -- fair interpolation ------------------------------------------------------------------
@pytest.mark.parametrize("energy", ["bending", "variation"])
def test_fair_interpolation_interpolates_and_beats_every_thesis_method(energy):
    Q = naca4("4412", 9)
    curve, rec = fair_interpolate(Q, energy=energy)
    np.testing.assert_allclose(curve.evaluate(rec.parameters), Q, atol=1e-10)
    thesis = [v for v in rec.methods.values() if np.isfinite(v)]
    assert len(thesis) >= 10 and "W1+FO" in rec.methods and "CL+TCL" in rec.methods
    assert rec.optimum <= min(thesis) + 1e-12
    e = curve_energies(curve)
    assert abs((e.bending if energy == "bending" else e.variation) - rec.optimum) <= \
        1e-9 * rec.optimum


def test_fair_interpolation_closed_and_options():
    Q = noisy_ellipse(12, noise=0.02)
    curve, rec = fair_interpolate(Q, closed=True, free="intervals")
    assert curve.periodic
    np.testing.assert_allclose(curve.evaluate(rec.parameters[:-1]), Q, atol=1e-10)
    assert rec.optimum <= min(v for v in rec.methods.values() if np.isfinite(v)) + 1e-12
    open_q = naca4("0012", 11)
    _, rmag = fair_interpolate(open_q, free="magnitudes")
    assert rmag.optimum <= min(v for v in rmag.methods.values() if np.isfinite(v)) + 1e-12
    with pytest.raises(InputError, match="end magnitudes"):
        fair_interpolate(Q, closed=True, free="magnitudes")
    with pytest.raises(InputError, match="at least 4"):
        fair_interpolate(open_q[:3])


# -- Fair an existing curve ------------------------------------------------------------
@pytest.fixture(scope="module")
def wiggly():
    rng = np.random.default_rng(3)
    t = np.linspace(0, 1, 21)
    Q = np.c_[t, 0.3 * np.sin(3 * t) + 0.004 * rng.standard_normal(21), 0 * t]
    return interpolate_curve(Q, parameterisation="CL", magnitudes="TCL")[0]


@pytest.mark.parametrize("continuity", ["G0", "G1", "G2"])
def test_fair_keeps_ends_and_tolerance(wiggly, continuity):
    tol = 4e-3
    new, rec = fair_curve(wiggly, tol, continuity=continuity, samples=100)
    if rec.max_deviation > tol:       # beyond at most between the samples, and said so
        assert any("between the 100 samples" in w for w in rec.warnings)
    assert rec.after.variation < 0.5 * rec.before.variation
    a, b = wiggly.domain
    assert new.domain == (a, b) and new.n_poles == wiggly.n_poles
    samples = wiggly.evaluate(np.linspace(a, b, 3001))
    assert dense_distances(samples, new).max() <= max(tol, rec.max_deviation) * 1.001
    for u in (a, b):
        d_old = wiggly.derivatives(np.array([u]), 2)[0]
        d_new = new.derivatives(np.array([u]), 2)[0]
        np.testing.assert_allclose(d_new[0], d_old[0], atol=1e-12)
        if continuity != "G0":
            t_old = d_old[1] / np.linalg.norm(d_old[1])
            t_new = d_new[1] / np.linalg.norm(d_new[1])
            np.testing.assert_allclose(t_new, t_old, atol=1e-9)
        if continuity == "G2":
            assert abs(new.curvature(u) - wiggly.curvature(u)) <= 1e-7 * (
                1 + wiggly.curvature(u))


def test_fair_closed_and_refined(wiggly):
    E, _ = interpolate_curve(noisy_ellipse(30, noise=0.01), closed=True, parameterisation="CL")
    new, rec = fair_curve(E, 0.02, refine=1)
    assert new.periodic and new.n_poles > E.n_poles
    assert rec.after.variation < rec.before.variation
    with pytest.raises(InputError, match="continuity"):
        fair_curve(wiggly, 1e-3, continuity="G3")
    with pytest.raises(InputError, match="B-spline"):
        fair_curve("curve", 1e-3)


@pytest.mark.parametrize("continuity", ["G0", "G1", "G2"])
def test_fair_meets_its_tolerance_between_the_samples(wiggly, continuity):
    """The deviation reported is measured densely, and it is within the tolerance."""
    tol = 4e-3
    new, rec = fair_curve(wiggly, tol, continuity=continuity, samples=100)
    assert rec.max_deviation <= tol
    a, b = wiggly.domain
    assert dense_distances(wiggly.evaluate(np.linspace(a, b, 20001)), new).max() <= \
        tol * (1 + 1e-6)
    assert not rec.warnings


def test_fair_a_polyline_and_a_line():
    """Degree-1 sources are elevated exactly and faired; a line stays straight."""
    from nurbs_wb.core.bspline import BSplineCurve
    P = np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0], [20, 10, 0], [30, 0, 0]], float)
    polyline = BSplineCurve(1, np.array([0, 0, 1, 2, 3, 4, 4], float), P)
    tol = 0.05
    new, rec = fair_curve(polyline, tol)
    assert new.degree == 3 and rec.max_deviation <= tol
    samples = polyline.evaluate(np.linspace(0, 4, 20001))
    assert dense_distances(samples, new).max() <= tol * (1 + 1e-6)
    for u, point in ((0.0, P[0]), (4.0, P[-1])):
        np.testing.assert_allclose(new.evaluate(np.array([u]))[0], point, atol=1e-9)
    line = BSplineCurve(1, np.array([0, 0, 1, 1], float), np.array([[0, 0, 0], [10, 5, 0.]]))
    new, rec = fair_curve(line, 0.01)
    S = new.evaluate(np.linspace(*new.domain, 201))
    off = np.cross(S, [10, 5, 0]) / np.linalg.norm([10, 5, 0])
    assert new.degree == 3 and np.abs(off).max() < 1e-9
    np.testing.assert_allclose(S[[0, -1]], line.poles, atol=1e-9)


def _l_polyline():
    from nurbs_wb.core.bspline import BSplineCurve
    return BSplineCurve(1, np.array([0, 0, 1, 2, 2], float),
                        np.array([[0, 0, 0], [10, 0, 0], [10, 10, 0]], float))


def test_energies_of_a_polyline_are_not_defined():
    """A corner's curvature is a Dirac delta, so int k^2 ds is unbounded: a fillet of
    radius r through the corner's angle theta alone has K2 = theta / r.  The polyline and
    its exact cubic elevation have corners counted and infinite energies; collinear
    vertices are no corners (energies 0)."""
    from nurbs_wb.core.bspline import BSplineCurve
    from nurbs_wb.core.compatibility import elevate_degree
    from nurbs_wb.core.fair_energy import energy_text
    poly = _l_polyline()
    for c in (poly, elevate_degree(poly, 2)):
        e = curve_energies(c)
        assert e.corners == 1 and e.bending == np.inf and e.variation == np.inf
        assert "not defined (1 corner" in e.summary()
    straight = BSplineCurve(1, np.array([0, 0, 1, 3, 3], float),
                            np.array([[0, 0, 0], [1, 1, 0], [3, 3, 0]], float))
    e = curve_energies(elevate_degree(straight, 2))
    assert e.corners == 0 and e.bending == 0.0 and e.variation == 0.0
    assert energy_text(np.inf).startswith("not defined") and energy_text(2.5) == "2.5"
    # the rounding argument behind the decision: the faired curve's K2 grows as the
    # tolerance (the room to round the corner) shrinks
    k2 = [fair_curve(poly, tol)[1].after.bending for tol in (0.4, 0.1)]
    assert k2[1] > 1.5 * k2[0]          # measured: 4.38 against 2.36


def test_fair_a_polyline_reports_no_energy_before():
    """Fairing a polyline: the energies before are not defined (not 0), the summary says
    so, and the energies after are finite."""
    new, rec = fair_curve(_l_polyline(), 0.1)
    assert rec.before.corners == 1 and np.isinf(rec.before.bending)
    assert np.isfinite(rec.after.bending) and np.isfinite(rec.after.variation)
    assert rec.after.corners == 0
    assert "before: bending energy and curvature variation not defined (1 corner" in \
        rec.summary()


def test_refine_takes_effect_on_a_polyline():
    """A source with corners is faired on a tolerance fit's knots: Refine divides their
    spans again (more knots) and the result still meets the tolerance, measured densely
    (the corner, where the distance peaks, among the points)."""
    poly = _l_polyline()
    tol = 0.1
    samples = poly.evaluate(np.union1d(np.linspace(0, 2, 20001), [1.0]))
    spans = []
    for refine in (0, 1):
        new, rec = fair_curve(poly, tol, refine=refine)
        spans.append(len(np.unique(new.knots)) - 1)
        assert dense_distances(samples, new).max() <= tol * (1 + 1e-6)
        assert rec.max_deviation <= tol and not rec.warnings
    assert spans[1] > spans[0]

"""Least-squares B-spline approximation and polyfit."""
import numpy as np
import pytest

from nurbs_wb.core.approximate import (REPORT_POLYFIT_X, REPORT_POLYFIT_Y, approximate_curve,
                                       averaged_knots, polyfit, polyval)
from nurbs_wb.core.banded import BandedSystem
from nurbs_wb.core.basis import collocation_rows
from nurbs_wb.errors import InputError, SingularSystemError

t = np.linspace(0, 2 * np.pi, 60)
DATA = np.column_stack([np.cos(t) * (1 + 0.3 * np.sin(3 * t)), np.sin(t), 0.2 * t])


@pytest.mark.parametrize("p", [2, 3, 5])
@pytest.mark.parametrize("ends", [True, False])
def test_as_many_poles_as_points_interpolates(p, ends):
    Q = DATA[::4]
    curve, rec = approximate_curve(Q, len(Q), degree=p, parameterisation="CL", interpolate_ends=ends)
    assert rec.max_residual < 1e-10
    # ... and equals the interpolant with the same knots (banded collocation solve)
    first, coeffs = collocation_rows(p, rec.knots, rec.parameters)
    poles = BandedSystem(first, coeffs).solve(Q)
    np.testing.assert_allclose(curve.poles, poles, atol=1e-9)


@pytest.mark.parametrize("method", ["ES", "CL", "Cent"])
def test_residuals_decrease_with_more_poles(method):
    prev_max, prev_rms = np.inf, np.inf
    for n in (5, 8, 12, 18, 27, 40):
        _, rec = approximate_curve(DATA, n, degree=3, parameterisation=method)
        assert rec.max_residual < prev_max and rec.rms_residual < prev_rms, n
        prev_max, prev_rms = rec.max_residual, rec.rms_residual
    assert prev_max < 2e-3


def test_end_interpolation_and_weights():
    rng = np.random.default_rng(1)
    noisy = DATA + rng.normal(scale=0.01, size=DATA.shape)
    c, rec = approximate_curve(noisy, 10, degree=3, parameterisation="CL", interpolate_ends=True)
    np.testing.assert_allclose(c.evaluate(0.0), noisy[0], atol=1e-14)
    np.testing.assert_allclose(c.evaluate(1.0), noisy[-1], atol=1e-14)
    c2, rec2 = approximate_curve(noisy, 10, degree=3, parameterisation="CL", interpolate_ends=False)
    assert rec2.rms_residual <= rec.rms_residual + 1e-15  # more freedom, smaller LSQ error
    w = np.ones(len(noisy))
    w[30] = 1e6
    _, rec3 = approximate_curve(noisy, 10, degree=3, parameterisation="CL", weights=w)
    assert rec3.residuals[30] < 0.1 * rec.residuals[30] + 1e-9
    assert rec3.weighted and "max residual" in rec3.summary()


def test_least_squares_optimality():
    """Perturbing any free pole increases the sum of squares (normal equations hold)."""
    c, rec = approximate_curve(DATA, 9, degree=3, parameters=np.linspace(0, 3, len(DATA)),
                               interpolate_ends=False)
    from nurbs_wb.core.bspline import BSplineCurve
    base = np.sum(rec.residuals ** 2)
    for j in (0, 4, 8):
        P = c.poles.copy()
        P[j] += 1e-4
        r = BSplineCurve(3, c.knots, P).evaluate(rec.parameters) - DATA
        assert np.sum(r ** 2) > base
    np.testing.assert_allclose(rec.parameters[[0, -1]], [0, 1])


def test_averaged_knots_every_span_has_data():
    u = np.sort(np.random.default_rng(2).random(50))
    u = (u - u[0]) / (u[-1] - u[0])
    U = averaged_knots(u, 20, 3)
    assert len(U) == 24 and np.all(np.diff(U) >= 0)
    counts = np.histogram(u, bins=np.unique(U))[0]
    assert np.all(counts >= 1)


def test_bad_input():
    with pytest.raises(InputError):
        approximate_curve(DATA[:5], 6, degree=3)
    with pytest.raises(InputError):
        approximate_curve(DATA, 3, degree=3)
    with pytest.raises(InputError):
        approximate_curve(DATA, 8, degree=3, weights=np.zeros(len(DATA)))
    with pytest.raises(InputError):
        approximate_curve(np.vstack([DATA[:3], DATA[2:3], DATA[3:]]), 8, degree=3)
    U = np.concatenate([[0] * 4, [0.01, 0.02, 0.03], [1] * 4])  # empty spans -> singular
    with pytest.raises(SingularSystemError):
        approximate_curve(DATA, 7, degree=3, parameters=np.r_[0.0, np.linspace(0.5, 1, 59)], knots=U)


def test_polyfit_report_example_interpolates():
    fit = polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, 4)
    assert fit.max_residual < 1e-12
    np.testing.assert_allclose(polyval(fit.coefficients, REPORT_POLYFIT_X), REPORT_POLYFIT_Y,
                               atol=1e-11)
    np.testing.assert_allclose(fit.coefficients,
                               np.polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, 4), rtol=1e-8)
    line = polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, 1, weights=[1, 1, 1, 1, 5])
    np.testing.assert_allclose(line.coefficients,
                               np.polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, 1,
                                          w=np.sqrt([1, 1, 1, 1, 5])), rtol=1e-10)
    with pytest.raises(InputError):
        polyfit([1, 2, 3], [1, 2, 3], 3)


def test_knot_rules_and_ill_conditioning_fallback():
    from nurbs_wb.core.approximate import resampled_averaged_knots
    from nurbs_wb.core.knots import make_knots
    _, rec = approximate_curve(DATA, 10, degree=3, parameterisation="CL")
    u = rec.parameters
    # n = M: the resampled rule is the interpolation averaging rule (P&T (9.8))
    np.testing.assert_allclose(resampled_averaged_knots(u, len(u), 3),
                               make_knots(u, 3, "averaged", constrained=False), atol=1e-15)
    # (9.68) degenerates as n approaches M; "auto" detects it and switches, with a warning
    _, bad = approximate_curve(DATA, 56, degree=3, parameterisation="CL", knots="averaged-ls")
    _, auto = approximate_curve(DATA, 56, degree=3, parameterisation="CL")
    assert any("ill-conditioned" in w for w in bad.warnings)
    assert any("resampled" in w for w in auto.warnings)
    _, ok = approximate_curve(DATA, 20, degree=3, parameterisation="CL")
    assert ok.warnings == []
    with pytest.raises(InputError):
        approximate_curve(DATA, 20, degree=3, parameterisation="CL", knots="magic")


@pytest.mark.parametrize("ends", [True, False])
def test_fewest_poles_is_bezier_least_squares(ends):
    """p + 1 poles: a single Bézier segment; compare with a dense lstsq on the Bernstein basis."""
    from nurbs_wb.core.bezier import bernstein_all
    curve, rec = approximate_curve(DATA, 4, degree=3, parameterisation="CL", interpolate_ends=ends)
    B = bernstein_all(3, rec.parameters)
    if ends:
        rhs = DATA - np.outer(B[:, 0], DATA[0]) - np.outer(B[:, 3], DATA[-1])
        inner = np.linalg.lstsq(B[:, 1:3], rhs, rcond=None)[0]
        ref = np.vstack([DATA[0], inner, DATA[-1]])
    else:
        ref = np.linalg.lstsq(B, DATA, rcond=None)[0]
    np.testing.assert_allclose(curve.poles, ref, atol=1e-12)


def test_explicit_knots_keep_the_parameter_range():
    u = np.linspace(0.0, 3.0, len(DATA))
    U = np.concatenate([[0] * 4, [0.75, 1.5, 2.25], [3] * 4])
    c, rec = approximate_curve(DATA, 7, degree=3, parameters=u, knots=U)
    assert c.domain == (0.0, 3.0)
    np.testing.assert_allclose(rec.parameters, u)
    c01, _ = approximate_curve(DATA, 7, degree=3, parameters=u / 3.0, knots=U / 3.0)
    np.testing.assert_allclose(c.poles, c01.poles, atol=1e-12)


def test_cholesky_breakdown_falls_back_to_lstsq(monkeypatch):
    """If the banded Cholesky of N^T W N fails (as on some LAPACK builds near 1/eps), the
    poles come from a QR/SVD least-squares solve: same curve, flagged ill-conditioned."""
    import nurbs_wb.core.approximate as approx
    from scipy.linalg import LinAlgError
    ref, _ = approximate_curve(DATA, 20, degree=3, parameterisation="CL")

    def broken(*args, **kwargs):
        raise LinAlgError("leading minor not positive definite")
    monkeypatch.setattr(approx, "cholesky_banded", broken)
    monkeypatch.setattr(approx, "ILL_CONDITIONED", 1.0)
    curve, rec = approximate_curve(DATA, 20, degree=3, parameterisation="CL", knots="averaged-ls")
    np.testing.assert_allclose(curve.poles, ref.poles, atol=1e-10)
    assert any("ill-conditioned" in w for w in rec.warnings)


def test_tangents_are_validated_normalised_or_estimated():
    """W methods get unit tangents: scaling them changes nothing, none -> estimated, bad -> error."""
    import numpy as np
    import pytest
    from nurbs_wb.core.approximate import approximate_curve
    from nurbs_wb.errors import InputError
    a = np.pi * (np.exp(np.arange(9) / 8.0) - 1) / (np.e - 1)
    Q = np.c_[np.cos(a), np.sin(a), 0 * a]
    T = np.c_[-np.sin(a), np.cos(a), 0 * a]
    for method in ("W1", "W0"):
        _, r1 = approximate_curve(Q, 6, parameterisation=method, tangents=T)
        _, r2 = approximate_curve(Q, 6, parameterisation=method, tangents=1.5 * T)
        np.testing.assert_allclose(r1.parameters, r2.parameters, atol=1e-15)
        _, r3 = approximate_curve(Q, 6, parameterisation=method)        # circle tangents: exact here
        np.testing.assert_allclose(r3.parameters, r1.parameters, atol=1e-12)
    with pytest.raises(InputError):
        approximate_curve(Q, 6, parameterisation="W1", tangents=np.ones((3, 3)))
    with pytest.raises(InputError, match="zero"):
        approximate_curve(Q, 6, parameterisation="W1", tangents=np.zeros((9, 3)))
    with pytest.raises(InputError, match="whole number"):
        approximate_curve(Q, 4.5)


HAIRPIN = np.array([(0, 0, 0), (10, 0, 0), (5, 1, 0), (0, 3, 0), (4, 6, 0), (9, 5, 0),
                    (12, 8, 0)], dtype=float)


def test_w_fallback_as_the_interpolated_curve():
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.errors import MethodDomainError
    with pytest.raises(MethodDomainError, match="W1 fails on segment 1"):
        approximate_curve(HAIRPIN, 5, parameterisation="W1")
    curve, rec = approximate_curve(HAIRPIN, 7, parameterisation="W1", strict=False)
    assert rec.fallback_segments == [0]
    assert any("W0RP" in w and "segment 1 (points 1-2)" in w for w in rec.warnings)
    # the same parameters as the interpolated curve's fallback (one parameterisation)
    _c, build = interpolate_curve(HAIRPIN, parameterisation="W1", strict=False)
    np.testing.assert_allclose(rec.parameters, build.parameters, atol=1e-12)
    # with as many poles as points the least-squares curve interpolates
    assert rec.max_residual < 1e-9 * np.ptp(HAIRPIN, axis=0).max()
    # a method defined everywhere is unchanged by strict
    a = approximate_curve(HAIRPIN, 5, parameterisation="W0RP")[1]
    b = approximate_curve(HAIRPIN, 5, parameterisation="W0RP", strict=False)[1]
    np.testing.assert_array_equal(a.parameters, b.parameters)
    assert b.fallback_segments == [] and not b.warnings

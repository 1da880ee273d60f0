"""BSplineCurve value type: evaluation against scipy, validation, domain."""
import numpy as np
import pytest
from scipy.interpolate import BSpline

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots, find_span
from nurbs_wb.errors import InputError


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 5])
def test_evaluation_and_derivatives_equal_scipy(degree):
    rng = np.random.default_rng(degree)
    n = 9
    knots = clamped_knots(degree, np.sort(rng.random(n - degree - 1)))
    poles = rng.random((n, 3))
    ours, ref = BSplineCurve(degree, knots, poles), BSpline(knots, poles, degree)
    u = np.linspace(0, 1, 37)
    for k in range(degree + 1):
        np.testing.assert_allclose(ours.derivative(u, k) if k else ours.evaluate(u),
                                   ref(u, nu=k), rtol=1e-10, atol=1e-10 * 10 ** k)


def test_exact_nurbs_circle():
    cp = np.array([(1, 2), (1, 3), (3, 3), (3, 2), (3, 1), (1, 1), (1, 2)], float)
    circle = BSplineCurve(2, [0, 0, 0, .25, .5, .5, .75, 1, 1, 1], cp,
                          [1, .5, .5, 1, .5, .5, 1])
    pts = circle.evaluate(np.linspace(0, 1, 201))
    assert np.abs(np.linalg.norm(pts[:, :2] - 2, axis=1) - 1).max() < 1e-14
    assert abs(circle.arc_length() - 2 * np.pi) < 1e-12
    np.testing.assert_allclose(circle.curvature(np.linspace(0, 1, 11)), 1.0, rtol=1e-12)


def test_last_span_is_non_empty_with_a_repeated_end_knot():
    knots = np.array([-1.75, -0.89, 0, 0, 0.87, 1.8, 2.69, 3.56, 4.39, 5.25, 6.14, 6.14, 7.0,
                      7.9, 8.8])
    assert find_span(3, knots, 6.14) == 9


def test_bad_poles_and_parameters_are_refused():
    with pytest.raises(InputError, match="NaN"):
        BSplineCurve(1, [0, 0, 1, 1], [[0, 0, 0], [np.nan, 1, 0]])
    line = BSplineCurve(1, [0, 0, 1, 1], [[0, 0, 0], [1, 1, 0]])
    with pytest.raises(InputError, match="outside"):
        line.evaluate(1.5)
    np.testing.assert_allclose(line.evaluate(1 + 1e-13), [1, 1, 0])   # round-off is clamped

"""Functions and curves in spline spaces (docs/methods.md#fill-multispan)."""
import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.compatibility import elevated_knots, merged_knots
from nurbs_wb.core.spline_spaces import bisected, halves, in_space, represent, span_samples
from nurbs_wb.errors import InputError, SingularSystemError


def _curve(seed=0, p=3, n=8):
    rng = np.random.default_rng(seed)
    U = clamped_knots(p, np.sort(rng.uniform(0.05, 0.95, n - p - 1)))
    return BSplineCurve(p, U, rng.normal(size=(n, 3)))


def test_elevation_and_insertion_keep_the_curve():
    c = _curve(1)
    U = merged_knots([elevated_knots(3, c.knots, 2), clamped_knots(5, [0.33, 0.5, 0.77])])
    e = in_space(c, 5, U)
    t = np.linspace(0, 1, 301)
    assert e.degree == 5 and len(e.knots) > len(c.knots)
    assert np.max(np.abs(e.evaluate(t) - c.evaluate(t))) < 1e-12


def test_a_space_without_the_curves_knot_is_refused():
    c = _curve(2)
    with pytest.raises(InputError):
        in_space(c, 3, clamped_knots(3, [0.5]))
    with pytest.raises(SingularSystemError, match="does not lie"):
        represent(c.evaluate, 3, clamped_knots(3, [0.5]))


def test_halves_are_the_two_pieces():
    c = _curve(3)
    left, right = halves(c, 0.3)
    w = np.linspace(0, 1, 101)
    assert np.max(np.abs(left.evaluate(w) - c.evaluate(0.3 * w))) < 1e-12
    assert np.max(np.abs(right.evaluate(w) - c.evaluate(0.3 + 0.7 * w))) < 1e-12
    assert left.domain == (0.0, 1.0) == right.domain


def test_represent_a_polynomial_in_a_spline_space():
    U = clamped_knots(4, [0.2, 0.5, 0.5, 0.9])
    P = represent(lambda t: np.stack([t ** 3, 1 - t, t * t], -1), 4, U)
    c = BSplineCurve(4, U, P)
    t = np.linspace(0, 1, 77)
    assert np.max(np.abs(c.evaluate(t) - np.stack([t ** 3, 1 - t, t * t], -1))) < 1e-13


def test_span_samples_and_bisection():
    U = clamped_knots(3, [0.5])
    s = span_samples(U, 4)
    assert len(s) == 8 and np.all((s > 0) & (s < 1)) and np.sum(s < 0.5) == 4
    assert list(bisected(U, [1])[4:-4]) == [0.5, 0.75]

"""Exact re-representation of B-spline curves (docs/methods.md#fill-multispan)."""
import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.spline_spaces import (elevated_knots, greville, in_space, merge_knots,
                                         represent, split_curve)
from nurbs_wb.errors import InputError, SingularSystemError


def _curve(seed=0, p=3, n=8):
    rng = np.random.default_rng(seed)
    U = clamped_knots(p, np.sort(rng.uniform(0.05, 0.95, n - p - 1)))
    return BSplineCurve(p, U, rng.normal(size=(n, 3)))


def test_greville_reproduces_the_identity():
    c = _curve()
    g = greville(c.degree, c.knots)
    line = BSplineCurve(c.degree, c.knots, np.stack([g, 0 * g, 0 * g], -1))
    t = np.linspace(0, 1, 50)
    assert np.allclose(line.evaluate(t)[:, 0], t, atol=1e-14)


def test_elevation_and_insertion_keep_the_curve():
    c = _curve(1)
    U = merge_knots(5, [elevated_knots(3, c.knots, 5), clamped_knots(5, [0.33, 0.5, 0.77])])
    e = in_space(c, 5, U)
    t = np.linspace(0, 1, 301)
    assert e.degree == 5 and len(e.knots) > len(c.knots)
    assert np.max(np.abs(e.evaluate(t) - c.evaluate(t))) < 1e-12


def test_a_space_without_the_curves_knot_is_refused():
    c = _curve(2)
    with pytest.raises(SingularSystemError, match="does not lie"):
        in_space(c, 3, clamped_knots(3, [0.5]))


def test_merge_keeps_the_largest_multiplicity_and_snaps_close_knots():
    U = merge_knots(3, [clamped_knots(3, [0.5, 0.5]), clamped_knots(3, [0.5 + 1e-13, 0.7])])
    assert list(U[4:-4]) == [0.5, 0.5, 0.7]
    with pytest.raises(InputError):
        merge_knots(3, [clamped_knots(3, []), clamped_knots(3, [], 0.0, 2.0)])


def test_split_pieces_are_the_two_halves():
    c = _curve(3)
    left, right = split_curve(c, 0.3)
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

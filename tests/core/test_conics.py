"""Conic segments by weight, exact circles/arcs/ellipses as rational B-splines."""
import math

import numpy as np
import pytest

from nurbs_wb.core import conics
from nurbs_wb.errors import InputError

T = np.linspace(0.0, 1.0, 2001)


def test_report_circle_is_exact():
    c = conics.report_circle()
    d = np.linalg.norm(c.evaluate(T) - conics.REPORT_CIRCLE_CENTRE, axis=1)
    assert np.max(np.abs(d - 1.0)) <= 1e-12
    np.testing.assert_allclose(c.evaluate(0.0), [1, 2, 0], atol=1e-15)
    np.testing.assert_allclose(c.evaluate(1.0), [1, 2, 0], atol=1e-15)


def test_rounded_bspline_is_not_a_circle():
    c = conics.report_rounded_bspline()
    d = np.linalg.norm(c.evaluate(T) - conics.REPORT_CIRCLE_CENTRE, axis=1)
    assert np.max(np.abs(d - 1.0)) > 0.05


@pytest.mark.parametrize("name, w", sorted(conics.REPORT_CONIC_WEIGHTS.items()))
def test_conic_classes(name, w):
    assert conics.classify_conic(w) == name
    pts = conics.conic_points(weight=w, t=T)[:, :2]
    x, y = pts[:, 0], pts[:, 1]
    if name == "line":
        np.testing.assert_allclose(y, 1.0, atol=1e-15)
        return
    # fit the implicit conic a x^2 + b xy + c y^2 + d x + e y + f = 0 through the points
    A = np.column_stack([x * x, x * y, y * y, x, y, np.ones_like(x)])
    coef = np.linalg.svd(A)[2][-1]
    assert np.max(np.abs(A @ coef)) < 1e-10  # the points lie on one conic
    disc = coef[1] ** 2 - 4 * coef[0] * coef[2]
    scale = np.abs(coef[:3]).max() ** 2
    if name == "parabola":
        assert abs(disc) < 1e-9 * scale
    elif name == "ellipse":
        assert disc < -1e-3 * scale
    else:
        assert disc > 1e-3 * scale


def test_conic_curve_matches_rational_points():
    for w in (0.5, 1.0, 2.0):
        np.testing.assert_allclose(conics.conic_curve(weight=w).evaluate(T),
                                   conics.conic_points(weight=w, t=T), atol=1e-13)
    line = conics.conic_curve(weight=0.0)
    np.testing.assert_allclose(line.evaluate(T)[:, 1], 1.0, atol=1e-15)
    with pytest.raises(InputError):
        conics.conic_segment(weight=-1)
    with pytest.raises(InputError):
        conics.classify_conic([0, 1, 1])


@pytest.mark.parametrize("start, end", [(0, 360), (30, 100), (-45, 200), (10, 370)])
def test_arcs_exact(start, end):
    c = conics.arc_curve((1, -2, 3), 2.5, start, end, normal=(1, 1, 1))
    pts = c.evaluate(T)
    np.testing.assert_allclose(np.linalg.norm(pts - [1, -2, 3], axis=1), 2.5, atol=1e-12)
    np.testing.assert_allclose((pts - [1, -2, 3]) @ np.array([1, 1, 1]), 0.0, atol=1e-12)
    arc = c.arc_length()
    assert abs(arc - 2.5 * math.radians(end - start)) < 1e-9


def test_circle_starts_on_xdir_and_ellipse():
    c = conics.circle_curve((0, 0, 0), 2.0)
    np.testing.assert_allclose(c.evaluate(0.0), [2, 0, 0], atol=1e-15)
    np.testing.assert_allclose(c.evaluate(0.25), [0, 2, 0], atol=1e-14)
    assert c.n_poles == 9
    e = conics.ellipse_curve((0, 0, 0), 3.0, 1.0)
    p = e.evaluate(T)
    np.testing.assert_allclose((p[:, 0] / 3) ** 2 + p[:, 1] ** 2, 1.0, atol=1e-12)


def test_arc_through_points():
    p0, p1, p2 = [3, 0, 0], [0, 3, 0], [-3, 0, 0]
    c = conics.arc_through_points(p0, p1, p2)
    np.testing.assert_allclose(c.evaluate(0.0), p0, atol=1e-12)
    np.testing.assert_allclose(c.evaluate(1.0), p2, atol=1e-12)
    np.testing.assert_allclose(np.linalg.norm(c.evaluate(T), axis=1), 3.0, atol=1e-12)
    assert np.all(c.evaluate(T)[:, 1] > -1e-12)  # goes through the upper half (via p1)
    with pytest.raises(InputError):
        conics.arc_through_points([0, 0, 0], [1, 1, 1], [2, 2, 2])
    with pytest.raises(InputError):
        conics.arc_curve(radius=-1)
    with pytest.raises(InputError):
        conics.arc_curve(start_deg=10, end_deg=10)

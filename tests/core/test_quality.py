"""Error measures of nurbs_wb.core.quality (thesis (4.1)-(4.9)) on hand-computable cases."""
import math

import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core import quality as q
from nurbs_wb.errors import InputError


class Circle:
    """Minimal curve source: counter-clockwise circle about the origin from angle 0."""

    def __init__(self, radius=1.0, sweep=math.pi):
        self.r, self.length = radius, radius * sweep

    def point_at_length(self, xi):
        a = np.asarray(xi, float) / self.r
        return np.column_stack([self.r * np.cos(a), self.r * np.sin(a), 0 * a])

    def curvature_at_length(self, xi):
        return np.full(np.shape(xi), 1.0 / self.r)


class Line:
    length = 5.0

    def point_at_length(self, xi):
        xi = np.asarray(xi, float)
        return np.column_stack([0.6 * xi, 0.8 * xi, 0 * xi])

    def curvature_at_length(self, xi):
        return np.zeros(np.shape(xi))


def rational_circle(radius=1.0):
    """Exact NURBS half circle: two rational quadratic quarter arcs, spans [0,.5], [.5,1]."""
    w = math.sqrt(0.5)
    poles = radius * np.array([[1, 0, 0], [1, 1, 0], [0, 1, 0], [-1, 1, 0], [-1, 0, 0]], float)
    return BSplineCurve(2, [0, 0, 0, .5, .5, 1, 1, 1], poles, [1, w, 1, w, 1])


HALF = dict(parameters=[0.0, 0.5, 1.0], lengths=[0.0, math.pi / 2, math.pi])


def bezier_quarter():
    k = 0.5522847498
    return BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], [[1, 0, 0], [1, k, 0], [k, 1, 0], [0, 1, 0]])


def test_zero_at_data_points_and_positive_inside():
    res = q.positional_error(bezier_quarter(), Circle(), [0, 1], [0, math.pi / 2])
    assert res.errors.shape == (1, 129) and res.samples.shape == (1, 129)
    assert res.errors[0, 0] < 1e-12 and res.errors[0, -1] < 1e-12
    assert 1e-5 < res.max < 1e-3
    assert res.method == "iteration" and res.iterations > 0


def test_iteration_and_dense_inversion_agree():
    a = q.positional_error(bezier_quarter(), Circle(), [0, 1], [0, math.pi / 2], tol=1e-10)
    b = q.positional_error(bezier_quarter(), Circle(), [0, 1], [0, math.pi / 2], method="dense")
    assert abs(a.max - b.max) < 1e-6


def test_line_with_uneven_speed_gives_zero():
    # cubic whose parameter speed varies: the geometric parameterisation removes it
    poles = np.array([[0, 0, 0], [0.3, 0.4, 0], [1.5, 2.0, 0], [3.0, 4.0, 0]])
    res = q.positional_error(BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], poles), Line(),
                             [0, 1], [0, 5.0], tol=1e-12)
    assert res.max < 1e-9


def test_exact_circle_gives_zero():
    res = q.positional_error(rational_circle(), Circle(), tol=1e-12, **HALF)
    assert res.per_span.shape == (2,)
    assert res.max < 1e-9
    dense = q.positional_error(rational_circle(), Circle(), method="dense", **HALF)
    assert dense.max < 1e-5


def test_offset_circle_gives_the_offset():
    res = q.positional_error(rational_circle(1.1), Circle(), tol=1e-12, **HALF)
    assert np.allclose(res.errors, 0.1, atol=1e-9)


def test_curvature_error_of_exact_circle_is_zero_and_of_offset_is_known():
    for variant in q.CURVATURE_VARIANTS:
        c = q.curvature_error(rational_circle(), Circle(), variant=variant, **HALF)
        assert c.max_percent < 1e-8 and c.variant == variant and c.description
    c = q.curvature_error(rational_circle(2.0), Circle(), **HALF)
    assert c.max_percent == pytest.approx(50.0)     # |1/2 - 1| / 1


def test_curvature_error_in_words_and_straight_true_curves():
    """Panels describe the variant in words (no rho, |k|); a straight true curve (a line,
    curvature zero or round-off) is flagged, a circle is not."""
    for variant in q.CURVATURE_VARIANTS:
        c = q.curvature_error(rational_circle(), Circle(), variant=variant, rho_fraction=0.1,
                              **HALF)
        words = q.curvature_error_in_words(c)
        assert not c.straight and "rho" not in words and "|k" not in words
        assert ("10 % of the largest true curvature" in words) == (variant != "none")
    poles = np.array([[0, 0, 0], [1, 4 / 3, 0], [2, 8 / 3, 0], [3.0, 4.0, 0]])
    line = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], poles)

    class Noisy(Line):
        def curvature_at_length(self, xi):
            return 1e-30 * np.ones_like(np.asarray(xi, dtype=float))
    assert q.curvature_error(line, Line(), [0, 1], [0, 5]).straight
    assert q.curvature_error(line, Noisy(), [0, 1], [0, 5]).straight


def test_curvature_guard_near_inflection():
    class Flat(Line):
        def curvature_at_length(self, xi):
            return 1e-3 * (np.asarray(xi) - 2.5)    # inflection at 2.5
    poles = np.array([[0, 0, 0], [1, 4 / 3, 0], [2, 8 / 3, 0], [3.0, 4.0, 0]])
    line = BSplineCurve(3, [0, 0, 0, 0, 1, 1, 1, 1], poles)
    c = q.curvature_error(line, Flat(), [0, 1], [0, 5])
    assert c.rho == pytest.approx(0.05 * 2.5e-3, rel=1e-6)
    assert np.isfinite(c.max_percent) and c.max_percent == pytest.approx(100.0)
    near = np.abs(c.xi - 2.5) < 0.05          # |k_true| < rho: guarded denominator
    assert np.all(c.errors_percent[near] < 100.0)
    raw = q.curvature_error(line, Flat(), [0, 1], [0, 5], variant="none")
    assert np.allclose(raw.errors_percent[near & (np.abs(c.xi - 2.5) > 1e-9)], 100.0)


def test_bad_input_raises():
    with pytest.raises(InputError):
        q.positional_error(rational_circle(), Circle(), [0, 1], [0, 1, 2])
    with pytest.raises(InputError):
        q.curvature_error(rational_circle(), Circle(), variant="bogus", **HALF)


def test_points_and_curve_deviation():
    circ = rational_circle()
    a = np.linspace(0.1, 3.0, 50)
    pts = np.column_stack([1.25 * np.cos(a), 1.25 * np.sin(a), 0 * a])
    d = q.points_to_curve_distance(pts, circ)
    assert np.allclose(d.distances, 0.25, atol=1e-9)
    dev = q.curve_to_curve_deviation(rational_circle(1.1), circ)
    assert dev.max == pytest.approx(0.1, abs=1e-9)
    assert dev.per_span.shape == (2,) and np.allclose(dev.per_span, 0.1, atol=1e-9)
    assert q.curve_to_curve_deviation(circ, circ).max < 1e-9


class Cylinder:
    """Duck-typed surface: evaluate(u, v) pairwise, u = angle, v = height."""

    def __init__(self, r):
        self.r, self.domain = r, ((0.0, math.pi), (0.0, 2.0))

    def evaluate(self, u, v):
        u, v = np.asarray(u, float), np.asarray(v, float)
        return np.column_stack([self.r * np.cos(u), self.r * np.sin(u), v])


def test_surface_deviation():
    dev = q.surface_to_surface_deviation(Cylinder(1.2), Cylinder(1.0), n=15)
    assert dev.max == pytest.approx(0.2, abs=1e-6)
    pts = np.array([[0.0, 1.5, 1.0], [-0.5, 0.0, 0.3]])
    d = q.points_to_surface_distance(pts, Cylinder(1.0))
    assert np.allclose(d.distances, [0.5, 0.5], atol=1e-6)


def test_surface_deviation_with_core_bspline_surface():
    from nurbs_wb.core.bspline_surface import BSplineSurface
    k = [0, 0, 0, 0, 1, 1, 1, 1]
    g = np.linspace(0, 3, 4)
    P = np.stack(list(np.meshgrid(g, g, indexing="ij")) + [np.zeros((4, 4))], axis=-1)
    P[1:3, 1:3, 2] = 0.0
    Q = P.copy()
    Q[..., 2] += 0.1                                   # parallel plane, 0.1 above
    dev = q.surface_to_surface_deviation(BSplineSurface(3, 3, k, k, P),
                                         BSplineSurface(3, 3, k, k, Q), n=9)
    assert dev.max == pytest.approx(0.1, abs=1e-9)
    assert np.allclose(dev.distances, 0.1, atol=1e-9)


def test_nan_parameters_are_refused():
    import numpy as np
    import pytest
    from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
    from nurbs_wb.core.curve_source import CircleArc
    from nurbs_wb.core.quality import positional_error
    from nurbs_wb.errors import InputError
    arc = CircleArc((0, 0, 0), 1.0, 0.0, np.pi / 2)
    line = BSplineCurve(1, clamped_knots(1, []), [[1, 0, 0], [0, 1, 0]])
    with pytest.raises(InputError, match="finite"):
        positional_error(line, arc, [0.0, np.nan], [0.0, arc.length])

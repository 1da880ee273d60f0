"""Knot vectors (thesis (2.43)-(2.46)) and the Schoenberg-Whitney check."""
import numpy as np
import pytest
from scipy.interpolate import make_interp_spline

from nurbs_wb.core.knots import KNOT_METHODS, make_knots, periodic_knots
from nurbs_wb.errors import InputError, SingularSystemError


def params(n, seed=0):
    d = np.random.default_rng(seed).uniform(0.5, 1.5, n - 1)
    return np.r_[0, np.cumsum(d)] / d.sum()


def test_natural_cubic_is_thesis_2_45_and_2_46():
    s = params(8)
    assert np.array_equal(make_knots(s, 3, "natural", True),
                          np.r_[[0] * 4, s[1:-1], [1] * 4])            # (2.45)
    assert np.array_equal(make_knots(s, 3, "natural", False),
                          np.r_[[0] * 4, s[2:-2], [1] * 4])            # (2.46)


@pytest.mark.parametrize("k", [1, 2, 3, 5, 7])  # scipy: odd degrees and k=2
def test_unconstrained_natural_equals_scipy_not_a_knot(k):
    s = params(12)
    y = np.random.default_rng(1).normal(size=12)
    assert np.allclose(make_knots(s, k, "natural", False), make_interp_spline(s, y, k=k).t)


def test_averaged_is_piegl_tiller():
    s = params(9)
    p = 3
    un = make_knots(s, p, "averaged", False)       # P&T (9.8)
    assert np.allclose(un[p + 1:-p - 1], [s[j:j + p].mean() for j in range(1, 9 - p)])
    con = make_knots(s, p, "averaged", True)       # P&T (9.22), end derivatives
    assert np.allclose(con[p + 1:-p - 1], [s[j - 1:j + p - 1].mean() for j in range(1, 9 - p + 2)])


def test_uniform_is_2_43():
    s = np.linspace(0, 1, 7)
    assert np.allclose(make_knots(s, 3, "uniform", False), np.r_[[0] * 4, 0.25, 0.5, 0.75, [1] * 4])


@pytest.mark.parametrize("method", KNOT_METHODS)
@pytest.mark.parametrize("p", [2, 3, 4, 5])
@pytest.mark.parametrize("constrained", [True, False])
def test_shape_and_clamping(method, p, constrained):
    n = 10
    s = np.linspace(0, 1, n) if method == "uniform" else params(n)
    U = make_knots(s, p, method, constrained)
    n_poles = n + 2 if constrained else n
    assert len(U) == n_poles + p + 1
    assert np.all(np.diff(U) >= 0)
    assert np.all(U[:p + 1] == 0) and np.all(U[-p - 1:] == 1)
    assert np.all((U[p + 1:-p - 1] > 0) & (U[p + 1:-p - 1] < 1))


def test_uniform_singular_is_reported():
    s = np.r_[0, 0.01, 0.02, 0.03, 0.04, 0.05, 1.0]
    with pytest.raises(SingularSystemError, match="Schoenberg-Whitney"):
        make_knots(s, 3, "uniform", False)


def test_bad_requests():
    with pytest.raises(InputError, match="natural, averaged, uniform"):
        make_knots(params(5), 3, "chordal")
    with pytest.raises(InputError, match="at least 4 points"):
        make_knots(params(3), 3, "natural", False)
    with pytest.raises(InputError, match="degree"):
        make_knots(params(5), 0)
    with pytest.raises(InputError, match="degree >= 2"):
        make_knots(params(5), 1, constrained=True)


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5])
def test_periodic_knots(p):
    s = np.r_[params(7), 1.0 + params(7)[1]]   # 7 distinct points + return -> 8 values
    s = np.r_[0, np.cumsum(np.diff(s))] / (s[-1] - s[0])
    U = periodic_knots(s, p)
    N = len(s) - 1
    assert len(U) == N + 2 * p + 1
    d = np.diff(U)
    assert np.allclose(d[:p], d[N:N + p])      # uniformly (periodically) extended
    assert U[N + p] - U[p] == pytest.approx(1.0)
    if p % 2:
        assert U[p] == 0 and U[N + p] == 1
    with pytest.raises(InputError, match="closed"):
        periodic_knots(np.linspace(0, 1, p + 1), p)


@pytest.mark.parametrize("p", [1, 2, 3, 4, 5, 6])
@pytest.mark.parametrize("constrained", [True, False])
def test_natural_spans_equal_binary_search(p, constrained):
    from nurbs_wb.core.bspline import find_span
    from nurbs_wb.core.knots import natural_spans
    if constrained and p < 2:
        return
    s = params(14)
    U = make_knots(s, p, "natural", constrained)
    assert np.array_equal(natural_spans(14, p, constrained), find_span(p, U, s))

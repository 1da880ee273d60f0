"""Colour maps, legends and zebra stripes (docs/methods.md#analysis-maps,
docs/methods.md#analysis-zebra)."""
import numpy as np
import pytest

from nurbs_wb.core.analysis_maps import (NO_VALUE, colours, legend, stripe_values,
                                         value_range, zebra_coordinate)
from nurbs_wb.errors import InputError


def test_range_auto_symmetric_clipped_and_given():
    v = np.array([-1.0, 0.5, 2.0, np.nan])
    assert value_range(v) == (-1.0, 2.0)
    assert value_range(v, symmetric=True) == (-2.0, 2.0)
    assert value_range(v, vmin=0.0) == (0.0, 2.0)
    lo, hi = value_range(np.r_[np.zeros(98), -50.0, 50.0], clip=1.0)
    assert -1 < lo <= 0 <= hi < 1
    lo, hi = value_range([3.0, 3.0])
    assert lo < 3.0 < hi
    with pytest.raises(InputError, match="greater"):
        value_range(v, vmin=1.0, vmax=1.0)


def test_colours_ends_middle_and_missing():
    c = colours([0.0, 1.0, 0.5, 9.0, np.nan], 0.0, 1.0)
    assert np.allclose(c[0], [0, 0, 1]) and np.allclose(c[1], [1, 0, 0])
    assert np.allclose(c[2], [0, 1, 0]) and np.allclose(c[3], c[1])
    assert np.allclose(c[4], NO_VALUE)
    d = colours([0.0], -1.0, 1.0, "diverging")
    assert np.allclose(d[0], [1, 1, 1])
    vals, cols = legend(-2.0, 2.0, ticks=5)
    assert np.allclose(vals, [-2, -1, 0, 1, 2]) and cols.shape == (5, 3)
    with pytest.raises(InputError):
        colours([0.0], 0, 1, "sepia")


def test_zebra_is_a_function_of_the_normal_with_the_stripe_period():
    # normals turning about the stripe axis: the reflected eye turns twice as fast
    th = np.linspace(-0.4, 0.4, 801)
    n = np.stack([np.zeros_like(th), np.sin(th), np.cos(th)], -1)
    z = zebra_coordinate(n, eye=(0, 0, 1), axis=(1, 0, 0), stripes=10)
    assert np.allclose(np.diff(z), np.diff(z)[0])                     # linear in the angle
    assert np.isclose(abs(z[-1] - z[0]), 2 * 0.8 * 10 / np.pi)
    s = stripe_values(z)
    assert set(s) == {0, 1}
    # equal normals, equal stripes (the stripes are continuous across a G1 edge)
    assert np.allclose(zebra_coordinate(n[::-1], stripes=10)[::-1], z)
    with pytest.raises(InputError):
        zebra_coordinate(n, eye=(0, 0, 0))

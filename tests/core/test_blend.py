"""Blend curves (docs/methods.md#blend): G1/G2/G3 at each end on lines, arcs and B-splines,
the degree rule, the magnitude methods, and the refusals."""
import itertools

import numpy as np
import pytest

from nurbs_wb.core.blend import (BlendEnd, bezier_blend, blend_curve, fo_blend_magnitudes,
                                 BlendInputs, minimum_degree)
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.conics import arc_curve
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.join_continuity import arc_length_jet, join_measures, reversed_jet
from nurbs_wb.core.quality import curvature_variation
from nurbs_wb.errors import InputError, MethodDomainError


def _line():
    return BSplineCurve(1, [0, 0, 1, 1], [[-6.0, -2.0, 0.0], [-1.0, 0.0, 0.5]])


def _arc():
    return arc_curve(centre=(7.0, 1.0, 0.0), radius=2.0, start_deg=200.0, end_deg=320.0)


def _bspline():
    a = np.linspace(0, 2, 7)
    curve, _ = interpolate_curve(np.c_[8 + 2 * a, -3 + np.sin(a), 0.3 * a * a])
    return curve


EDGES = {"line": _line, "arc": _arc, "bspline": _bspline}


def _end(curve, at_end, leaving):
    """BlendEnd at one end of ``curve`` (``at_end``: its last point), oriented so that the
    blend leaves (``leaving``: the blend starts there) or enters the curve."""
    u = curve.domain[1] if at_end else curve.domain[0]
    d = curve.derivatives(np.array([u]), 3)[0]
    jet = arc_length_jet(d[1], d[2], d[3])
    # the blend continues the first curve beyond its end, and enters the second from its
    # start: reverse where the curve runs the other way
    if leaving != at_end:
        jet = reversed_jet(jet)
    return BlendEnd(d[0], *jet), jet


def _measure(blend, end0, jet0, end1, jet1):
    d = blend.derivatives(np.array([0.0, 1.0]), 3)
    ja, jb = (arc_length_jet(*d[i, 1:]) for i in (0, 1))
    L = blend.arc_length()
    return (join_measures(end0.point, jet0, d[0, 0], ja, L),
            join_measures(d[1, 0], jb, end1.point, jet1, L))


@pytest.mark.parametrize("first, second", list(itertools.product(EDGES, EDGES)))
@pytest.mark.parametrize("k0, k1", [(1, 1), (2, 2), (3, 3), (1, 3), (3, 1), (2, 3)])
def test_blends_reach_the_continuity_asked_for(first, second, k0, k1):
    e0, j0 = _end(EDGES[first](), at_end=True, leaving=True)
    e1, j1 = _end(EDGES[second](), at_end=False, leaving=False)
    if second == first:                       # a second copy, moved away
        e1 = BlendEnd(e1.point + [0.0, 9.0, 0.0], e1.tangent, e1.curvature,
                      e1.curvature_derivative)
    blend, rec = blend_curve(e0, e1, continuity=(k0, k1))
    assert rec.degree == minimum_degree((k0, k1)) == k0 + k1 + 1
    m0, m1 = _measure(blend, e0, j0, e1, j1)
    for m, k in ((m0, k0), (m1, k1)):
        assert m.gap < 1e-12 * m.length and m.angle < 1e-10
        if k >= 2:
            assert m.curvature < 1e-9
        if k >= 3:
            assert m.g3 < 1e-9
        assert m.continuity == "G%d" % k or (m.continuity > "G%d" % k)


def test_blend_from_the_start_of_an_edge_continues_it_backwards():
    arc = _arc()
    e0, j0 = _end(arc, at_end=False, leaving=True)           # leave the arc's first point
    e1, j1 = _end(_line(), at_end=True, leaving=False)       # arrive at the line's last point
    blend, _ = blend_curve(e0, e1, continuity=(2, 2))
    m0, m1 = _measure(blend, e0, j0, e1, j1)
    assert m0.continuity == "G2" and m1.continuity == "G2"
    start_dir = blend.derivative(0.0)
    assert start_dir @ arc.derivative(arc.domain[0]) < 0      # away from the arc


def test_a_degree_too_low_is_refused_with_the_degree_needed():
    e0, _ = _end(_arc(), True, True)
    e1, _ = _end(_bspline(), False, False)
    with pytest.raises(InputError, match="raise the degree to 7"):
        blend_curve(e0, e1, continuity=(3, 3), degree=5)
    with pytest.raises(InputError, match="G1, G2 or G3"):
        blend_curve(e0, e1, continuity=(4, 1))


def test_higher_degree_g2_blend_is_the_quintic():
    """The free poles minimise the jerk energy, whose minimiser with G2 ends is quintic."""
    e0, _ = _end(_arc(), True, True)
    e1, _ = _end(_bspline(), False, False)
    q5, _ = blend_curve(e0, e1, continuity=(2, 2))
    q7, rec = blend_curve(e0, e1, continuity=(2, 2), degree=7)
    assert rec.free_poles == 2
    u = np.linspace(0, 1, 101)
    assert np.abs(q5.evaluate(u) - q7.evaluate(u)).max() < 1e-10


def test_fo_speeds_make_the_cubic_blend_orthogonal_at_both_ends():
    e0, _ = _end(_arc(), True, True)
    e1, _ = _end(_bspline(), False, False)
    tau = fo_blend_magnitudes(BlendInputs(e0, e1, (1, 1), 3))
    cubic, _ = bezier_blend(e0, e1, tau[0], tau[1], (1, 1))
    d2 = cubic.derivatives(np.array([0.0, 1.0]), 2)[:, 2]
    assert abs(d2[0] @ e0.tangent) < 1e-12 * np.linalg.norm(d2[0])
    assert abs(d2[1] @ e1.tangent) < 1e-12 * np.linalg.norm(d2[1])


def test_magnitude_methods():
    e0, _ = _end(_line(), True, True)
    e1, _ = _end(_bspline(), False, False)
    fo, rfo = blend_curve(e0, e1, magnitudes="FO")
    mv, rmv = blend_curve(e0, e1, magnitudes="MinVariation")
    assert curvature_variation(mv) <= curvature_variation(fo) + 1e-12
    own, rown = blend_curve(e0, e1, magnitudes="Own")
    from nurbs_wb.core.parameterisation import segment_magnitudes
    d = e1.point - e0.point
    c = np.linalg.norm(d)
    a, b = segment_magnitudes("W1", c, d @ e0.tangent / c, d @ e1.tangent / c,
                              e0.tangent @ e1.tangent)
    assert np.isclose(rown.tau0, a) and np.isclose(rown.tau1, b)
    typed, rt = blend_curve(e0, e1, magnitudes="Custom", end_magnitudes=(2.0, 5.0))
    assert np.isclose(np.linalg.norm(typed.derivative(0.0)), 2.0)
    assert np.isclose(np.linalg.norm(typed.derivative(1.0)), 5.0)
    with pytest.raises(InputError, match="two positive"):
        blend_curve(e0, e1, magnitudes="Custom", end_magnitudes=(2.0, -1.0))
    away, _ = _end(_arc(), True, True)                 # leaves at 151 deg to the chord
    with pytest.raises(MethodDomainError, match="use FO or MinVariation"):
        blend_curve(away, e1, magnitudes="Own")


def test_tangents_pointing_apart_fall_back_with_a_warning():
    e0 = BlendEnd([0.0, 0, 0], [-1.0, 0, 0], [0.0, 0, 0])
    e1 = BlendEnd([1.0, 0, 0], [-1.0, 0, 0], [0.0, 0, 0])
    _, rec = blend_curve(e0, e1, continuity=(1, 1))
    assert rec.tau0 > 0 and rec.tau1 > 0 and rec.warnings


def test_coincident_ends_and_missing_derivatives_are_refused():
    e = BlendEnd([0.0, 0, 0], [1.0, 0, 0], [0.0, 1, 0])
    with pytest.raises(InputError, match="coincide"):
        blend_curve(e, BlendEnd([0.0, 0, 0], [0.0, 1, 0], [1.0, 0, 0]))
    with pytest.raises(InputError, match="curvature derivative"):
        blend_curve(e, BlendEnd([3.0, 0, 0], [1.0, 0, 0], [0, 1.0, 0]), continuity=(3, 1))

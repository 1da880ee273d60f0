"""Computations stay finite at every accepted size (docs/methods.md#decision-scale-safe):
each test is a falsifying example of the fuzz suite (a numpy RuntimeWarning on the way),
run with RuntimeWarning as an error, against the same data at ordinary size or the
documented NurbsError."""
import numpy as np
import pytest

from nurbs_wb.core import parameterisation as par
from nurbs_wb.core.blend import BlendEnd, blend_curve
from nurbs_wb.core.constraints import EndCondition, circle_curvature
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.scale import SAFE_RANGE, box_diagonal, column_ranges, power_scale
from nurbs_wb.errors import InputError, MethodDomainError

pytestmark = pytest.mark.filterwarnings("error::RuntimeWarning")

BIG = 1e95


def test_power_scale_is_an_exact_power_of_four_outside_the_safe_range():
    assert power_scale([3.0, -7.0]) == 1.0                  # ordinary data: untouched
    assert power_scale([]) == power_scale([0.0]) == power_scale([np.inf]) == 1.0
    for big in (BIG, 3e-60, 2.0 * SAFE_RANGE[1], 0.5 * SAFE_RANGE[0]):
        k = power_scale([big / 3.0, -big])
        m, e = np.frexp(k)
        assert m == 0.5 and (e - 1) % 2 == 0                # 4**n
        assert 0.25 <= big / k <= 4.0


def test_ca_of_nearly_collinear_points_at_1e95():
    """Open CA, degree 1: the cross products of the chords overflowed, the circle radii went
    to zero and the parameters to NaN."""
    P = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 2.22784168e-214]]) * BIG
    curve, rec = interpolate_curve(P, degree=1, parameterisation="CA", constrained=False)
    assert np.all(np.isfinite(curve.poles))
    np.testing.assert_allclose(rec.parameters, [0, 0.25, 0.5, 0.75, 1.0], rtol=0, atol=1e-15)


def test_closed_ca_at_1e95_matches_the_same_points_at_size_1():
    P = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0.3], [3, 0, 0.3]])
    big = par.ca_params(P * BIG, closed=True)
    np.testing.assert_allclose(big, par.ca_params(P, closed=True), rtol=1e-14, atol=0)
    np.testing.assert_allclose(par.ca_arc_lengths(P * BIG, closed=True),
                               par.ca_arc_lengths(P, closed=True) * BIG, rtol=1e-14)
    curve, rec = interpolate_curve(P * BIG, degree=1, parameterisation="CA", closed=True)
    assert np.all(np.isfinite(rec.parameters)) and np.all(np.diff(rec.parameters) > 0)


@pytest.mark.parametrize("scale", [BIG, 1e-95])
def test_co_at_extreme_sizes_matches_the_same_points_at_size_1(scale):
    """CO's ratios hold fourth powers of the chords."""
    P = np.array([[0, 0, 0], [1, 0.2, 0], [2, 0.1, 0.3], [3.5, 0, 0.3], [4, 1, 0]])
    np.testing.assert_allclose(par.co_params(P * scale), par.co_params(P), rtol=1e-13)


def test_end_curvature_estimate_at_1e95():
    """An estimated end curvature (order 2, no curvature given): the circle through the
    last three points overflowed (fourth powers of the chords)."""
    P = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [5, 0, 0],
                  [6, 0, 0.3]])
    ends = dict(start_condition=EndCondition(order=0), end_condition=EndCondition(order=2))
    curve, rec = interpolate_curve(P * BIG, degree=2, parameterisation="CL", **ends)
    small = interpolate_curve(P, degree=2, parameterisation="CL", **ends)[1]
    np.testing.assert_allclose(rec.constraints.end.curvature * BIG,
                               small.constraints.end.curvature, rtol=1e-12, atol=1e-14)
    assert np.all(np.isfinite(curve.poles))


def test_circle_curvature_is_one_over_the_radius_at_every_size():
    for size in (1.0, BIG, 1e-95):
        a, b, c = (np.array(v) * size for v in ([1.0, 0, 0], [0, 1.0, 0], [-1.0, 0, 0]))
        np.testing.assert_allclose(circle_curvature(a, b, c), [-1.0 / size, 0, 0],
                                   rtol=1e-14)


def test_w1_intervals_beyond_a_double_name_the_segment():
    """W1 with a tangent normal to its chords up to 1e-25: b = (2 - alpha^2) c / y came out
    near 1e25 c, the parameter intervals underflowed to zero and the end magnitudes divided
    by them."""
    P = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0]])
    with pytest.raises(MethodDomainError, match=r"W1 gives intervals too unequal.*"
                                                r"segment \d \(from point \d\).*use CL"):
        interpolate_curve(P, degree=2, parameterisation="W1",
                          point_constraints=[(1, np.array([1.03397577e-25, 0.0, 1.0]))])
    t = np.array([1e-15, 0.0, 1.0])                 # less extreme: finite, increasing
    curve, rec = interpolate_curve(P, degree=2, parameterisation="W1",
                                   point_constraints=[(1, t / np.linalg.norm(t))])
    assert np.all(np.diff(rec.parameters) >= par.MIN_INTERVAL)


def test_check_intervals_accepts_min_interval_and_names_the_curve_of_a_stack():
    s = np.array([0.0, par.MIN_INTERVAL, 1.0])
    par.check_intervals(s, "CL")
    stack = np.array([[0.0, 0.5, 1.0], [0.0, 1.0, 1.0]])
    with pytest.raises(MethodDomainError, match=r"curve 2, segment 2 \(from point 2\)"):
        par.check_intervals(stack, "W1")


def test_blend_with_end_jets_out_of_proportion_is_refused():
    """MinVariation between ends 1e95 apart with a curvature derivative of 1: the poles
    reach ~1e283 (the measure overflowed on the way)."""
    start = BlendEnd(np.zeros(3), np.array([1.0, 0, 0]))
    end = BlendEnd(np.array([0, 0, BIG]), np.array([1.0, 0, 0]), np.zeros(3),
                   np.array([0, 0, 1.0]))
    with pytest.raises(InputError, match="poles would reach .* out of proportion"):
        blend_curve(start, end, continuity=(1, 3), degree=5, magnitudes="MinVariation")


def test_min_variation_with_a_huge_jet_inside_the_limit():
    """A curvature derivative of 1e90 on a unit chord: poles near 1e91 are accepted, and the
    measure (sixth powers of the derivatives) must not overflow."""
    start = BlendEnd(np.zeros(3), np.array([1.0, 0, 0]))
    end = BlendEnd(np.array([0, 0, 1.0]), np.array([1.0, 0, 0]), np.zeros(3),
                   np.array([0, 0, 1e90]))
    curve, rec = blend_curve(start, end, continuity=(1, 3), degree=5,
                             magnitudes="MinVariation")
    assert np.all(np.isfinite(curve.poles)) and 1e90 < np.abs(curve.poles).max() < 1e100
    assert np.isfinite(rec.tau0) and np.isfinite(rec.tau1)


def test_cpd_spacing_of_a_curve_at_1e95_matches_size_1():
    """CPD spacing reads the curvature of a spline source: |C' x C''| overflowed (squared
    norms of products of two 1e95 derivatives)."""
    from nurbs_wb.core.curve_source import SplineSource
    from nurbs_wb.core.spacing import space_points
    P = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0.3],
                  [4.54030231, 0.841470985, 0.3]])
    spaced = [space_points(SplineSource(interpolate_curve(P * f, parameterisation="CL")[0]),
                           3, spacing="cpd")[1].lengths / f for f in (BIG, 1.0)]
    np.testing.assert_allclose(spaced[0], spaced[1], rtol=1e-9, atol=0)


def test_curvatures_from_derivatives_at_every_size():
    from nurbs_wb.core.scale import curvatures_from_derivatives
    d1, d2 = np.array([[2.0, 0, 0], [0, 0, 0]]), np.array([[0, 3.0, 0], [1.0, 0, 0]])
    for f in (1.0, 1e160, 1e-160):                 # C' x C'' at 1e160: 1e320
        np.testing.assert_allclose(curvatures_from_derivatives(d1 * f, d2 * f),
                                   [0.75 / f, 0.0], rtol=1e-15)
        np.testing.assert_allclose(curvatures_from_derivatives(d1 * f, d2 * f, [0, 0, -1.0]),
                                   [-0.75 / f, 0.0], rtol=1e-15)


def test_own_blend_speeds_with_a_tangent_normal_to_the_chord_to_round_off():
    """Own (W1) with the end tangent at 90 deg to the chord up to 2e-317: b = c/y
    overflowed; an infinite speed is outside Own's domain, and FO's nearly-zero speeds
    give way to chord-length ones."""
    from nurbs_wb.core.blend import own_blend_magnitudes, BlendInputs
    start = BlendEnd(np.array([0, 0, 7.0]), np.array([1.0, 0, 0]))
    end = BlendEnd(np.array([0, 1.6975966e-316, 0]), np.array([0, 1.0, 0]))
    with pytest.raises(MethodDomainError, match="within 90 deg"):
        own_blend_magnitudes(BlendInputs(start, end, (1, 1), 3))
    curve, rec = blend_curve(start, end, continuity=(1, 1), magnitudes="FO")
    assert (rec.tau0, rec.tau1) == (7.0, 7.0) and any("chord-length" in w for w in rec.warnings)


@pytest.mark.parametrize("shape", [(1, 3), (7, 3), (1000, 2), (50, 4, 3)])
def test_column_ranges_equal_numpys_peak_to_peak_bit_for_bit(shape):
    v = np.random.default_rng(5).normal(size=shape) * 10.0 ** np.arange(shape[-1])
    flat = v.reshape(shape[0], -1)
    assert np.array_equal(column_ranges(v), np.ptp(flat, axis=0))
    assert box_diagonal(v[..., :]) == float(np.linalg.norm(np.ptp(flat, axis=0)))
    assert np.array_equal(column_ranges(np.zeros((0, 3))), np.zeros(3))
    assert np.array_equal(column_ranges(np.array([3.0, -1.0, 2.5])), [4.0])


def _wavy_curve(scale=1.0):
    from nurbs_wb.core.bspline import BSplineCurve
    P = np.array([[0, 0, 0], [1, 2, 0], [3, -1, 1], [4, 1, 0.5], [6, 0, 0], [7, 2, 1]]) * scale
    return BSplineCurve(3, [0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1], P)


@pytest.mark.parametrize("scale", [BIG, 1e-95])
def test_curvature_vectors_and_variation_at_extreme_sizes(scale):
    """The comb's curvature vectors hold fourth powers of the first derivative and the
    curvature variation sixth powers: at 1e95 they overflowed to NaN/0."""
    from nurbs_wb.core.quality import curvature_variation
    from nurbs_wb.core.scale import (curvature_vectors_from_derivatives,
                                     curvatures_from_derivatives)
    u = np.linspace(0, 1, 41)
    small, big = _wavy_curve().derivatives(u, 2), _wavy_curve(scale).derivatives(u, 2)
    K1 = curvature_vectors_from_derivatives(small[:, 1], small[:, 2])
    Kb = curvature_vectors_from_derivatives(big[:, 1], big[:, 2])
    np.testing.assert_allclose(Kb * scale, K1, rtol=1e-12, atol=1e-14 * np.abs(K1).max())
    np.testing.assert_allclose(np.linalg.norm(K1, axis=1),
                               curvatures_from_derivatives(small[:, 1], small[:, 2]), rtol=1e-13)
    v1 = curvature_variation(_wavy_curve())
    assert v1 > 0
    np.testing.assert_allclose(curvature_variation(_wavy_curve(scale)) * scale ** 3, v1,
                               rtol=1e-12)


def test_curvature_vector_is_the_circle_centre_direction_over_the_radius():
    t = np.linspace(0.1, 6, 30)
    r = 2.5
    d1 = np.c_[-r * np.sin(t), r * np.cos(t), 0 * t] * 3.0          # speed 3 r
    d2 = np.c_[-r * np.cos(t), -r * np.sin(t), 0 * t] * 9.0
    from nurbs_wb.core.scale import curvature_vectors_from_derivatives
    K = curvature_vectors_from_derivatives(d1, d2)
    np.testing.assert_allclose(K, -np.c_[np.cos(t), np.sin(t), 0 * t] / r, atol=1e-15)
    assert np.array_equal(curvature_vectors_from_derivatives(np.zeros((1, 3)), np.ones((1, 3))),
                          np.zeros((1, 3)))

"""Headless FreeCAD: with a repeated point dropped before the build, every warning and error
of a curve object names the data points and segments as the user gave them
(docs/design.md#point-numbers); without repeats the numbers are those of the core."""
import math

import FreeCAD
import pytest

from conftest import assert_valid
from nurbs_wb.errors import NurbsError
from nurbs_wb.features.interpolated_curve import make_interpolated_curve

V = FreeCAD.Vector


def repeated(points, after=0):
    """``points`` with point ``after`` (0-based) given twice: the copy is dropped."""
    return list(points[:after + 1]) + [points[after]] + list(points[after + 1:])


#: doubles back at its 3rd point (2, 0, 0)
BACK = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (1, 0, 0), (1, 1, 0)]
#: turns back sharply at its 3rd point: CO is unstable there
HAIRPIN = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (-1, 0.1, 0), (-2, 0.3, 0)]
#: one hairpin between its 4th and 5th points: W1 is undefined on segment 4
LONG = [(0, 0, 0), (4, 2, 0), (8, 3, 0), (12, 3, 0), (6, 3.5, 0), (10, 6, 0), (14, 8, 0),
        (18, 9, 0)]
#: its last two points 1e-4 apart
CLOSE_END = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (2.0001, 1, 0)]
LINE = [(0, 0, 0), (1, 0, 0), (2, 0, 0), (3, 0, 0), (4, 0, 0), (5, 0, 0)]
#: a sine through 8 evenly spaced points
SINE = [(float(x), math.sin(x), 0.0) for x in range(8)]


def _warnings(curve):
    assert_valid(curve)
    return "\n".join(curve.Warnings)


@pytest.mark.parametrize("points, number", [(BACK, 3), (repeated(BACK), 4)])
def test_a_doubled_back_tangent_names_the_point_as_given(doc, points, number):
    text = _warnings(make_interpolated_curve(points=points, doc=doc, Parameterisation="CL"))
    assert "double back (first: point %d)" % number in text


@pytest.mark.parametrize("points, number", [(HAIRPIN, 3), (repeated(HAIRPIN), 4)])
def test_co_unstable_names_the_point_as_given(doc, points, number):
    with pytest.raises(NurbsError, match=r"CO is unstable at point %d \(" % number):
        make_interpolated_curve(points=points, doc=doc, Parameterisation="CO")


@pytest.mark.parametrize("points, where, segments", [
    (LONG, "segment 4 (points 4-5) of 7", [4]),
    (repeated(LONG), "segment 5 (points 5-6) of 8", [5]),
    # the repeat inside the segment: it runs from the kept point 4 to point 6
    (repeated(LONG, after=3), "segment 4 (points 4-6) of 8", [4])])
def test_the_w_fallback_names_its_segment_as_given(doc, points, where, segments):
    curve = make_interpolated_curve(points=points, doc=doc, Parameterisation="W1",
                                    Strict=False)
    assert "W1 is undefined on %s " % where in _warnings(curve)
    assert list(curve.FallbackSegments) == segments


@pytest.mark.parametrize("points, number", [(LONG, 4), (repeated(LONG), 5)])
def test_a_strict_w1_names_the_segment_as_given(doc, points, number):
    with pytest.raises(NurbsError, match=r"W1 fails on segment %d \(from point %d\)"
                       % (number, number)):
        make_interpolated_curve(points=points, doc=doc, Parameterisation="W1", Strict=True)


@pytest.mark.parametrize("points, tangent_point, number", [(LINE, 3, 3),
                                                           (repeated(LINE), 4, 4)])
def test_unequal_intervals_name_the_segment_as_given(doc, points, tangent_point, number):
    """The typed tangent sits at the same place (the 3rd distinct point) in both."""
    with pytest.raises(NurbsError, match=r"intervals too unequal .*segment %d \(from point "
                                         r"%d\)" % (number, number)):
        make_interpolated_curve(points=points, doc=doc, Degree=2, Parameterisation="W1",
                                TangentPoints=[tangent_point],
                                PointTangents=[V(1.03397577e-25, 0, 1)])


@pytest.mark.parametrize("points, pair", [(CLOSE_END, "4 and 5"),
                                          (repeated(CLOSE_END), "5 and 6")])
def test_the_pole_spread_names_the_close_pair_as_given(doc, points, pair):
    curve = make_interpolated_curve(points=points, doc=doc, Parameterisation="CL",
                                    Knots="averaged", Magnitudes="Custom",
                                    CustomEndMagnitudes=[10.0, 1.0])
    assert "points %s are very close" % pair in _warnings(curve)


@pytest.mark.parametrize("points, number", [(SINE, 4), (repeated(SINE), 5)])
def test_the_pole_spread_names_the_conditioned_point_as_given(doc, points, number):
    """No close pair: the warning blames the derivative condition at the 4th distinct
    point (a tangent across the data with a huge magnitude)."""
    curve = make_interpolated_curve(points=points, doc=doc, Parameterisation="CL",
                                    Knots="averaged", Constrained=False,
                                    TangentPoints=[number], PointTangents=[V(0, 0, 1)],
                                    PointMagnitudes=[1e4])
    assert "the derivative conditions (at point %d) pull" % number in _warnings(curve)


@pytest.mark.parametrize("points, number", [(LONG, 4), (repeated(LONG), 5)])
def test_a_zero_point_tangent_names_the_point_as_given(doc, points, number):
    with pytest.raises(NurbsError, match="the tangent at point %d is zero" % number):
        make_interpolated_curve(points=points, doc=doc, Parameterisation="CL",
                                TangentPoints=[number], PointTangents=[V(0, 0, 0)])


@pytest.mark.parametrize("points, number", [(LONG, 4), (repeated(LONG), 5)])
def test_a_curvature_s_tangential_part_names_the_point_as_given(doc, points, number):
    curve = make_interpolated_curve(points=points, doc=doc, Parameterisation="CL",
                                    TangentPoints=[number], PointTangents=[V(1, 0, 0)],
                                    CurvaturePoints=[number], PointCurvatures=[V(1, 1, 0)])
    assert "point %d: the curvature vector's component along the tangent" % number \
        in _warnings(curve)


def test_a_closed_curve_s_seam_does_not_shift_the_numbers(doc):
    """The seam rolls the points inside the core; the W fallback still names the segment
    between the 4th and 5th points as given (the 3rd and 4th distinct ones)."""
    loop = [(0, 0, 0), (10, 0, 0), (10, 0, 0), (14, 8, 0), (5, 12, 0), (10, 12, 0),
            (-4, 6, 0)]
    for seam in (1, 4):
        curve = make_interpolated_curve(points=loop, doc=doc, closed=True, seam_point=seam,
                                        Parameterisation="W1", Strict=False)
        text = _warnings(curve)
        assert "point 3 repeats the point before it" in text
        assert "W1 is undefined on segment 4 (points 4-5) of 7 " in text, (seam, text)
        assert list(curve.FallbackSegments) == [4]


@pytest.mark.parametrize("options, message", [
    (dict(TangentPoints=[10], PointTangents=[V(1, 0, 0)]),
     "has point 10 but the curve has 9 data points"),
    (dict(closed=True, seam_point=10),
     "Seam is 10 but the curve has 9 data points: give a point number from 1 to 9"),
    (dict(TangentPoints=[5], PointTangents=[V(1, 0, 0)], CurvaturePoints=[6],
          PointCurvatures=[V(0, 1, 0)]), r"CurvaturePoints \[6\] have no tangent")])
def test_out_of_range_conditions_name_the_points_as_given(doc, options, message):
    with pytest.raises(NurbsError, match=message):           # 9 points as given, 8 kept
        make_interpolated_curve(points=repeated(LONG), doc=doc, **options)


@pytest.mark.parametrize("points, number", [(None, 4), ("repeated", 5)])
def test_the_fitted_curve_names_the_point_as_given(doc, points, number):
    import numpy as np
    from nurbs_wb.features.fitted_curve import make_fitted_curve
    t = np.linspace(0, 1, 12)
    spike = [tuple(p) for p in np.c_[t, np.where(np.arange(12) == 6, 1.0, 0.0), 0 * t]]
    with pytest.raises(NurbsError, match="cannot be reached with degree 7: point %d stays"
                                         % number):
        make_fitted_curve(points=spike if points is None else repeated(spike), doc=doc,
                          tolerance=1e-9, degree=7)


@pytest.mark.parametrize("points, where, segments", [
    (LONG, "segment 4 (points 4-5) of 7", [4]),
    (repeated(LONG), "segment 5 (points 5-6) of 8", [5])])
def test_the_least_squares_curve_names_its_fallback_segment_as_given(doc, points, where,
                                                                     segments):
    from nurbs_wb.features.approximated_curve import make_approximated_curve
    curve = make_approximated_curve(points=points, doc=doc, n_poles=6, parameterisation="W1")
    assert "W1 is undefined on %s " % where in _warnings(curve)
    assert list(curve.FallbackSegments) == segments

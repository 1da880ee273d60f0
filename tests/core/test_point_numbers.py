"""Point and segment numbers in the core's messages (docs/design.md#point-numbers): ``k + 1``
for every direct core call, the numbers of the points as given inside
``numbered_as_given(PointNumbering(kept))``, which the curve objects use after dropping
repeated points (their objects are tested in tests/freecad/test_given_point_numbers.py)."""
import numpy as np
import pytest

from nurbs_wb.core.constraints import point_constraints
from nurbs_wb.core.fit_tolerance import fit_curve
from nurbs_wb.core.interpolate import interpolate_curve, repeated_points
from nurbs_wb.core.point_numbers import (PointNumbering, current_numbering, numbered_as_given,
                                         point_number, seam_numbering, segment_count,
                                         segment_points, shown_numbers)
from nurbs_wb.core.records import FallbackWarning
from nurbs_wb.errors import NurbsError

LONG = np.array([(0, 0, 0), (4, 2, 0), (8, 3, 0), (12, 3, 0), (6, 3.5, 0), (10, 6, 0),
                 (14, 8, 0), (18, 9, 0)], dtype=float)
HAIRPIN = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [-1, 0.1, 0], [-2, 0.3, 0.0]])
BACK = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [1, 0, 0.0], [1, 1, 0]])
CLOSE_END = np.array([(0, 0, 0), (1, 0, 0), (2, 0, 0), (2, 1, 0), (2.0001, 1, 0)], float)
LINE = np.array([[0.0, 0, 0], [1, 0, 0], [2, 0, 0], [3, 0, 0], [4, 0, 0], [5, 0, 0]])
SPIKE = np.c_[np.linspace(0, 1, 12), np.where(np.arange(12) == 6, 1.0, 0.0), np.zeros(12)]


def as_given(Q):
    """``Q`` as a user gave it with its first point twice, and its numbering once the
    copy is dropped (the core builds on ``Q``)."""
    given = np.insert(Q, 1, Q[0], axis=0)
    return PointNumbering(~repeated_points(given))


def text(build, numbering=None):
    with numbered_as_given(numbering):
        try:
            return "\n".join(str(w) for w in build()[1].warnings)
        except NurbsError as exc:
            return str(exc)


#: (points, build on them, the text without a numbering (as before), the text with the
#: first point given twice)
FAMILIES = {
    "tangents": (BACK, lambda Q: interpolate_curve(Q, parameterisation="CL"),
                 "double back (first: point 3)", "double back (first: point 4)"),
    "CO": (HAIRPIN, lambda Q: interpolate_curve(Q, parameterisation="CO"),
           "CO is unstable at point 3 (", "CO is unstable at point 4 ("),
    "W fallback": (LONG, lambda Q: interpolate_curve(Q, parameterisation="W1", strict=False),
                   "W1 is undefined on segment 4 (points 4-5) of 7 (a tangent turns too far "
                   "from its chord there); the W0RP magnitudes were used there instead "
                   "(docs/methods.md#decision-w-fallback)",
                   "W1 is undefined on segment 5 (points 5-6) of 8 ("),
    "W strict": (LONG, lambda Q: interpolate_curve(Q, parameterisation="W1"),
                 "W1 fails on segment 4 (from point 4) (",
                 "W1 fails on segment 5 (from point 5) ("),
    "intervals": (LINE, lambda Q: interpolate_curve(
                      Q, degree=2, parameterisation="W1",
                      point_constraints=[(2, [1.03397577e-25, 0, 1])]),
                  "unequal for a knot vector: segment 3 (from point 3) gets",
                  "unequal for a knot vector: segment 4 (from point 4) gets"),
    "pole spread": (CLOSE_END, lambda Q: interpolate_curve(
                        Q, parameterisation="CL", knots="averaged", magnitudes="Custom",
                        end_magnitudes=[10.0, 1.0]),
                    "points 4 and 5 are very close", "points 5 and 6 are very close"),
    "zero tangent": (LONG, lambda Q: interpolate_curve(Q, point_constraints=[(3, [0, 0, 0])]),
                     "the tangent at point 4 is zero", "the tangent at point 5 is zero"),
    "curvature": (LONG, lambda Q: interpolate_curve(
                      Q, parameterisation="CL", point_constraints=[(3, [1, 0, 0], None,
                                                                    [1, 1, 0])]),
                  "point 4: the curvature vector's component along the tangent",
                  "point 5: the curvature vector's component along the tangent"),
    "fit": (SPIKE, lambda Q: fit_curve(Q, 1e-9, degree=7),
            "degree 7: point 4 stays", "degree 7: point 5 stays"),
}


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_each_message_family_counts_the_points_as_given(family):
    Q, build, plain, given = FAMILIES[family]
    assert plain in text(lambda: build(Q))
    shown = text(lambda: build(Q), as_given(Q))
    assert given in shown and plain not in shown
    assert current_numbering() is None                  # the numbering ends with the block


def test_the_numbering_maps_kept_points_and_back():
    n = PointNumbering([True, False, False, True, True, False, True])
    assert [n.number(k) for k in range(4)] == [1, 4, 5, 7]
    assert n.number(-1) == 7 and n.number(4) == 8 and n.dropped == 3 and n.given == 7
    # a dropped point counts as the kept one before it, at the same place
    assert [n.kept_number(g) for g in range(1, 8)] == [1, 1, 1, 2, 3, 3, 4]
    assert n.kept_number(9) == 9 and n.kept_number(0) == 0        # refused later
    same = PointNumbering.unchanged(4)
    assert [same.number(k) for k in range(4)] == [1, 2, 3, 4] and same.dropped == 0


def test_a_segment_spans_the_dropped_points_and_is_named_by_its_first():
    with numbered_as_given(PointNumbering([True, True, False, False, True, True])):
        assert segment_points(1, 4) == (2, 5)          # kept 2 -> 3 runs from 2 to 5
        assert segment_points(3, 4) == (6, 1)          # closed: the last returns to 1
        assert segment_count(3) == 5
    assert segment_points(1, 4) == (2, 3) and segment_count(3) == 3 and point_number(0) == 1


def test_the_fallback_warning_and_records_say_where_they_count():
    """``FallbackWarning.segments`` counts as given (0-based), the record keeps the core's
    segments (one per pair of kept points), which a feature shows by the numbering."""
    Q = np.insert(LONG, 4, LONG[3], axis=0)                # the 5th point repeats the 4th
    numbering = PointNumbering(~repeated_points(Q))
    with numbered_as_given(numbering):
        curve, rec = interpolate_curve(LONG, parameterisation="W1", strict=False)
    (w,) = [w for w in rec.warnings if isinstance(w, FallbackWarning)]
    assert "segment 4 (points 4-6) of 8 " in w.message and w.segments == (3,)
    assert rec.fallback_segments == [3] and shown_numbers(rec.fallback_segments) == [4]
    assert shown_numbers([3, 4], numbering) == [4, 6]


def test_a_seam_keeps_the_numbers_of_the_points_as_given():
    loop = np.array([(0, 0, 0), (10, 0, 0), (14, 8, 0), (5, 12, 0), (10, 12, 0), (-4, 6, 0)],
                    float)
    for seam in (0, 2, 5):
        curve, rec = interpolate_curve(loop, closed=True, seam=seam, parameterisation="W1",
                                       strict=False)
        assert "segment 3 (points 3-4) of 6 " in "\n".join(rec.warnings)
        assert shown_numbers(rec.fallback_segments, seam_numbering(None, seam, 6)) == [3]
        with pytest.raises(NurbsError, match="CO is unstable at point 4 "):
            interpolate_curve(loop, closed=True, seam=seam, parameterisation="CO")
    inner = seam_numbering(PointNumbering([True, False, True, True, True]), 2, 4)
    assert [inner.number(k) for k in range(4)] == [4, 5, 1, 3] and inner.dropped == 1


def test_errors_before_the_build_count_as_given_too():
    big = np.array([[0, 0, 0], [1e6, 0, 0], [1e6, 5e-7, 0], [2e6, 1, 0]], float)
    plain = ("points 2 and 3 coincide (1 coincident consecutive pair(s), counting from 1); "
             "remove duplicate points")
    with pytest.raises(NurbsError) as exc:
        interpolate_curve(big)
    assert str(exc.value) == plain
    with pytest.raises(NurbsError, match="points 3 and 4 coincide"):
        with numbered_as_given(PointNumbering([True, False, True, True, True])):
            interpolate_curve(big)
    with pytest.raises(NurbsError, match="^point 3 has two constraints; give one$"):
        point_constraints([(2, [1, 0, 0]), (-3, [0, 1, 0])], 5, True)
    with pytest.raises(NurbsError, match="^point 4 has two constraints; give one$"):
        with numbered_as_given(PointNumbering([True, False, True, True, True, True])):
            point_constraints([(2, [1, 0, 0]), (-3, [0, 1, 0])], 5, True)


def test_numberings_nest_and_end_with_their_block():
    outer, inner = PointNumbering([True, False, True]), PointNumbering([True, True, False, True])
    with numbered_as_given(outer):
        with numbered_as_given(inner):
            assert point_number(2) == 4
        assert point_number(1) == 3
        with pytest.raises(RuntimeError):
            with numbered_as_given(None):
                assert point_number(1) == 2
                raise RuntimeError
        assert current_numbering() is outer
    assert current_numbering() is None

"""Poles far wider than the data are reported, with the cause and the fix
(docs/methods.md#decision-pole-spread); ordinary interpolants are not."""
import numpy as np
import pytest

from nurbs_wb.core.banded import data_size
from nurbs_wb.core.constraints import EndCondition, PointConstraint
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.pole_spread import (POLE_SPREAD_LIMIT, close_intervals, pole_spread,
                                       spread_warnings)
from nurbs_wb.core.surface_interpolate import interpolate_surface


def _sine_points(steps):
    x = np.r_[0.0, np.cumsum(steps)]
    return np.c_[x, np.sin(x), np.zeros_like(x)]


def _conditioned(Q, tangent_skew=0.0, **kw):
    """The conditioned build of the finding: CL, averaged knots, a start tangent of
    magnitude 0.1, tangents at points 2 and 5 (along the sine, plus ``tangent_skew``)."""
    pcs = [PointConstraint(k, np.array([1.0, np.cos(Q[k, 0]) + tangent_skew, 0.0]))
           for k in (1, 4)]
    opts = dict(parameterisation="CL", knots="averaged",
                start_condition=EndCondition(1, magnitude=0.1), point_constraints=pcs)
    opts.update(kw)
    return interpolate_curve(Q, **opts)


def _spread_warnings(record):
    return [w for w in record.warnings if "poles spread" in w.message]


SHORT_FIRST = _sine_points([1e-5, 1, 1, 1, 1, 1, 1])        # points 1 and 2 close
SHORT_SECOND = _sine_points([1, 1e-5, 1, 1, 1, 1, 1])       # points 2 and 3 close
EVEN = _sine_points([1.0] * 7)


def test_close_pair_beside_conditions_is_reported_with_cause_and_fix():
    curve, rec = _conditioned(SHORT_FIRST)
    assert pole_spread(curve.poles, SHORT_FIRST) > 1e7          # measured 9.6e7
    (w,) = _spread_warnings(rec)
    assert "points 1 and 2 are very close compared with their neighbours" in w.message
    for fix in ("remove one of them", "drop the start condition",
                "drop the tangent at point 2", "ES parameterisation"):
        assert fix in w.message
    assert "tangent at point 5" not in w.message
    # the solve's own ill-conditioning warning reaches the record too
    assert any("ill-conditioned" in x for x in rec.warnings)


def test_blow_up_below_the_solve_growth_test_is_reported():
    """Points 2 and 3 close, the tangent at point 2 off their chord: the poles spread
    1.5e3 x the points, the checked solve's growth (900) stays below its own test."""
    curve, rec = _conditioned(SHORT_SECOND, tangent_skew=0.3)
    assert pole_spread(curve.poles, SHORT_SECOND) > 1e3
    (w,) = _spread_warnings(rec)
    assert "points 2 and 3 are very close" in w.message
    assert "drop the tangent at point 2" in w.message
    assert "start condition" not in w.message


def test_fitting_tangents_on_the_same_close_pair_do_not_warn():
    curve, rec = _conditioned(SHORT_SECOND)
    assert pole_spread(curve.poles, SHORT_SECOND) < 2
    assert rec.warnings == []


def test_well_spaced_version_of_the_same_data_does_not_warn():
    for skew in (0.0, 0.3):
        curve, rec = _conditioned(EVEN, tangent_skew=skew)
        assert pole_spread(curve.poles, EVEN) < 2
        assert rec.warnings == []


@pytest.mark.parametrize("fix", ["remove point 2", "ES"])
def test_the_named_fixes_remove_the_blow_up(fix):
    if fix == "ES":
        curve, rec = _conditioned(SHORT_FIRST, parameterisation="ES")
        Q = SHORT_FIRST
    else:
        Q = np.delete(SHORT_FIRST, 1, axis=0)
        curve, rec = interpolate_curve(
            Q, parameterisation="CL", knots="averaged",
            start_condition=EndCondition(1, magnitude=0.1),
            point_constraints=[PointConstraint(3, np.array([1.0, np.cos(Q[3, 0]), 0.0]))])
    assert pole_spread(curve.poles, Q) < 2
    assert _spread_warnings(rec) == []


def test_plain_constrained_curve_is_checked_too():
    """No point conditions: a close last pair and a large start magnitude, which the
    checked solve let through silently (poles 865 x the points)."""
    P = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (1.0001, 1, 0)], float)
    curve, rec = interpolate_curve(P, degree=3, knots="averaged", parameterisation="CL",
                                   magnitudes="Custom", end_magnitudes=[10.0, 1.0])
    assert pole_spread(curve.poles, P) > 500
    (w,) = _spread_warnings(rec)
    assert "points 3 and 4 are very close" in w.message
    assert "drop the end condition" in w.message


def test_random_well_spaced_sets_do_not_warn():
    """Chords between 0.5 and 2, turning by up to 60 degrees, tangents at two interior
    points within 30 degrees of the chord direction, start magnitudes of the curve's
    scale: the poles stay within a few times the points and nothing is reported."""
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(40):
        n = int(rng.integers(6, 14))
        heading = np.cumsum(rng.uniform(-np.pi / 3, np.pi / 3, n - 1))
        steps = rng.uniform(0.5, 2.0, n - 1)[:, None] * np.c_[np.cos(heading),
                                                               np.sin(heading)]
        Q = np.c_[np.vstack([np.zeros(2), np.cumsum(steps, axis=0)]), np.zeros(n)]
        ks = rng.choice(np.arange(1, n - 1), 2, replace=False)
        pcs = []
        for k in ks:
            a = np.arctan2(*(Q[k + 1, :2] - Q[k - 1, :2])[::-1]) + rng.uniform(-0.5, 0.5)
            pcs.append(PointConstraint(int(k), np.array([np.cos(a), np.sin(a), 0.0])))
        curve, rec = interpolate_curve(
            Q, parameterisation=str(rng.choice(["CL", "Cent", "W1"])),
            knots=str(rng.choice(["averaged", "natural"])),
            start_condition=EndCondition(1, magnitude=float(rng.uniform(0.3, 3.0))
                                         * np.linalg.norm(steps, axis=1).sum()),
            point_constraints=pcs)
        worst = max(worst, pole_spread(curve.poles, Q))
        assert _spread_warnings(rec) == []
    assert 1.0 < worst < POLE_SPREAD_LIMIT / 10


def test_close_intervals_and_closed_curves_count_from_one():
    assert close_intervals([0, 1, 2, 2.001, 3, 4]) == [2]
    assert close_intervals([0, 1, 2, 3]) == []
    assert close_intervals([0, 1]) == []
    # a closed curve's last interval returns to point 1
    Q = np.array([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 1e-5, 0)], float)
    s = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(np.vstack([Q, Q[:1]]), axis=0),
                                            axis=1))]
    s /= s[-1]
    (w,) = spread_warnings(Q, 1e3 * Q, s, closed=True)
    assert "points 5 and 1 are very close" in w.message
    assert spread_warnings(Q, 50 * Q, s, closed=True) == []


def _grid(row_steps, col_steps):
    x, y = np.r_[0.0, np.cumsum(row_steps)], np.r_[0.0, np.cumsum(col_steps)]
    X, Y = np.meshgrid(x, y, indexing="ij")
    return np.stack([X, Y, np.sin(X) * np.cos(0.5 * Y)], axis=-1)


def test_surface_with_close_rows_and_columns_is_reported():
    """Rows 1-2 and columns 3-4 1e-5 apart, CL, averaged knots, FO cross-boundary
    derivatives, zero twists: poles 397 x the grid, silently before."""
    G = _grid([1e-5, 1, 1, 1, 1, 1, 1], [1, 1, 1e-5, 1, 1])
    surface, rec = interpolate_surface(G, parameterisation="CL", knots="averaged",
                                       twist="zero")
    assert pole_spread(surface.poles, G) > 100
    (w,) = _spread_warnings(rec)
    assert "rows 1 and 2 are very close" in w.message
    assert "columns 3 and 4 are very close" in w.message
    assert "unconstrained" in w.message and "natural knots" in w.message
    for fixed in (dict(knots="natural"), dict(constrained=False)):
        opts = dict(parameterisation="CL", knots="averaged", twist="zero")
        opts.update(fixed)
        if fixed.get("constrained") is False:
            opts.pop("twist")
        surface, rec = interpolate_surface(G, **opts)
        assert pole_spread(surface.poles, G) < 2 and _spread_warnings(rec) == []


def test_well_spaced_surface_does_not_warn():
    G = _grid([1.0] * 7, [1.0] * 5)
    surface, rec = interpolate_surface(G, parameterisation="CL", knots="averaged",
                                       twist="zero")
    assert pole_spread(surface.poles, G) < 2
    assert rec.warnings == []


def test_spread_is_the_ratio_of_the_largest_coordinate_ranges():
    Q = np.array([(0, 0, 0), (2, 1, 0), (4, 0, 0)], float)
    P = np.array([(0, 0, 0), (1, 50, 0), (4, 0, 0)], float)
    assert pole_spread(P, Q) == pytest.approx(50 / 4)
    assert data_size(Q) == 4


@pytest.mark.parametrize("seam", [0, 2])
def test_closed_curve_names_points_as_given_whatever_the_seam(seam):
    a = np.linspace(0, 2 * np.pi, 9)[:-1]
    Q = np.c_[np.cos(a), np.sin(a), np.zeros(8)]
    Q = np.insert(Q, 3, Q[2] + [1e-5, 0, 0], axis=0)           # points 3 and 4 close
    curve, rec = interpolate_curve(Q, closed=True, parameterisation="CL", seam=seam,
                                   point_constraints=[(2, (0.0, 1.0, 0.0))])
    assert pole_spread(curve.poles, Q) > 1e3                  # measured 5.8e3
    (w,) = _spread_warnings(rec)
    assert "points 3 and 4 are very close" in w.message
    assert "drop the tangent at point 3" in w.message

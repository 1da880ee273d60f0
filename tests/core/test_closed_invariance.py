"""Closed curves do not depend on their first point or direction
(docs/methods.md#decision-closed-invariant); the seam option; C2 at the seam."""
import numpy as np
import pytest

from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.parameterisation import (cyclic_log_intervals, params_from_magnitudes,
                                            segment_cosines, segment_magnitudes, chords)
from nurbs_wb.core.tangents import estimate_tangents
from nurbs_wb.errors import InputError
from nurbs_wb.studies.closed_invariance import (METHODS, loop_differences, loops,
                                                periodic_points)

LOOPS = loops()


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("name", sorted(LOOPS))
def test_rolled_and_reversed_loops_give_the_same_curve(method, name):
    for degree in (3,) if method not in ("W1", "CO", "Geom") else (2, 3, 4, 5):
        shape, intervals = loop_differences(LOOPS[name], method, degree)
        assert shape < 1e-12 and intervals < 1e-12, (method, name, degree, shape, intervals)


def test_the_first_release_rule_did_depend_on_the_start():
    """The sequential rule (3.3) from segment 0 (what the least squares replaces) moves the
    curve by far more than round-off on the same data: the test above can fail."""
    Q = LOOPS["ellipse"]
    T = estimate_tangents(Q, closed=True)
    a, b = segment_magnitudes("W1", *segment_cosines(chords(Q, True), T, True))
    sequential = params_from_magnitudes(a, b)            # the open rule applied to a loop
    rolled = params_from_magnitudes(np.roll(a, -3), np.roll(b, -3))
    assert np.abs(np.roll(np.diff(sequential), -3) - np.diff(rolled)).max() > 1e-4
    lsq = params_from_magnitudes(a, b, closed=True)
    lsq_rolled = params_from_magnitudes(np.roll(a, -3), np.roll(b, -3), closed=True)
    assert np.abs(np.roll(np.diff(lsq), -3) - np.diff(lsq_rolled)).max() < 1e-15


def test_least_squares_misses_every_joint_by_the_same_factor():
    Q = LOOPS["noisy loop"]
    T = estimate_tangents(Q, closed=True)
    a, b = segment_magnitudes("W0", *segment_cosines(chords(Q, True), T, True))
    d = np.diff(params_from_magnitudes(a, b, closed=True))
    r = np.log(a) - np.log(np.roll(b, 1))
    miss = np.log(d / np.roll(d, 1)) - r                   # every joint, cyclic
    assert np.ptp(miss) < 1e-12
    assert abs(miss[0] + r.mean()) < 1e-12 and abs(r.mean()) > 1e-3   # a real compromise


def test_consistent_ratios_are_reproduced_exactly():
    r = np.array([0.3, -0.1, 0.5, -0.7])              # sums to zero: a consistent loop
    d = cyclic_log_intervals(r)
    assert np.allclose(np.log(d[1:] / d[:-1]), r[1:], atol=1e-15)
    assert abs(np.log(d[0] / d[-1]) - r[0]) < 1e-15


def test_open_curves_keep_the_sequential_rule():
    Q = LOOPS["3-D loop"][:9]
    T = estimate_tangents(Q)
    a, b = segment_magnitudes("W1", *segment_cosines(chords(Q), T))
    s = params_from_magnitudes(a, b)
    d = np.diff(s)
    assert np.allclose(d[1:] / d[:-1], a[1:] / b[:-1], rtol=1e-13)


@pytest.mark.parametrize("degree", [2, 3, 4, 5])
@pytest.mark.parametrize("method", ["W1", "CO", "Geom", "Harm", "CL"])
def test_the_seam_stays_c_p_minus_1(degree, method):
    curve, _ = interpolate_curve(LOOPS["ellipse"], closed=True, degree=degree,
                                 parameterisation=method)
    a = curve.domain[0]
    d0 = curve.derivatives(np.array([a]), degree - 1)[0]
    d1 = curve.derivatives(np.array([a + 1.0]), degree - 1)[0]
    scale = np.abs(d0).max(axis=1)
    assert np.all(np.abs(d0 - d1).max(axis=1) <= 1e-12 * scale), (d0 - d1)


@pytest.mark.parametrize("degree", [3, 4])
def test_seam_moves_parameter_zero_not_the_shape(degree):
    Q = LOOPS["3-D loop"]
    base, rb = interpolate_curve(Q, closed=True, degree=degree)
    curve, rec = interpolate_curve(Q, closed=True, degree=degree, seam=4)
    assert rec.seam == 4 and rb.seam == 0
    u = np.linspace(0, 1, 201)
    s4 = rb.parameters[4]
    size = np.ptp(Q, axis=0).max()
    assert np.abs(periodic_points(curve, u) - periodic_points(base, u + s4)).max() < 1e-12 * size
    first = curve.evaluate(np.array([0.0 if degree % 2 else 1.0]))[0]
    assert np.abs(first - Q[4]).max() < 1e-12 * size


def test_seam_errors():
    Q = LOOPS["ellipse"]
    for bad in (-1, 12, 1.5, "x"):
        with pytest.raises(InputError, match="seam"):
            interpolate_curve(Q, closed=True, seam=bad)
    with pytest.raises(InputError, match="closed curves only"):
        interpolate_curve(Q, seam=2)
    with pytest.raises(InputError, match="Custom parameters"):
        interpolate_curve(Q, closed=True, seam=2, parameters=np.arange(13.0))


def test_report_section_holds_the_table():
    from nurbs_wb.studies import closed_invariance
    sec = closed_invariance.report_section("unused")
    assert sec["title"] and "<table>" in sec["html"] and "W1" in sec["html"]

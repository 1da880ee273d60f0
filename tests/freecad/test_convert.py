"""Core <-> Part conversion, including OCC periodic curves with any end multiplicity."""
import numpy as np
import pytest

import FreeCAD
import Part

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.fc.convert import curve_from_part, curve_to_part, to_vector


def _max_gap(core, part, us):
    return max((to_vector(core.evaluate(u)) - part.value(u)).Length for u in us)


@pytest.mark.parametrize("rational", [False, True])
def test_clamped_round_trip(rational):
    rng = np.random.default_rng(1)
    w = rng.random(8) + 0.5 if rational else None
    core = BSplineCurve(3, clamped_knots(3, [0.2, 0.5, 0.5, 0.7]), rng.random((8, 3)), w)
    part = curve_to_part(core)
    us = np.linspace(0, 1, 23)
    assert _max_gap(core, part, us) < 1e-14
    back = curve_from_part(part)
    assert np.abs(back.evaluate(us) - core.evaluate(us)).max() < 1e-14


@pytest.mark.parametrize("n", [6, 7, 11])
def test_occ_periodic_interpolant_round_trip(n):
    """OCC's periodic interpolate gives end multiplicity 2: the unwrapped knots must match."""
    rng = np.random.default_rng(n)
    a = np.linspace(0, 2 * np.pi, n + 1)[:-1]
    pts = [FreeCAD.Vector(np.cos(t) + 0.1 * rng.random(), np.sin(t), 0.2 * rng.random()) for t in a]
    part = Part.BSplineCurve()
    part.interpolate(Points=pts, PeriodicFlag=True)
    core = curve_from_part(part)
    assert core.periodic
    lo, hi = part.FirstParameter, part.LastParameter
    us = np.linspace(lo, hi, 41)
    assert _max_gap(core, part, us) < 1e-12
    again = curve_to_part(core)
    assert again.isPeriodic()
    assert max((again.value(u) - part.value(u)).Length for u in us) < 1e-12


def test_uniform_periodic_round_trip():
    rng = np.random.default_rng(5)
    poles = rng.random((6, 3))
    core = BSplineCurve(3, np.arange(-3, 10.0), np.vstack([poles, poles[:3]]), periodic=True)
    part = curve_to_part(core)
    us = np.linspace(0, 6, 25)
    assert part.isPeriodic() and _max_gap(core, part, us) < 1e-14
    assert np.abs(curve_from_part(part).evaluate(us) - core.evaluate(us)).max() < 1e-14

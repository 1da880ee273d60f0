"""Our constrained cubic (natural knots) equals OCC's interpolant with the same data."""
import numpy as np
import pytest

import Part  # noqa: F401  (conftest puts FreeCAD on the path)

from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.fc.convert import curve_from_part, curve_to_part, to_vector, to_vectors


def data(n=12):
    a = np.linspace(0, 1.7 * np.pi, n) ** 1.1
    return np.c_[(1 + 0.2 * a) * np.cos(a), np.sin(a), 0.3 * np.sin(2 * a)]


def occ_interpolant(Q, params, d0, d1):
    bs = Part.BSplineCurve()
    bs.interpolate(Points=to_vectors(Q), Parameters=[float(x) for x in params],
                   InitialTangent=to_vector(d0), FinalTangent=to_vector(d1), Scale=False)
    return bs


@pytest.mark.parametrize("method,mag", [("W1", "FO"), ("CL", "TCL"), ("CA", "TAL"),
                                        ("W0", "Own")])
def test_constrained_cubic_equals_occ(method, mag):
    Q = data()
    curve, b = interpolate_curve(Q, parameterisation=method, magnitudes=mag)
    occ = curve_from_part(occ_interpolant(Q, b.parameters, *b.end_derivatives))
    assert occ.degree == 3
    assert np.allclose(occ.knots, curve.knots, atol=1e-14)
    scale = np.abs(curve.poles).max()
    assert np.abs(occ.poles - curve.poles).max() <= 1e-9 * scale


def test_curve_to_part_round_trip_open_and_periodic():
    Q = data(9)
    curve, _ = interpolate_curve(Q)
    bs = curve_to_part(curve)
    u = np.linspace(0, 1, 17)
    pts = np.array([[p.x, p.y, p.z] for p in (bs.value(float(x)) for x in u)])
    assert np.abs(pts - curve.evaluate(u)).max() < 1e-12
    a = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    C = np.c_[np.cos(a), 0.5 * np.sin(a), 0.1 * np.cos(3 * a)]
    closed, b = interpolate_curve(C, closed=True)
    bs = curve_to_part(closed)
    assert bs.isPeriodic() and bs.isClosed()
    for x in b.parameters[1:]:
        p = bs.value(float(x))
        assert np.allclose([p.x, p.y, p.z], closed.evaluate(x), atol=1e-12)
    assert bs.Continuity in ("C2", "CN")

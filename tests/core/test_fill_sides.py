"""Side approximation and tangent fields of the multi-span fill
(docs/methods.md#fill-multispan, docs/methods.md#fill-neighbours)."""
import numpy as np

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.fill_sides import (ExactSide, SampledSide, TangentPlanes, approximate_side,
                                      fit_tangent_field)
from nurbs_wb.studies.fill_neighbours import great_arc_jets

R = 10.0


def _arc():
    A = np.array([1.0, 0.0, 0.0])
    B = np.array([0.0, 0.6, 0.8])
    return SampledSide(great_arc_jets(A, B, R))


def test_sampled_side_reversed_flips_odd_derivatives():
    s = _arc()
    r = s.reversed()
    t = np.array([0.2, 0.7])
    J, Jr = s.jets(t, 2), r.jets(1 - t, 2)
    assert np.allclose(Jr[:, 0], J[:, 0]) and np.allclose(Jr[:, 1], -J[:, 1])
    assert np.allclose(Jr[:, 2], J[:, 2])


def test_approximated_arc_meets_the_tolerance_and_keeps_its_ends():
    s = _arc()
    planes = TangentPlanes(lambda t: s.jets(t, 0)[:, 0])
    c, info = approximate_side(s, 5, tolerance=1e-9, planes=planes, angle_tolerance=1e-10)
    assert info["converged"] and info["deviation"] <= 1e-9
    t = np.random.default_rng(0).uniform(0, 1, 400)
    pts = c.evaluate(t)
    assert np.max(np.abs(np.linalg.norm(pts, axis=1) - R)) < 1e-9     # on the sphere
    ends = s.jets(np.array([0.0, 1.0]), 1)
    assert np.allclose(c.derivatives(np.array([0.0, 1.0]), 1), ends, atol=1e-12)


def test_tangent_field_lies_in_the_planes_with_exact_ends():
    s = _arc()
    c, _ = approximate_side(s, 5, tolerance=1e-11)
    planes = TangentPlanes(lambda t: s.jets(t, 0)[:, 0])
    n0 = planes.normals(np.array([0.0, 1.0]))
    A = np.cross(n0[0], c.derivative(0.0))
    B = np.cross(n0[1], c.derivative(1.0))
    U, P, info = fit_tangent_field(c, planes, A, B, np.zeros(3), np.zeros(3), c.knots,
                                   angle_tolerance=1e-11)
    X = BSplineCurve(5, U, P)
    t = np.random.default_rng(1).uniform(0, 1, 500)
    n = planes.normals(t)
    x = X.evaluate(t)
    ang = np.arctan2(np.abs(np.einsum("ij,ij->i", x, n)), np.linalg.norm(np.cross(x, n), axis=1))
    assert info["converged"] and ang.max() < 1e-10
    assert np.allclose(P[0], A) and np.allclose(P[-1], B)


def test_exact_side_keeps_a_bezier():
    poles = np.array([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 0.0]])
    s = ExactSide(BSplineCurve(3, clamped_knots(3, []), poles))
    assert np.allclose(s.exact.poles, poles) and np.allclose(s.reversed().exact.poles, poles[::-1])

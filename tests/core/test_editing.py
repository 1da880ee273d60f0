"""The editing model of the 3D edit mode (nurbs_wb.core.editing), without a GUI."""
import numpy as np
import pytest

from nurbs_wb.core import editing as ed
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.surface_interpolate import interpolate_surface
from nurbs_wb.errors import InputError

POINTS = np.array([[0.0, 0.0, 0.0], [1.0, 1.2, 0.1], [2.5, 1.0, 0.3], [3.5, -0.4, 0.2],
                   [5.0, 0.2, -0.1], [6.0, 1.5, 0.0]])


# -- drag planes ------------------------------------------------------------------------

@pytest.mark.parametrize("mode,normal", [("XY", (0, 0, 1)), ("XZ", (0, 1, 0)),
                                         ("YZ", (1, 0, 0))])
def test_principal_plane_keeps_the_third_coordinate(mode, normal):
    anchor = np.array([1.0, 2.0, 3.0])
    plane = ed.drag_plane(mode, anchor, view_direction=(0.3, -0.5, -0.8))
    origin, direction = np.array([5.0, -4.0, 9.0]), np.array([-0.2, 0.7, -1.0])
    p = plane.intersect(origin, direction)
    k = int(np.argmax(normal))
    assert p[k] == pytest.approx(anchor[k], abs=1e-12)
    # on the line: (p - origin) is parallel to the direction
    assert np.linalg.norm(np.cross(p - origin, direction)) < 1e-12


def test_view_plane_is_normal_to_the_view_and_through_the_anchor():
    view = np.array([1.0, -2.0, -0.5])
    anchor = np.array([0.5, 0.5, 0.5])
    plane = ed.drag_plane("view", anchor, view)
    p = plane.intersect(anchor + 3.0 * np.array([0.0, 0.2, 0.4]) - 7.0 * view, view)
    assert np.dot(p - anchor, view) == pytest.approx(0.0, abs=1e-12)
    np.testing.assert_allclose(plane.project(anchor + 2.0 * view), anchor, atol=1e-12)


def test_sketch_plane_needs_a_sketch_normal_and_parallel_rays_miss():
    with pytest.raises(InputError, match="sketch"):
        ed.drag_plane("sketch", (0, 0, 0), (0, 0, -1))
    plane = ed.drag_plane("sketch", (0, 0, 2), (0, 0, -1), sketch_normal=(0, 0, 5))
    assert plane.intersect((3, 4, 10), (1, 1, 0)) is None
    np.testing.assert_allclose(plane.intersect((3, 4, 10), (0, 0, -1)), (3, 4, 2))
    with pytest.raises(InputError, match="unknown drag plane"):
        ed.drag_plane("diagonal", (0, 0, 0), (0, 0, 1))


def test_nearest_within_radius_and_exclusions():
    cands = np.array([[0.0, 0.0], [10.0, 0.0], [10.0, 3.0]])
    assert ed.nearest_within((9.0, 1.0), cands, 5.0) == 1
    assert ed.nearest_within((9.0, 1.0), cands, 5.0, exclude=[1]) == 2
    assert ed.nearest_within((50.0, 50.0), cands, 5.0) is None
    assert ed.nearest_within((0.0, 0.0), np.zeros((0, 2)), 5.0) is None


# -- curve data -------------------------------------------------------------------------

def test_moved_point_changes_only_that_point():
    new = ed.moved_point(POINTS, 2, (9.0, 9.0, 9.0))
    assert np.array_equal(new[2], [9.0, 9.0, 9.0])
    assert np.array_equal(np.delete(new, 2, axis=0), np.delete(POINTS, 2, axis=0))
    assert np.array_equal(POINTS[2], [2.5, 1.0, 0.3])       # the input is not modified
    with pytest.raises(InputError, match="does not exist"):
        ed.moved_point(POINTS, 6, (0, 0, 0))


def test_insert_at_a_curve_parameter_keeps_the_point_on_the_rebuilt_curve():
    curve, rec = interpolate_curve(POINTS, parameterisation="CL", magnitudes="TCL")
    s = rec.parameters
    u = 0.5 * (s[2] + s[3])
    new, k = ed.inserted_point(POINTS, s, u, curve.evaluate(u))
    assert k == 3 and len(new) == len(POINTS) + 1
    np.testing.assert_allclose(new[k], curve.evaluate(u))
    rebuilt, rec2 = interpolate_curve(new, parameterisation="CL", magnitudes="TCL")
    np.testing.assert_allclose(rebuilt.evaluate(rec2.parameters), new, atol=1e-10)
    # the curve hardly changes: the new point was on it
    assert np.abs(rebuilt.evaluate(np.linspace(0, 1, 50))
                  - curve.evaluate(np.linspace(0, 1, 50))).max() < 0.2


def test_insertion_index_closed_last_interval_and_errors():
    s = np.array([0.0, 0.25, 0.5, 0.75, 1.0])        # closed: 4 points and the return
    assert ed.insertion_index(s, 0.9, closed=True) == 4
    assert ed.insertion_index(s, 0.1, closed=True) == 1
    new, k = ed.inserted_point(POINTS[:4], s, 0.9, (7, 7, 7), closed=True)
    assert k == 4 and np.array_equal(new[-1], [7, 7, 7])
    with pytest.raises(InputError, match="already"):
        ed.insertion_index(s, 0.5)
    with pytest.raises(InputError, match="outside"):
        ed.insertion_index(s, 1.5)
    with pytest.raises(InputError, match="do not fit"):
        ed.inserted_point(POINTS, s, 0.1, (0, 0, 0))


def test_delete_keeps_the_order_and_refuses_too_few():
    new = ed.deleted_point(POINTS, 0)
    assert np.array_equal(new, POINTS[1:])
    with pytest.raises(InputError, match="at least 4"):
        ed.deleted_point(POINTS[:4], 1, min_points=4)


def test_parameter_near_ray_finds_the_picked_curve_point():
    curve, _ = interpolate_curve(POINTS)
    for u0 in (0.0, 0.137, 0.5, 0.862, 1.0):
        p, d = curve.evaluate(u0), curve.derivative(u0)
        # a ray perpendicular to the curve through C(u0), offset by h along the ray
        n = np.cross(d, (0.0, 0.0, 1.0))
        n /= np.linalg.norm(n)
        direction = np.cross(n, d)
        u, dist = ed.parameter_near_ray(curve, p - 5.0 * direction, direction)
        assert u == pytest.approx(u0, abs=1e-7) and dist < 1e-9
        u, dist = ed.parameter_near_ray(curve, p + 0.01 * n - 5.0 * direction, direction)
        assert u == pytest.approx(u0, abs=2e-3) and dist == pytest.approx(0.01, rel=0.05)


# -- handle scales ----------------------------------------------------------------------

def test_tangent_handle_length_is_the_end_magnitude_under_the_convention():
    """A curve built with typed end tangents and magnitudes: the handle of its end
    derivative gives that direction and magnitude back (|C'| = 3 L / mean interval)."""
    t0, t1 = np.array([1.0, 2.0, 0.0]), np.array([1.0, -1.0, 0.5])
    curve, rec = interpolate_curve(POINTS, parameterisation="CL", end_tangents=[t0, t1],
                                   magnitudes="Custom",
                                   end_magnitudes=[4.0, 9.0])
    s = rec.parameters
    for u, t, tau in ((0.0, t0, 4.0), (1.0, t1, 9.0)):
        h = ed.tangent_handle(curve.derivative(u), s)
        assert np.linalg.norm(h) == pytest.approx(tau * (1.0 / (len(s) - 1)) / 3.0)
        unit, mag = ed.derivative_from_handle(h, s)
        np.testing.assert_allclose(unit, t / np.linalg.norm(t), atol=1e-10)
        assert mag == pytest.approx(tau, rel=1e-10)
    with pytest.raises(InputError, match="zero length"):
        ed.derivative_from_handle((0, 0, 0), s)


def test_twist_handle_sets_the_surface_twist():
    u = np.linspace(0.0, 1.0, 5)
    U, V = np.meshgrid(u, np.linspace(0.0, 1.0, 4), indexing="ij")
    grid = np.dstack([3 * U, 2 * V, 0.3 * np.sin(2 * U) * np.cos(3 * V)])
    surf, rec = interpolate_surface(grid, parameterisation="CL", twist="adini")
    s, t = rec.parameters_u, rec.parameters_v
    handle = np.array([0.02, -0.01, 0.05])
    twists = rec.twists.copy()
    twists[2] = ed.twist_from_handle(handle, s, t)
    surf2, rec2 = interpolate_surface(grid, parameterisation="CL", twists=twists)
    assert rec2.twist_method == "given"
    np.testing.assert_allclose(surf2.twist(s[0], t[-1]), twists[2], rtol=1e-8, atol=1e-8)
    np.testing.assert_allclose(ed.twist_handle(surf2.twist(s[0], t[-1]), s, t), handle,
                               atol=1e-10)
    assert ed.mean_interval(s) == pytest.approx(0.25)


# -- grid data --------------------------------------------------------------------------

def test_grid_selection_moves_a_point_a_row_or_a_column():
    grid = np.arange(4 * 3 * 3, dtype=float).reshape(4, 3, 3)
    delta = np.array([0.5, -1.0, 2.0])
    for mode, expected in (("point", {(1, 2)}), ("row", {(1, 0), (1, 1), (1, 2)}),
                           ("column", {(0, 2), (1, 2), (2, 2), (3, 2)})):
        sel = ed.grid_selection(grid.shape, 1, 2, mode)
        assert {tuple(x) for x in sel} == expected
        moved = ed.moved_grid(grid, sel, delta)
        changed = {(i, j) for i in range(4) for j in range(3)
                   if not np.array_equal(moved[i, j], grid[i, j])}
        assert changed == expected
        for i, j in expected:
            np.testing.assert_allclose(moved[i, j] - grid[i, j], delta)
    with pytest.raises(InputError, match="unknown selection"):
        ed.grid_selection(grid.shape, 0, 0, "diagonal")
    with pytest.raises(InputError, match="grid row"):
        ed.grid_selection(grid.shape, 4, 0)


def test_span_samples_cover_every_span_and_respect_the_cap():
    brk = np.array([0.0, 0.1, 0.5, 1.0])
    u = ed.span_samples(brk, 4, 1000)
    assert len(u) == 3 * 4 + 1 and np.all(np.diff(u) > 0)
    assert set(brk) <= set(u.tolist())
    assert len(ed.span_samples(np.linspace(0, 1, 501), 12, 1000)) == 500 * 2 + 1


def test_surface_preview_is_the_surface_and_its_iso_curve_derivatives():
    u = np.linspace(0.0, 1.0, 6)
    U, V = np.meshgrid(u, np.linspace(0.0, 1.0, 5), indexing="ij")
    grid = np.dstack([3 * U, 2 * V, 0.3 * np.sin(2 * U) * np.cos(3 * V)])
    surf, rec = interpolate_surface(grid)
    s, t = rec.parameters_u, rec.parameters_v
    fu, fv = np.linspace(0, 1, 17), np.linspace(0, 1, 13)
    rows, cols, rj, cj = ed.surface_preview(surf, s, t, fu, fv, 2, 3)
    assert rows.shape == (6, 13, 3) and cols.shape == (5, 17, 3)
    np.testing.assert_allclose(rows, surf.evaluate_grid(s, fv), atol=1e-12)
    np.testing.assert_allclose(cols, surf.evaluate_grid(fu, t).transpose(1, 0, 2), atol=1e-12)
    np.testing.assert_allclose(rows[:, [0, -1]], grid[:, [0, -1]], atol=1e-10)   # the data
    dr = surf.derivatives(np.full(len(fv), s[2]), fv, 2)
    dc = surf.derivatives(fu, np.full(len(fu), t[3]), 2)
    for k, (a, b) in enumerate(((0, 0), (0, 1), (0, 2))):
        np.testing.assert_allclose(rj[k], dr[:, a, b], atol=1e-9)
        np.testing.assert_allclose(cj[k], dc[:, b, a], atol=1e-9)


@pytest.mark.parametrize("index", [0, 2, 5])
def test_keywords_with_tangent_impose_the_dragged_derivative(index):
    """A tangent handle dragged at a point: the rebuilt curve has exactly that derivative
    there (|C'| = 3 L / mean interval of the handle's length L), the other end does not
    move, the other data points stay interpolated."""
    base = dict(parameterisation="CL", magnitudes="FO")
    curve0, rec0 = interpolate_curve(POINTS, **base)
    s = rec0.parameters
    handle = np.array([0.4, 0.9, -0.2])
    t, tau = ed.derivative_from_handle(handle, s)
    other = rec0.tau1 if index == 0 else rec0.tau0
    kw = ed.keywords_with_tangent(base, index, len(POINTS), t, tau, other_magnitude=other)
    curve, rec = interpolate_curve(POINTS, **kw)
    s1 = rec.parameters
    np.testing.assert_allclose(ed.tangent_handle(curve.derivative(s1[index]), s1), handle,
                               atol=1e-9)
    np.testing.assert_allclose(curve.evaluate(s1), POINTS, atol=1e-9)
    if index == 0:
        np.testing.assert_allclose(curve.derivative(1.0), curve0.derivative(1.0), rtol=1e-9)
    if index == 5:
        np.testing.assert_allclose(curve.derivative(0.0), curve0.derivative(0.0), rtol=1e-9)


def test_keywords_with_tangent_on_free_ends_closed_curves_and_bad_input():
    kw = ed.keywords_with_tangent(dict(parameterisation="CL", constrained=False), 0,
                                  len(POINTS), (1, 0, 0), 7.0)
    assert kw["constrained"] and kw["end_condition"].order == 0
    curve, rec = interpolate_curve(POINTS, **kw)
    np.testing.assert_allclose(curve.derivative(0.0), (7.0, 0, 0), atol=1e-9)
    kw = ed.keywords_with_tangent(dict(parameterisation="CL", closed=True), 0, len(POINTS),
                                  (0, 1, 0), 5.0)
    curve, rec = interpolate_curve(POINTS, **kw)
    np.testing.assert_allclose(curve.derivative(rec.parameters[0]), (0, 5.0, 0), atol=1e-8)
    with pytest.raises(InputError, match="positive"):
        ed.keywords_with_tangent({}, 1, len(POINTS), (1, 0, 0), 0.0)

"""Curve-network surfaces: every curve on the surface, reproduction of a bicubic, order and
orientation, closed profiles, refusals naming the curves and the gap."""
import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.conics import circle_curve
from nurbs_wb.core.intersections import closest_points
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core.network import network_deviation, network_surface
from nurbs_wb.core.progress import Progress
from nurbs_wb.errors import Cancelled, InputError, MethodDomainError
from nurbs_wb.studies.surface_cases import grid_network, hood_network, wing_network


def f(x, y):
    return 2 * np.sin(.3 * x) * np.cos(.25 * y)


def _rel(S, rec):
    for K, p in ((S.knots_u, S.degree_u), (S.knots_v, S.degree_v)):
        inner = K[p + 1:-p - 1]
        assert np.unique(inner, return_counts=True)[1].max(initial=0) <= p   # OCC's rule
    du, dv = network_deviation(S, rec)
    size = np.ptp(S.poles.reshape(-1, 3), axis=0).max()
    return max(du.max(), dv.max()) / size


@pytest.mark.parametrize("par", ["curves", "CL", "Cent", "W1", "ES"])
def test_every_curve_lies_on_the_surface(par):
    u, v = grid_network(f, [0, 3, 5, 10], [0, 4, 7, 10])
    S, rec = network_surface(u, v, parameterisation=par)
    assert _rel(S, rec) < 1e-12
    assert rec.degree == (3, 3) and rec.max_gap < 1e-12


def test_hood_and_wing_networks():
    for (u, v), closed in ((hood_network(), (False, False)), (wing_network(), (True, False))):
        S, rec = network_surface(u, v)
        assert rec.closed == closed and _rel(S, rec) < 1e-12


def test_closed_profiles_give_a_closed_surface():
    S, rec = network_surface(*wing_network())
    v = np.linspace(0, 1, 17)
    np.testing.assert_allclose(S.evaluate(np.zeros(17), v), S.evaluate(np.ones(17), v),
                               atol=1e-12)


def test_reproduces_a_bicubic_from_its_iso_curves():
    rng = np.random.default_rng(2)
    uj, vi = np.array([0, .2, .45, .7, 1.0]), np.array([0, .3, .6, .8, 1.0])
    ku, kv = (make_knots(x, 3, "natural", constrained=False) for x in (uj, vi))
    x, y = np.meshgrid(np.linspace(0, 6, 5), np.linspace(0, 5, 5), indexing="ij")
    S0 = BSplineSurface(3, 3, ku, kv, np.stack([x, y, rng.random((5, 5))], axis=2))
    u_curves = [S0.iso_curve("v", v) for v in vi]          # run in u, at v = v_i
    v_curves = [S0.iso_curve("u", u) for u in uj]
    S, rec = network_surface(u_curves, v_curves)
    assert rec.u_reparameterised == [False] * 5 and rec.speed_jump == 1.0
    g = np.linspace(0, 1, 21)
    uu, vv = np.meshgrid(g, g, indexing="ij")
    np.testing.assert_allclose(S.evaluate(uu, vv), S0.evaluate(uu, vv), atol=1e-12)


def test_shuffled_and_reversed_input_gives_the_same_surface():
    u, v = grid_network(f, [0, 4, 10], [0, 5, 10])
    S, rec = network_surface(u, v)
    S2, rec2 = network_surface([u[2], u[0].reversed(), u[1]], [v[1], v[2], v[0].reversed()])
    assert rec2.u_order == [1, 2, 0] and rec2.v_order == [2, 0, 1]
    assert rec2.u_reversed == [True, False, False] and rec2.v_reversed == [True, False, False]
    g = np.linspace(0, 1, 11)
    uu, vv = np.meshgrid(g, g, indexing="ij")
    np.testing.assert_allclose(S2.evaluate(uu, vv), S.evaluate(uu, vv), atol=1e-12)


def test_overshooting_curves_are_cut_at_the_outer_crossings():
    u, v = grid_network(f, [1, 4, 8], [1, 5, 9])
    longer = interpolate_curve([(x, 5, f(x, 5)) for x in np.linspace(-2, 11, 15)],
                               parameterisation="CL")[0]
    u2 = [interpolate_curve([(x, y, f(x, y)) for y in np.unique(np.r_[np.linspace(-1, 11, 13),
                             1, 5, 9])], parameterisation="CL")[0] for x in (1, 4, 8)]
    v2 = [v[0], longer, v[2]]
    # the longer curves pass through the crossings of the others only if they share them
    meets = [closest_points(a, b)[0].gap for a in u2 for b in v2]
    S, rec = network_surface(u2, v2, tolerance=max(meets) * 2 + 1e-12)
    du, dv = network_deviation(S, rec)
    assert max(du.max(), dv.max()) <= max(meets) * 2 + 1e-12
    assert S.evaluate(0.0, 0.0)[0] == pytest.approx(1.0, abs=1e-6)


def test_curves_that_do_not_meet_are_named_with_the_gap():
    u, v = grid_network(f, [0, 5, 10], [0, 5, 10])
    moved = BSplineCurve(v[1].degree, v[1].knots, v[1].poles + [0, 0, 0.25])
    with pytest.raises(InputError, match=r"u-curve 1 and v-curve 2 do not meet: they are "
                                         r"0\.25 apart"):
        network_surface(u, [v[0], moved, v[2]])
    with pytest.raises(InputError, match=r"move them so that they cross$"):   # a real gap
        network_surface(u, [v[0], moved, v[2]])
    with pytest.raises(InputError, match=r"move them so that they cross, or raise the "
                                         r"tolerance$"):       # a gap of a few tolerances
        network_surface(u, [v[0], moved, v[2]], tolerance=0.01)
    with pytest.raises(InputError, match=r"Profile A and Guide 2 do not meet"):
        network_surface(u, [v[0], moved, v[2]], names=(["Profile A", "B", "C"],
                                                       ["Guide 1", "Guide 2", "Guide 3"]))


def test_curves_meeting_twice_are_refused():
    u, v = grid_network(f, [0, 5, 10], [0, 5, 10])
    xy = [(0, 4), (2.5, 4.5), (5, 5), (7, 6), (5, 7), (7.5, 6.8), (10, 6)]  # x = 5 twice
    loop = interpolate_curve([(x, y, f(x, y)) for x, y in xy])[0]
    with pytest.raises(InputError, match=r"u-curve 2 and v-curve 2 meet 2 times"):
        network_surface(u, [v[0], loop, v[2]])


def test_curves_out_of_order_are_refused():
    u, v = grid_network(f, [0, 5, 10], [0, 5, 10])
    # two v-curves that swap places: y = 2 -> 8 and y = 8 -> 2 between x = 0 and x = 10
    a, b = (interpolate_curve([(x, y0 + (y1 - y0) * x / 10, f(x, y0 + (y1 - y0) * x / 10))
                               for x in (0, 5, 10)])[0] for y0, y1 in ((2, 8), (8, 2)))
    with pytest.raises(InputError, match="in the order .*, not "):
        network_surface(u, [v[0], a, b, v[2]])


def test_a_rational_curve_that_meets_no_curve_is_refused_for_that():
    u, v = grid_network(f, [0, 5, 10], [0, 5, 10])
    with pytest.raises(InputError, match="v-curve 2") as exc:    # counted from 1
        network_surface(u, [v[0], circle_curve((5, 5, 0), 1.0), v[2]])
    assert "rational" not in str(exc.value)


@pytest.mark.parametrize("span_deg", [90.0, 200.0])
def test_arcs_in_a_network_are_replaced_within_the_tolerance_and_named(span_deg):
    """A cylinder strip through three arcs (rational, exact) and straight lines: the
    surface is the cylinder to the stand-ins' accuracy (independent: the distance from the
    axis), the arcs lie on it, and a warning names each replaced curve."""
    from nurbs_wb.core.conics import arc_curve
    R = 7.0
    arcs = [arc_curve((0, 0, z), R, 0.0, span_deg) for z in (0.0, 4.0, 10.0)]
    assert all(a.is_rational for a in arcs)
    lines = [BSplineCurve(1, [0, 0, 1, 1], [(R * np.cos(a), R * np.sin(a), 0.0),
                                            (R * np.cos(a), R * np.sin(a), 10.0)])
             for a in np.radians(np.linspace(0.0, span_deg, 4))]
    S, rec = network_surface(arcs, lines)
    size = 2 * R + 10.0
    w = np.linspace(0, 1, 61)
    uu, vv = (x.ravel() for x in np.meshgrid(w, w))
    P = S.evaluate(S.knots_u[0] + uu * (S.knots_u[-1] - S.knots_u[0]),
                   S.knots_v[0] + vv * (S.knots_v[-1] - S.knots_v[0]))
    assert np.abs(np.hypot(P[:, 0], P[:, 1]) - R).max() < 1e-7 * size
    du, dv = network_deviation(S, rec)      # the stand-ins cross the lines within their gap
    assert rec.max_gap <= 0.5e-7 * size
    assert max(du.max(), dv.max()) <= 2 * rec.max_gap + 1e-12 * size
    named = [w for w in rec.warnings if "arcs or conics" in w]
    assert len(named) == 1 and named[0].startswith("u-curve 1, u-curve 2 and u-curve 3 are")
    dev = float(named[0].split("within ")[1].split(" (")[0])
    assert dev <= 0.5e-7 * size
    assert S.degree_u == 5


def test_parameterisation_domain_errors_name_the_curve():
    with pytest.raises(MethodDomainError, match="along u-curve 1"):
        network_surface(*wing_network(), parameterisation="W1")


def test_cancel_stops_the_build():
    with pytest.raises(Cancelled):
        network_surface(*grid_network(f, [0, 5, 10], [0, 5, 10]),
                        progress=Progress(cancelled=lambda: True))


def test_one_list_is_split_into_the_two_directions():
    from nurbs_wb.core.network import split_families
    u, v = grid_network(f, [0, 5, 10], [0, 5, 10])
    mixed = [v[1], u[0], u[2], v[0], u[1], v[2]]
    a, b = split_families(mixed)
    assert sorted(a) == [0, 3, 5] and sorted(b) == [1, 2, 4]
    lonely = interpolate_curve([(20, 0, 0), (21, 1, 0), (22, 0, 1)])[0]
    with pytest.raises(InputError, match="^curve 7 meets no other curve"):
        split_families(mixed + [lonely])
    diagonal = interpolate_curve([(0, 0, f(0, 0)), (5, 5, f(5, 5)), (10, 10, f(10, 10))])[0]
    with pytest.raises(InputError, match="would both run in one direction"):
        split_families(mixed + [diagonal])


def test_a_face_along_a_boundary_u_curve_gives_its_tangent_plane():
    # the network of z = f(x, y); the neighbour along x = 0: f's own tangent planes there,
    # and the v-curves (y = const) leave x = 0 along f's x-direction (in those planes)
    u, _ = grid_network(f, [0, 3, 6, 10], [0, 4, 7, 10])
    fx = lambda x, y: 0.6 * np.cos(.3 * x) * np.cos(.25 * y)          # noqa: E731
    v = [interpolate_curve([(x, y, f(x, y)) for x in np.unique(np.r_[np.linspace(0, 10, 11),
                                                                     3, 6])],
                           parameterisation="CL", magnitudes="TCL",
                           end_tangents=[(1, 0, fx(0, y)), (1, 0, fx(10, y))])[0]
         for y in (0, 4, 7, 10)]

    def normal(p):                               # of z = f(x, y)
        fx = 0.6 * np.cos(.3 * p[:, 0]) * np.cos(.25 * p[:, 1])
        fy = -0.5 * np.sin(.3 * p[:, 0]) * np.sin(.25 * p[:, 1])
        n = np.stack([-fx, -fy, np.ones(len(p))], axis=1)
        return n / np.linalg.norm(n, axis=1)[:, None]

    def plane(points, tangents):
        return np.cross(normal(points), tangents)

    def worst(S):
        w = np.linspace(0, 1, 201)
        d = S.derivatives(w, np.zeros(201), 1)           # along the u-curve x = 0 (v = 0)
        n = np.cross(d[:, 1, 0], d[:, 0, 1])
        n /= np.linalg.norm(n, axis=1)[:, None]
        m = normal(d[:, 0, 0])
        return np.degrees(np.arctan2(np.linalg.norm(np.cross(n, m), axis=1),
                                     np.abs(np.einsum("ij,ij->i", n, m)))).max()
    S, rec = network_surface(u, v, boundary_tangents={0: plane})
    assert rec.u_order[0] == 0 and _rel(S, rec) < 1e-12
    free, _ = network_surface(u, v)
    # the v-curves (interpolants) leave x = 0 almost, not exactly, in f's planes: that
    # angle is the floor; in between the crossings the face's planes are followed
    assert rec.face_angles[0] < 1e-9 and rec.face_angles[1] == -1
    assert worst(free) > 10 * worst(S), (worst(S), worst(free))
    # between the crossings too (the u-curve interpolates f's points: its tangent is the floor)
    assert worst(S) < 1e-6 and rec.field_angles[0] < 1e-8, (worst(S), rec.field_angles)
    with pytest.raises(InputError, match="not a boundary"):
        network_surface(u, v, boundary_tangents={1: plane})


def test_a_surface_too_large_to_hold_is_refused_before_it_is_built(monkeypatch):
    from nurbs_wb.core import network
    monkeypatch.setattr(network, "MAX_SURFACE_POLES", 10000)
    with pytest.raises(InputError, match=r"would have \d+ x \d+ poles, more than the limit"):
        network_surface(*grid_network(f, [0, 3, 6, 10], [0, 4, 7, 10]))


def _boundary_angles(S, normals, samples=201):
    """Largest normal angle (deg, atan2) of ``S`` to ``normals(points)`` along v = 0, v = 1,
    u = 0, u = 1 (the first/last u-curve, the first/last v-curve)."""
    w, c = np.linspace(0, 1, samples), np.ones(samples)
    out = []
    for uu, vv in ((w, 0 * c), (w, c), (0 * c, w), (c, w)):
        d = S.derivatives(uu, vv, 1)
        n = np.cross(d[:, 1, 0], d[:, 0, 1])
        n /= np.linalg.norm(n, axis=1)[:, None]
        m = normals(d[:, 0, 0])
        out.append(np.degrees(np.arctan2(np.linalg.norm(np.cross(n, m), axis=1),
                                         np.abs(np.einsum("ij,ij->i", n, m)))).max())
    return np.array(out)


def _sheet_plane(twist=0.0):
    from nurbs_wb.studies.surface_cases import sheet_normals
    return lambda points, tangents: np.cross(sheet_normals(points, twist), tangents)


def test_faces_along_both_directions_are_met_everywhere_along_the_boundaries():
    # a bumped patch inside a polynomial sheet: the sheet is the neighbour on all four sides
    from nurbs_wb.studies.surface_cases import sheet_network, sheet_normals
    u, v = sheet_network()
    plane = _sheet_plane()
    free, _ = network_surface(u, v)
    assert _boundary_angles(free, sheet_normals).min() > 0.1
    both = {0: plane, 3: plane, ("v", 0): plane, ("v", 3): plane}
    for faces, sides in (({0: plane, ("u", 3): plane}, [0, 1]), (both, [0, 1, 2, 3]),
                         ({0: plane, ("v", 0): plane}, [0, 2])):
        S, rec = network_surface(u, v, boundary_tangents=faces)
        assert _rel(S, rec) < 1e-12
        got = _boundary_angles(S, sheet_normals)[sides]
        assert got.max() < 1e-8, (faces.keys(), got)            # between the crossings too
        assert np.all(rec.field_angles[sides] < 1e-8)
        assert np.all(np.delete(rec.field_angles, sides) == -1)
        assert rec.twist_mismatch < 1e-6
        assert not any("twist" in str(w) or "tangent planes" in str(w) for w in rec.warnings)


def test_faces_with_different_corner_twists_are_met_with_a_warning():
    # the faces along the v-curves have the sheet's planes at the corners, not its twist
    from nurbs_wb.studies.surface_cases import sheet_network, sheet_normals
    u, v = sheet_network(twist=0.02)
    a, b = _sheet_plane(), _sheet_plane(0.02)
    S, rec = network_surface(u, v, boundary_tangents={0: a, 3: a, ("v", 0): b, ("v", 3): b})
    assert _rel(S, rec) < 1e-12
    assert rec.twist_mismatch > 0.1
    assert any("different twists" in str(w) for w in rec.warnings), rec.warnings
    got = np.r_[_boundary_angles(S, sheet_normals)[:2],
                _boundary_angles(S, lambda p: sheet_normals(p, 0.02))[2:]]
    assert got.max() < 1e-3 and np.all(got <= rec.field_angles + 1e-9), (got, rec.field_angles)


def test_boundary_faces_only_on_boundaries_and_open_directions():
    from nurbs_wb.studies.surface_cases import sheet_network
    u, v = sheet_network()
    plane = _sheet_plane()
    with pytest.raises(InputError, match="v-curve 2, which is not a boundary"):
        network_surface(u, v, boundary_tangents={("v", 1): plane})
    with pytest.raises(InputError, match="u-curve index or"):
        network_surface(u, v, boundary_tangents={("w", 0): plane})
    wu, wv = wing_network()                     # closed profiles (u-curves), open guides
    with pytest.raises(InputError, match="need open u-curves"):
        network_surface(wu, wv, boundary_tangents={("v", 0): plane})


def test_a_face_along_a_closed_boundary_curve_takes_a_periodic_field():
    # a tube of closed u-curves; the face along the z = 0 loop: its vertical extrusion
    # (normal C' x e_z); the v-curves leave the loop vertically
    ths, zs = np.array([0, 1.3, 2.9, 4.4]), [0, 1, 2.5, 3]

    def X(z, t):
        r = 1 + 0.2 * z * z + 0.15 * np.cos(2 * t) + 0.05 * z * np.sin(3 * t)
        return r * np.cos(t), r * np.sin(t), z
    u = []
    for z in zs:
        P = [X(z, t) for t in np.unique(np.r_[np.linspace(0, 2 * np.pi, 17)[:-1], ths])]
        u.append(interpolate_curve(np.array(P + [P[0]]), parameterisation="CL",
                                   magnitudes="TCL", closed=True)[0])
    v = [interpolate_curve(np.array([X(q, t) for q in np.unique(np.r_[np.linspace(0, 3, 7),
                                                                     zs])]),
                           parameterisation="CL", magnitudes="TCL",
                           end_tangents=[(0, 0, 1), (np.nan,) * 3])[0] for t in ths]
    e = np.array([0.0, 0.0, 1.0])
    S, rec = network_surface(u, v, boundary_tangents={0: lambda p, t: np.cross(np.cross(t, e),
                                                                                   t)})
    free, _ = network_surface(u, v)
    assert rec.closed == (True, False) and _rel(S, rec) < 1e-12

    def worst(surface):
        w = np.linspace(0, 1, 401)
        d = surface.derivatives(w, 0 * w, 1)
        n, m = np.cross(d[:, 1, 0], d[:, 0, 1]), np.cross(d[:, 1, 0], e)
        return np.degrees(np.arctan2(np.linalg.norm(np.cross(n, m), axis=1),
                                     np.abs(np.einsum("ij,ij->i", n, m)))).max()
    assert worst(S) < 1e-9 and worst(free) > 1.0, (worst(S), worst(free))
    v_ = np.linspace(0, 1, 41)                  # no crease at the seam
    a, b = S.normal(np.zeros(41), v_), S.normal(np.ones(41), v_)
    assert np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1),
                                 np.einsum("ij,ij->i", a, b))).max() < 1e-8


def _sine_network():
    xs, ys = np.arange(4.0), np.arange(5.0)
    G = np.array([[[x, y, 0.2 * np.sin(x + y)] for x in xs] for y in ys])
    return ([interpolate_curve(G[i])[0] for i in range(len(ys))],
            [interpolate_curve(G[:, j])[0] for j in range(len(xs))])


def test_close_crossing_parameters_that_spread_are_reported():
    """Two u-curves 1 apart given parameters 10^-6 apart: the poles spread about 1.7e3
    times the curves' poles and the warning names the curves and the fix; spacing the
    parameters (or the ES parameterisation) brings the spread back to about 1."""
    from nurbs_wb.core.pole_spread import POLE_SPREAD_LIMIT, pole_spread
    U, V = _sine_network()
    u = [0, 1 / 3, 2 / 3, 1]

    def spread(out):
        S, rec = out
        data = np.concatenate([c.poles for c in rec.u_curves + rec.v_curves])
        return pole_spread(S.poles, data), [str(w) for w in rec.warnings
                                            if "poles spread" in str(w)]

    ratio, warned = spread(network_surface(U, V, parameters=(u, [0, .25, .5, .5 + 1e-6, 1])))
    assert ratio > 10 * POLE_SPREAD_LIMIT and len(warned) == 1
    assert "u-curve 3 and u-curve 4 have very close parameters: space their parameters " \
        "further apart or use the ES parameterisation" in warned[0]
    names = (["A", "B", "C", "D", "E"], ["p", "q", "r", "s"])
    _, warned = spread(network_surface(U, V, parameters=(u, [0, .25, .5, .5 + 1e-6, 1]),
                                       names=names))
    assert "C and D have very close parameters" in warned[0]
    for out in (network_surface(U, V, parameters=(u, [0, .25, .5, .75, 1])),
                network_surface(U, V, parameterisation="ES"), network_surface(U, V)):
        ratio, warned = spread(out)
        assert ratio < 2 and not warned

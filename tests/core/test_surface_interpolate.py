"""Surface interpolation (thesis (2.9)-(2.14), (2.47)-(2.48)) and its input checks."""
import numpy as np
import pytest

from nurbs_wb.core import twist as tw
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core.parameterisation import parameterise
from nurbs_wb.core.surface_interpolate import (ConstrainedLayout, interpolate_surface,
                                               reconcile_parameters, validate_grid)
from nurbs_wb.errors import InputError, NurbsError


def wavy_grid(R=6, C=7):
    """A smooth doubly curved grid with uneven spacing (no method's domain limits hit)."""
    x = np.linspace(0, 1, R) ** 1.15
    y = np.linspace(0, 1, C) ** 0.9
    X, Y = np.meshgrid(3 * x, 2 * y, indexing="ij")
    Z = 0.3 * np.sin(1.3 * X) * np.cos(1.1 * Y) + 0.1 * X * Y
    return np.stack([X + 0.1 * Y, Y, Z], axis=-1)


def max_rel_residual(surf, build, Q):
    uu, vv = np.meshgrid(build.parameters_u, build.parameters_v, indexing="ij")
    return np.abs(surf.evaluate(uu, vv) - Q).max() / np.abs(Q).max()


POINT_ONLY = ("ES", "CL", "Cent", "Geom", "Harm", "CA", "CO")
W_FAMILY = ("FSimp", "W0", "W0RP", "W0RC", "W1", "W2a", "W2b", "W2c")


@pytest.mark.parametrize("par", POINT_ONLY + W_FAMILY)
@pytest.mark.parametrize("twist", tw.COMPUTED_TWIST_METHODS)
def test_constrained_passes_through_every_point(par, twist):
    Q = wavy_grid()
    for mag in ("FO", "TCL", "FSimp", "Own", "TAL"):
        surf, build = interpolate_surface(Q, parameterisation=par, magnitudes=mag, twist=twist)
        assert max_rel_residual(surf, build, Q) < 1e-10, (par, mag, twist)
        assert build.twists.shape == (4, 3) and build.twist_method == twist
        Du, Dv = build.cross_derivatives
        assert Du.shape == (2, Q.shape[1], 3) and Dv.shape == (Q.shape[0], 2, 3)


@pytest.mark.parametrize("par", POINT_ONLY + W_FAMILY)
@pytest.mark.parametrize("degree", [(1, 1), (2, 3), (3, 3), (4, 5), (5, 2)])
def test_unconstrained_passes_through_every_point(par, degree):
    Q = wavy_grid()
    surf, build = interpolate_surface(Q, parameterisation=par, constrained=False, degree=degree)
    assert (surf.degree_u, surf.degree_v) == degree
    assert max_rel_residual(surf, build, Q) < 1e-10
    assert build.twists is None


@pytest.mark.parametrize("knots", ["natural", "averaged"])
@pytest.mark.parametrize("degree", [(2, 2), (3, 3), (4, 3), (5, 5)])
def test_other_knots_and_degrees(knots, degree):
    Q = wavy_grid(8, 9)
    for constrained in (True, False):
        surf, build = interpolate_surface(Q, parameterisation="CL", knots=knots,
                                          degree=degree, constrained=constrained)
        assert max_rel_residual(surf, build, Q) < 1e-10


def test_reconciled_parameters_are_row_and_column_means():
    Q = wavy_grid()
    s, t, _ = reconcile_parameters(Q, parameterisation="CL")
    cols = [parameterise(Q[:, l], parameterisation="CL").parameters for l in range(Q.shape[1])]
    rows = [parameterise(Q[k], parameterisation="CL").parameters for k in range(Q.shape[0])]
    np.testing.assert_allclose(s, np.mean(cols, axis=0), atol=1e-15)
    np.testing.assert_allclose(t, np.mean(rows, axis=0), atol=1e-15)
    _, build = interpolate_surface(Q, parameterisation="CL")
    np.testing.assert_allclose(build.parameters_u, s)
    np.testing.assert_allclose(build.knots_u, make_knots(s, 3, "natural", True))


def bicubic_case(R=5, C=6, seed=1):
    rng = np.random.default_rng(seed)
    s = np.sort(np.r_[0, rng.uniform(0.05, 0.95, R - 2), 1])
    t = np.sort(np.r_[0, rng.uniform(0.05, 0.95, C - 2), 1])
    ku, kv = make_knots(s, 3, "natural", True), make_knots(t, 3, "natural", True)
    true = BSplineSurface(3, 3, ku, kv, rng.normal(size=(R + 2, C + 2, 3)))
    uu, vv = np.meshgrid(s, t, indexing="ij")
    Du = np.stack([true.partial(np.full(C, s[0]), t, 1, 0), true.partial(np.full(C, 1.0), t, 1, 0)])
    Dv = np.stack([true.partial(s, np.full(R, 0.0), 0, 1), true.partial(s, np.full(R, 1.0), 0, 1)],
                  axis=1)
    T = np.array([true.twist(float(a), float(b)) for a, b in tw.CORNERS])
    return true, true.evaluate(uu, vv), s, t, Du, Dv, T


@pytest.mark.parametrize("shape", [(2, 2), (3, 2), (5, 6), (9, 4)])
def test_true_derivatives_and_twists_reproduce_a_bicubic_spline(shape):
    true, Q, s, t, Du, Dv, T = bicubic_case(*shape)
    surf, build = interpolate_surface(Q, parameters=(s, t), cross_derivatives=(Du, Dv), twists=T)
    np.testing.assert_allclose(surf.poles, true.poles, atol=1e-11 * np.abs(true.poles).max())
    assert build.twist_method == "given" and build.magnitudes == "given"
    np.testing.assert_allclose(build.twists, T)


def test_twist_influence_is_the_response_to_a_unit_twist():
    _, Q, s, t, Du, Dv, T = bicubic_case(6, 5)
    lay = ConstrainedLayout(s, t, (3, 3), make_knots(s, 3), make_knots(t, 3))
    G = lay.twist_influence()
    mid = tw.corner_midparams(s, t)
    zero = np.zeros((4, 3))
    for c2 in range(4):
        unit = zero.copy()
        unit[c2, 0] = 1.0
        surf = lay.surface(np.zeros_like(Q), np.zeros_like(Du), np.zeros_like(Dv), unit)
        np.testing.assert_allclose(surf.evaluate(mid[:, 0], mid[:, 1])[:, 0], G[:, c2],
                                   atol=1e-15)


def test_build_record_labels_and_dict():
    surf, build = interpolate_surface(wavy_grid(), twist="adini")
    d = build.twists_by_corner()
    assert list(d) == list(tw.CORNER_LABELS)
    np.testing.assert_allclose(build.twists, build.adini_twists)
    assert build.knots[0] is build.knots_u


@pytest.mark.parametrize("grid, fragment", [
    ([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0]]], "ragged"),
    ([[[0, 0, 0], [1, 0, 0]]], "at least"),
    ([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [np.nan, 1, 0]]], "NaN"),
    ([[[0, 0, 0], [1, 0, 0]], [[0, 0, 0], [1, 1, 0]]], "coincident"),
    ([[[0, 0, 0], [1, 0, 0]], [[0, 1, 0], [0, 1, 0]]], "coincident"),
    (np.zeros((3, 3)), "shape"),
    ([], "empty"),
    ("not a grid", "grid"),
])
def test_bad_grids_are_rejected(grid, fragment):
    with pytest.raises(InputError, match=fragment):
        interpolate_surface(grid, parameterisation="CL")


def test_bad_options_are_rejected():
    Q = wavy_grid()
    with pytest.raises(InputError, match="twist"):
        interpolate_surface(Q, twist="energy")
    with pytest.raises(InputError, match="at least"):
        interpolate_surface(Q[:3], constrained=False, degree=3)
    with pytest.raises(InputError):
        interpolate_surface(Q, parameters=(np.linspace(0, 1, 5), np.linspace(0, 1, 7)))
    with pytest.raises(InputError, match="increasing"):
        interpolate_surface(Q, parameters=(np.r_[0, .5, .4, .6, .8, 1], np.linspace(0, 1, 7)))
    with pytest.raises(InputError, match="cross_derivatives"):
        interpolate_surface(Q, cross_derivatives=(np.zeros((2, 3, 3)), np.zeros((6, 2, 3))))
    with pytest.raises(InputError, match="twists"):
        interpolate_surface(Q, twists=np.zeros((3, 3)))
    with pytest.raises(InputError, match="degree"):
        interpolate_surface(Q, degree=(1, 3))
    with pytest.raises(NurbsError, match="column|row"):
        bad = Q.copy()
        bad[2, 3] = bad[2, 1]   # row 2 doubles back on itself: CO is undefined there
        interpolate_surface(bad, parameterisation="CO")


def test_validate_grid_accepts_lists_and_2d_points():
    g = validate_grid([[(0, 0), (1, 0)], [(0, 1), (1, 1.2)]])
    assert g.shape == (2, 2, 3) and np.all(g[..., 2] == 0)


@pytest.mark.parametrize("options", [dict(tangent_method="bessel"), dict(lambda_limit=True),
                                     dict(knots="averaged", twist="bessel"),
                                     dict(parameterisation="CA", magnitudes="Own")])
def test_more_options_pass_through_every_point(options):
    Q = wavy_grid(7, 5)
    surf, build = interpolate_surface(Q, **options)
    assert max_rel_residual(surf, build, Q) < 1e-10
    if options.get("lambda_limit"):
        assert build.lam == tw.LAMBDA_LIMIT


def test_explicit_knot_vectors_are_used_everywhere():
    Q = wavy_grid()
    _, ref = interpolate_surface(Q, parameterisation="CL")
    surf, build = interpolate_surface(Q, parameterisation="CL", knots=(ref.knots_u, ref.knots_v))
    np.testing.assert_allclose(build.cross_derivatives[0], ref.cross_derivatives[0], rtol=1e-12)
    np.testing.assert_allclose(build.twists, ref.twists, rtol=1e-10, atol=1e-12)
    with pytest.raises(InputError, match="knot vector"):
        interpolate_surface(Q, knots=(ref.knots_u[1:], ref.knots_v))


# -- batched rows/columns (one factorisation per direction) ------------------------------
def _cross_by_curves(Q, s, t, par, mag, tangent_method="circle"):
    """The definition: interpolate_curve on every column and row at the shared parameters."""
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.surface_interpolate import _own_magnitudes
    R, C = Q.shape[:2]
    Du, Dv = np.zeros((2, C, 3)), np.zeros((R, 2, 3))
    for out, curves, params in ((Du, np.swapaxes(Q, 0, 1), s), (Dv, Q, t)):
        for i, q in enumerate(curves):
            m, custom = mag, None
            if mag == "Own":
                m, custom = _own_magnitudes(q, params, par, tangent_method)
            _, b = interpolate_curve(q, parameterisation=par, magnitudes=m, parameters=params,
                                     end_magnitudes=custom, tangent_method=tangent_method)
            if out is Du:
                out[:, i] = b.end_derivatives
            else:
                out[i] = b.end_derivatives
    return Du, Dv


@pytest.mark.parametrize("mag", ["FO", "TCL", "TAL", "FSimp", "Own"])
@pytest.mark.parametrize("par", ["W1", "CL", "CO"])
def test_batched_cross_derivatives_equal_curve_by_curve(mag, par):
    from nurbs_wb.core.surface_interpolate import estimate_cross_derivatives, reconcile_parameters
    Q = wavy_grid(7, 6)
    s, t, _ = reconcile_parameters(Q, parameterisation=par)
    Du, Dv, _ = estimate_cross_derivatives(Q, s, t, parameterisation=par, magnitudes=mag)
    rDu, rDv = _cross_by_curves(Q, s, t, par, mag)
    scale = np.abs(rDu).max() + np.abs(rDv).max()
    assert np.abs(Du - rDu).max() <= 1e-12 * scale
    assert np.abs(Dv - rDv).max() <= 1e-12 * scale


@pytest.mark.parametrize("par", POINT_ONLY + W_FAMILY)
def test_batched_reconciled_parameters_equal_curve_by_curve(par):
    from nurbs_wb.core.surface_interpolate import reconcile_parameters
    from nurbs_wb.core.tangents import estimate_tangents
    Q = wavy_grid(6, 8)

    def one(q):
        T = estimate_tangents(q) if par in W_FAMILY else None
        return parameterise(q, parameterisation=par, tangents=T).parameters
    s_ref = np.mean([one(Q[:, l]) for l in range(Q.shape[1])], axis=0)
    t_ref = np.mean([one(Q[k]) for k in range(Q.shape[0])], axis=0)
    s, t, _ = reconcile_parameters(Q, parameterisation=par)
    assert np.allclose(s, s_ref, rtol=0, atol=1e-15)
    assert np.allclose(t, t_ref, rtol=0, atol=1e-15)


def test_batched_errors_name_the_row_or_column():
    Q = wavy_grid(6, 6)
    Q[1, 3] = Q[1, 3] + [2.0, 1e-3, 0.0]     # a kink: W2a has no solution on column 4
    with pytest.raises(NurbsError, match=r"^column 4: W2a fails on segment 1 "):
        interpolate_surface(Q, parameterisation="W2a")


def test_zero_twist_poles_from_column_basis_and_added_twists_equal_direct_solves():
    from nurbs_wb.core.magnitudes import end_derivative_basis
    from nurbs_wb.core.surface_interpolate import estimate_cross_derivatives, reconcile_parameters
    Q = wavy_grid(7, 5)
    s, t, _ = reconcile_parameters(Q, parameterisation="W1")
    ku, kv = make_knots(s, 3, "natural", True), make_knots(t, 3, "natural", True)
    layout = ConstrainedLayout(s, t, (3, 3), ku, kv)
    Du, Dv, _ = estimate_cross_derivatives(Q, s, t)
    basis = end_derivative_basis(layout.Mu, np.swapaxes(Q, 0, 1))
    direct = layout.poles(Q, Du, Dv, np.zeros((4, 3)))
    assert np.allclose(layout.zero_twist_poles(Q, Du, Dv, basis), direct, rtol=0,
                       atol=1e-13 * np.abs(direct).max())
    T = np.arange(12.0).reshape(4, 3) - 5.0
    assert np.allclose(layout.add_twists(direct, T), layout.poles(Q, Du, Dv, T), rtol=0,
                       atol=1e-13 * np.abs(direct).max())

"""Fuzzing the builders: interpolation (open, closed, surfaces), least squares, polyfit,
spacing and the GCS approximation (oracle: conftest)."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from conftest import record
from strategies import SCALES, data_size, fuzz_settings, grids, point_lists

from nurbs_wb.core.approximate import approximate_curve, polyfit
from nurbs_wb.core.basis import basis_matrix
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.pole_spread import POLE_SPREAD_LIMIT
from nurbs_wb.core.surface_interpolate import interpolate_surface

EPS = np.finfo(float).eps
#: a result may miss its constraints by this fraction of the data size (the builders' rule)
MISS = 2e-8


def _finite(*arrays):
    for a in arrays:
        assert np.all(np.isfinite(np.asarray(a, dtype=float))), "NaN or inf in a result"


def _tol(P):
    return MISS * data_size(P) + 1e3 * EPS * float(np.abs(P).max())


def _wide_swings_reported(samples, data, rec):
    """A result that reaches farther than POLE_SPREAD_LIMIT times its data says so: its
    poles spread at least as wide as its points (convex hull), so the record must hold
    the warning of docs/methods.md#decision-pole-spread."""
    if data_size(samples) > POLE_SPREAD_LIMIT * data_size(data):
        assert any("poles spread" in w for w in rec.warnings), \
            "reaches %.3g x its data without a warning" % (data_size(samples) / data_size(data))


def _passes_through(curve, rec, P):
    """The points as an array, after checking that the open ``curve`` is finite and passes
    through them at its parameters."""
    _finite(curve.poles, curve.knots, rec.parameters)
    Q = np.asarray(P, dtype=float)
    miss = np.abs(curve.evaluate(rec.parameters) - Q).max()
    # evaluation round-off grows with the poles (as in _derivative_misses)
    tol = _tol(Q) + 1e3 * EPS * float(np.abs(curve.poles).max())
    assert miss <= tol, "misses its points by %.3g of the size" % (miss / data_size(Q))
    return Q


def _on_domain(curve, s):
    lo = curve.domain[0]
    return np.where(s < lo, s + 1.0, s)          # even-degree closed curves start at s_0 + 1


CURVE_OPTIONS = dict(
    degree=st.integers(1, 6),
    parameterisation=st.sampled_from(["CL", "Cent", "ES", "CA", "W1", "W2a", "FSimp", "CO"]),
    magnitudes=st.sampled_from(["FO", "TCL", "TAL", "Own", "FSimp"]),
    knots=st.sampled_from(["natural", "averaged", "uniform"]),
    constrained=st.booleans())


@fuzz_settings(400)
@given(P=point_lists(), **CURVE_OPTIONS)
def test_interpolate_curve(P, degree, parameterisation, magnitudes, knots, constrained):
    out = record("interpolate_curve", lambda: interpolate_curve(
        P, degree=degree, parameterisation=parameterisation, magnitudes=magnitudes,
        knots=knots, constrained=constrained))
    if out is None:
        return
    curve, rec = out
    Q = _passes_through(curve, rec, P)
    _wide_swings_reported(curve.sample(400), Q, rec)
    if rec.constrained:
        D = curve.derivative(np.array([curve.domain[0], curve.domain[1]]), 1)
        scale = _tol(Q) + 1e-9 * float(np.abs(rec.end_derivatives).max())
        assert np.abs(D - rec.end_derivatives).max() <= scale * 10, "misses its end derivatives"


@fuzz_settings(300)
@given(P=point_lists(min_points=3), degree=st.integers(1, 5),
       parameterisation=st.sampled_from(["CL", "Cent", "ES", "W1", "CA"]))
def test_interpolate_closed_curve(P, degree, parameterisation):
    out = record("interpolate_curve(closed)", lambda: interpolate_curve(
        P, degree=degree, parameterisation=parameterisation, closed=True))
    if out is None:
        return
    curve, rec = out
    _finite(curve.poles, curve.knots)
    Q = np.asarray(P, dtype=float)
    n = len(rec.parameters) - 1
    Q = Q[:n]
    miss = np.abs(curve.evaluate(_on_domain(curve, rec.parameters[:-1])) - Q).max()
    assert miss <= _tol(Q), "misses its points by %.3g of the size" % (miss / data_size(Q))
    _wide_swings_reported(curve.sample(400), Q, rec)


@fuzz_settings(300)
@given(G=grids(), degree=st.integers(2, 5), degree_v=st.integers(2, 5),
       knots=st.sampled_from(["natural", "averaged", "uniform"]),
       constrained=st.booleans(),
       parameterisation=st.sampled_from(["CL", "Cent", "W1"]),
       twist=st.sampled_from(["zero", "adini", "bessel", "improved"]))
def test_interpolate_surface(G, degree, degree_v, knots, constrained, parameterisation, twist):
    out = record("interpolate_surface", lambda: interpolate_surface(
        G, degree=(degree, degree_v), knots=knots, constrained=constrained,
        parameterisation=parameterisation, twist=twist))
    if out is None:
        return
    surface, rec = out
    _finite(surface.poles)
    u, v = np.meshgrid(rec.parameters_u, rec.parameters_v, indexing="ij")
    miss = np.abs(surface.evaluate(u, v) - G).max()
    assert miss <= _tol(G), "misses its points by %.3g of the size" % (miss / data_size(G))
    (u0, u1), (v0, v1) = surface.domain
    _wide_swings_reported(surface.evaluate_grid(np.linspace(u0, u1, 41),
                                                np.linspace(v0, v1, 41)), G, rec)


@fuzz_settings(500)
@given(P=point_lists(min_points=2, max_points=30), data=st.data(),
       degree=st.integers(1, 5), ends=st.booleans(),
       knots=st.sampled_from(["auto", "averaged-ls", "resampled"]),
       parameterisation=st.sampled_from(["CL", "Cent", "ES"]))
def test_approximate_curve(P, data, degree, ends, knots, parameterisation):
    n_poles = data.draw(st.integers(2, len(P) + 1))
    out = record("approximate_curve", lambda: approximate_curve(
        P, n_poles, degree=degree, interpolate_ends=ends, knots=knots,
        parameterisation=parameterisation))
    if out is None:
        return
    curve, rec = out
    _finite(curve.poles, rec.residuals)
    Q = np.asarray(P, dtype=float)
    N = basis_matrix(curve.degree, curve.knots, rec.parameters)[0]
    free = slice(1, -1) if ends else slice(None)
    r = Q - N @ curve.poles
    g = N[:, free].T @ r                                    # the normal equations
    scale = np.abs(N[:, free]).T @ (np.abs(Q) + np.abs(N) @ np.abs(curve.poles))
    assert np.all(np.abs(g) <= 1e-7 * scale + 1e-300), "normal equations do not hold"
    if ends:
        assert max(rec.residuals[0], rec.residuals[-1]) <= _tol(Q), "misses a pinned end"


@fuzz_settings(300)
@given(x=st.lists(st.floats(-1e6, 1e6) | st.sampled_from([1e-200, 2e-200, 1.0, 1 + 1e-15]),
                  min_size=1, max_size=12),
       degree=st.integers(0, 6), data=st.data())
def test_polyfit(x, degree, data):
    y = data.draw(st.lists(st.floats(-1e3, 1e3), min_size=len(x), max_size=len(x)))
    fit = record("polyfit", lambda: (lambda f: (f, f))(polyfit(x, y, degree)))
    if fit is None:
        return
    f = fit[0]
    _finite(f.coefficients, f.residuals)
    xs, ys = np.asarray(x, float), np.asarray(y, float)
    mu, sigma = xs.mean(), xs.std() or 1.0
    V = np.vander((xs - mu) / sigma, degree + 1)
    c = np.linalg.lstsq(V, ys, rcond=None)[0]
    # the same least-squares problem: residual vectors agree (to the round-off that the
    # condition amplifies, beyond 1e8 only with a warning)
    cond = np.linalg.cond(V)
    assert f.warnings or cond <= 1e8 * 1.01, "ill-conditioned fit without a warning"
    tol = 1e-6 + (cond * 1e3 * EPS if f.warnings else 0.0)
    assert np.abs(f.residuals - np.abs(V @ c - ys)).max() <= tol * (np.abs(ys).max() + 1)


@fuzz_settings(120)
@given(P=point_lists(min_points=4, max_points=8),
       spacing=st.sampled_from(["distance", "angle", "weighted", "mia", "cpd", "icpd"]),
       n=st.integers(2, 25))
def test_space_points(P, spacing, n):
    from nurbs_wb.core.curve_source import SplineSource
    from nurbs_wb.core.spacing import space_points
    built = record("space_points(source)", lambda: interpolate_curve(P, parameterisation="CL"))
    if built is None:
        return
    src = SplineSource(built[0])
    out = record("space_points", lambda: space_points(src, n, spacing=spacing))
    if out is None:
        return
    pts, rec = out
    _finite(pts, rec.lengths)
    assert len(pts) == n and np.all(np.diff(rec.lengths) > 0)
    assert abs(rec.lengths[0]) == 0 and abs(rec.lengths[-1] - src.length) <= 1e-9 * src.length
    on = src.point_at_length(rec.lengths)
    assert np.abs(on - pts).max() <= 1e-9 * max(data_size(P), 1e-300)


@fuzz_settings(60)
@given(S=st.floats(0.1, 100), r=st.floats(-0.9, 5), k0=st.floats(-5, 5), k1=st.floats(-5, 5),
       tol=st.sampled_from([1e-3, 1e-5, 1e-7]))
def test_gcs_source_bspline(S, r, k0, k1, tol):
    from nurbs_wb.core.gcs import GCS, source_bspline
    out = record("source_bspline(GCS)", lambda: source_bspline(GCS(S, r, k0, k1),
                                                                tolerance=tol))
    if out is None:
        return
    curve, rec = out
    _finite(curve.poles)
    assert rec.deviation <= tol


@st.composite
def unit_vectors(draw):
    v = np.array(draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3)))
    n = np.linalg.norm(v)
    return v / n if n > 1e-3 else np.array([1.0, 0.0, 0.0])


@st.composite
def end_conditions(draw):
    from nurbs_wb.core.constraints import EndCondition
    order = draw(st.integers(0, 2))
    tangent = draw(st.none() | unit_vectors())
    magnitude = draw(st.none() | st.sampled_from([0.1, 1.0, 5.0, 1e-6, 1e6]))
    curvature = draw(st.none() | unit_vectors().map(lambda v: v * 0.7))
    return EndCondition(order, tangent, magnitude, curvature if order == 2 else None)


def _derivative_misses(curve, s, derivatives, size):
    """Largest miss of the imposed ``{(index, order): vector}`` derivatives as a multiple
    of the tolerance: 1e-7 of their size plus the round-off of an order-k derivative of
    the poles and the data's miss tolerance, both times ``(p/h)^k`` (``h`` the shortest
    knot span)."""
    spans = np.diff(np.unique(curve.knots))
    h = float(spans.min()) if len(spans) else 1.0
    big = float(np.abs(curve.poles).max())
    worst = 0.0
    for (i, k), v in derivatives.items():
        d = curve.derivative(np.array([s[i]]), k)[0]
        tol = 1e-7 * float(np.abs(v).max()) + (1e3 * EPS * big + MISS * size) * \
            (curve.degree / h) ** k
        worst = max(worst, float(np.abs(d - v).max()) / tol)
    return worst


@fuzz_settings(300)
@given(P=point_lists(min_points=3, max_points=10), degree=st.integers(2, 5),
       start=end_conditions(), end=end_conditions(), data=st.data(),
       parameterisation=st.sampled_from(["CL", "Cent", "W1", "CA"]),
       knots=st.sampled_from(["natural", "averaged", "uniform"]))
def test_interpolate_curve_with_conditions(P, degree, start, end, data, parameterisation, knots):
    """End conditions and interior tangent/curvature constraints (Hermite rows): the curve
    passes through its points and takes every imposed derivative."""
    n = len(P)
    interior = data.draw(st.lists(st.integers(1, max(1, n - 2)), max_size=2, unique=True)) \
        if n > 2 else []
    pcs = [(k, data.draw(unit_vectors())) for k in interior if 0 < k < n - 1]
    out = record("interpolate_curve(conditions)", lambda: interpolate_curve(
        P, degree=degree, parameterisation=parameterisation, knots=knots,
        start_condition=start, end_condition=end, point_constraints=pcs))
    if out is None:
        return
    curve, rec = out
    Q = _passes_through(curve, rec, P)
    _wide_swings_reported(curve.sample(400), Q, rec)
    if rec.constraints is not None:
        worst = _derivative_misses(curve, rec.parameters, rec.constraints.derivatives,
                                   data_size(Q))
        assert worst <= 1.0, "misses an imposed derivative by %.3g x its tolerance" % worst


@st.composite
def blend_ends(draw, order):
    from nurbs_wb.core.blend import BlendEnd
    point = np.array(draw(st.lists(st.floats(-10, 10), min_size=3, max_size=3)))
    T = draw(unit_vectors())
    K = draw(unit_vectors())
    K = K - (K @ T) * T                          # a curvature vector is normal to T
    K *= draw(st.sampled_from([0.0, 0.1, 1.0, 10.0]))
    dK = np.array(draw(st.lists(st.floats(-1, 1), min_size=3, max_size=3)))
    return BlendEnd(point * draw(SCALES), T, K if order >= 2 else None,
                    dK if order >= 3 else None)


def _curvature_vector(curve, u):
    d1, d2 = curve.derivative(np.array([u]), 1)[0], curve.derivative(np.array([u]), 2)[0]
    s = d1 @ d1
    return (d2 - (d1 @ d2) / s * d1) / s


@fuzz_settings(200)
@given(k0=st.integers(1, 3), k1=st.integers(1, 3), extra=st.integers(0, 2), data=st.data(),
       magnitudes=st.sampled_from(["FO", "Own", "MinVariation"]))
def test_blend_curve(k0, k1, extra, data, magnitudes):
    """A blend starts and ends at its end points with their tangent directions and (G2)
    curvature vectors."""
    from nurbs_wb.core.blend import blend_curve, minimum_degree
    start, end = data.draw(blend_ends(k0)), data.draw(blend_ends(k1))
    out = record("blend_curve", lambda: blend_curve(
        start, end, continuity=(k0, k1), degree=minimum_degree((k0, k1)) + extra,
        magnitudes=magnitudes))
    if out is None:
        return
    curve, rec = out
    _finite(curve.poles)
    a, b = curve.domain
    size = float(np.linalg.norm(end.point - start.point)) + 1e-300
    for e, u, k in ((start, a, k0), (end, b, k1)):
        assert np.abs(curve.evaluate(np.array([u]))[0] - e.point).max() <= 1e-9 * size + \
            1e3 * EPS * np.abs(e.point).max(), "misses an end point"
        d1 = curve.derivative(np.array([u]), 1)[0]
        assert np.abs(d1 / np.linalg.norm(d1) - e.tangent).max() <= 1e-7, "wrong tangent"
        if k >= 2 and not any("holds only" in w for w in rec.warnings):
            K = _curvature_vector(curve, u)
            assert np.abs(K - e.curvature).max() <= 1e-6 * (np.abs(e.curvature).max()
                                                            + 1.0 / size), "wrong curvature"

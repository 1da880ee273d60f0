"""Fuzzing the builders: interpolation (open, closed, surfaces), least squares, polyfit,
spacing and the GCS approximation (oracle: conftest)."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from conftest import record
from strategies import data_size, fuzz_settings, grids, point_lists

from nurbs_wb.core.approximate import approximate_curve, polyfit
from nurbs_wb.core.basis import basis_matrix
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.surface_interpolate import interpolate_surface

EPS = np.finfo(float).eps
#: a result may miss its constraints by this fraction of the data size (the builders' rule)
MISS = 2e-8


def _finite(*arrays):
    for a in arrays:
        assert np.all(np.isfinite(np.asarray(a, dtype=float))), "NaN or inf in a result"


def _tol(P):
    return MISS * data_size(P) + 1e3 * EPS * float(np.abs(P).max())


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
    _finite(curve.poles, curve.knots, rec.parameters)
    Q = np.asarray(P, dtype=float)
    miss = np.abs(curve.evaluate(rec.parameters) - Q).max()
    assert miss <= _tol(Q), "misses its points by %.3g of the size" % (miss / data_size(Q))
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
    fit = record("polyfit", lambda: (polyfit(x, y, degree), None))
    if fit is None:
        return
    f = fit[0]
    _finite(f.coefficients, f.residuals)
    xs, ys = np.asarray(x, float), np.asarray(y, float)
    mu, sigma = xs.mean(), xs.std() or 1.0
    V = np.vander((xs - mu) / sigma, degree + 1)
    c = np.linalg.lstsq(V, ys, rcond=None)[0]
    # the same least-squares problem: residual vectors agree
    assert np.abs(f.residuals - np.abs(V @ c - ys)).max() <= 1e-6 * (np.abs(ys).max() + 1)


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

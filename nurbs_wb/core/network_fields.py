"""Cross-boundary derivative fields of a network surface along boundaries with a
neighbouring face, and the corner twists they share (docs/methods.md#decision-network-faces).

* :func:`boundary_planes` — :class:`~nurbs_wb.core.fill_sides.TangentPlanes` along a
  boundary curve from a face's in-plane cross directions ``f(points, tangents)``.
* :func:`crossing_field` — a B-spline field along a boundary curve through the network's
  cross derivatives at the crossings (exactly: the network curves stay on the surface),
  with optional end derivatives (corner twists), fitted in least squares to a smooth field
  in the face's tangent planes; spans where it leaves them by more than an angle tolerance
  are bisected.
* :func:`network_fields` — all four boundary fields and the four corner twists of a
  network whose boundaries have faces in one or both directions, consistent so that the
  Boolean sum keeps every curve and takes every field as its cross derivative.
"""
import warnings as _warnings
from dataclasses import dataclass, field

import numpy as np
from scipy import sparse
from scipy.interpolate import CubicSpline
from scipy.sparse.linalg import spsolve

from nurbs_wb.core.basis import collocation_rows
from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.compatibility import elevated_knots, merged_knots
from nurbs_wb.core.fill_sides import MAX_SPANS, TangentPlanes, span_check_points, tangent_frame
from nurbs_wb.core.skinning import interpolate_across
from nurbs_wb.core.spline_spaces import MAX_POLES, bisected, span_samples
from nurbs_wb.errors import InputError, SingularSystemError

#: radians: a fitted field may leave the face's tangent planes by this much
ANGLE_TOLERANCE = 1e-10
#: relative difference of two faces' corner twists above which a warning is given
TWIST_AGREEMENT = 1e-6
#: a field's values at the crossings must be kept to this (relative to their size)
CROSSING_TOLERANCE = 1e-11


def boundary_planes(curve, directions, label=""):
    """Tangent planes of a face along ``curve`` (on [0, 1]): the normal at ``s`` is
    ``C'(s) x f(C(s), C'(s))`` for the face's in-plane cross directions ``f``."""
    seen = {}                      # the fits ask again for the same points (faces: OCC)

    def normals(s):
        key = np.asarray(s, dtype=float).tobytes()
        if key not in seen:
            d = curve.derivatives(s, 1)
            cross = np.asarray(directions(d[:, 0], d[:, 1]), dtype=float)
            if cross.shape != (len(s), 3) or not np.all(np.isfinite(cross)):
                raise InputError("the cross directions of the face along %s must be finite "
                                 "(M, 3) arrays" % (label or "a boundary"))
            if len(seen) > 64:
                seen.clear()
            seen[key] = np.cross(d[:, 1], cross)
        return seen[key]
    return TangentPlanes(normals, label)


def _target(curve, planes, sites, values, ends, periodic):
    """Smooth field in the planes through ``values`` at ``sites``: the cubic spline of the
    values (end derivatives ``ends`` where given, periodic with ``periodic``) with its
    normal component replaced by the cubic spline of the values' own normal components
    (0 where the data lie in the planes) -> ``G(w) -> (field, normal angle of the field,
    in-plane binormals, normals)``."""
    values = np.array(values, dtype=float)
    nu = np.einsum("ij,ij->i", values, planes.normals(sites))
    free = "not-a-knot" if len(sites) > 3 else "natural"
    if periodic:
        values[-1], nu[-1] = values[0], nu[0]
        bc = off_bc = "periodic"
    else:
        bc = tuple(free if z is None else (1, np.asarray(z, dtype=float)) for z in ends)
        off_bc = (free, free)
    vec = CubicSpline(sites, values, bc_type=bc, axis=0)
    off = CubicSpline(sites, nu, bc_type=off_bc)

    def G(w):
        _, b, n, _ = tangent_frame(curve, planes, w)
        x, o = vec(w), off(w)
        g = x - (np.einsum("ij,ij->i", x, n) - o)[:, None] * n
        return g, np.arctan2(np.abs(o), np.abs(np.einsum("ij,ij->i", g, b))), b, n
    return G


def _rows(p, U, x, order=0):
    """Sparse ``(len(x), n)`` matrix of the ``order``-th derivatives of the basis at ``x``."""
    x = np.atleast_1d(np.asarray(x, dtype=float))
    first, coeffs = collocation_rows(p, U, x, np.full(len(x), order))
    cols = first[:, None] + np.arange(p + 1)[None, :]
    rows = np.broadcast_to(np.arange(len(x))[:, None], cols.shape)
    return sparse.csr_matrix((coeffs.ravel(), (rows.ravel(), cols.ravel())),
                             shape=(len(x), len(U) - p - 1))


def _constrained_fit(A, g, B, c):
    """Least squares ``min |A x - g|`` subject to ``B x = c`` (sparse KKT system, checked)."""
    n = A.shape[1]
    K = sparse.bmat([[A.T @ A, B.T], [B, None]], format="csc")
    rhs = np.vstack([A.T @ g, c])
    with _warnings.catch_warnings():
        _warnings.simplefilter("ignore")           # a singular system is reported below
        try:
            x = np.asarray(spsolve(K, rhs)).reshape(rhs.shape)
        except RuntimeError:
            x = np.full(rhs.shape, np.nan)
    scale = max(1.0, float(np.abs(c).max()))
    if not np.all(np.isfinite(x)) or np.abs(B @ x[:n] - c).max() > CROSSING_TOLERANCE * scale:
        raise SingularSystemError("the cross-derivative field cannot take the values at the "
                                  "crossings in its space (constraint system singular); use "
                                  "fewer curves or the smooth reparameterisation")
    return x[:n]


def crossing_field(curve, planes, sites, values, *, ends=(None, None), periodic=False,
                   angle_tolerance=ANGLE_TOLERANCE, max_spans=MAX_SPANS):
    """Cross-derivative field along a boundary ``curve`` (on [0, 1]) of a network surface
    -> ``(BSplineCurve, info)``.

    The field takes ``values`` (the other direction's derivatives) at ``sites`` (the
    crossings, ascending from 0 to 1) exactly, the end derivatives ``ends`` where given
    (corner twists) and, with ``periodic``, equal derivatives at 0 and 1; its other poles
    fit a smooth field in ``planes`` in least squares.  It has the curve's degree (at least
    3) and knots, the crossings added, and spans where its normal angle (of the plane of
    the curve's tangent and the field) to the planes exceeds ``angle_tolerance`` radians
    above the data's own are bisected up to ``max_spans``.
    ``info``: dict(angle (rad, largest at the check points), floor (rad: the data's own
    angle to the planes, of the values at the crossings or of the curve's tangent), spans,
    converged).
    """
    sites = np.asarray(sites, dtype=float)
    values = np.asarray(values, dtype=float)
    p = max(3, curve.degree)
    U = merged_knots([elevated_knots(curve.degree, curve.knots, p - curve.degree),
                      np.concatenate([[0.0] * (p + 1), sites[1:-1], [1.0] * (p + 1)])])
    G = _target(curve, planes, sites, values, ends, periodic)
    floor = float(G(sites)[1].max())
    derivs = [(e, z) for e, z in enumerate(ends) if z is not None]
    while True:
        n = len(U) - p - 1
        B = [_rows(p, U, sites)]
        C = [values]
        if derivs or periodic:
            D = _rows(p, U, np.array([0.0, 1.0]), 1)
            for e, z in derivs:
                B.append(D[e])
                C.append(np.asarray(z, dtype=float)[None, :])
            if periodic:
                B.append(D[0] - D[1])
                C.append(np.zeros((1, 3)))
        s = span_samples(U, p + 2)
        P = _constrained_fit(_rows(p, U, s), G(s)[0], sparse.vstack(B, format="csr"),
                             np.vstack(C))
        fld = BSplineCurve(p, U, P)
        t, nspans = span_check_points(U)
        w = t.ravel()
        X = fld.evaluate(w)
        _, floor_w, b, nrm = G(w)
        ang = np.arctan2(np.abs(np.einsum("ij,ij->i", X, nrm)),
                         np.abs(np.einsum("ij,ij->i", X, b)))
        excess = (ang - floor_w).reshape(t.shape)
        bad = excess.max(axis=1) > angle_tolerance
        converged = not np.any(bad)
        if converged or 2 * nspans > max_spans or n + int(bad.sum()) > MAX_POLES:
            d1 = curve.derivative(w)             # the curve itself may leave the planes
            off = np.arctan2(np.abs(np.einsum("ij,ij->i", d1, nrm)),
                             np.linalg.norm(np.cross(d1, nrm), axis=1))
            return fld, dict(angle=float(ang.max()), floor=max(floor, float(off.max())),
                             spans=nspans, converged=bool(converged))
        U = bisected(U, np.nonzero(bad)[0])


@dataclass
class NetworkFields:
    """Cross derivatives of a network surface along its four boundaries.

    ``along_u[b]``: ``S_v(u, b)`` along the first (b = 0) / last u-curve, ``along_v[a]``:
    ``S_u(a, v)`` along the first / last v-curve (None where that direction takes no
    derivative data); ``twists[a][b]``: ``S_uv(a, b)`` (None unless both do)."""
    along_u: list
    along_v: list
    twists: object = None
    angles: np.ndarray = None          # (4,) rad: u0, u1, v0, v1 fields' angle (-1: no face)
    floors: np.ndarray = None          # (4,) rad: the data's own angle (crossings, curve)
    twist_mismatch: float = 0.0        # the two faces' corner twists: normal parts' difference
                                       # relative to the twist (0 when they agree)
    warnings: list = field(default_factory=list)


def _interpolant(values, s, degree, knots, closed, ends=None):
    """The interpolation operator across the curves applied to ``values`` -> curve."""
    d, U, X = interpolate_across(values, s, degree, knots, closed, end_derivatives=ends)
    return BSplineCurve(d, U, X)


def network_fields(U_k, V_k, uj, vi, closed, faces_u, faces_v, degrees, knots, names,
                   angle_tolerance=ANGLE_TOLERANCE):
    """Fields and twists for the Boolean sum -> :class:`NetworkFields`.

    ``U_k``/``V_k``: the compatible curves (sorted, on the common parameters), ``uj``/``vi``
    their crossing parameters, ``faces_u[b]``/``faces_v[a]``: in-plane direction functions
    of the faces along the first/last u-curve / v-curve (None: no face), ``degrees``:
    ``(du, dv)`` of the interpolation across, ``names``: the four boundary curves' names.

    A direction whose boundaries have a face takes derivative data: along a boundary with
    a face the field is :func:`crossing_field`, along one without, the interpolant of the
    crossing derivatives.  With faces in both directions every corner twist is shared by a
    u- and a v-field: each field is first fitted with free ends, the twist is then their
    mean (or the one field's end derivative, or at a corner without faces the mean of the
    two interpolants' end derivatives), and the fields are fitted again through it.
    """
    closed_u, closed_v = closed
    du, dv = degrees
    cons_v, cons_u = any(f is not None for f in faces_u), any(f is not None for f in faces_v)
    n, m = len(V_k), len(U_k)
    Dd = [np.array([c.derivative(float(b)) for c in V_k]) for b in (0, 1)]   # S_v at u_j
    Cd = [np.array([c.derivative(float(a)) for c in U_k]) for a in (0, 1)]   # S_u at v_i
    bnd_u, bnd_v = (U_k[0], U_k[-1]), (V_k[0], V_k[-1])

    def wrap(x, closed_):
        return np.vstack([x, x[:1]]) if closed_ else x

    planes_u = [None if f is None else boundary_planes(c, f, nm)
                for f, c, nm in zip(faces_u, bnd_u, names[:2])]
    planes_v = [None if f is None else boundary_planes(c, f, nm)
                for f, c, nm in zip(faces_v, bnd_v, names[2:])]

    def fit_u(b, ends=(None, None)):
        return crossing_field(bnd_u[b], planes_u[b], uj, wrap(Dd[b], closed_u), ends=ends,
                              periodic=closed_u, angle_tolerance=angle_tolerance)

    def fit_v(a, ends=(None, None)):
        return crossing_field(bnd_v[a], planes_v[a], vi, wrap(Cd[a], closed_v), ends=ends,
                              periodic=closed_v, angle_tolerance=angle_tolerance)
    out = NetworkFields([None, None], [None, None], angles=np.full(4, -1.0),
                        floors=np.full(4, -1.0))
    info = [None] * 4
    twists = None
    if cons_u and cons_v:
        free_u = [fit_u(b)[0] if planes_u[b] else None for b in (0, 1)]
        free_v = [fit_v(a)[0] if planes_v[a] else None for a in (0, 1)]
        twists = [[None, None], [None, None]]
        for a in (0, 1):
            for b in (0, 1):
                got = [f.derivative(float(a)) for f in (free_u[b],) if f is not None]
                got += [f.derivative(float(b)) for f in (free_v[a],) if f is not None]
                if not got:
                    got = [_interpolant(Dd[b], uj, min(du, n - 1), knots, False)
                           .derivative(float(a)),
                           _interpolant(Cd[a], vi, min(dv, m - 1), knots, False)
                           .derivative(float(b))]
                elif len(got) == 2:           # only the normal parts must agree
                    nc = np.cross(Cd[a][-b], Dd[b][-a])
                    nc = nc / max(np.linalg.norm(nc), 1e-300)
                    size = max(np.linalg.norm(got[0]), np.linalg.norm(got[1]), 1e-300)
                    out.twist_mismatch = max(out.twist_mismatch,
                                             abs(float((got[0] - got[1]) @ nc)) / size)
                twists[a][b] = np.mean(got, axis=0)
        out.twists = twists
    for b in (0, 1) if cons_v else ():
        ends = (twists[0][b], twists[1][b]) if twists else None
        if planes_u[b] is not None:
            out.along_u[b], info[b] = fit_u(b, ends or (None, None))
        else:
            out.along_u[b] = _interpolant(Dd[b], uj, du, knots, closed_u, ends)
    for a in (0, 1) if cons_u else ():
        ends = (twists[a][0], twists[a][1]) if twists else None
        if planes_v[a] is not None:
            out.along_v[a], info[2 + a] = fit_v(a, ends or (None, None))
        else:
            out.along_v[a] = _interpolant(Cd[a], vi, dv, knots, closed_v, ends)
    if out.twist_mismatch > TWIST_AGREEMENT:
        out.warnings.append(("the faces at a corner ask for different twists (normal parts "
                             "%.3g apart, relative): the surface meets both by bending within "
                             "a small region of the corner" % out.twist_mismatch,
                             "corners"))
    for k, inf in enumerate(info):
        if inf is None:
            continue
        out.angles[k], out.floors[k] = inf["angle"], inf["floor"]
        if not inf["converged"]:
            out.warnings.append(("the surface follows the face's tangent planes within %.3g "
                                 "deg only (%d spans)" % (np.degrees(inf["angle"]),
                                                          inf["spans"]), names[k]))
    return out


__all__ = ["ANGLE_TOLERANCE", "NetworkFields", "boundary_planes", "crossing_field",
           "network_fields"]

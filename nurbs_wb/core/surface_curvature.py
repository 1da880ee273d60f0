"""Curvature of surfaces from their first and second partial derivatives
(docs/methods.md#analysis-curvature).

First fundamental form ``E = S_u·S_u, F = S_u·S_v, G = S_v·S_v``; second ``L = S_uu·n,
M = S_uv·n, N = S_vv·n`` with the unit normal ``n = S_u × S_v / |S_u × S_v|``:

* Gaussian curvature ``K = (LN − M²) / (EG − F²)``,
* mean curvature ``H = (EN − 2FM + GL) / (2 (EG − F²))`` (positive where the surface bends
  towards ``n``: a sphere with its outward normal has ``H = −1/R``),
* principal curvatures ``H ± √(H² − K)``, and the largest absolute one
  ``|H| + √(H² − K)``; the square root is taken of the equal, cancellation-free
  ``((W11 − W22)/2)² + W12 W21`` of the shape operator ``W = I⁻¹ II``.

Everything is vectorised over points.  The partials come from any exact evaluator:
:meth:`nurbs_wb.core.bspline_surface.BSplineSurface.derivatives` (rational ones too) or
:func:`elementary_derivatives` for planes, cylinders, cones, spheres and tori in OCC's
parameterisations.
"""
from dataclasses import dataclass

import numpy as np

from nurbs_wb.errors import InputError

#: names of the scalar curvature maps
KINDS = ("gaussian", "mean", "max_abs", "k_max", "k_min")


@dataclass
class CurvatureRecord:
    """Per-point curvatures (``(M,)`` arrays, NaN where the surface is degenerate) and unit
    normals ``(M, 3)``; ``regular`` marks the points with a tangent plane."""
    gaussian: np.ndarray
    mean: np.ndarray
    k_max: np.ndarray
    k_min: np.ndarray
    max_abs: np.ndarray
    normal: np.ndarray
    regular: np.ndarray

    def values(self, kind):
        """One of :data:`KINDS`."""
        if kind not in KINDS:
            raise InputError("unknown curvature %r: choose one of %s" % (kind, ", ".join(KINDS)))
        return getattr(self, kind)


def curvatures(derivs, scale=1.0):
    """:class:`CurvatureRecord` from partials ``derivs[:, k, l] = ∂^(k+l) S / ∂u^k ∂v^l``
    (shape ``(M, >=3, >=3, 3)``, as returned by ``BSplineSurface.derivatives(u, v, 2)``).

    ``scale`` (model size) sets the degeneracy threshold ``|S_u × S_v| <= 1e-14 scale²``.
    """
    D = np.asarray(derivs, dtype=float)
    if D.ndim != 4 or D.shape[1] < 3 or D.shape[2] < 3 or D.shape[3] != 3:
        raise InputError("curvatures need partials of shape (M, 3, 3, 3), got %r" % (D.shape,))
    Su, Sv, Suu, Suv, Svv = D[:, 1, 0], D[:, 0, 1], D[:, 2, 0], D[:, 1, 1], D[:, 0, 2]
    cr = np.cross(Su, Sv)
    length = np.linalg.norm(cr, axis=-1)
    regular = length > 1e-14 * max(scale, 1e-300) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        n = cr / np.where(regular, length, 1.0)[:, None]
        E, F, G = (np.einsum("ij,ij->i", a, b) for a, b in ((Su, Su), (Su, Sv), (Sv, Sv)))
        L, M, N = (np.einsum("ij,ij->i", a, n) for a in (Suu, Suv, Svv))
        det = E * G - F * F
        K = (L * N - M * M) / det
        H = (E * N - 2 * F * M + G * L) / (2 * det)
        # (k1 - k2)/2 from the shape operator W = I^-1 II (stable at umbilics, where
        # H² - K would cancel): ((W11 - W22)/2)² + W12 W21
        W11, W22 = (G * L - F * M) / det, (E * N - F * M) / det
        W12, W21 = (G * M - F * N) / det, (E * M - F * L) / det
        disc = np.sqrt(np.maximum(0.25 * (W11 - W22) ** 2 + W12 * W21, 0.0))
    nan = np.where(regular, 1.0, np.nan)
    K, H, disc = K * nan, H * nan, disc * nan
    return CurvatureRecord(K, H, H + disc, H - disc, np.abs(H) + disc, n * nan[:, None],
                           regular)


def _frame(axis, xdir, ydir=None):
    """Orthonormal ``(X, Y, Z)``: ``Y = Z × X`` (a direct frame) unless ``ydir`` gives its
    side (OCC's indirect frames: ``Y = −Z × X``)."""
    z = np.asarray(axis, dtype=float)
    z = z / np.linalg.norm(z)
    x = np.asarray(xdir, dtype=float)
    x = x - (x @ z) * z
    if np.linalg.norm(x) < 1e-12:
        raise InputError("the x direction of a surface must not be parallel to its axis")
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    if ydir is not None and float(np.asarray(ydir, dtype=float) @ y) < 0:
        y = -y
    return x, y, z


def elementary_derivatives(kind, u, v, *, centre=(0, 0, 0), axis=(0, 0, 1), xdir=(1, 0, 0),
                           ydir=None, radius=1.0, minor_radius=0.0, semi_angle=0.0):
    """Partials ``(M, 3, 3, 3)`` up to order 2 of an elementary surface in OCC's
    parameterisation (``Geom_Plane``, ``Geom_CylindricalSurface``, ``Geom_ConicalSurface``,
    ``Geom_SphericalSurface``, ``Geom_ToroidalSurface``): ``kind`` is ``"plane"``,
    ``"cylinder"``, ``"cone"``, ``"sphere"`` or ``"torus"``; ``(xdir, axis × xdir, axis)``
    is the surface's frame (OCC's XDirection, YDirection, main direction); ``ydir`` (its
    side only) gives an indirect frame's ``YDirection = −axis × xdir``."""
    u, v = np.broadcast_arrays(np.asarray(u, dtype=float), np.asarray(v, dtype=float))
    u, v = u.ravel(), v.ravel()
    X, Y, Z = _frame(axis, xdir, ydir)
    C = np.asarray(centre, dtype=float)
    cu, su = np.cos(u)[:, None], np.sin(u)[:, None]
    e = cu * X + su * Y                  # radial direction and its u-derivatives
    eu = -su * X + cu * Y
    D = np.zeros((len(u), 3, 3, 3))
    one = np.ones_like(u)[:, None]
    if kind == "plane":
        D[:, 0, 0] = C + u[:, None] * X + v[:, None] * Y
        D[:, 1, 0], D[:, 0, 1] = X * one, Y * one
        return D
    if kind in ("cylinder", "cone"):
        sa, ca = (0.0, 1.0) if kind == "cylinder" else (np.sin(semi_angle), np.cos(semi_angle))
        rho = (radius + v * sa)[:, None]
        D[:, 0, 0] = C + rho * e + (v * ca)[:, None] * Z
        D[:, 1, 0], D[:, 2, 0] = rho * eu, -rho * e
        D[:, 0, 1] = sa * e + ca * Z
        D[:, 1, 1] = sa * eu
        return D
    if kind == "sphere":
        cv, sv = np.cos(v)[:, None], np.sin(v)[:, None]
        R = float(radius)
        D[:, 0, 0] = C + R * (cv * e + sv * Z)
        D[:, 1, 0], D[:, 2, 0] = R * cv * eu, -R * cv * e
        D[:, 0, 1], D[:, 0, 2] = R * (-sv * e + cv * Z), -R * (cv * e + sv * Z)
        D[:, 1, 1] = -R * sv * eu
        return D
    if kind == "torus":
        cv, sv = np.cos(v)[:, None], np.sin(v)[:, None]
        R, r = float(radius), float(minor_radius)
        rho = R + r * cv
        D[:, 0, 0] = C + rho * e + r * sv * Z
        D[:, 1, 0], D[:, 2, 0] = rho * eu, -rho * e
        D[:, 0, 1], D[:, 0, 2] = r * (-sv * e + cv * Z), -r * (cv * e + sv * Z)
        D[:, 1, 1] = -r * sv * eu
        return D
    raise InputError("unknown elementary surface %r" % kind)

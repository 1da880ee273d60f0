"""Test and benchmark data for fitting and fairing (docs/methods.md#fit-samples).

* :func:`naca4`: NACA 4-digit airfoils from the closed-form thickness and camber lines
  (Abbott & von Doenhoff, *Theory of Wing Sections*, §6.4), cosine-spaced, from the
  trailing edge over the upper surface to the leading edge and back along the lower
  surface.  ``sharp=True`` uses the closed trailing edge coefficient (-0.1036 instead of
  -0.1015), so the trailing edge is a corner where the two surfaces meet;
* :func:`digitised_spiral`: an Archimedean spiral ``r = a + b theta`` sampled at equal arc
  length and rounded to a digitiser grid, plus noise;
* :func:`noisy_ellipse`: a closed ellipse with Gaussian noise and a few outliers;
* :func:`end_shape`: an arc, an S-curve, a spiral or a hairpin at equal arc length, with
  the exact unit tangents and curvature vectors at its ends (G1/G2 end conditions).

Every generator is deterministic (``seed``) and returns ``(M, 3)`` points (z = 0).
"""
import numpy as np

from nurbs_wb.errors import InputError


def _count(n, least):
    if isinstance(n, bool) or int(n) != n or int(n) < least:
        raise InputError("need a whole number of points >= %d, got %r" % (least, n))
    return int(n)


def naca4(code="2412", n=1001, noise=0.0, seed=0, sharp=True, chord=1.0):
    """``n`` points (odd: the leading edge is a data point) of a NACA ``code`` airfoil."""
    code = str(code)
    if len(code) != 4 or not code.isdigit() or code[2:] == "00":
        raise InputError("a NACA 4-digit code is four digits with a non-zero thickness, "
                         "e.g. '2412', got %r" % code)
    n = _count(n, 7)
    m, pos, t = int(code[0]) / 100.0, int(code[1]) / 10.0, int(code[2:]) / 100.0
    half = n // 2 + 1
    beta = np.linspace(0.0, np.pi, half)
    x = 0.5 * (1.0 - np.cos(beta))
    a4 = -0.1036 if sharp else -0.1015
    yt = 5 * t * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 + 0.2843 * x ** 3
                  + a4 * x ** 4)
    if m > 0 and pos > 0:
        fore = x < pos
        yc = np.where(fore, m / pos ** 2 * (2 * pos * x - x ** 2),
                      m / (1 - pos) ** 2 * ((1 - 2 * pos) + 2 * pos * x - x ** 2))
        dyc = np.where(fore, 2 * m / pos ** 2 * (pos - x), 2 * m / (1 - pos) ** 2 * (pos - x))
    else:
        yc, dyc = np.zeros_like(x), np.zeros_like(x)
    th = np.arctan(dyc)
    xu, yu = x - yt * np.sin(th), yc + yt * np.cos(th)
    xl, yl = x + yt * np.sin(th), yc - yt * np.cos(th)
    X = np.concatenate([xu[::-1], xl[1:]])
    Y = np.concatenate([yu[::-1], yl[1:]])
    if n % 2 == 0:
        X, Y = X[:-1], Y[:-1]
    P = np.c_[X, Y, np.zeros_like(X)] * chord
    return _noisy(P, noise * chord, seed)


def digitised_spiral(n=2000, turns=3.0, grid=1e-3, noise=0.0, seed=0, a=0.1, b=0.15):
    """``n`` points of ``r = a + b theta`` over ``turns`` turns, equal arc length apart,
    rounded to a ``grid`` (a digitiser's resolution) and then noisy."""
    n = _count(n, 4)
    th = np.linspace(0.0, 2 * np.pi * float(turns), 20 * n)
    r = a + b * th
    P = np.c_[r * np.cos(th), r * np.sin(th)]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    ss = np.linspace(0.0, s[-1], n)
    P = np.c_[np.interp(ss, s, P[:, 0]), np.interp(ss, s, P[:, 1]), np.zeros(n)]
    if grid:
        P[:, :2] = np.round(P[:, :2] / grid) * grid
    keep = np.concatenate([[True], np.any(np.diff(P, axis=0) != 0.0, axis=1)])
    return _noisy(P[keep], noise, seed)


def noisy_ellipse(n=1000, a=2.0, b=1.0, noise=0.0, outliers=0, outlier_size=0.0, seed=0):
    """``n`` points of a closed ellipse (no repeated end point), ``outliers`` of them
    moved by ``outlier_size`` along the normal (alternately out and in)."""
    n = _count(n, 8)
    t = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    P = np.c_[a * np.cos(t), b * np.sin(t), np.zeros(n)]
    P = _noisy(P, noise, seed)
    if outliers:
        rng = np.random.default_rng(seed + 1)
        idx = rng.choice(n, size=int(outliers), replace=False)
        nrm = np.c_[b * np.cos(t[idx]), a * np.sin(t[idx]), np.zeros(idx.size)]
        nrm /= np.linalg.norm(nrm, axis=1)[:, None]
        sign = np.where(np.arange(idx.size) % 2 == 0, 1.0, -1.0)
        P[idx] += sign[:, None] * outlier_size * nrm
    return P


def _arc(t, size):
    r = 0.5 * size
    c, s = np.cos(t), np.sin(t)
    return np.c_[r * c, r * s], np.c_[-r * s, r * c], np.c_[-r * c, -r * s]


def _s_curve(t, size):
    a, w, phi = 0.15 * size, 2 * np.pi / size, 0.3
    x = t * size
    return (np.c_[x, a * np.sin(w * x + phi)],
            np.c_[size + 0 * t, a * w * size * np.cos(w * x + phi)],
            np.c_[0 * t, -a * (w * size) ** 2 * np.sin(w * x + phi)])


def _spiral(t, size):
    a, b = 0.1 * size, 0.1 * size / np.pi
    r = a + b * t
    c, s = np.cos(t), np.sin(t)
    return (np.c_[r * c, r * s], np.c_[b * c - r * s, b * s + r * c],
            np.c_[-2 * b * s - r * c, 2 * b * c - r * s])


def _hairpin(t, size):
    L, w = 0.5 * size, 0.1 * size          # tip radius w^2 / (2 L) = size / 200
    return (np.c_[L * t * t, w * t], np.c_[2 * L * t, w + 0 * t],
            np.c_[2 * L + 0 * t, 0 * t])


#: name -> (position and derivatives of the shape parameter, parameter range)
END_SHAPES = {"arc": (_arc, 0.0, 2 * np.pi / 3), "S": (_s_curve, 0.0, 1.0),
              "spiral": (_spiral, 0.0, 3 * np.pi), "hairpin": (_hairpin, -1.0, 1.0)}


def end_shape(name, n, noise=0.0, seed=0, size=50.0):
    """``(points, tangents, curvatures)``: ``n`` points at equal arc length of a shape of
    about ``size`` -- ``arc`` (120 degrees, radius ``size / 2``), ``S`` (one period of a
    sine, amplitude ``0.15 size``, phase 0.3), ``spiral`` (Archimedean, 1.5 turns),
    ``hairpin`` (a parabola, tip radius ``size / 200``) -- plus Gaussian ``noise``; the
    exact unit tangents and curvature vectors of the shape at its two ends (rows)."""
    if name not in END_SHAPES:
        raise InputError("unknown shape %r; use one of %s" % (name, ", ".join(END_SHAPES)))
    n = _count(n, 2)
    f, a, b = END_SHAPES[name]
    t = np.linspace(a, b, 20001)
    P = f(t, size)[0]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(P, axis=0), axis=1))])
    at = np.interp(np.linspace(0.0, s[-1], n), s, t)
    Q = _noisy(np.c_[f(at, size)[0], np.zeros(n)], noise, seed)
    _, d1, d2 = (np.c_[v, np.zeros(2)] for v in f(np.array([a, b]), size))
    T = d1 / np.linalg.norm(d1, axis=1)[:, None]
    K = (d2 - np.einsum("kd,kd->k", d2, T)[:, None] * T) / \
        np.einsum("kd,kd->k", d1, d1)[:, None]
    return Q, T, K


def _noisy(P, noise, seed):
    if noise:
        rng = np.random.default_rng(seed)
        P = P.copy()
        P[:, :2] += float(noise) * rng.standard_normal((P.shape[0], 2))
    return P

"""Multi-span N-sided G1 fill that keeps its sides and meets the faces around the hole G1
(docs/methods.md#fill-multispan, docs/methods.md#fill-neighbours).

The assembly of thesis (7.11) with N tensor-product B-spline patches of degree ``p``
instead of N bicubic Bézier patches (docs/methods.md#fill-nsided-assembly): patch ``k``
has spoke ``k`` as its edge ``v = 0``, spoke ``k+1`` as ``u = 0``, the half-side from the
split point ``S_k`` to the corner ``C_{k+1}`` as ``u = 1`` and the other half of side
``k+1``, reversed, as ``v = 1``.  Each patch's knot vectors are the union of those of its
edges, so polynomial sides of any degree and span count are kept exactly; other sides are
approximated within a tolerance (:func:`nurbs_wb.core.fill_sides.approximate_side`).

Every patch is the bicubically blended (Hermite) Coons patch of its four edges and of a
cross-derivative field along each edge, exact in the patch's space:

* along a side with a neighbour face, the field is fitted into the neighbour's tangent
  planes (:func:`nurbs_wb.core.fill_sides.fit_tangent_field`) and the spoke ends lie in
  those planes, so the fill is G1 to the neighbour to the angle tolerance; along a free
  side it is the cubic Hermite field of its end data;
* along spoke ``k`` the two patches' fields obey Kahmann's condition (7.8) with
  ``p = α_k``, ``q(v) = β_k (1 − v)`` — (7.14) in continuous form — so the fill is G1
  inside by construction; patch ``k-1``'s field is a cubic Hermite whose twist at the
  centre solves the cyclic system of thesis §7.5 in derivative form,
  ``x_k + α_k x_{k−1} = β_k (s_k''(0) − s_k'(0))`` (:func:`nurbs_wb.core.nsided.solve_cyclic`;
  the ``P^k_11`` system of the bicubic case);
* twists shared by two conditions are made to agree: at a corner ``C_k`` the two fields'
  end derivatives (averaged, then clamped), at a split point the derivative of (7.8),
  ``S^k_uv(1, 0) + α_k S^{k−1}_uv(0, 1) = −β_k s_k'(1)``.

Even N as in docs/methods.md#decision-nsided-even (the twist system is singular).
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.bezier import bezier_elevate
from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.continuity import continuity_from_derivatives
from nurbs_wb.core.fill_sides import (ExactSide, SampledSide, TangentPlanes, approximate_side,
                                      fit_tangent_field, raised_multiplicity, side_in_degree)
from nurbs_wb.core.nsided import (alphas_betas, check_corner_angles, consistent_splits,
                                  cyclic_forward, default_centre, even_n_error, is_c1_case,
                                  newell_normal, order_boundary_loop, solve_cyclic,
                                  spoke_leg_lengths, SpokeMeasures)
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.core.compatibility import merged_knots
from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.core.spline_spaces import KNOT_SNAP, halves as split_halves, in_space, represent
from nurbs_wb.errors import InputError, MethodDomainError

#: the most sides a fill takes
MAX_SIDES = 64
#: degree used for sides that must be approximated (unless a higher one is asked for)
APPROXIMATION_DEGREE = 5


# -- inputs ---------------------------------------------------------------------------


def as_fill_side(item, i=0):
    """An :class:`ExactSide` or :class:`SampledSide` for one input side.

    Accepted: those two classes; a :class:`BSplineCurve` (rational ones are sampled);
    a ``(k, 3)`` array, ``k >= 2``, taken as the control polygon of a degree ``k-1`` Bézier
    curve.
    """
    label = "side %d" % i
    if isinstance(item, (ExactSide, SampledSide)):
        return item
    if isinstance(item, BSplineCurve):
        if item.is_rational:
            return SampledSide.of_curve(item, label)
        return ExactSide(item, label)
    arr = np.asarray(item, dtype=float)
    if arr.ndim != 2 or arr.shape[1] != 3 or arr.shape[0] < 2 or not np.all(np.isfinite(arr)):
        raise InputError("%s must be a B-spline curve or a finite (k, 3) Bézier control "
                         "polygon with k >= 2 (got shape %r)" % (label, arr.shape))
    p = arr.shape[0] - 1
    return ExactSide(BSplineCurve(p, clamped_knots(p, []), arr), label)


def _as_planes(item, i):
    if item is None or isinstance(item, TangentPlanes):
        return item
    if callable(item):
        return TangentPlanes(item, "side %d" % i)
    raise InputError("neighbour %d must be None, a TangentPlanes or a callable s -> normals" % i)


# -- record ---------------------------------------------------------------------------


@dataclass
class BSplineFillRecord(SpokeMeasures):
    """What :func:`fill_nsided_bspline` chose and measured.

    Per-side lists are in the caller's input order.  ``internal``:
    :func:`continuity_from_derivatives` dicts per spoke k (patch k's v0 edge vs patch k-1's
    u0 edge); ``neighbour_angle_deg``: per side, the largest angle between the fill's normal
    and the neighbour's along the side (None without a neighbour); ``boundary_deviation``:
    per side, the largest distance between the fill's edge and the given side;
    ``side_approximation``: per side, None when kept exactly, else the info of
    :func:`approximate_side`; ``field_fits``: per side the infos of its two tangent fields;
    ``consistency``: the largest disagreement between two conditions that set the same pole
    (twist points, split-point poles), relative to the model size.
    """
    n_sides: int
    degree: int
    alphas: np.ndarray
    betas: np.ndarray
    det: float
    normal: np.ndarray
    centre: np.ndarray
    split: np.ndarray
    corner_angles_deg: np.ndarray
    c1_special_case: bool
    internal: list
    neighbour_angle_deg: list
    boundary_deviation: list
    side_approximation: list
    field_fits: list
    consistency: float
    poles: list
    loop_order: list
    loop_flipped: list
    size: float
    warnings: List[BuildWarning] = field(default_factory=list)

    @property
    def max_neighbour_angle_deg(self):
        vals = [a for a in self.neighbour_angle_deg if a is not None]
        return max(vals) if vals else None


# -- helpers --------------------------------------------------------------------------


def _d(curve, t, k=1):
    return curve.derivatives(np.atleast_1d(float(t)), k)[0, k]


def _tangential(z, n):
    return z - (z @ n) * n


def coons_twist(B, R, T, L, a, b):
    """Twist ``S_uv(a, b)`` of the bilinearly blended Coons patch on ``B`` (v = 0), ``R``
    (u = 1), ``T`` (v = 1), ``L`` (u = 0)."""
    K = B.evaluate(0.0) - B.evaluate(1.0) - T.evaluate(0.0) + T.evaluate(1.0)
    return _d(R, b) - _d(L, b) + _d(T, a) - _d(B, a) - K


def hermite_curve(p0, p1, d0, d1):
    """Cubic Hermite curve on [0, 1] with end values ``p0``, ``p1`` and end derivatives
    ``d0``, ``d1``, as a Bézier curve."""
    p0, p1, d0, d1 = (np.asarray(x, dtype=float) for x in (p0, p1, d0, d1))
    return BSplineCurve(3, clamped_knots(3, []), np.array([p0, p0 + d0 / 3, p1 - d1 / 3, p1]))


#: the cubic Hermite basis h0, h1 (values) and g0, g1 (derivatives) on [0, 1]
HERMITE = (lambda t: 1 - 3 * t ** 2 + 2 * t ** 3, lambda t: 3 * t ** 2 - 2 * t ** 3,
           lambda t: t - 2 * t ** 2 + t ** 3, lambda t: t ** 3 - t ** 2)


def hermite_blends(p, U):
    """Poles of the four cubic Hermite blends in the space ``(p, U)``: ``(4, n)``."""
    return represent(lambda t: np.stack([f(t) for f in HERMITE], -1), p, U).T


def hermite_coons_net(p, U, V, B, T, L, R, Bv, Tv, Lu, Ru, corner):
    """Poles in ``(p, U) × (p, V)`` of the bicubically blended Coons patch interpolating
    the edge curves ``B`` (v = 0), ``T`` (v = 1) (pole rows in ``U``), ``L`` (u = 0), ``R``
    (u = 1) (in ``V``) and the cross derivatives ``Bv``, ``Tv`` (∂/∂v, in ``U``), ``Lu``,
    ``Ru`` (∂/∂u, in ``V``).  ``corner[key][a][b]`` for key ``P``, ``Su``, ``Sv``, ``Suv``
    holds the corner data at ``(u, v) = (a, b)``; it must agree with the edges (the
    cubic Hermite blends are exact in any space of degree >= 3)."""
    hu, hv = hermite_blends(p, U), hermite_blends(p, V)

    def ten(a, b, vec):
        return a[:, None, None] * b[None, :, None] * np.asarray(vec, float)

    P1 = (hu[0][:, None, None] * L[None] + hu[1][:, None, None] * R[None]
          + hu[2][:, None, None] * Lu[None] + hu[3][:, None, None] * Ru[None])
    P2 = (B[:, None] * hv[0][None, :, None] + T[:, None] * hv[1][None, :, None]
          + Bv[:, None] * hv[2][None, :, None] + Tv[:, None] * hv[3][None, :, None])
    P12 = np.zeros_like(P1)
    for a in (0, 1):
        for b in (0, 1):
            P12 += (ten(hu[a], hv[b], corner["P"][a][b]) + ten(hu[2 + a], hv[b], corner["Su"][a][b])
                    + ten(hu[a], hv[2 + b], corner["Sv"][a][b])
                    + ten(hu[2 + a], hv[2 + b], corner["Suv"][a][b]))
    P = P1 + P2 - P12
    P[:, 0], P[:, -1], P[0, :], P[-1, :] = B, T, L, R
    return P


def _spoke(P00, leg, S, T, p):
    """Spoke ``[P00, P00 + leg, S − T/3, S]`` elevated to degree ``p``, on [0, 1]."""
    cubic = np.array([P00, P00 + leg, S - T / 3.0, S])
    poles = bezier_elevate(cubic, p - 3) if p > 3 else cubic
    return BSplineCurve(p, clamped_knots(p, []), poles)


def _angle(a, b):
    """Angle (radians) between the lines of ``a`` and ``b`` (atan2 of cross and dot)."""
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1),
                      np.abs(np.einsum("...i,...i", a, b)))


def _fill_degree(sides, degree):
    exact = [s.exact.degree for s in sides if s.exact is not None]
    need = max([3] + exact)
    if any(s.exact is None for s in sides):
        need = max(need, APPROXIMATION_DEGREE)
    if degree is None:
        return need
    degree = int(degree)
    low = [s.label for s in sides if s.exact is not None and s.exact.degree > degree]
    if low:
        raise InputError("degree %d is lower than the degree of %s: a side is kept exactly "
                         "only at its own degree or higher; use degree >= %d"
                         % (degree, ", ".join(low), max(exact)))
    if degree < 3 or degree > 12:
        raise InputError("the fill's degree must be between 3 and 12 (got %d)" % degree)
    return degree


def neighbour_centre(split_points, normal, planes):
    """Default centre when neighbours are known (docs/methods.md#decision-fill-centre):
    :func:`nurbs_wb.core.nsided.default_centre` (the centroid of the split points; for
    N = 4 the crossing of the diagonals), raised along ``normal`` by the mean height that parabolas
    leaving each split point ``S_k`` in its neighbour's tangent plane (normal ``planes[k]``,
    None for a free side) and arriving level at the centre reach there:
    ``h_k = (S_k − c)·n + d_k s_k / 2`` with ``d_k`` the in-plane distance and ``s_k`` the
    plane's slope towards the centre."""
    S = np.asarray(split_points, dtype=float)
    n = np.asarray(normal, dtype=float)
    c = default_centre(S, n)
    h = []
    for Sk, nk in zip(S, planes):
        if nk is None:
            continue
        nk = nk if nk @ n >= 0 else -nk
        rad = (Sk - c) - ((Sk - c) @ n) * n
        d = np.linalg.norm(rad)
        if nk @ n <= 0.1 or d == 0:          # a neighbour steeper than ~84°: no estimate
            continue
        h.append((Sk - c) @ n + 0.5 * d * ((nk @ rad) / d) / (nk @ n))
    return c + (np.mean(h) if h else 0.0) * n


# -- the fill -------------------------------------------------------------------------


def fill_nsided_bspline(sides, *, neighbours=None, centre=None, split=None, degree=None,
                        tolerance=1e-10, angle_tolerance=1e-10, samples=33, progress=None):
    """Fill the hole bounded by N ``sides`` with N G1-joined B-spline patches
    (docs/methods.md#fill-multispan), G1 to the ``neighbours`` where given
    (docs/methods.md#fill-neighbours).

    ``sides``: N curves (see :func:`as_fill_side`) in any order and orientation;
    ``neighbours``: None or N items (None, :class:`TangentPlanes` or a callable
    ``s -> (M, 3)`` normals at the side's own parameter in [0, 1]); ``centre``: the common
    corner; ``split``: one parameter in (0, 1) per side along its own direction;
    ``degree``: the patches' degree (default: the highest side degree, at least 3, and at
    least 5 when a side is approximated); ``tolerance``: for approximated sides, relative to
    the model size; ``angle_tolerance``: radians, for the tangent fields and the tangents
    of approximated sides; ``samples``: per edge for the measurements (>= 20).

    Returns ``(patches, BSplineFillRecord)``, ``patches`` = N :class:`BSplineSurface`.
    Odd N always works; even N raises :class:`MethodDomainError` unless its singular
    system is consistent (docs/methods.md#decision-nsided-even).
    """
    prog = as_progress(progress)
    items = list(sides)
    N = len(items)
    if N < 3:
        raise InputError("an N-sided fill needs at least 3 sides forming a closed loop "
                         "(got %d)" % N)
    if N > MAX_SIDES:
        raise InputError("an N-sided fill takes at most %d sides (got %d)" % (MAX_SIDES, N))
    if int(samples) < 20:
        raise InputError("measure with at least 20 samples per edge (got %d)" % samples)
    src = [as_fill_side(x, i) for i, x in enumerate(items)]
    nb = [None] * N if neighbours is None else list(neighbours)
    if len(nb) != N:
        raise InputError("give one neighbour (or None) per side: %d sides, %d neighbours"
                         % (N, len(nb)))
    nb = [_as_planes(x, i) for i, x in enumerate(nb)]
    ends = [s.jets(np.array([0.0, 1.0]), 0)[:, 0] for s in src]
    order, flipped = order_boundary_loop(ends)
    sd = [src[i].reversed() if f else src[i] for i, f in zip(order, flipped)]
    pl = [None if nb[i] is None else (nb[i].reversed() if f else nb[i])
          for i, f in zip(order, flipped)]
    labels = ["side %d" % i for i in order]
    sample_pts = np.concatenate([s.jets(np.linspace(0, 1, 17), 0)[:, 0] for s in sd])
    size = max(1e-300, box_diagonal(sample_pts))
    p = _fill_degree(sd, degree)
    warnings = []

    # 1. sides at degree p (exact, or approximated within the tolerance)
    curves, approx, kinks = [], [None] * N, []
    for k, s in enumerate(sd):
        if s.exact is not None:
            curves.append(side_in_degree(s, p))
            kinks.append([x for x in np.unique(s.exact.knots)[1:-1]])
        else:
            c, info = approximate_side(s, p, tolerance=tolerance * size, planes=pl[k],
                                       angle_tolerance=angle_tolerance)
            curves.append(c)
            kinks.append([])
            approx[k] = info
            if not info["converged"]:
                warnings.append(BuildWarning(
                    "approximated to %.3g (tangent %.3g rad) with %d spans, not within the "
                    "tolerance" % (info["deviation"], info["tangent_angle"], info["spans"]),
                    labels[k]))
        prog.update(0.3 * (k + 1) / N, "sides")
    for k in range(N):                                  # close the loop exactly
        k1 = (k + 1) % N
        a, b = curves[k].poles[-1], curves[k1].poles[0]
        gap = float(np.linalg.norm(a - b))
        if gap > 1e-9 * size:
            warnings.append(BuildWarning("corner with %s closed (gap %.3g)"
                                         % (labels[k1], gap), labels[k]))
        m = 0.5 * (a + b)
        curves[k].poles[-1] = m
        curves[k1].poles[0] = m

    # 2. splits and halves
    sig = np.full(N, 0.5)
    if split is not None:
        s_in = np.asarray(split, dtype=float).ravel()
        if s_in.shape != (N,):
            raise InputError("give one split parameter per side (%d), got %d" % (N, s_in.size))
        if not np.all((s_in > 0) & (s_in < 1)):
            raise InputError("split parameters must lie strictly between 0 and 1")
        sig = np.array([1 - s_in[i] if f else s_in[i] for i, f in zip(order, flipped)])
    adj = consistent_splits(sig)
    if split is not None and np.max(np.abs(adj - sig)) > 1e-12:
        warnings.append(BuildWarning("split parameters inconsistent with prod(alpha) = 1; "
                                     "used the nearest consistent set %s"
                                     % np.round(adj, 6).tolist()))
    sig = adj
    halves = [split_halves(c, float(s)) for c, s in zip(curves, sig)]
    L = [h[0] for h in halves]                 # C_k -> S_k, s = sigma w
    R = [h[1] for h in halves]                 # S_k -> C_{k+1}, s = sigma + (1-sigma) w
    revL = [h.reversed() for h in L]           # S_k -> C_k, s = sigma (1 - u)
    S = np.array([r.poles[0] for r in R])

    # 3. centre, central plane, spokes (first legs for alpha_k = (1 - sigma_k)/sigma_k)
    loop = np.concatenate([c.evaluate(np.linspace(0, 1, 8, endpoint=False)) for c in curves])
    normal = newell_normal(loop)
    nS = [None if pl[k] is None else pl[k].normals(np.array([sig[k]]))[0] for k in range(N)]
    if centre is not None:
        P00 = np.asarray(centre, dtype=float).ravel()
    elif any(n is not None for n in nS):
        P00 = neighbour_centre(S, normal, nS)
    else:
        P00 = default_centre(S, normal)
    if P00.shape != (3,) or not np.all(np.isfinite(P00)):
        raise InputError("the centre must be a finite 3-D point")
    radial = S - P00
    inplane = radial - np.outer(radial @ normal, normal)
    lens = np.linalg.norm(inplane, axis=-1)
    if np.any(lens <= 1e-9 * size):
        raise MethodDomainError("split point %d lies straight above/below the centre: move "
                                "the centre or the split point" % int(np.argmin(lens)))
    dirs = inplane / lens[:, None]
    angles = check_corner_angles(dirs, normal)
    ell = spoke_leg_lengths(dirs, normal, (1 - sig) / sig, lens / 3.0)
    Tend = []
    for k in range(N):
        T = radial[k].copy()
        if nS[k] is not None:
            t = R[k].derivative(0.0)
            t = t / np.linalg.norm(t)
            T = _tangential(T, nS[k])
            across = np.cross(nS[k], t)
            if np.linalg.norm(np.cross(T, t)) < 0.2 * np.linalg.norm(T):
                T = np.linalg.norm(radial[k]) * across * np.sign(across @ radial[k] or 1.0)
        Tend.append(T)
    spokes = [_spoke(P00, ell[k] * dirs[k], S[k], Tend[k], p) for k in range(N)]
    alpha, beta = alphas_betas(ell[:, None] * dirs, normal)
    prog.update(0.35, "spokes")

    # patch k's boundary curves: B = spoke k, L = spoke k+1, R = R_k, T = revL_{k+1}
    def bnd(k):
        k1 = (k + 1) % N
        return spokes[k], R[k], revL[k1], spokes[k1]

    # 4. cross-derivative fields along the sides: fitted into the neighbour's tangent
    #    planes, or cubic Hermite on free sides; twists at the split points obey the
    #    derivative of (7.8) at S_k: S^k_uv(1,0) + alpha_k S^c_uv(0,1) = -beta_k T_k
    Xf, Yf = [None] * N, [None] * N          # patch k's fields along u = 1 and v = 1
    fits = [[None, None] for _ in range(N)]
    jobs = {}                                # ("X" | "Y", patch) -> fit arguments
    for k in range(N):
        if pl[k] is None:
            continue
        c, k1 = (k - 1) % N, (k + 1) % N
        n = nS[k]
        X0 = _tangential(coons_twist(*bnd(k), 1.0, 0.0), n)
        Y0 = _tangential(coons_twist(*bnd(c), 0.0, 1.0), n)
        r = _tangential(-beta[k] * Tend[k] - X0 - alpha[k] * Y0, n)
        planes_r, planes_l = pl[k].mapped(sig[k], 1.0), pl[k].mapped(sig[k], 0.0)
        Zk = _tangential(coons_twist(*bnd(k), 1.0, 1.0), planes_r.normals(np.array([1.0]))[0])
        Zc = _tangential(coons_twist(*bnd(c), 1.0, 1.0), planes_l.normals(np.array([1.0]))[0])
        kr = [(x - sig[k]) / (1 - sig[k]) for x in kinks[k] if x > sig[k] + 1e-10]
        kl = [1 - x / sig[k] for x in kinks[k] if x < sig[k] - 1e-10]
        jobs["X", k] = [R[k], planes_r, Tend[k], _d(revL[k1], 1.0), X0 + 0.5 * r, Zk,
                        raised_multiplicity(p, R[k].knots, kr)]
        jobs["Y", c] = [revL[k], planes_l, Tend[k], _d(R[c], 1.0),
                        Y0 + 0.5 * r / alpha[k], Zc, raised_multiplicity(p, revL[k].knots, kl)]
    # pass 1: free end derivatives; then make the twists that two conditions share agree
    first = {key: fit_tangent_field(*args, angle_tolerance=angle_tolerance)
             for key, args in jobs.items()}
    prog.update(0.55, "tangent fields")

    def end_derivative(key, t):
        U, P, _ = first[key]
        return _d(BSplineCurve(p, U, P), t)
    for k in range(N):                       # corner C_{k+1} of patch k
        if ("X", k) in jobs and ("Y", k) in jobs:
            z = 0.5 * (end_derivative(("X", k), 1.0) + end_derivative(("Y", k), 1.0))
            jobs["X", k][5] = jobs["Y", k][5] = z
        elif ("X", k) in jobs:
            jobs["X", k][5] = end_derivative(("X", k), 1.0)
        elif ("Y", k) in jobs:
            jobs["Y", k][5] = end_derivative(("Y", k), 1.0)
    for k in range(N):                       # split point S_k: X'(0) + alpha Y'(0) = -beta T
        c = (k - 1) % N
        if ("X", k) in jobs:
            xs, ys = end_derivative(("X", k), 0.0), end_derivative(("Y", c), 0.0)
            r = -beta[k] * Tend[k] - xs - alpha[k] * ys
            jobs["X", k][4], jobs["Y", c][4] = xs + 0.5 * r, ys + 0.5 * r / alpha[k]
    for key, args in jobs.items():           # pass 2: twists clamped
        args[6] = first[key][0]
        U, P, info = fit_tangent_field(*args, angle_tolerance=angle_tolerance,
                                       clamp_twists=True)
        kind, k = key
        if kind == "X":
            Xf[k] = BSplineCurve(p, U, P)
            fits[k][0] = info
        else:
            Yf[k] = BSplineCurve(p, U, P)
            fits[(k + 1) % N][1] = info
    for (kind, k), args in jobs.items():
        info = fits[k][0] if kind == "X" else fits[(k + 1) % N][1]
        side = k if kind == "X" else (k + 1) % N
        half = "S->C%d" % ((k + 1) % N if kind == "X" else side)
        if not info["converged"]:
            warnings.append(BuildWarning("tangent field within %.3g rad only (%d spans)"
                                         % (info["angle"], info["spans"]),
                                         "%s (%s)" % (labels[side], half)))
        if np.max(info["end_angles"]) > max(angle_tolerance, 1e-9):
            warnings.append(BuildWarning(
                "the next side leaves the neighbour's tangent plane at the corner by %.3g°: "
                "no G1 fill there (the faces around the hole are not tangent at that corner)"
                % np.degrees(np.max(info["end_angles"])), "%s (%s)" % (labels[side], half)))
    prog.update(0.75, "tangent fields")
    twist_c = []                             # patch k's twist at C_{k+1}
    consistency = 0.0
    for k in range(N):
        got = [_d(f, 1.0) for f in (Xf[k], Yf[k]) if f is not None]
        if len(got) == 2:
            consistency = max(consistency, float(np.linalg.norm(got[0] - got[1])))
        twist_c.append(np.mean(got, axis=0) if got else coons_twist(*bnd(k), 1.0, 1.0))
    for k in range(N):                       # free sides: cubic Hermite fields
        if pl[k] is not None:
            continue
        c, k1 = (k - 1) % N, (k + 1) % N
        X0 = coons_twist(*bnd(k), 1.0, 0.0)
        Y0 = coons_twist(*bnd(c), 0.0, 1.0)
        r = -beta[k] * Tend[k] - X0 - alpha[k] * Y0
        Xf[k] = hermite_curve(Tend[k], _d(revL[k1], 1.0), X0 + 0.5 * r, twist_c[k])
        Yf[c] = hermite_curve(Tend[k], _d(R[c], 1.0), Y0 + 0.5 * r / alpha[k], twist_c[c])

    # 5. twists at the centre: the cyclic system of thesis §7.5 in derivative form,
    #    x_k + alpha_k x_{k-1} = beta_k (spoke_k''(0) - spoke_k'(0)), x_k = S^k_uv(0, 0)
    D0 = [spokes[k].derivatives(np.zeros(1), 2)[0] for k in range(N)]
    rhs = np.array([beta[k] * (D0[k][2] - D0[k][1]) for k in range(N)])
    c1 = is_c1_case(alpha, beta, 1e-7)
    initial = np.array([coons_twist(*bnd(k), 0.0, 0.0) for k in range(N)])
    try:
        x00, det, free = solve_cyclic(alpha, rhs, initial=initial)
    except MethodDomainError:
        pp, _ = cyclic_forward(alpha, rhs)
        raise even_n_error(N, alpha, beta, float(np.max(np.abs(pp[-1])))) from None
    # 6. spoke cross fields: H_k = patch k's d/du along spoke k+1 (cubic Hermite), and
    #    F_{k+1} = -alpha H_k + beta (1 - t) spoke'(t) for patch k+1 ((7.8), q = beta (1 - v))
    H = [hermite_curve(D0[k][1], _d(revL[(k + 1) % N], 0.0), x00[k], _d(Yf[k], 0.0))
         for k in range(N)]

    def F(k):
        h, s, a_, b_ = H[(k - 1) % N], spokes[k], alpha[k], beta[k]
        return lambda t: (-a_ * h.derivatives(t, 0)[:, 0]
                          + b_ * (1 - t)[:, None] * s.derivatives(t, 1)[:, 1])
    for k in range(N):
        mis = -alpha[k] * _d(H[(k - 1) % N], 1.0) - beta[k] * Tend[k] - _d(Xf[k], 0.0)
        consistency = max(consistency, float(np.linalg.norm(mis)))
    prog.update(0.8, "patches")

    # 7. knot vectors (U_k = V_{k-1} is spoke k's) and the Hermite–Coons patches
    Uk = [merged_knots([revL[(k + 1) % N].knots, Yf[k].knots, R[(k - 1) % N].knots,
                        Xf[(k - 1) % N].knots], KNOT_SNAP) for k in range(N)]
    Vk = [Uk[(k + 1) % N] for k in range(N)]

    def poles_in(curve, U):
        return in_space(curve, p, U).poles

    Bp = [poles_in(spokes[k], Uk[k]) for k in range(N)]          # spoke k in U_k = V_{k-1}
    nets = []
    for k in range(N):
        k1 = (k + 1) % N
        U, V = Uk[k], Vk[k]
        Tp, Rp = poles_in(revL[k1], U), poles_in(R[k], V)
        Rp[-1] = Tp[-1] = curves[k].poles[-1]
        Rp[0], Tp[0] = S[k], S[k1]
        corner = {"P": [[P00, S[k1]], [S[k], curves[k].poles[-1]]],
                  "Su": [[D0[k][1], _d(revL[k1], 0.0)], [Tend[k], _d(revL[k1], 1.0)]],
                  "Sv": [[D0[k1][1], Tend[k1]], [_d(R[k], 0.0), _d(R[k], 1.0)]],
                  "Suv": [[x00[k], _d(Yf[k], 0.0)], [_d(Xf[k], 0.0), twist_c[k]]]}
        P = hermite_coons_net(p, U, V, Bp[k], Tp, Bp[k1], Rp,
                              represent(F(k), p, U, size), poles_in(Yf[k], U),
                              poles_in(H[k], V), poles_in(Xf[k], V), corner)
        nets.append(P)
    if N % 2 == 0:
        warnings.append(BuildWarning(
            "even N = %d: the singular twist system was consistent%s; its free parameter was "
            "set closest to the Coons twists"
            % (N, " (the C1 special case alpha = 1, beta = 0)" if c1 else "")))
    patches = [BSplineSurface(p, p, Uk[k], Vk[k], nets[k]) for k in range(N)]
    prog.update(0.9, "measurements")

    # 8. measurements
    internal = spoke_continuity(patches, samples, size)
    nb_angle, bdev = [None] * N, [0.0] * N
    w = np.linspace(0.0, 1.0, int(samples))
    for k in range(N):
        c = (k - 1) % N
        Dr = patches[k].derivatives(np.ones_like(w), w, 1)        # u = 1: half S_k -> C_k+1
        Dl = patches[c].derivatives(w, np.ones_like(w), 1)        # v = 1: half S_k -> C_k
        sr, sl = sig[k] + (1 - sig[k]) * w, sig[k] * (1 - w)
        true = sd[k].jets(np.concatenate([sr, sl]), 0)[:, 0]
        got = np.concatenate([Dr[:, 0, 0], Dl[:, 0, 0]])
        bdev[k] = float(np.max(np.linalg.norm(got - true, axis=-1)))
        if pl[k] is not None:
            nf = np.concatenate([np.cross(Dr[:, 1, 0], Dr[:, 0, 1]),
                                 np.cross(Dl[:, 1, 0], Dl[:, 0, 1])])
            nn = pl[k].normals(np.concatenate([sr, sl]))
            nb_angle[k] = float(np.degrees(np.max(_angle(nf, nn))))
    prog.done()

    def to_input(vals):
        out = [None] * N
        for pos, i in enumerate(order):
            out[i] = vals[pos]
        return out
    split_in = to_input([1 - s if f else s for s, f in zip(sig, flipped)])
    rec = BSplineFillRecord(
        N, p, alpha, beta, float(det), normal, P00, np.array(split_in), angles, c1, internal,
        to_input(nb_angle), to_input(bdev), to_input(approx), to_input(fits),
        consistency / size, [pt.poles.shape[:2] for pt in patches], order, flipped, size,
        warnings)
    return patches, rec


def spoke_continuity(patches, samples=33, scale=1.0):
    """:func:`continuity_from_derivatives` across every spoke ``k`` (patch k at ``(t, 0)``,
    patch k-1 at ``(0, t)``)."""
    N = len(patches)
    t = np.linspace(0.0, 1.0, int(samples))
    z = np.zeros_like(t)
    out = []
    for k in range(N):
        A = patches[k].derivatives(t, z, 2)
        B = patches[(k - 1) % N].derivatives(z, t, 2)
        dA = (A[:, 0, 0], A[:, 0, 1], A[:, 1, 0], A[:, 0, 2], A[:, 1, 1], A[:, 2, 0])
        dB = (B[:, 0, 0], B[:, 1, 0], B[:, 0, 1], B[:, 2, 0], B[:, 1, 1], B[:, 0, 2])
        out.append(continuity_from_derivatives(dA, dB, scale))
    return out

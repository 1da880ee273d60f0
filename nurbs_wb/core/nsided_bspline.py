"""Multi-span N-sided G1 fill that keeps its sides and meets the faces around the hole G1
(docs/methods.md#fill-multispan, docs/methods.md#fill-neighbours).

The assembly of thesis (7.11) with N tensor-product B-spline patches of degree ``p``
instead of N bicubic Bézier patches (docs/methods.md#fill-nsided-assembly): patch ``k``
has spoke ``k`` as its edge ``v = 0``, spoke ``k+1`` as ``u = 0``, the half-side from the
split point ``S_k`` to the corner ``C_{k+1}`` as ``u = 1`` and the other half of side
``k+1``, reversed, as ``v = 1``.  Each patch's knot vectors are the union of those of its
edges, so polynomial sides of any degree and span count are kept exactly; other sides are
approximated within a tolerance (:func:`nurbs_wb.core.fill_sides.approximate_side`).

With a neighbour face per side, the cross-boundary derivative of the two patches along the
side is a B-spline field fitted into the neighbour's tangent planes
(:func:`nurbs_wb.core.fill_sides.fit_tangent_field`), and the spoke ends lie in those planes;
the end twists are chosen so that the patch twists at the corners and at the split points
satisfy the derivative of every G1 condition that meets there.  The internal G1 solve is
the one of thesis §7.5 in B-spline form: (7.14) row by row with the cross-derivative scale
factors of each patch's knot vectors, and the cyclic system for the ``P^k_11``
(:func:`nurbs_wb.core.nsided.solve_cyclic`).  Even N as in
docs/methods.md#decision-nsided-even.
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
                                  spoke_leg_lengths)
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.spline_spaces import (greville, in_space, merge_knots, represent,
                                         split_curve)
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
            a, b = item.domain
            return SampledSide(lambda s, k: item.derivatives(a + (b - a) * s, k)
                               * ((b - a) ** np.arange(k + 1))[None, :, None], label)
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
class BSplineFillRecord:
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
    warnings: List[str] = field(default_factory=list)

    @property
    def max_gap(self):
        return max(m["c0_gap"] for m in self.internal)

    @property
    def max_angle_deg(self):
        return max(m["g1_angle_deg"] for m in self.internal)

    @property
    def max_neighbour_angle_deg(self):
        vals = [a for a in self.neighbour_angle_deg if a is not None]
        return max(vals) if vals else None

    @property
    def max_boundary_deviation(self):
        return max(self.boundary_deviation)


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


def coons_net(B, R, T, L, U, V, p):
    """Poles of the bilinearly blended Coons patch in the space ``(p, U) × (p, V)`` (the
    linear blends have the Greville abscissae as coefficients); ``B``, ``T`` are pole rows
    in ``U``, ``L``, ``R`` in ``V``."""
    xi, eta = greville(p, U)[:, None, None], greville(p, V)[None, :, None]
    P = ((1 - xi) * L[None] + xi * R[None] + (1 - eta) * B[:, None] + eta * T[:, None]
         - ((1 - xi) * (1 - eta) * B[0] + xi * (1 - eta) * B[-1] + (1 - xi) * eta * T[0]
            + xi * eta * T[-1]))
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
    size = max(1e-300, float(np.linalg.norm(np.ptp(sample_pts, axis=0))))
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
                warnings.append("%s: approximated to %.3g (tangent %.3g rad) with %d spans, "
                                "not within the tolerance" % (labels[k], info["deviation"],
                                                              info["tangent_angle"],
                                                              info["spans"]))
        prog.update(0.3 * (k + 1) / N, "sides")
    for k in range(N):                                  # close the loop exactly
        k1 = (k + 1) % N
        a, b = curves[k].poles[-1], curves[k1].poles[0]
        gap = float(np.linalg.norm(a - b))
        if gap > 1e-9 * size:
            warnings.append("corner between %s and %s closed (gap %.3g)"
                            % (labels[k], labels[k1], gap))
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
        warnings.append("split parameters inconsistent with prod(alpha) = 1; used the "
                        "nearest consistent set %s" % np.round(adj, 6).tolist())
    sig = adj
    halves = [split_curve(c, float(s)) for c, s in zip(curves, sig)]
    L = [h[0] for h in halves]                 # C_k -> S_k, s = sigma w
    R = [h[1] for h in halves]                 # S_k -> C_{k+1}, s = sigma + (1-sigma) w
    revL = [h.reversed() for h in L]           # S_k -> C_k, s = sigma (1 - u)
    S = np.array([r.poles[0] for r in R])

    # 3. centre, central plane, spokes (first legs for alpha_k = (1 - sigma_k)/sigma_k)
    loop = np.concatenate([c.evaluate(np.linspace(0, 1, 8, endpoint=False)) for c in curves])
    normal = newell_normal(loop)
    P00 = (default_centre(S, normal) if centre is None
           else np.asarray(centre, dtype=float).ravel())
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
    nS = [None if pl[k] is None else pl[k].normals(np.array([sig[k]]))[0] for k in range(N)]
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

    # 4. tangent fields along the sides with neighbours
    Xf, Yf = [None] * N, [None] * N          # patch k's u=1 field / v=1 field
    uknots = [revL[(k + 1) % N].knots for k in range(N)]    # patch k's v=1 edge knots
    vknots = [R[k].knots for k in range(N)]                  # patch k's u=1 edge knots
    fits = [[None, None] for _ in range(N)]
    for k in range(N):
        if pl[k] is None:
            continue
        c = (k - 1) % N
        n = nS[k]
        X0 = _tangential(coons_twist(*bnd(k), 1.0, 0.0), n)
        Y0 = _tangential(coons_twist(*bnd(c), 0.0, 1.0), n)
        r = _tangential(-beta[k] * Tend[k] - X0 - alpha[k] * Y0, n)
        Xt, Yt = X0 + 0.5 * r, Y0 + 0.5 * r / alpha[k]
        # X_k on R_k (patch k, u = 1), Y_c on revL_k (patch c, v = 1)
        planes_r, planes_l = pl[k].mapped(sig[k], 1.0), pl[k].mapped(sig[k], 0.0)
        n1 = planes_r.normals(np.array([1.0]))[0]
        n0 = planes_l.normals(np.array([1.0]))[0]
        Zk = _tangential(coons_twist(*bnd(k), 1.0, 1.0), n1)
        Zc = _tangential(coons_twist(*bnd(c), 1.0, 1.0), n0)
        kr = [(x - sig[k]) / (1 - sig[k]) for x in kinks[k] if x > sig[k] + 1e-10]
        kl = [1 - x / sig[k] for x in kinks[k] if x < sig[k] - 1e-10]
        Ur, Pr, ir = fit_tangent_field(R[k], planes_r, Tend[k], _d(revL[(k + 1) % N], 1.0),
                                       Xt, Zk, raised_multiplicity(p, R[k].knots, kr),
                                       angle_tolerance=angle_tolerance)
        Ul, Pl, il = fit_tangent_field(revL[k], planes_l, Tend[k], _d(R[c], 1.0), Yt, Zc,
                                       raised_multiplicity(p, revL[k].knots, kl),
                                       angle_tolerance=angle_tolerance)
        Xf[k], vknots[k] = BSplineCurve(p, Ur, Pr), Ur
        Yf[c], uknots[c] = BSplineCurve(p, Ul, Pl), Ul
        fits[k] = [ir, il]
        for info, half in ((ir, "S->C%d" % ((k + 1) % N)), (il, "S->C%d" % k)):
            if not info["converged"]:
                warnings.append("%s (%s): tangent field within %.3g rad only (%d spans)"
                                % (labels[k], half, info["angle"], info["spans"]))
            if np.max(info["end_angles"]) > max(angle_tolerance, 1e-9):
                warnings.append("%s (%s): the next side leaves the neighbour's tangent plane "
                                "at the corner by %.3g°: no G1 fill there (the faces around "
                                "the hole are not tangent at that corner)"
                                % (labels[k], half, np.degrees(np.max(info["end_angles"]))))
        prog.update(0.35 + 0.4 * (k + 1) / N, "tangent fields")

    # 5. knot vectors: U_k = V_{k-1} (spoke k) contains patch k's v=1 and patch k-1's u=1
    Uk = [merge_knots(p, [uknots[k], vknots[(k - 1) % N]]) for k in range(N)]
    Vk = [Uk[(k + 1) % N] for k in range(N)]

    def poles_in(curve, U):
        return in_space(curve, p, U).poles

    Bp = [poles_in(spokes[k], Uk[k]) for k in range(N)]          # spoke k in U_k = V_{k-1}
    nets = []
    for k in range(N):
        k1 = (k + 1) % N
        Tp = poles_in(revL[k1], Uk[k])
        Rp = poles_in(R[k], Vk[k])
        Rp[-1] = Tp[-1] = curves[k].poles[-1]
        Rp[0] = Bp[k][-1] = S[k]
        Tp[0] = Bp[k1][-1] = S[k1]
        nets.append(coons_net(Bp[k], Rp, Tp, Bp[k1], Uk[k], Vk[k], p))
    # 6. rows next to sides with neighbours
    consistency = 0.0
    for k in range(N):
        P = nets[k]
        nu, nv = P.shape[:2]
        rho = p / (1.0 - Uk[k][nu - 1])
        tau = p / (1.0 - Vk[k][nv - 1])
        corner = []
        if Xf[k] is not None:
            x = poles_in(Xf[k], Vk[k])
            P[nu - 2, 1:nv - 1] = P[nu - 1, 1:nv - 1] - x[1:nv - 1] / rho
            corner.append(P[nu - 2, nv - 2].copy())
        if Yf[k] is not None:
            y = poles_in(Yf[k], Uk[k])
            P[1:nu - 1, nv - 2] = P[1:nu - 1, nv - 1] - y[1:nu - 1] / tau
            corner.append(P[nu - 2, nv - 2].copy())
        if len(corner) == 2:
            consistency = max(consistency, float(np.linalg.norm(corner[0] - corner[1])))
            P[nu - 2, nv - 2] = 0.5 * (corner[0] + corner[1])
    prog.update(0.8, "G1 solve")

    # 7. internal G1 (7.14) per spoke in B-spline form, and the cyclic P11 system
    lam = np.array([p / Vk[k][p + 1] for k in range(N)])          # patch k, d/dv at v=0
    mu = np.array([p / Uk[k][p + 1] for k in range(N)])           # patch k, d/du at u=0
    a = np.array([alpha[k] * mu[(k - 1) % N] / lam[k] for k in range(N)])
    Q = [represent(lambda t, s=spokes[k]: (1 - t)[:, None] * s.derivatives(t, 1)[:, 1],
                   p, Uk[k], size) for k in range(N)]
    rhs = np.array([Bp[k][1] * (1 + a[k]) + beta[k] * Q[k][1] / lam[k] for k in range(N)])
    c1 = is_c1_case(alpha, beta, 1e-7)
    try:
        x11, det, free = solve_cyclic(a, rhs, initial=np.array([nets[k][1, 1] for k in range(N)]))
    except MethodDomainError:
        pp, _ = cyclic_forward(a, rhs)
        raise even_n_error(N, alpha, beta, float(np.max(np.abs(pp[-1])))) from None
    for k in range(N):
        nets[k][1, 1] = x11[k]
    split_dev = 0.0
    for k in range(N):
        c = (k - 1) % N
        P, Pc = nets[k], nets[c]
        nu = P.shape[0]
        col = Pc[1, :].copy()                                      # patch c's column 1
        row = Bp[k] - a[k] * (col - Bp[k]) + beta[k] * Q[k] / lam[k]
        if pl[k] is not None:
            consistency = max(consistency, float(np.linalg.norm(row[nu - 2] - P[nu - 2, 1])))
        split_dev = max(split_dev, float(np.linalg.norm(row[nu - 1] - P[nu - 1, 1])))
        P[2:nu - 1, 1] = row[2:nu - 1]
    if split_dev > 1e-9 * size:
        warnings.append("the spoke G1 condition moves the split-point poles by %.3g; the "
                        "sides are kept and G1 at the split points is approximate"
                        % split_dev)
    if N % 2 == 0:
        warnings.append("even N = %d: the singular P11 system was consistent%s; the free P11 "
                        "parameter was set closest to the Coons patches"
                        % (N, " (the C1 special case alpha = 1, beta = 0)" if c1 else ""))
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

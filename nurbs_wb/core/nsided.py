"""N-sided G1 filling with N bicubic Bézier patches around a common centre
(thesis §7.3–7.6 and Appendix D; docs/methods.md#fill-nsided).

Assembly convention (thesis (7.11), docs/methods.md#fill-nsided-assembly): every patch ``k``
has its origin ``P^k_00`` at the common centre; patch ``k``'s edge ``v = 0`` (``P^k_{i,0}``,
"spoke k") is patch ``c = k-1``'s edge ``u = 0`` (``P^c_{0,i}``); the outer edges are ``u = 1``
and ``v = 1``. ``E_k = P^k_10 - P_00`` is the first control leg of spoke ``k``.

* :func:`g1_nsided` — the G1 algorithm of thesis §7.5 on given nets: central tangent plane,
  α_k, β_k (γ_k = 0), the cyclic N×N solve for the ``P^k_11`` (O(N), vector right-hand
  sides), the remaining second-row points from (7.14).  For even N the system is singular
  (det = 1 − (−1)^N Πα_k = 0): it is solved when its right-hand side is consistent — always
  so in the C1 special case α = 1, β = γ = 0 — and raises :class:`MethodDomainError`
  otherwise.
* :func:`initial_patches` / :func:`fill_nsided` — the recipe of
  docs/methods.md#fill-nsided-initial for a hole bounded by N cubic sides: split points,
  centre, cubic spokes whose first legs lie in one plane and are sized so that
  α_k = (1 − σ_k)/σ_k, i.e. each side is split at σ* = 1/(1+α_k) and the outer boundary is preserved
  exactly; bicubic Coons patches.
* :func:`g2_diagnostic` — the 2N×2N G2 system of thesis §7.6: its determinant (0 whenever
  Πα = 1) and whether the right-hand side is consistent.
* :func:`order_boundary_loop`, :func:`fit_cubic_bezier` — input normalisation.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.bezier import (bernstein_all, bezier_derivatives, bezier_eval,
                                  bezier_split)
from nurbs_wb.core.continuity import (edge_continuity, kahmann_g1_rows, kahmann_residual,
                                      orient_for_join)
from nurbs_wb.core.records import BuildWarning, as_warnings
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.deprecation import renamed_module_names, renamed_options
from nurbs_wb.errors import InputError, MethodDomainError

# -- validation ---------------------------------------------------------------------


def _scale(points):
    pts = np.asarray(points, dtype=float).reshape(-1, 3)
    return max(1.0, float(np.max(column_ranges(pts))))


def _check_nets(nets, tol=1e-9):
    """(N, 4, 4, 3) array of bicubic nets satisfying (7.11); raises InputError otherwise."""
    try:
        P = np.array([np.asarray(n, dtype=float) for n in nets])
    except ValueError:
        raise InputError("the N patches must all be bicubic nets of shape (4, 4, 3)")
    if P.ndim != 4 or P.shape[1:] != (4, 4, 3):
        raise InputError("the N-sided algorithm works on bicubic nets of shape (4, 4, 3), got "
                         "%r; degree-elevate first (bezier_surface_elevate)" % (P.shape[1:],))
    N = P.shape[0]
    if N < 3:
        raise InputError("an N-sided region needs N >= 3 patches (got %d); N = 4 around a "
                         "point is one patch split in four" % N)
    if not np.all(np.isfinite(P)):
        raise InputError("a control net contains NaN or inf")
    t = tol * _scale(P)
    centre = P[0, 0, 0]
    for k in range(N):
        if np.linalg.norm(P[k, 0, 0] - centre) > t:
            raise InputError("patch %d does not start at the common centre P_00 (every patch "
                             "needs its parametric origin at the centre)" % (k + 1))
        c = (k - 1) % N
        gap = np.max(np.linalg.norm(P[k, :, 0] - P[c, 0, :], axis=-1))
        if gap > t:
            raise InputError("patch %d's edge v=0 is not patch %d's edge u=0 (gap %.3g): the "
                             "patches must be ordered around the centre with "
                             "P^k_{i,0} = P^(k-1)_{0,i}" % (k + 1, c + 1, gap))
    return P


# -- α, β and the central tangent plane -------------------------------------------------


def spoke_legs(nets):
    """First control legs ``E_k = P^k_10 - P_00`` (N, 3)."""
    P = np.asarray(nets, dtype=float)
    return P[:, 1, 0] - P[:, 0, 0]


def central_normal(legs):
    """Unit normal of the central tangent plane: the normalised sum of the unit patch
    normals ``E_k × E_{k+1}`` at the centre (docs/methods.md#decision-nsided-normal)."""
    E = np.asarray(legs, dtype=float)
    cr = np.cross(E, np.roll(E, -1, axis=0))
    length = np.linalg.norm(cr, axis=-1)
    if np.any(length <= 1e-14 * np.max(np.linalg.norm(E, axis=-1)) ** 2):
        k = int(np.argmin(length))
        raise MethodDomainError("patch %d has parallel (or zero) spoke legs at the centre: its "
                                "corner angle is 0° or 180°, outside (0°, 180°)" % (k + 1))
    s = np.sum(cr / length[:, None], axis=0)
    ns = np.linalg.norm(s)
    if ns <= 1e-9 * len(E):
        raise MethodDomainError("the patch normals at the centre cancel out: no common tangent "
                                "plane can be chosen (the patches fold over the centre)")
    return s / ns


def corner_angles(legs, normal):
    """Signed corner angles θ_k between ``E_k`` and ``E_{k+1}`` about ``normal`` (radians)."""
    E = np.asarray(legs, dtype=float)
    E1 = np.roll(E, -1, axis=0)
    return np.arctan2(np.cross(E, E1) @ normal, np.einsum("ij,ij->i", E, E1))


def check_corner_angles(legs, normal, margin_deg=1e-6):
    """θ_k in degrees; MethodDomainError unless every θ_k is in (0°, 180°) and they add to 360°."""
    th = np.degrees(corner_angles(legs, normal))
    for k, a in enumerate(th):
        if not margin_deg < a < 180.0 - margin_deg:
            raise MethodDomainError(
                "patch %d has a corner angle of %.6g° between S_u and S_v at the centre; the "
                "N-sided algorithm needs every angle strictly inside (0°, 180°): "
                "move the centre or the split points so that the spokes fan out in order"
                % (k + 1, a))
    total = float(np.sum(th))
    if abs(total - 360.0) > 1e-6:
        raise MethodDomainError("the spokes wind %.4g times around the centre (angles add to "
                                "%.6g°, not 360°): the patches would overlap" % (total / 360.0,
                                                                                 total))
    return th


def alphas_betas(legs, normal):
    """α_k, β_k of (7.12) ``E_{k+1} = -α_k E_{k-1} + β_k E_k`` (bicubic: n_c/m_c = 1).

    ``α_k = (E_k × E_{k+1})·n / (E_{k-1} × E_k)·n``,
    ``β_k = (E_{k-1} × E_{k+1})·n / (E_{k-1} × E_k)·n`` (the 2-D decomposition of (7.12)).
    Πα_k = 1 identically (the product telescopes; docs/thesis_errata.md#erratum-prod-alpha).
    """
    E = np.asarray(legs, dtype=float)
    Em, Ep = np.roll(E, 1, axis=0), np.roll(E, -1, axis=0)
    den = np.cross(Em, E) @ normal
    alpha = (np.cross(E, Ep) @ normal) / den
    beta = (np.cross(Em, Ep) @ normal) / den
    return alpha, beta


# -- the cyclic solve ---------------------------------------------------------------------


def cyclic_determinant(alpha):
    """det of the cyclic matrix (rows ``x_k + α_k x_{k-1}``): ``1 − (−1)^N Πα_k``."""
    a = np.asarray(alpha, dtype=float)
    return float(1.0 - (-1.0) ** len(a) * np.prod(a))


def cyclic_forward(alpha, rhs):
    """x_k = p_k + q_k x_{N-1} for k < N-1, and (p, q) of the last equation."""
    N = len(alpha)
    p = np.zeros_like(rhs)
    q = np.zeros(N)
    p[0], q[0] = rhs[0], -alpha[0]
    for k in range(1, N):
        p[k] = rhs[k] - alpha[k] * p[k - 1]
        q[k] = -alpha[k] * q[k - 1]
    return p, q


def solve_cyclic(alpha, rhs, initial=None, tol=1e-9):
    """Solve ``x_k + α_k x_{k-1 mod N} = rhs_k`` (thesis §7.5, step 4) in O(N).

    Returns ``(x, det, free)``.  When ``det`` = 0 (even N) and the right-hand side is
    consistent, the one-parameter family is resolved by the member closest to ``initial``
    (``free=True``); an inconsistent right-hand side raises :class:`MethodDomainError`.
    """
    alpha = np.asarray(alpha, dtype=float)
    rhs = np.asarray(rhs, dtype=float)
    det = cyclic_determinant(alpha)
    p, q = cyclic_forward(alpha, rhs)
    scale = max(1.0, float(np.max(np.abs(rhs))))
    if abs(det) > tol:
        last = p[-1] / det
        x = p + q[:, None] * last
        x[-1] = last
        return x, det, False
    # singular: consistent iff p_{N-1} = 0 (then x_{N-1} = t is free)
    if np.max(np.abs(p[-1])) > 1e3 * tol * scale:
        raise MethodDomainError(
            "the cyclic system for the P11 points is singular (det = 1 - (-1)^N prod(alpha) = "
            "%.3g) and its right-hand side is inconsistent (residual %.3g): no G1 solution"
            % (det, float(np.max(np.abs(p[-1])))))
    pp, qq = p.copy(), q.copy()
    pp[-1], qq[-1] = 0.0, 1.0
    x0 = pp if initial is None else np.asarray(initial, dtype=float)
    t = (qq @ (x0 - pp)) / (qq @ qq)
    return pp + qq[:, None] * t, det, True


# -- the G1 algorithm -------------------------------------------------------------------


def is_c1_case(alpha, beta, tol=1e-9):
    """True for the C1 special case α_k = 1, β_k = 0 (docs/methods.md#decision-nsided-even)."""
    return bool(np.all(np.abs(alpha - 1.0) <= tol) and np.all(np.abs(beta) <= tol))


def even_n_error(N, alpha, beta, residual=None):
    """The MethodDomainError for an even N whose singular P11 system has no solution."""
    rhs = ("" if residual is None else
           " and the right-hand side of the singular system is inconsistent (residual %.3g)"
           % residual)
    return MethodDomainError(
        "N-sided G1 fill with N = %d sides: for even N the cyclic system for the P11 points "
        "is singular (det = 1 - (-1)^N prod(alpha_k) = 0, because prod(alpha_k) = 1 for every "
        "geometry), so in general there is no G1 solution.  This geometry is not the solvable "
        "C1 special case alpha_k = 1, beta_k = 0 (opposite spokes collinear with equal first "
        "legs; here max|alpha-1| = %.3g, max|beta| = %.3g)%s.  Use an odd number of sides "
        "(split one boundary edge in two), or for N = 4 place the centre and split points so "
        "that opposite spokes are collinear." % (N, float(np.max(np.abs(alpha - 1.0))),
                                                 float(np.max(np.abs(beta))), rhs))


def g1_nsided(nets, normal=None, tol=1e-9):
    """Apply the G1 algorithm of thesis §7.5 (docs/methods.md#fill-nsided-g1) to N bicubic nets
    around a centre.

    Even N: the singular cyclic system is solved (the member of its one-parameter family
    closest to the initial ``P^k_11``) when its right-hand side is consistent, as in the C1
    case α = 1, β = 0; otherwise :func:`even_n_error` is raised.

    Returns ``(new_nets (N, 4, 4, 3), info)`` with ``info`` = dict(alphas, betas, gammas,
    det, normal, angles_deg, c1_special_case, free_p11).  Modified points per patch:
    ``P^k_01`` (projection into the central plane, shared with ``P^(k+1)_10``), ``P^k_11``
    (cyclic solve) and ``P^k_21``, ``P^k_31`` ((7.14); ``P^k_31`` slides along the boundary
    tangent at the split point, (7.13)).  All four corners of every patch stay fixed.
    """
    P = _check_nets(nets, tol).copy()
    N = P.shape[0]
    centre = P[0, 0, 0].copy()
    E = spoke_legs(P)
    n = central_normal(E) if normal is None else np.asarray(normal, float) / np.linalg.norm(normal)
    # step 1: project the first legs into the central tangent plane; keep shared copies equal
    E = E - np.outer(E @ n, n)
    P[:, 1, 0] = centre + E
    P[:, 0, 1] = np.roll(P[:, 1, 0], -1, axis=0)          # P^k_01 = P^(k+1)_10
    angles = check_corner_angles(E, n)
    # step 2-3: alpha, beta; gamma = 0
    alpha, beta = alphas_betas(E, n)
    gamma = np.zeros(N)
    det = cyclic_determinant(alpha)
    c1 = is_c1_case(alpha, beta, 1e-7)
    # step 4: P^k_11 + alpha_k P^c_11 = R_k (c = k-1; P^c_{0,j} = P^k_{j,0})
    S1, S2, S0 = P[:, 1, 0], P[:, 2, 0], P[:, 0, 0]
    rhs = (alpha[:, None] * S1 + beta[:, None] * (2.0 / 3.0) * (S2 - S1)
           + gamma[:, None] / 3.0 * (S1 - S0) + S1)
    try:
        x, det, free = solve_cyclic(alpha, rhs, initial=P[:, 1, 1], tol=tol)
    except MethodDomainError:
        p, _ = cyclic_forward(alpha, rhs)
        raise even_n_error(N, alpha, beta, float(np.max(np.abs(p[-1])))) from None
    P[:, 1, 1] = x
    # step 5: P^k_21, P^k_31 from (7.14) with patch c's (fixed) second column as data
    for k in range(N):
        c = (k - 1) % N
        A = orient_for_join(P[c], "u0", "a")
        row = kahmann_g1_rows(A, P[k, :, 0], alpha[k], beta[k], gamma[k])
        P[k, 2:, 1] = row[2:]
    info = dict(alphas=alpha, betas=beta, gammas=gamma, det=float(det), normal=n,
                angles_deg=angles, c1_special_case=c1, free_p11=free)
    return P, info


def internal_continuity(nets, samples=33):
    """:func:`edge_continuity` on every spoke ``k`` (patch k's v0 vs patch k-1's u0)."""
    N = len(nets)
    return [edge_continuity(nets[k], "v0", nets[(k - 1) % N], "u0", samples, reversed=False)
            for k in range(N)]


def kahmann_residuals(nets, alphas, betas, gammas=None):
    """Residual of (7.14) per spoke (docs/methods.md#continuity-measures)."""
    N = len(nets)
    g = np.zeros(N) if gammas is None else gammas
    return [kahmann_residual(nets[k], nets[(k - 1) % N], alphas[k], betas[k], g[k])
            for k in range(N)]


# -- G2 diagnostic (thesis §7.6) ---------------------------------------------------------


def g2_system(nets, alphas, betas, gammas=None, eta=0.0, sigma=0.0):
    """The 2N×2N matrix and (2N, 3) right-hand side of the G2 equations of thesis §7.6.

    Unknowns ``(P^0_11..P^(N-1)_11, P^0_02..P^(N-1)_02)``; bicubic factors
    ``(n-1)/m = 2/3``, ``n/(m-1) = 3/2``, ``n(n-1)/(m(m-1)) = 1``; the ``−β`` sign of the
    first block follows the equation, not the printed matrix
    (docs/thesis_errata.md#erratum-g2-matrix).
    """
    P = np.asarray(nets, dtype=float)
    N = P.shape[0]
    a, b = np.asarray(alphas, float), np.asarray(betas, float)
    g = np.zeros(N) if gammas is None else np.asarray(gammas, float)
    eta = np.broadcast_to(np.asarray(eta, float), (N,))
    sig = np.broadcast_to(np.asarray(sigma, float), (N,))
    M = np.zeros((2 * N, 2 * N))
    R = np.zeros((2 * N, 3))
    for k in range(N):
        c, d = (k - 1) % N, (k - 2) % N
        C = P[c]
        M[k, k] = 1.0
        M[k, c] += a[k]
        M[k, N + c] += -b[k] * 2.0 / 3.0
        R[k] = (a[k] * C[0, 1] - b[k] * 2.0 / 3.0 * C[0, 1] + g[k] / 3.0 * (C[0, 1] - C[0, 0])
                + C[0, 1])
        r = N + k
        M[r, N + k] = 1.0
        M[r, N + d] += -a[k] ** 2
        M[r, N + c] += -b[k] ** 2
        M[r, c] += 2.0 * a[k] * b[k] * 1.5
        R[r] = (a[k] ** 2 * (-2 * C[1, 0] + C[0, 0])
                - 2 * a[k] * b[k] * 1.5 * (-C[1, 0] - C[0, 1] + C[0, 0])
                + b[k] ** 2 * (-2 * C[0, 1] + C[0, 0])
                - eta[k] / 2.0 * (C[1, 0] - C[0, 0])
                + sig[k] * 0.5 * (C[0, 1] - C[0, 0])
                + 2 * P[k, 0, 1] - P[k, 0, 0])
    return M, R


def _g2_real_system(P, M, R, free_eta_sigma):
    """The real (6N × 6N or 6N × 8N) form of the G2 centre equations (coordinates interleaved);
    with ``free_eta_sigma`` the scalars η_k, σ_k of (7.15) are extra unknowns."""
    N = P.shape[0]
    A = np.kron(M, np.eye(3))
    if free_eta_sigma:
        extra = np.zeros((6 * N, 2 * N))
        for k in range(N):
            C = P[(k - 1) % N]
            rows = slice(3 * (N + k), 3 * (N + k) + 3)
            extra[rows, k] = 0.5 * (C[1, 0] - C[0, 0])        # + eta/(m-1) (P^c_10 - P^c_00)
            extra[rows, N + k] = -0.5 * (C[0, 1] - C[0, 0])   # - sigma n/(m(m-1)) (P^c_01 - P^c_00)
        A = np.hstack([A, extra])
    return A, R.ravel()


def _consistency(A, b):
    x, *_ = np.linalg.lstsq(A, b, rcond=None)
    res = float(np.max(np.abs(A @ x - b)))
    return res <= 1e-8 * max(1.0, float(np.max(np.abs(b)))), res


def g2_diagnostic(nets, alphas=None, betas=None, eta=0.0, sigma=0.0, tol=1e-9):
    """Report on the G2 system of thesis §7.6 for the given (G1) assembly.

    The square 2N×2N system (unknowns ``P^k_11``, ``P^k_02``; ``η_k = eta``,
    ``σ_k = sigma``) as in the thesis: its determinant (0 for every N, because Πα = 1), its
    rank, and whether this right-hand side is consistent.  In general it is not: **no G2
    solution exists**, and the message says so instead of returning one.

    Also reported: ``consistent_free_eta_sigma`` — whether the same 2N centre equations
    become consistent when η_k and σ_k are unknowns too (the freedom (7.15) keeps).  That is
    a necessary condition only (the rows j >= 1 of (7.15) and the shared second-column points
    are not in this system), so it is not presented as a G2 construction.

    Returns dict(det, rank, size, singular_values, consistent, residual,
    consistent_free_eta_sigma, residual_free_eta_sigma, message).
    """
    P = _check_nets(nets)
    N = P.shape[0]
    if alphas is None or betas is None:
        E = spoke_legs(P)
        n = central_normal(E)
        E = E - np.outer(E @ n, n)
        alphas, betas = alphas_betas(E, n)
    M, R = g2_system(P, alphas, betas, None, eta, sigma)
    sv = np.linalg.svd(M, compute_uv=False)
    rank = int(np.sum(sv > tol * sv[0]))
    det = float(np.linalg.det(M))
    consistent, res = _consistency(*_g2_real_system(P, M, R, False))
    consistent_free, res_free = _consistency(*_g2_real_system(P, M, R, True))
    if rank == 2 * N:
        msg = "the G2 system is regular (det = %.3g): a G2 solution exists" % det
    elif consistent:
        msg = ("the G2 system is singular (det = %.3g, rank %d of %d) but consistent for this "
               "geometry: a (non-unique) G2 solution of the centre equations exists"
               % (det, rank, 2 * N))
    else:
        msg = ("no G2 solution: the G2 system is singular (det = %.3g, rank %d of %d, since "
               "prod(alpha) = 1) and inconsistent (residual %.3g); the thesis finds the same "
               "for N = 3, 4, 5" % (det, rank, 2 * N, res))
    if not consistent:
        msg += ("; with eta_k, sigma_k free the centre equations are %s (a necessary "
                "condition only)" % ("consistent" if consistent_free else "inconsistent too"))
    return dict(det=det, rank=rank, size=2 * N, singular_values=sv, consistent=bool(consistent),
                residual=res, consistent_free_eta_sigma=bool(consistent_free),
                residual_free_eta_sigma=res_free, message=msg)


# -- input normalisation ----------------------------------------------------------------


def fit_cubic_bezier(points):
    """Least-squares cubic Bézier through sampled points with the end points fixed.

    Chord-length parameters and a linear least-squares fit of the two inner control points,
    then a joint Gauss–Newton refinement of the inner points and every sample's parameter
    (orthogonal distance regression, ``scipy.optimize.least_squares`` with the analytic
    Jacobian).  Returns ``(control (4, 3), max_deviation)``, the deviation being the largest
    distance of a sample from the fitted curve.
    """
    from scipy.optimize import least_squares

    Q = np.asarray(points, dtype=float)
    if Q.ndim != 2 or Q.shape[1] != 3 or Q.shape[0] < 4:
        raise InputError("a sampled boundary curve needs at least 4 points of shape (M, 3)")
    if not np.all(np.isfinite(Q)):
        raise InputError("a sampled boundary curve contains NaN or inf")
    chord = np.linalg.norm(np.diff(Q, axis=0), axis=-1)
    if chord.sum() <= 0:
        raise InputError("a sampled boundary curve has zero length")
    t0 = np.concatenate([[0.0], np.cumsum(chord)]) / chord.sum()
    B = bernstein_all(3, t0)
    rhs = Q - np.outer(B[:, 0], Q[0]) - np.outer(B[:, 3], Q[-1])
    inner, *_ = np.linalg.lstsq(B[:, 1:3], rhs, rcond=None)
    M = Q.shape[0]

    def unpack(x):
        ctrl = np.vstack([Q[0], x[:6].reshape(2, 3), Q[-1]])
        t = np.concatenate([[0.0], x[6:], [1.0]])
        return ctrl, t

    def resid(x):
        ctrl, t = unpack(x)
        return (bezier_eval(ctrl, t) - Q).ravel()

    def jac(x):
        ctrl, t = unpack(x)
        Bt = bernstein_all(3, t)
        d1 = bezier_derivatives(ctrl, t, 1)[:, 1]
        J = np.zeros((M, 3, 6 + M - 2))
        for c in range(3):
            J[:, c, c] = Bt[:, 1]
            J[:, c, 3 + c] = Bt[:, 2]
        idx = np.arange(1, M - 1)
        J[idx, :, 6 + idx - 1] = d1[idx]
        return J.reshape(3 * M, -1)

    x0 = np.concatenate([inner.ravel(), t0[1:-1]])
    lb = np.concatenate([np.full(6, -np.inf), np.zeros(M - 2)])
    ub = np.concatenate([np.full(6, np.inf), np.ones(M - 2)])
    sol = least_squares(resid, x0, jac=jac, bounds=(lb, ub), xtol=1e-15, ftol=1e-15,
                        gtol=1e-15, max_nfev=200)
    ctrl, t = unpack(sol.x)
    dev = float(np.max(np.linalg.norm(bezier_eval(ctrl, t) - Q, axis=-1)))
    return ctrl, dev


def as_cubic_sides(curves):
    """``(sides (N, 4, 3), fit_deviations)``: (4, 3) arrays are control polygons, longer
    (M, 3) arrays are samples fitted by :func:`fit_cubic_bezier`."""
    sides, devs = [], []
    for i, c in enumerate(curves):
        a = np.asarray(c, dtype=float)
        if a.ndim != 2 or a.shape[1] != 3:
            raise InputError("boundary curve %d must be a (4, 3) cubic Bézier control polygon "
                             "or (M, 3) samples, got shape %r" % (i + 1, a.shape))
        if not np.all(np.isfinite(a)):
            raise InputError("boundary curve %d contains NaN or inf" % (i + 1))
        if a.shape[0] == 4:
            sides.append(a)
            devs.append(0.0)
        elif a.shape[0] > 4:
            ctrl, dev = fit_cubic_bezier(a)
            sides.append(ctrl)
            devs.append(dev)
        else:
            raise InputError("boundary curve %d has %d points: give a cubic (4 control points) "
                             "or at least 5 samples" % (i, a.shape[0]))
    return np.array(sides), devs


def order_boundary_loop(curves, tol=1e-7):
    """Chain N curves (any order, any orientation) into one closed loop.

    ``curves``: sequence of (k, 3) control polygons (end points = curve end points).
    Returns ``(order, flipped)``: loop position ``p`` uses ``curves[order[p]]``, reversed if
    ``flipped[p]``.  Raises :class:`InputError` naming the gap or the branch otherwise.
    ``tol`` is relative to ``max(1, model size)``.
    """
    C = [np.asarray(c, dtype=float) for c in curves]
    N = len(C)
    if N < 3:
        raise InputError("an N-sided fill needs at least 3 boundary edges forming a closed "
                         "loop (got %d)" % N)
    ends = np.array([[c[0], c[-1]] for c in C])          # (N, 2, 3)
    t = tol * _scale(ends)
    for i in range(N):
        if np.linalg.norm(ends[i, 0] - ends[i, 1]) <= t:
            raise InputError("boundary edge %d is closed or has zero length: every side of the "
                             "hole must run between two different corners" % (i + 1))
    used = [False] * N
    order, flipped = [0], [False]
    used[0] = True
    current = ends[0, 1]
    for _ in range(N - 1):
        d = np.linalg.norm(ends - current, axis=-1)       # (N, 2)
        cand = [(i, s) for i in range(N) if not used[i] for s in (0, 1) if d[i, s] <= t]
        if not cand:
            free = [i for i in range(N) if not used[i]]
            near = min(float(d[i].min()) for i in free)
            raise InputError(
                "the boundary edges do not form a closed loop: no remaining edge starts or "
                "ends at (%.6g, %.6g, %.6g), the end of edge %d (nearest gap %.3g > tolerance "
                "%.3g); select edges that meet end to end" % (tuple(current)
                                                              + (order[-1] + 1, near, t)))
        if len({i for i, _ in cand}) > 1:
            raise InputError("the boundary edges branch at (%.6g, %.6g, %.6g): edges %s all "
                             "meet there; select exactly one closed loop"
                             % (tuple(current) + (sorted({i for i, _ in cand}),)))
        i, s = cand[0]
        used[i] = True
        order.append(i)
        flipped.append(s == 1)
        current = ends[i, 1 - s]
    if np.linalg.norm(current - ends[0, 0]) > t:
        raise InputError("the boundary edges form an open chain, not a closed loop: the last "
                         "end (%.6g, %.6g, %.6g) misses the first start by %.3g"
                         % (tuple(current) + (float(np.linalg.norm(current - ends[0, 0])),)))
    return order, flipped


# -- initial patches (docs/methods.md#fill-nsided-initial) ------------------------------


def coons_bicubic(v0, u1, v1, u0):
    """Bilinearly blended Coons patch on four cubic boundaries, exactly as a bicubic net.

    ``v0`` = ``P_{i,0}``, ``v1`` = ``P_{i,3}`` (running in u), ``u0`` = ``P_{0,j}``,
    ``u1`` = ``P_{3,j}`` (running in v); corners must agree.  Linear blends degree-elevated
    to 3 have control values ``i/3``, so ``P_ij = (1-i/3) u0_j + (i/3) u1_j + (1-j/3) v0_i
    + (j/3) v1_i - bilinear corners``.
    """
    v0, u1, v1, u0 = (np.asarray(x, dtype=float) for x in (v0, u1, v1, u0))
    s = (np.arange(4) / 3.0)
    a, b = s[:, None, None], s[None, :, None]
    P = ((1 - a) * u0[None, :] + a * u1[None, :] + (1 - b) * v0[:, None] + b * v1[:, None]
         - ((1 - a) * (1 - b) * v0[0] + a * (1 - b) * v0[-1] + (1 - a) * b * v1[0]
            + a * b * v1[-1]))
    return P


def newell_normal(points):
    """Unit Newell normal of a closed polygon (the loop orientation sets its sign)."""
    Q = np.asarray(points, dtype=float)
    Q1 = np.roll(Q, -1, axis=0)
    n = np.array([np.sum((Q[:, 1] - Q1[:, 1]) * (Q[:, 2] + Q1[:, 2])),
                  np.sum((Q[:, 2] - Q1[:, 2]) * (Q[:, 0] + Q1[:, 0])),
                  np.sum((Q[:, 0] - Q1[:, 0]) * (Q[:, 1] + Q1[:, 1]))])
    ln = np.linalg.norm(n)
    if ln <= 1e-14 * _scale(Q) ** 2:
        raise MethodDomainError("the boundary loop encloses no area seen from any direction: "
                                "it cannot be filled around a centre")
    return n / ln


def consistent_splits(sigma):
    """Nearest split parameters with Π(1-σ_k)/σ_k = 1 (required by Πα_k = 1).

    The log-targets ``log((1-σ)/σ)`` are shifted by their mean (least squares).
    """
    s = np.asarray(sigma, dtype=float)
    la = np.log((1 - s) / s)
    la = la - la.mean()
    return 1.0 / (1.0 + np.exp(la))


def spoke_leg_lengths(dirs, normal, alpha_target, ref):
    """Leg lengths ℓ_k giving α_k = ℓ_{k+1} sinθ_k / (ℓ_{k-1} sinθ_{k-1}) = target.

    log ℓ_{k+1} - log ℓ_{k-1} = log α_k - log sinθ_k + log sinθ_{k-1}; solved in least
    squares, the free scale of each k→k+2 cycle chosen so that ℓ matches ``ref`` in
    geometric mean.
    """
    N = len(dirs)
    s = np.sin(corner_angles(dirs, normal))
    a = np.log(alpha_target) - np.log(s) + np.log(np.roll(s, 1))
    D = np.zeros((N, N))
    for k in range(N):
        D[k, (k + 1) % N] += 1.0
        D[k, (k - 1) % N] -= 1.0
    lam, *_ = np.linalg.lstsq(D, a, rcond=None)
    lref = np.log(ref)
    classes = [list(range(N))] if N % 2 else [list(range(0, N, 2)), list(range(1, N, 2))]
    for cl in classes:
        lam[cl] += np.mean(lref[cl] - lam[cl])
    return np.exp(lam)


def default_centre(split_points, normal):
    """Centroid of the split points; for N = 4 the point where the diagonals S_0S_2 and
    S_1S_3 cross (seen along ``normal``; height averaged), which makes opposite spokes
    collinear — the solvable C1 special case (docs/methods.md#decision-nsided-even)."""
    S = np.asarray(split_points, dtype=float)
    if len(S) != 4:
        return S.mean(axis=0)
    n = np.asarray(normal, dtype=float)
    e1 = np.cross(n, [1.0, 0, 0] if abs(n[0]) < 0.9 else [0, 1.0, 0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(n, e1)
    q = np.stack([S @ e1, S @ e2], axis=-1)
    A = np.column_stack([q[2] - q[0], q[1] - q[3]])
    if abs(np.linalg.det(A)) <= 1e-12 * max(1.0, float(np.max(np.abs(A)))) ** 2:
        return S.mean(axis=0)
    s, t = np.linalg.solve(A, q[1] - q[0])
    if not (0 < s < 1 and 0 < t < 1):
        return S.mean(axis=0)
    return 0.5 * ((S[0] + s * (S[2] - S[0])) + (S[1] + t * (S[3] - S[1])))


@dataclass
class InitialPatchesRecord:
    """What :func:`initial_patches` chose: centre, plane normal, split parameters (loop order),
    split points, spoke control polygons, and notes."""
    nets: np.ndarray
    centre: np.ndarray
    normal: np.ndarray
    split: np.ndarray
    split_points: np.ndarray
    spokes: np.ndarray
    halves: list
    warnings: List[str] = field(default_factory=list)


def initial_patches(sides, centre=None, split=None):
    """N initial bicubic patches for a hole bounded by ``sides`` (N cubic control polygons
    in loop order, side k running from corner C_k to C_{k+1}).

    Recipe (docs/methods.md#fill-nsided-initial): split side k at σ_k (default 0.5) → S_k;
    centre = centroid of the split points unless given; the central plane ⟂ the loop's Newell
    normal; spoke k = cubic ``[P00, P00 + ℓ_k d_k, S_k - (S_k - P00)/3, S_k]`` with ``d_k`` the
    in-plane direction towards S_k and ℓ_k chosen so that α_k = (1-σ_k)/σ_k, i.e.
    σ_k = 1/(1+α_k) (the split that preserves the outer boundary).  Split parameters with
    Π(1-σ)/σ ≠ 1 cannot all be honoured; the nearest consistent set is used (warning).
    Patch k = Coons patch on spoke k, the half-side S_k → C_{k+1}, the half-side
    S_{k+1} → C_{k+1} and spoke k+1.
    """
    X = np.asarray(sides, dtype=float)
    N = X.shape[0]
    warnings = []
    sig = np.full(N, 0.5) if split is None else np.asarray(split, dtype=float).ravel()
    if sig.shape != (N,):
        raise InputError("give one split parameter per side (%d), got %d" % (N, sig.size))
    if not np.all((sig > 0) & (sig < 1)):
        raise InputError("split parameters must lie strictly between 0 and 1")
    adj = consistent_splits(sig)
    if np.max(np.abs(adj - sig)) > 1e-12:
        warnings.append("split parameters %s are inconsistent with prod(alpha) = 1 "
                        "(prod((1-s)/s) = %.6g); used the nearest consistent set %s"
                        % (np.round(sig, 6).tolist(), float(np.prod((1 - sig) / sig)),
                           np.round(adj, 6).tolist()))
        sig = adj
    halves = [bezier_split(X[k], sig[k]) for k in range(N)]
    S = np.array([h[0][-1] for h in halves])
    loop = np.concatenate([bezier_eval(X[k], np.linspace(0, 1, 8, endpoint=False))
                           for k in range(N)])
    normal = newell_normal(loop)
    P00 = default_centre(S, normal) if centre is None else np.asarray(centre, dtype=float).ravel()
    if P00.shape != (3,) or not np.all(np.isfinite(P00)):
        raise InputError("the centre must be a finite 3-D point")
    radial = S - P00
    inplane = radial - np.outer(radial @ normal, normal)
    lens = np.linalg.norm(inplane, axis=-1)
    if np.any(lens <= 1e-9 * _scale(X)):
        k = int(np.argmin(lens))
        raise MethodDomainError("split point %d lies straight above/below the centre (seen along "
                                "the loop normal): move the centre or the split point"
                                % (k + 1))
    dirs = inplane / lens[:, None]
    check_corner_angles(dirs, normal)
    ell = spoke_leg_lengths(dirs, normal, (1 - sig) / sig, lens / 3.0)
    if np.any(ell > 0.9 * lens):
        warnings.append("some first spoke legs are long compared with the spokes (max ratio "
                        "%.3g): the centre is far from symmetric; consider moving it"
                        % float(np.max(ell / lens)))
    spokes = np.array([[P00, P00 + ell[k] * dirs[k], S[k] - radial[k] / 3.0, S[k]]
                       for k in range(N)])
    nets = np.empty((N, 4, 4, 3))
    for k in range(N):
        k1 = (k + 1) % N
        right_k = halves[k][1]                 # S_k -> C_{k+1}: patch k's edge u = 1
        left_k1 = halves[k1][0][::-1]          # S_{k+1} -> C_{k+1}: patch k's edge v = 1
        nets[k] = coons_bicubic(spokes[k], right_k, left_k1, spokes[k1])
        # boundary rows bitwise equal to the curves (exact (7.11) sharing, exact boundary)
        nets[k][:, 0], nets[k][0, :] = spokes[k], spokes[k1]
        nets[k][3, :], nets[k][:, 3] = right_k, left_k1
    return InitialPatchesRecord(nets, P00, normal, sig, S, spokes, halves, warnings)


# -- the public fill -------------------------------------------------------------------


class SpokeMeasures:
    """The largest measurements of a fill record: ``internal`` (per spoke) and
    ``boundary_deviation`` (per side)."""

    @property
    def max_gap(self):
        return max(m["c0_gap"] for m in self.internal)

    @property
    def max_angle_deg(self):
        return max(m["g1_angle_deg"] for m in self.internal)

    @property
    def max_boundary_deviation(self):
        return max(self.boundary_deviation)


@dataclass
class FillRecord(SpokeMeasures):
    """Everything measured and chosen by :func:`fill_nsided`.

    ``internal`` / ``internal_before``: :func:`edge_continuity` dicts per spoke k (patch k's
    v0 edge vs patch k-1's u0 edge) after / before the G1 step; ``boundary_deviation``: per
    input side, the max control-point distance between the fill's outer edges and the side
    (an upper bound of the curve distance; 0 = preserved); ``fit_deviation``: per input side,
    the cubic approximation error of sampled input (0 for cubic polygons).  Per-side lists are
    in the caller's input order; ``split`` too (in each curve's own direction).
    """
    n_sides: int
    alphas: np.ndarray
    betas: np.ndarray
    gammas: np.ndarray
    det: float
    normal: np.ndarray
    centre: np.ndarray
    split: np.ndarray
    corner_angles_deg: np.ndarray
    c1_special_case: bool
    internal: list
    internal_before: list
    kahmann_residuals: list
    boundary_deviation: list
    fit_deviation: list
    loop_order: list
    loop_flipped: list
    warnings: List[BuildWarning] = field(default_factory=list)


@renamed_options(old_positional=("centre", "split", "samples"))
def fill_nsided(boundary_curves, *, centre=None, split=None, samples=33):
    """Fill the N-sided hole bounded by ``boundary_curves`` with N G1-joined bicubic patches.

    ``boundary_curves``: N cubic Bézier control polygons (4, 3) or sampled curves (M > 4, 3),
    in any order and orientation (chained by :func:`order_boundary_loop`).  ``centre``: the
    common corner (default: centroid of the split points).  ``split``: one parameter in (0, 1)
    per curve, in that curve's own direction (default 0.5).  Returns
    ``(nets (N, 4, 4, 3), FillRecord)``.  Odd N always works; even N raises
    :class:`MethodDomainError` unless the geometry is the C1 special case.
    """
    sides_in, fit_dev = as_cubic_sides(boundary_curves)
    N = len(sides_in)
    order, flipped = order_boundary_loop(sides_in)
    sides = np.array([sides_in[i][::-1] if f else sides_in[i] for i, f in zip(order, flipped)])
    # snap the corners (ends matched within the loop tolerance) so the loop closes exactly
    for k in range(N):
        k1 = (k + 1) % N
        corner = 0.5 * (sides[k][-1] + sides[k1][0])
        sides[k][-1] = sides[k1][0] = corner
    sig_loop = None
    if split is not None:
        s_in = np.asarray(split, dtype=float).ravel()
        if s_in.shape != (N,):
            raise InputError("give one split parameter per boundary curve (%d), got %d"
                             % (N, s_in.size))
        sig_loop = np.array([1 - s_in[i] if f else s_in[i] for i, f in zip(order, flipped)])
    init = initial_patches(sides, centre, sig_loop)
    before = internal_continuity(init.nets, samples)
    nets, info = g1_nsided(init.nets, normal=init.normal)
    after = internal_continuity(nets, samples)
    kres = kahmann_residuals(nets, info["alphas"], info["betas"], info["gammas"])
    # boundary deviation per loop side: left half = patch (k-1)'s v1 reversed, right = k's u1
    dev_loop = []
    for k in range(N):
        left, right = init.halves[k]
        got_left = nets[(k - 1) % N][:, 3][::-1]
        got_right = nets[k][3, :]
        dev_loop.append(float(max(np.max(np.linalg.norm(got_left - left, axis=-1)),
                                  np.max(np.linalg.norm(got_right - right, axis=-1)))))
    dev_in = [0.0] * N
    split_in = np.zeros(N)
    for p, (i, f) in enumerate(zip(order, flipped)):
        dev_in[i] = dev_loop[p]
        split_in[i] = 1 - init.split[p] if f else init.split[p]
    warnings = as_warnings(init.warnings)
    if N % 2 == 0:
        warnings.append(BuildWarning(
            "even N = %d: the singular P11 system was consistent%s; the free P11 parameter "
            "was set closest to the initial patches"
            % (N, " (the C1 special case alpha = 1, beta = 0)" if info["c1_special_case"]
               else "")))
    rec = FillRecord(N, info["alphas"], info["betas"], info["gammas"], info["det"],
                     info["normal"], init.centre, split_in, info["angles_deg"],
                     info["c1_special_case"], after, before, kres, dev_in, list(fit_dev),
                     order, flipped, warnings)
    return nets, rec


__getattr__ = renamed_module_names(globals(), {"InitialData": "InitialPatchesRecord"})

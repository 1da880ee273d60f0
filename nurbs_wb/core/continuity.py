"""Continuity between Bézier patches along a shared edge (thesis Ch. 7;
docs/methods.md#continuity).

Two jobs, pure numpy:

* **Constraint builders** (docs/methods.md#continuity-joins): given patch ``A`` and patch ``B``
  joined along ``A(1, v) = B(0, v)`` (A's edge ``"u1"``, B's edge ``"u0"``), return a copy of
  ``B`` whose first rows are moved so that the join is C0 (7.2), C1 (7.3), C2 (7.4), simple G1
  (7.5–7.6), simple G2 (7.7), Kahmann G1 (7.8–7.9) or Kahmann G2 (7.10, with the "+" signs of
  the un-re-oriented form, docs/methods.md#decision-kahmann-g2-signs).  :func:`orient_for_join`
  / :func:`restore_orientation` map any pair of edges onto that standard orientation.
* **Measurements** (docs/methods.md#continuity-measures): :func:`shared_edges` finds
  coincident boundary edges in a list of nets (collapsed edges skipped, see
  :func:`degenerate_edges`);
  :func:`edge_continuity` samples a shared edge and returns the maximum positional gap, the
  maximum angle between unit normals (orientation-independent) and the normal-curvature
  mismatch in several tangent directions; :func:`kahmann_residual` checks the re-oriented
  Kahmann identity (7.14) directly on the control points.

Nets have shape ``(m+1, n+1, 3)``, first index along ``u``.  Edges are named as in
:mod:`nurbs_wb.core.bezier`: ``"u0"`` = ``net[0, :]``, ``"u1"`` = ``net[-1, :]``,
``"v0"`` = ``net[:, 0]``, ``"v1"`` = ``net[:, -1]``.
"""
import numpy as np

from nurbs_wb.core.bezier import (EDGES, bezier_elevate, bezier_surface_boundary,
                                  bezier_surface_derivatives)
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError

# -- orientation ------------------------------------------------------------------------


def _net(net, what="net"):
    a = np.array(net, dtype=float)
    if a.ndim != 3 or a.shape[0] < 2 or a.shape[1] < 2 or a.shape[2] != 3:
        raise InputError("%s must be a Bézier control net of shape (m+1, n+1, 3), got %r"
                         % (what, a.shape))
    if not np.all(np.isfinite(a)):
        raise InputError("%s contains NaN or inf" % what)
    return a


def _check_edge(edge):
    if edge not in EDGES:
        raise InputError("edge must be one of %s (got %r)" % (", ".join(EDGES), edge))


def orient_for_join(net, edge, side):
    """Re-index ``net`` so that ``edge`` becomes its ``"u1"`` edge (``side="a"``) or its
    ``"u0"`` edge (``side="b"``), running in the edge's own direction.

    The result is a view-free copy; :func:`restore_orientation` undoes it.
    """
    _check_edge(edge)
    P = _net(net)
    T = P if edge[0] == "u" else P.transpose(1, 0, 2)
    at_start = edge[1] == "0"
    want_start = side == "b"
    if at_start != want_start:
        T = T[::-1]
    return np.ascontiguousarray(T)


def restore_orientation(oriented, edge, side):
    """Inverse of :func:`orient_for_join`."""
    _check_edge(edge)
    T = np.asarray(oriented, dtype=float)
    if (edge[1] == "0") != (side == "b"):
        T = T[::-1]
    if edge[0] == "v":
        T = T.transpose(1, 0, 2)
    return np.ascontiguousarray(T)


# -- constraint builders (standard orientation A(1,v) = B(0,v)) ---------------------------


def _pair(net_a, net_b, need_equal_cross=False):
    A, B = _net(net_a, "net_a"), _net(net_b, "net_b")
    if A.shape[1] != B.shape[1]:
        raise InputError("the shared edge has degree %d on A and %d on B; degree-elevate "
                         "one patch along the edge first (bezier_surface_elevate)"
                         % (A.shape[1] - 1, B.shape[1] - 1))
    if need_equal_cross and A.shape[0] != B.shape[0]:
        raise InputError("this condition is stated for equal cross degrees (m_A = m_B); got "
                         "%d and %d: degree-elevate first" % (A.shape[0] - 1, B.shape[0] - 1))
    return A, B


def _need_rows(B, k):
    if B.shape[0] < k + 1:
        raise InputError("patch B needs at least %d rows across the edge (degree >= %d)"
                         % (k + 1, k))


def join_c0(net_a, net_b):
    """B with ``P^B_{0,j} = P^A_{m,j}`` (7.2)."""
    A, B = _pair(net_a, net_b)
    B[0] = A[-1]
    return B


def join_c1(net_a, net_b):
    """B with C0 and ``S^B_u(0,v) = S^A_u(1,v)`` (7.3; ``m_B ΔP^B = m_A ΔP^A`` in general)."""
    A, B = _pair(net_a, net_b)
    mA, mB = A.shape[0] - 1, B.shape[0] - 1
    B[0] = A[-1]
    B[1] = B[0] + (mA / mB) * (A[-1] - A[-2])
    return B


def join_c2(net_a, net_b):
    """B with C1 and equal second cross derivatives (7.4)."""
    A, B = _pair(net_a, net_b)
    _need_rows(B, 2)
    if A.shape[0] < 3:
        raise InputError("C2 needs patch A of degree >= 2 across the edge")
    mA, mB = A.shape[0] - 1, B.shape[0] - 1
    B = join_c1(A, B)
    d2a = A[-1] - 2 * A[-2] + A[-3]
    B[2] = (mA * (mA - 1)) / (mB * (mB - 1)) * d2a + 2 * B[1] - B[0]
    return B


def join_g1(net_a, net_b, alpha):
    """Simple G1 (7.5–7.6): ``P^B_{1,j} - P^B_{0,j} = α (P^A_{m,j} - P^A_{m-1,j})``, α > 0.

    α is the ratio of control legs (it absorbs ``m_A / m_B``).
    """
    if not alpha > 0:
        raise InputError("G1 needs alpha > 0 (got %s)" % (alpha,))
    A, B = _pair(net_a, net_b)
    B[0] = A[-1]
    B[1] = B[0] + alpha * (A[-1] - A[-2])
    return B


def join_g2(net_a, net_b, alpha, eta=0.0):
    """Simple G2 (Barsky & DeRose, 7.7): ``S^B_uu = α² S^A_uu + η S^A_u`` on top of G1."""
    A, B = _pair(net_a, net_b, need_equal_cross=True)
    _need_rows(B, 2)
    m = A.shape[0] - 1
    B = join_g1(A, B, alpha)
    d2a = A[-1] - 2 * A[-2] + A[-3]
    B[2] = alpha ** 2 * d2a + eta / (m - 1) * (A[-1] - A[-2]) + 2 * B[1] - B[0]
    return B


def _edge_diffs(row):
    """First differences along the edge padded with zeros: D[j] = row[j+1] - row[j], D[n] = 0."""
    D = np.zeros_like(row)
    D[:-1] = row[1:] - row[:-1]
    return D


def _shift(x, k):
    """x[j - k] with zeros outside the index range (k may be negative)."""
    out = np.zeros_like(x)
    n = x.shape[0]
    if k >= 0:
        out[k:] = x[:n - k] if k else x
    else:
        out[:n + k] = x[-k:]
    return out


def kahmann_g1_rows(A, B0, alpha, beta, gamma):
    """Second row of B from (7.9) in general-degree form
    (docs/methods.md#decision-kahmann-g2-signs).

    ``P^B_{1,j} = α ΔA_j + [β (n-j) (A_{m,j+1}-A_{m,j}) + γ j (A_{m,j}-A_{m,j-1})] / m_B + P^B_{0,j}``
    with ``m_B = m_A = m`` in the thesis.  ``A`` is the oriented net of patch A, ``B0`` the
    shared edge row; returns the row ``P^B_{1,·}`` for ``m_B = A.shape[0]-1``.
    """
    A = np.asarray(A, dtype=float)
    m = A.shape[0] - 1
    n = A.shape[1] - 1
    j = np.arange(n + 1, dtype=float)[:, None]
    D = _edge_diffs(A[-1])          # D[j] = A_{m,j+1} - A_{m,j}
    Dm = _shift(D, 1)               # D[j-1] = A_{m,j} - A_{m,j-1}
    return (alpha * (A[-1] - A[-2]) + beta * (n - j) / m * D + gamma * j / m * Dm
            + np.asarray(B0, dtype=float))


def join_kahmann_g1(net_a, net_b, alpha, beta=0.0, gamma=0.0):
    """Kahmann G1 (7.8–7.9): ``S^B_u = p S^A_u + q S^A_v``, ``p = α > 0``,
    ``q(v) = β(1-v) + γ v``.  β = γ = 0 gives (7.6); α = 1 as well gives C1.
    """
    if not alpha > 0:
        raise InputError("Kahmann G1 needs alpha > 0 (got %s)" % (alpha,))
    A, B = _pair(net_a, net_b, need_equal_cross=True)
    B[0] = A[-1]
    B[1] = kahmann_g1_rows(A, B[0], alpha, beta, gamma)
    return B


def join_kahmann_g2(net_a, net_b, alpha, beta=0.0, gamma=0.0, eta=0.0, sigma=0.0, nu=0.0):
    """Kahmann G2 (7.10): coinciding Dupin indicatrices,
    ``S^B_uu = p² S^A_uu + 2pq S^A_uv + q² S^A_vv + r S^A_u + s S^A_v`` with ``p = α``,
    ``q = β(1-v)+γv``, ``r = η``, ``s = σ(1-v)+νv`` (Kahmann: r = s = 0).

    Signs of the 2αβ and 2αγ terms are "+" for ``p = +α``
    (docs/thesis_errata.md#erratum-kahmann-g2-signs; the thesis
    prints "−", which belongs to the re-oriented (7.15)).  Equal cross degrees ``m``.
    """
    A, B = _pair(net_a, net_b, need_equal_cross=True)
    _need_rows(B, 2)
    m = A.shape[0] - 1
    n = A.shape[1] - 1
    B = join_kahmann_g1(A, B, alpha, beta, gamma)
    j = np.arange(n + 1, dtype=float)[:, None]
    d2a = A[-1] - 2 * A[-2] + A[-3]
    T = _edge_diffs(A[-1]) - _edge_diffs(A[-2])          # twist differences T_j
    D = _edge_diffs(A[-1])
    D2 = np.zeros_like(A[-1])
    D2[:-2] = A[-1][2:] - 2 * A[-1][1:-1] + A[-1][:-2]   # A_{m,j+2} - 2A_{m,j+1} + A_{m,j}
    mm = m * (m - 1)
    row = (alpha ** 2 * d2a
           + 2 * alpha * beta * (n - j) / (m - 1) * T
           + 2 * alpha * gamma * j / (m - 1) * _shift(T, 1)
           + beta ** 2 * (n - j) * (n - j - 1) / mm * D2
           + 2 * beta * gamma * (n - j) * j / mm * _shift(D2, 1)
           + gamma ** 2 * j * (j - 1) / mm * _shift(D2, 2)
           + eta / (m - 1) * (A[-1] - A[-2])
           + sigma * (n - j) / mm * D + nu * j / mm * _shift(D, 1)
           + 2 * B[1] - B[0])
    B[2] = row
    return B


def kahmann_residual(net_k, net_c, alpha, beta, gamma=0.0):
    """Max residual of the re-oriented Kahmann G1 identity (7.14) on the control points.

    Patch ``k``'s edge ``v = 0`` is patch ``c``'s edge ``u = 0`` (thesis (7.11));
    (7.14): ``P^k_{j,1} = -α(P^c_{1,j} - P^c_{0,j}) + β (n-j)/m (P^c_{0,j+1} - P^c_{0,j})
    + γ j/m (P^c_{0,j} - P^c_{0,j-1}) + P^c_{0,j}``.  Returns ``max_j ||lhs - rhs||``
    (the C0 identity ``P^k_{j,0} = P^c_{0,j}`` is included).
    """
    K, C = _net(net_k, "net_k"), _net(net_c, "net_c")
    if K.shape[0] != C.shape[1]:
        raise InputError("patch k's u-degree must equal patch c's v-degree (m_k = n_c)")
    # (7.14) is (7.9) for A = c flipped in u and B = k transposed (p = -alpha re-orients).
    A = orient_for_join(C, "u0", "a")
    Bk = orient_for_join(K, "v0", "b")
    c0 = np.linalg.norm(Bk[0] - A[-1], axis=-1).max()
    rhs = kahmann_g1_rows(A, A[-1], alpha, beta, gamma)
    g1 = np.linalg.norm(Bk[1] - rhs, axis=-1).max()
    return float(max(c0, g1))


# -- finding shared edges -------------------------------------------------------------


def _scale(nets):
    pts = np.concatenate([np.asarray(n, dtype=float).reshape(-1, 3) for n in nets])
    return max(1.0, float(np.max(column_ranges(pts))))


def degenerate_edges(nets, tol=1e-9):
    """``[(i, edge)]`` of boundary edges collapsed to a point (teapot lid apex, bottom)."""
    nets = [_net(n) for n in nets]
    t = tol * _scale(nets)
    out = []
    for i, P in enumerate(nets):
        for e in EDGES:
            row = bezier_surface_boundary(P, e)
            if np.max(np.linalg.norm(row - row[0], axis=-1)) <= t:
                out.append((i, e))
    return out


def shared_edges(nets, tol=1e-9):
    """Coincident boundary edges between different patches.

    Returns ``[(i, edge_i, j, edge_j, reversed)]`` with ``i < j``: edge ``edge_i`` of
    ``nets[i]`` and ``edge_j`` of ``nets[j]`` have the same control polygon (after degree
    elevation to a common degree), run in the same direction (``reversed=False``) or in
    opposite directions.  Such edges coincide point by point with aligned parameters, i.e.
    the join is exactly C0.  Edges collapsed to a point are skipped (list them with
    :func:`degenerate_edges`).  ``tol`` is relative to ``max(1, model size)``.
    """
    nets = [_net(n) for n in nets]
    if not nets:
        return []
    t = tol * _scale(nets)
    degenerate = set(degenerate_edges(nets, tol))
    owners, rows = [], []
    for i, P in enumerate(nets):
        for e in EDGES:
            if (i, e) not in degenerate:
                owners.append((i, e))
                rows.append(bezier_surface_boundary(P, e))
    if not rows:
        return []
    from scipy.spatial import cKDTree
    deg = max(r.shape[0] for r in rows) - 1
    R = np.array([bezier_elevate(r, deg - (r.shape[0] - 1)) for r in rows])   # (E, deg+1, 3)
    # candidates: control-polygon centroids (invariant under reversal) within the tolerance
    pairs = sorted(cKDTree(R.mean(axis=1)).query_pairs(r=2 * t))
    out = []
    for a, b in pairs:
        (i, ei), (j, ej) = owners[a], owners[b]
        if i == j:
            continue
        if np.max(np.linalg.norm(R[a] - R[b], axis=-1)) <= t:
            rev = False
        elif np.max(np.linalg.norm(R[a] - R[b][::-1], axis=-1)) <= t:
            rev = True
        else:
            continue
        if i > j:
            i, ei, j, ej = j, ej, i, ei
        out.append((i, ei, j, ej, rev))
    return sorted(out, key=lambda x: (x[0], EDGES.index(x[1]), x[2], EDGES.index(x[3])))


# -- measuring continuity along an edge -----------------------------------------------


def _detect_reversed(A, B):
    """True when B's edge u0 runs opposite to A's edge u1 (compare end points)."""
    a0, a1 = A[-1, 0], A[-1, -1]
    b0, b1 = B[0, 0], B[0, -1]
    same = np.linalg.norm(a0 - b0) + np.linalg.norm(a1 - b1)
    flip = np.linalg.norm(a0 - b1) + np.linalg.norm(a1 - b0)
    return bool(flip < same)


def normal_curvature(d, Su, Sv, Suu, Suv, Svv, n):
    """κ_n in the tangent direction ``d`` (least-squares a S_u + b S_v = d)."""
    E = np.einsum("...i,...i", Su, Su)
    F = np.einsum("...i,...i", Su, Sv)
    G = np.einsum("...i,...i", Sv, Sv)
    r1 = np.einsum("...i,...i", Su, d)
    r2 = np.einsum("...i,...i", Sv, d)
    det = E * G - F * F
    ok = det > 1e-14 * np.maximum(E * G, 1e-300)
    with np.errstate(divide="ignore", invalid="ignore"):
        a = np.where(ok, (G * r1 - F * r2) / det, 0.0)
        b = np.where(ok, (E * r2 - F * r1) / det, 0.0)
        L = np.einsum("...i,...i", Suu, n)
        M = np.einsum("...i,...i", Suv, n)
        N = np.einsum("...i,...i", Svv, n)
        num = L * a * a + 2 * M * a * b + N * b * b
        den = E * a * a + 2 * F * a * b + G * b * b
        k = np.where(ok & (den > 0), num / den, np.nan)
    return k


def edge_continuity(net_a, edge_a, net_b, edge_b, samples=33, reversed=None):
    """Measured continuity along a shared edge (docs/methods.md#continuity-measures).

    ``edge_a`` of ``net_a`` is compared with ``edge_b`` of ``net_b`` at ``samples``
    parameters ``w`` in [0, 1] (``reversed`` = the edges run in opposite directions; ``None``
    detects it from the end points).  Returns a dict:

    * ``c0_gap``: max ``||S^A(w) - S^B(w)||`` over the samples;
    * ``g1_angle_deg``: max angle between the unit normals, computed as
      ``atan2(|n1 x n2|, |n1 . n2|)`` (orientation-independent, accurate near 0);
    * ``curvature_mismatch``: max ``|κ_n^A - κ_n^B|`` of the normal curvatures in the tangent
      directions of ``curvature_directions`` (edge tangent ``t``, the in-plane perpendicular
      ``p = n x t`` and ``(t ± p)/√2``), with B's normal oriented like A's;
      ``curvature_by_direction`` gives the max per direction, ``max_curvature`` the largest
      |κ_n| seen (to judge the mismatch relatively);
    * ``reversed``, ``samples``, ``skipped`` (samples without a normal or edge tangent, e.g.
      at a collapsed corner).
    """
    A = orient_for_join(net_a, edge_a, "a")
    B = orient_for_join(net_b, edge_b, "b")
    if reversed is None:
        reversed = _detect_reversed(A, B)
    if reversed:
        B = B[:, ::-1]
    w = np.linspace(0.0, 1.0, int(samples))
    dA = bezier_surface_derivatives(A, np.ones_like(w), w, 2)
    dB = bezier_surface_derivatives(B, np.zeros_like(w), w, 2)
    out = continuity_from_derivatives(dA, dB, _scale([A, B]))
    out["reversed"] = bool(reversed)
    return out


def continuity_from_derivatives(dA, dB, scale=1.0):
    """The measurements of :func:`edge_continuity` from sampled derivatives.

    ``dA``, ``dB`` = ``(S, S_u, S_v, S_uu, S_uv, S_vv)`` arrays ``(M, 3)`` of the two sides at
    the same M edge points, with ``S_v`` along the edge (any surface type: used for OCC
    surfaces across knot lines by the Chapter 7 study).  ``scale`` = model size for the
    degeneracy thresholds.
    """
    gap = np.linalg.norm(dA[0] - dB[0], axis=-1)

    def _unit(x):
        length = np.linalg.norm(x, axis=-1, keepdims=True)
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(length > 0, x / length, 0.0), length[..., 0]

    nA, lA = _unit(np.cross(dA[1], dA[2]))
    nB, lB = _unit(np.cross(dB[1], dB[2]))
    tA, lt = _unit(dA[2])
    good = (lA > 1e-12 * scale ** 2) & (lB > 1e-12 * scale ** 2) & (lt > 1e-12 * scale)
    cross = np.linalg.norm(np.cross(nA, nB), axis=-1)
    dot = np.einsum("...i,...i", nA, nB)
    angle = np.degrees(np.arctan2(cross, np.abs(dot)))
    nB = np.where((dot < 0)[..., None], -nB, nB)   # orient B like A for curvature

    p, _ = _unit(np.cross(nA, tA))
    s = np.sqrt(0.5)
    dirs = {"tangent": tA, "perpendicular": p, "diagonal+": s * (tA + p),
            "diagonal-": s * (tA - p)}
    by_dir, kmax = {}, 0.0
    for name, d in dirs.items():
        ka = normal_curvature(d, *dA[1:], nA)
        kb = normal_curvature(d, *dB[1:], nB)
        diff = np.abs(ka - kb)
        ok = good & np.isfinite(diff)
        by_dir[name] = float(diff[ok].max()) if np.any(ok) else float("nan")
        if np.any(ok):
            kmax = max(kmax, float(np.max(np.abs(ka[ok]))), float(np.max(np.abs(kb[ok]))))
    finite = [v for v in by_dir.values() if np.isfinite(v)]
    return {
        "c0_gap": float(gap.max()),
        "g1_angle_deg": float(angle[good].max()) if np.any(good) else float("nan"),
        "curvature_mismatch": float(max(finite)) if finite else float("nan"),
        "curvature_by_direction": by_dir,
        "max_curvature": kmax,
        "reversed": False,
        "samples": int(gap.shape[0]),
        "skipped": int(np.count_nonzero(~good)),
    }


def assembly_continuity(nets, tol=1e-9, samples=33):
    """:func:`edge_continuity` for every pair found by :func:`shared_edges`.

    Returns ``[(i, edge_i, j, edge_j, reversed, measurement_dict)]``.
    """
    return [(i, ei, j, ej, rev, edge_continuity(nets[i], ei, nets[j], ej, samples, rev))
            for i, ei, j, ej, rev in shared_edges(nets, tol)]

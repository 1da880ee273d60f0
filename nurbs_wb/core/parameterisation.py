"""Data parameterisations (thesis §2.2 and Ch.3), all vectorised over segments.

Each method is described in docs/methods.md (anchors ``param-<id>``, e.g.
docs/methods.md#param-w1).

``parameterise(points, parameterisation=..., tangents=None, closed=False, parameters=None)``
returns a :class:`ParameterRecord`.  Open data ``Q_0..Q_M`` get ``M + 1`` parameters on [0, 1];
closed data (``N`` distinct points, the segment ``Q_{N-1} -> Q_0`` included) get
``N + 1`` parameters, the last (= 1) for the return to ``Q_0``.

* point-only: ``ES`` (2.18), ``CL`` (2.19), ``Cent`` (2.20), ``Geom`` (2.21),
  ``Harm`` (2.22), ``CA`` (2.23)-(2.25) with the collinearity guard
  ``delta = 0.0002`` rad, ``CO`` (3.19)-(3.21);
* segment-magnitude methods (need a unit tangent at every point): ``FSimp`` (2.29),
  ``W0`` (3.13)-(3.14), ``W0RP`` (3.15)-(3.16), ``W0RC`` (3.17)-(3.18), ``W1``
  (3.22)-(3.24), ``W2a`` (3.25)-(3.28), ``W2b`` (= Farin sophisticated, (2.33)-(2.34)),
  ``W2c`` (3.29)-(3.30).  Their ``a_k, b_k`` (:func:`segment_magnitudes`) give the
  parameters by the C1 rule (2.32)/(3.3) and the own end magnitudes (3.4)-(3.5);
* ``Custom``: user parameters, affinely normalised to [0, 1].

Caps (docs/methods.md#decision-caps-60): ``W0`` clamps ``x, y`` to ``>= 0.5`` and keeps ``z``;
``W0RP``, ``W0RC``, ``W2c`` cap ``theta, phi`` at 60 deg; ``W2b`` clamps the dot
products at 0.5; ``W1`` and ``W2a`` have no cap.

Domain behaviour (docs/methods.md#decision-domain-errors): with ``strict=True`` (the
default of the core functions) any method that yields a non-positive or non-real
``a_k``/``b_k`` raises :class:`MethodDomainError` naming the segment and its angles;
with ``strict=False`` those segments take the magnitudes of :data:`FALLBACK_METHOD`
(W0RP, docs/methods.md#decision-w-fallback), recorded in ``ParameterRecord.fallback``
and a warning.  In particular ``W2a`` raises where ``25x^2y^2 - 16xyz < 0`` (no real
solution, e.g. equal tangents beyond 36.9 deg); use ``W2b``, ``W2c`` or ``W1``
there.  ``W1`` raises if ``phi >= 90 deg`` (``y <= 0``: (3.22) gives no ``b > 0``,
docs/methods.md#decision-w1-domain);
``CO`` raises where ``d_k.e_k <= 0`` or ``d_{k+1}.e_k <= 0`` (Table 3.2).
Closed curves do not depend on the first point or the direction: the W family, FSimp
and CO take the least-squares compromise of the cyclic ratio rule (3.3)
(:func:`cyclic_log_intervals`), Geom and Harm the means of the intervals
(docs/methods.md#decision-closed-invariant; the spline itself is C2 at the seam,
docs/methods.md#decision-closed-curves).
"""
from dataclasses import dataclass, field
from typing import List, Optional

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.basis import BLOCK  # noqa: F401 (elements per block of the kernels)
from nurbs_wb.core.point_numbers import point_number, segment_count, segment_points
from nurbs_wb.core.records import BuildWarning, FallbackWarning
from nurbs_wb.core.scale import power_scale
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError, MethodDomainError

PARAMETERISATIONS = _methods.ids("param")
#: methods that need a unit tangent at every data point
TANGENT_METHODS_NEEDED = tuple(m.id for m in _methods.records("param") if m.needs_tangents)
#: methods defined by per-segment magnitudes a_k, b_k (:func:`segment_magnitudes`)
SEGMENT_METHODS = tuple(m.id for m in _methods.records("param") if m.family == "segment")
#: rad, CA's collinearity guard (docs/methods.md#decision-ca-collinearity)
CA_DELTA = 0.0002
_CAP = np.pi / 3.0                      # the 60 deg cap
#: the segment method used where the chosen one has no positive magnitudes and the build is
#: not strict (docs/methods.md#decision-w-fallback)
FALLBACK_METHOD = "W0RP"
#: smallest parameter interval, as a fraction of the whole: below it, parameters near 1
#: can no longer be told apart (docs/methods.md#decision-scale-safe)
MIN_INTERVAL = float(np.finfo(float).eps)


@dataclass
class ParameterRecord:
    """Parameters and what the method derived on the way."""
    parameters: np.ndarray              # normalised, (M+1,) open / (N+1,) closed
    a: Optional[np.ndarray] = None      # per-segment magnitudes (segments,) or None
    b: Optional[np.ndarray] = None
    tau0: Optional[float] = None        # own end-derivative magnitudes (3.4)-(3.5)
    tau1: Optional[float] = None
    warnings: List[BuildWarning] = field(default_factory=list)
    #: segment methods: mask (like ``a``) of the segments that took the fallback magnitudes
    #: (docs/methods.md#decision-w-fallback), or None
    fallback: Optional[np.ndarray] = None
    params = renamed_field("parameters")

    def fallback_segments(self):
        """0-based indices of the segments that took the fallback (a stack: ``(curve,
        segment)`` pairs); empty when none did."""
        if self.fallback is None:
            return []
        idx = np.argwhere(self.fallback)
        return [int(i[0]) for i in idx] if self.fallback.ndim == 1 else \
            [(int(i[0]), int(i[1])) for i in idx]


def check_method(method):
    """Return the identifier of ``method`` or raise :class:`InputError` listing the valid
    names (:func:`nurbs_wb.core.methods.get`)."""
    from nurbs_wb.core import methods
    return methods.get("param", method).id


# --------------------------------------------------------------------- geometry
def chords(points, closed=False):
    """Chord vectors ``Q_{k+1} - Q_k`` (the closing chord included if ``closed``).

    ``points`` (N, 3) or a stack (B, N, 3) (chords along the point axis)."""
    Q = np.asarray(points, dtype=float)
    return np.roll(Q, -1, axis=-2) - Q if closed else np.diff(Q, axis=-2)


def _coordinate_rows(v):
    """``(..., n, 3)`` -> contiguous ``(3, ..., n)`` (long inner loops)."""
    return np.ascontiguousarray(np.moveaxis(np.asarray(v, dtype=float), -1, 0))


def chord_rows(points, closed=False):
    """Chords as coordinate rows and their squared lengths: ``(D (3, ..., M), c2 (..., M))``.

    Computed once by :func:`nurbs_wb.core.interpolate.interpolate_curve` and shared
    with the tangent estimate and the parameterisation (``chords=`` arguments)."""
    QT = _coordinate_rows(points)
    D = np.roll(QT, -1, axis=-1) - QT if closed else np.diff(QT, axis=-1)
    return D, _dot(D, D)


def segment_cosines(chord_vectors, tangents, closed=False, c2=None):
    """``(c, x, y, z)`` per segment: chord length, ``s.t_k``, ``s.t_{k+1}``, ``t_k.t_{k+1}``.

    Shapes ``(M, 3)``/``(N, 3)``, or stacks ``(B, M, 3)``/``(B, N, 3)`` -> ``(B, M)``.
    With ``c2`` (squared chord lengths) the chords are taken as coordinate rows
    ``(3, ..., M)`` (:func:`chord_rows`)."""
    D = _coordinate_rows(chord_vectors) if c2 is None else chord_vectors   # (3, ..., M)
    T = _coordinate_rows(tangents)               # (3, ..., N)
    t0 = T if closed else T[..., :-1]
    t1 = np.roll(T, -1, axis=-1) if closed else T[..., 1:]
    c = np.sqrt(_dot(D, D) if c2 is None else c2)
    x = _dot(D, t0)
    x /= c
    y = _dot(D, t1)
    y /= c
    return c, x, y, _dot(t0, t1)


def segment_cosines_reference(points, tangents, closed=False):
    """:func:`segment_cosines` the plain way (one curve, ``(M, 3)`` rows, no coordinate
    rows), kept beside the fused form to test it against."""
    Q, T = np.asarray(points, dtype=float), np.asarray(tangents, dtype=float)
    D = chords(Q, closed)
    t0 = T if closed else T[:-1]
    t1 = np.roll(T, -1, axis=0) if closed else T[1:]
    c = np.linalg.norm(D, axis=1)
    return (c, np.einsum("ij,ij->i", D, t0) / c, np.einsum("ij,ij->i", D, t1) / c,
            np.einsum("ij,ij->i", t0, t1))


def _dot(A, B):
    """Column-wise dot products of two (3, M) arrays."""
    return A[0] * B[0] + A[1] * B[1] + A[2] * B[2]


def row_norms(v):
    """Euclidean norms of the rows of an (..., n, 3) array (faster than ``np.linalg.norm``)."""
    return np.sqrt(np.einsum("...j,...j->...", v, v))


def _angle(cosine):
    return np.arccos(np.clip(cosine, -1.0, 1.0))


# ------------------------------------------------------------ segment magnitudes
def w1_root(x, y):
    """``a/c`` of W=1: the root of ``g(a) = a^4 - 4a^2 + a x y^2 + 4 - 2y^2`` on (0, sqrt 2).

    (3.24) with ``c = 1``; ``g(0) > 0 > g(sqrt 2)`` when ``0 < y``, ``x < sqrt 2``.
    Vectorised bracketed Newton from ``a = 1`` (exact for straight data); a step
    that leaves the bracket is replaced by bisection; converged to machine precision.
    """
    x, y = np.broadcast_arrays(np.asarray(x, dtype=float), np.asarray(y, dtype=float))
    xf, yf = x.ravel(), y.ravel()
    a = np.empty(xf.shape)
    for i in range(0, xf.size, BLOCK):          # cache-sized blocks
        a[i:i + BLOCK] = _w1_block(xf[i:i + BLOCK], yf[i:i + BLOCK])
    return a.reshape(x.shape)


def _w1_block(x, y):
    xy2 = x * y * y
    const = 4.0 - 2.0 * y * y
    a = _w1_newton(xy2, const)
    return _w1_bracketed(xy2, const) if a is None else a


def _w1_newton(xy2, const, max_iter=30):
    """Plain Newton from ``a = 1`` (in place, no bracket bookkeeping); None unless it
    converges inside ``(0, sqrt 2)`` for every element.  The root there is unique
    (``g`` rises then falls for ``x > 0``, falls for ``x <= 0``), so it is the
    bracketed method's root; without bisection steps the iterates are the same."""
    a = np.ones(xy2.shape)
    a2, g, tmp = np.empty_like(a), np.empty_like(a), np.empty_like(a)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        for _ in range(max_iter):
            np.multiply(a, a, out=a2)
            np.subtract(a2, 4.0, out=g)             # g = (a2 - 4) a2 + a x y^2 + const
            g *= a2
            np.multiply(a, xy2, out=tmp)
            g += tmp
            g += const
            np.multiply(a2, 4.0, out=tmp)           # g' = (4 a2 - 8) a + x y^2
            tmp -= 8.0
            tmp *= a
            tmp += xy2
            g /= tmp
            np.subtract(a, g, out=tmp)              # new = a - g / g'
            np.subtract(tmp, a, out=g)
            np.abs(g, out=g)
            step = g.max() if a.size else 0.0
            a, tmp = tmp, a
            if step <= 1e-15:
                return a if np.all((a > 0.0) & (a < np.sqrt(2.0))) else None
    return None


def _w1_bracketed(xy2, const):
    """Bracketed Newton on ``(0, sqrt 2)`` (bisection where a step leaves the bracket)."""
    root2 = np.sqrt(2.0)
    a = np.ones(xy2.shape)
    lo = np.zeros(xy2.shape)
    hi = np.full(xy2.shape, root2)
    for _ in range(200):
        a2 = a * a
        g = (a2 - 4.0) * a2 + a * xy2 + const
        pos = g > 0                                   # a lies left of the root
        lo = np.maximum(lo, a * pos)
        hi = np.minimum(hi, a + (root2 - a) * pos)
        with np.errstate(divide="ignore", invalid="ignore"):
            new = a - g / ((4.0 * a2 - 8.0) * a + xy2)
        bad = ~((new > lo) & (new < hi)) & (new != a)   # left the bracket (or NaN)
        if bad.any():
            new[bad] = 0.5 * (lo[bad] + hi[bad])
        step = np.abs(new - a).max() if a.size else 0.0
        a = new
        if step <= 1e-15 or (hi - lo).max() <= 1e-15:
            break
    return a


def segment_magnitudes(method, c, x, y, z):
    """Per-segment ``(a, b)`` of a segment-magnitude method, vectorised.

    ``c`` chord lengths, ``x = s.t_k``, ``y = s.t_{k+1}``, ``z = t_k.t_{k+1}``
    (``theta = acos x``, ``phi = acos y``).  The method's record
    (:mod:`nurbs_wb.core.methods`) gives its domain test and its function; see the
    module docstring for caps and domain errors.
    """
    from nurbs_wb.core import methods
    rec = methods.get("param", method)
    if rec.family != "segment":
        raise InputError("%r has no segment magnitudes; valid: %s"
                         % (method, ", ".join(SEGMENT_METHODS)))
    c, x, y, z = _segment_inputs(c, x, y, z)
    if rec.domain is not None:
        rec.domain(c, x, y, z)
    a, b = rec.function(c, x, y, z)
    _require(_positive(a, b), method, c, x, y, DEGENERATE)
    return a, b


DEGENERATE = "non-positive segment magnitude (degenerate tangents)"


def _segment_inputs(c, x, y, z):
    c, x, y, z = (np.asarray(v, dtype=float) for v in (c, x, y, z))
    return np.broadcast_arrays(c, x, y, z)


def _positive(a, b):
    return np.isfinite(a) & np.isfinite(b) & (a > 0) & (b > 0)


def segment_magnitudes_with_fallback(method, c, x, y, z):
    """``(a, b, fallback)``: :func:`segment_magnitudes`, except that the segments where
    ``method`` is undefined (outside its domain, or no positive finite magnitude) take the
    magnitudes of :data:`FALLBACK_METHOD` (docs/methods.md#decision-w-fallback);
    ``fallback`` is their mask.  A segment the fallback cannot handle either (degenerate
    tangents) raises :class:`MethodDomainError` as :func:`segment_magnitudes` does."""
    from nurbs_wb.core import methods
    rec = methods.get("param", method)
    if rec.family != "segment":
        raise InputError("%r has no segment magnitudes; valid: %s"
                         % (method, ", ".join(SEGMENT_METHODS)))
    c, x, y, z = _segment_inputs(c, x, y, z)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        a, b = rec.function(c, x, y, z)
        ok = _positive(a, b)
        if rec.defined is not None:
            ok &= rec.defined(c, x, y, z)
    fallback = ~ok
    if fallback.any():
        fa, fb = methods.get("param", FALLBACK_METHOD).function(c, x, y, z)
        a, b = np.where(ok, a, fa), np.where(ok, b, fb)
        _require(_positive(a, b), method, c, x, y, DEGENERATE)
    return a, b, fallback


def _capped_angles(x, y):
    """``theta, phi`` capped at 60 deg (W0RP, W0RC, W2c)."""
    return np.minimum(_angle(x), _CAP), np.minimum(_angle(y), _CAP)


def fsimp_magnitudes(c, x, y, z):
    """FSimp (2.29): ``a = b = 1.2 c``."""
    a = b = 1.2 * c
    return a, b


def w0_magnitudes(c, x, y, z):
    """W=0 (3.13)-(3.14), with ``x, y`` clamped to ``>= 0.5``."""
    xc, yc = np.maximum(x, 0.5), np.maximum(y, 0.5)
    den = 4.0 - z * z
    return 3.0 * c * (2.0 * xc - yc * z) / den, 3.0 * c * (2.0 * yc - xc * z) / den


def w0rp_magnitudes(c, x, y, z):
    """W=0 relaxed planar (3.15)-(3.16)."""
    th, ph = _capped_angles(x, y)
    cz = np.cos(th + ph)
    den = 4.0 - cz * cz
    return (3.0 * c * (2.0 * np.cos(th) - np.cos(ph) * cz) / den,
            3.0 * c * (2.0 * np.cos(ph) - np.cos(th) * cz) / den)


def w0rc_magnitudes(c, x, y, z):
    """W=0 relaxed circular (3.17)-(3.18)."""
    th, ph = _capped_angles(x, y)
    return (3.0 * c * np.cos(th) / (2.0 + np.cos(2.0 * th)),
            3.0 * c * np.cos(ph) / (2.0 + np.cos(2.0 * ph)))


def w2c_magnitudes(c, x, y, z):
    """W=2c (3.29)-(3.30)."""
    th, ph = _capped_angles(x, y)
    root = 5.0 + np.sqrt(9.0 + 16.0 * np.tan(th) * np.tan(ph))
    return 8.0 * c / (np.cos(th) * root), 8.0 * c / (np.cos(ph) * root)


def w1_defined(c, x, y, z):
    """Mask of the segments where W=1 has a positive ``b``: ``phi < 90 deg`` (3.22)."""
    return np.asarray(y) > 0


def w1_domain(c, x, y, z):
    """W=1 needs ``phi < 90 deg`` on every segment ((3.22) has no ``b > 0`` otherwise)."""
    _require(w1_defined(c, x, y, z), "W1", c, x, y, "a tangent there makes 90 deg or more "
             "with the chord, so no positive magnitude exists; add points there, or use a "
             "point-only parameterisation (CL, Cent, CA)")


def w1_magnitudes(c, x, y, z):
    """W=1 (3.22)-(3.24): ``a = alpha c`` with ``alpha`` the root of (3.24).  A cosine ``y``
    so small (phi within round-off of 90 deg) that ``b`` passes every double gives
    ``b = inf``, which the callers' positivity check refuses at once."""
    alpha = w1_root(x, y)
    with np.errstate(over="ignore", divide="ignore"):
        return alpha * c, (2.0 - alpha * alpha) * c / y


def w2a_defined(c, x, y, z):
    """Mask of the segments where (3.28) has a real solution: ``25x^2y^2 - 16xyz >= 0``."""
    return 25.0 * x * x * y * y - 16.0 * x * y * z >= 0


def w2a_domain(c, x, y, z):
    """W=2a needs a real solution of (3.28): ``25x^2y^2 - 16xyz >= 0``."""
    _require(w2a_defined(c, x, y, z), "W2a", c, x, y,
             "no real solution (25x^2y^2 - 16xyz < 0); use W2b, W2c or W1")


def w2a_magnitudes(c, x, y, z):
    """W=2a (3.28)."""
    rad = 25.0 * x * x * y * y - 16.0 * x * y * z
    den = 5.0 * x * y + np.sqrt(np.maximum(rad, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        return 8.0 * c * y / den, 8.0 * c * x / den


def w2b_magnitudes(c, x, y, z):
    """W=2b = Farin sophisticated (2.33)-(2.34), dot products clamped at 0.5."""
    return c / np.maximum(x, 0.5), c / np.maximum(y, 0.5)


def _require(ok, method, c, x, y, why):
    ok = np.asarray(ok)
    if np.all(ok):
        return
    flat = int(np.flatnonzero(~ok.ravel())[0])
    th = np.degrees(_angle(np.ravel(x)[flat]))
    ph = np.degrees(_angle(np.ravel(y)[flat]))
    seg = flat % ok.shape[-1] if ok.ndim > 1 else flat
    where = "segment %d (from point %d)" % ((point_number(seg),) * 2)     # counting from 1
    if ok.ndim > 1:                              # a stack of curves
        idx = np.unravel_index(flat, ok.shape)
        where = "curve %d, %s" % (int(np.ravel_multi_index(idx[:-1], ok.shape[:-1])) + 1,
                                  where)
    raise MethodDomainError(
        "%s fails on %s (the tangents turn %.1f deg along it and make %.1f deg with its "
        "chord; %d segment(s) affected): %s" % (method, where, th, ph, int((~ok).sum()), why))


def check_intervals(params, method):
    """:class:`MethodDomainError` unless every interval of the normalised ``params`` ((M+1,)
    or a stack) is at least :data:`MIN_INTERVAL` (docs/methods.md#decision-scale-safe)."""
    d = np.diff(params, axis=-1)
    ok = d >= MIN_INTERVAL
    if np.all(ok):
        return
    flat = int(np.flatnonzero(~ok.ravel())[0])
    seg = flat % ok.shape[-1]
    where = "segment %d (from point %d)" % ((point_number(seg),) * 2)     # counting from 1
    if ok.ndim > 1:
        where = "curve %d, %s" % (flat // ok.shape[-1] + 1, where)
    raise MethodDomainError(
        "%s gives intervals too unequal for a knot vector: %s gets %.3g of the whole, "
        "below %.1e (%d segment(s)); magnitude ratios that multiply beyond the precision "
        "of a double (tangents nearly normal to their chords, or data turning almost "
        "back) cause this: use CL, Cent or CA, or tangents closer to the chords"
        % (method, where, float(d.ravel()[flat]), MIN_INTERVAL, int((~ok).sum())))


def params_from_intervals(delta):
    """Normalised parameters from positive interval lengths (cumulative sum).

    ``delta`` (M,) or a stack (B, M) (one curve per row) -> (M+1,) or (B, M+1)."""
    delta = np.asarray(delta, dtype=float)
    s = np.zeros(delta.shape[:-1] + (delta.shape[-1] + 1,))
    np.cumsum(delta, axis=-1, out=s[..., 1:])
    s /= s[..., -1:]
    s[..., -1] = 1.0
    return s


def intervals_from_ratios(log_ratio):
    """Intervals with ``Delta_0 = 1`` and ``Delta_k = Delta_{k-1} r_k`` (in logs, no overflow).

    Along the last axis (stacks of curves allowed)."""
    log_ratio = np.asarray(log_ratio, dtype=float)
    L = np.zeros(log_ratio.shape[:-1] + (log_ratio.shape[-1] + 1,))
    np.cumsum(log_ratio, axis=-1, out=L[..., 1:])
    L -= L.max(axis=-1, keepdims=True)
    return np.exp(L, out=L)


def params_from_magnitudes(a, b, closed=False):
    """(2.32)/(3.3): ``Delta_k / Delta_{k-1} = a_k / b_{k-1}``; returns normalised ``s``.

    Open: the rule holds at every joint.  Closed: the ``N`` cyclic joint ratios cannot all
    hold (their product is not 1), so the least-squares compromise in log-interval space
    is taken (:func:`cyclic_log_intervals`; docs/methods.md#decision-closed-invariant)."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if closed:
        log_r = np.log(a) - np.log(np.roll(b, 1, axis=-1))     # joint k: a_k / b_{k-1}
        return params_from_intervals(cyclic_log_intervals(log_r))
    return params_from_intervals(intervals_from_ratios(np.log(a[..., 1:])
                                                       - np.log(b[..., :-1])))


def cyclic_log_intervals(log_ratio):
    """Intervals ``Delta_0 .. Delta_{N-1}`` of a loop from the ``N`` joint log ratios
    ``r_k = log(Delta_k / Delta_{k-1})`` (cyclic, joint ``k`` at point ``Q_k``).

    Least squares in log-interval space: minimise ``sum_k (L_k - L_{k-1} - r_k)^2`` over
    ``L = log Delta``.  The differences ``e_k = L_k - L_{k-1}`` of a loop sum to zero and
    any such ``e`` is attainable, so the minimiser is ``e = r - mean(r)``: every joint
    misses its ratio by the same factor ``exp(-mean r)`` (the geometric mean of the
    closure error) and the result does not depend on where the loop starts nor on its
    direction (reversal maps ``r_k`` to ``-r``).  With consistent ratios
    (``sum r = 0``) the rule holds exactly (docs/methods.md#decision-closed-invariant)."""
    r = np.asarray(log_ratio, dtype=float)
    r = r - r.mean(axis=-1, keepdims=True)
    return intervals_from_ratios(r[..., 1:])


# ------------------------------------------------------------ point-only methods
def ca_arc_lengths(points, closed=False, delta=CA_DELTA):
    """Span arc lengths ``l_k`` of CA (2.23)-(2.24), with the collinearity guard (on chords
    divided by :func:`~nurbs_wb.core.scale.power_scale`: radii are cubes of lengths)."""
    D = chords(points, closed)
    k = power_scale(D)
    D = D / k
    c = row_norms(D)
    M = len(c)
    if M < 2:
        return c * k
    u = D if closed else D[:-1]                    # Q_{k+1} - Q_k
    v = u + (np.roll(D, -1, axis=0) if closed else D[1:])   # Q_{k+2} - Q_k
    cu, cv = row_norms(u), row_norms(v)
    w = np.roll(c, -1) if closed else c[1:]        # |Q_{k+2} - Q_{k+1}|
    cross = row_norms(np.cross(u, v))
    with np.errstate(divide="ignore", invalid="ignore"):   # Q_{k+2} = Q_k: no circle
        collinear = ~(np.arcsin(np.clip(cross / (cu * cv), 0.0, 1.0)) >= delta)
    with np.errstate(divide="ignore", invalid="ignore"):
        r = np.where(collinear, np.inf, cu * cv * w / (2.0 * cross))
    if closed:                                     # span k lies in triples k-1 and k
        r_sum = np.roll(r, 1) + r
        guard = np.roll(collinear, 1) | collinear
    else:
        r_sum = np.concatenate([[2.0 * r[0]], r[:-1] + r[1:], [2.0 * r[-1]]])
        guard = np.concatenate([[collinear[0]], collinear[:-1] | collinear[1:],
                                [collinear[-1]]])
    with np.errstate(divide="ignore", invalid="ignore"):
        arc = r_sum * np.arcsin(np.clip(c / r_sum, 0.0, 1.0))
    return np.where(guard, c, arc) * k


def co_domain(points, closed=False):
    """CO needs ``d_k.e_k > 0`` and ``d_{k+1}.e_k > 0`` at every interior point (Table 3.2;
    closed: at every point); raises :class:`MethodDomainError` naming the first point where
    the data turn back."""
    de0, de1 = _co_dots(chords(points, closed), closed)[3:]
    bad = ~((de0 > 0) & (de1 > 0))
    if np.any(bad):
        k = point_number(np.flatnonzero(bad)[0] + (0 if closed else 1))   # counting from 1
        raise MethodDomainError(
            "CO is unstable at point %d (the data turn back sharply there: a chord "
            "points backwards against a neighbouring one; %d point(s) affected); use CL, CA "
            "or W1"
            % (k, int(bad.sum())))


def _co_dots(D, closed=False):
    # d_k, d_{k+1} around each interior point (closed: around every point, joint k at Q_k)
    dk, dk1 = (np.roll(D, 1, axis=0), D) if closed else (D[:-1], D[1:])
    e = dk + dk1
    return dk, dk1, e, np.einsum("ij,ij->i", dk, e), np.einsum("ij,ij->i", dk1, e)


def co_params(points, closed=False):
    """Circle-orthogonal parameters (3.19)-(3.21), needing no tangents (inside
    :func:`co_domain`; on chords divided by :func:`~nurbs_wb.core.scale.power_scale`, as
    the ratios hold fourth powers of lengths)."""
    D = chords(points, closed)
    dk, dk1, e, de0, de1 = _co_dots(D / power_scale(D), closed)
    e2 = np.einsum("ij,ij->i", e, e)
    phi = 0.5 * np.einsum("ij,ij->i", dk1, dk1) * e2
    psi = 0.5 * np.einsum("ij,ij->i", dk, dk) * e2
    log_r = (np.log(de1 * de1 + phi) + np.log(de0) - np.log(de0 * de0 + psi) - np.log(de1))
    if closed:      # every joint of the loop, least squares (docs/methods.md#decision-closed-invariant)
        return params_from_intervals(cyclic_log_intervals(log_r))
    return params_from_intervals(intervals_from_ratios(log_r))


def _power_chord_params(points, closed, power):
    c = row_norms(chords(points, closed))
    return params_from_intervals(c ** power)


def es_params(points, closed=False):
    """Equally spaced (2.18)."""
    Q = np.asarray(points, dtype=float)
    n_seg = Q.shape[-2] if closed else Q.shape[-2] - 1
    return np.broadcast_to(np.linspace(0.0, 1.0, n_seg + 1),
                           Q.shape[:-2] + (n_seg + 1,)).copy()


def cl_params(points, closed=False):
    """Chord length (2.19)."""
    return _power_chord_params(points, closed, 1.0)


def centripetal_params(points, closed=False):
    """Centripetal (2.20): square roots of the chord lengths."""
    return _power_chord_params(points, closed, 0.5)


def _means_inputs(points, closed):
    return (es_params(points, closed), cl_params(points, closed),
            centripetal_params(points, closed))


def _interval_means(points, mean):
    """Closed Geom/Harm: ``mean`` of the three normalised *intervals* of ES, CL and Cent (a
    loop has no origin for the cumulative means (2.21)-(2.22);
    docs/methods.md#decision-closed-invariant)."""
    d = np.stack([np.diff(s, axis=-1) for s in _means_inputs(points, True)])
    return params_from_intervals(mean(d))


def geometric_mean_params(points, closed=False):
    """Geometric mean of ES, CL and Cent (2.21); closed: of their intervals."""
    if closed:
        return _interval_means(points, lambda d: np.cbrt(d[0] * d[1] * d[2]))
    es, cl, ce = _means_inputs(points, closed)
    s = np.cbrt(es * cl * ce)
    s[..., -1] = 1.0
    return s


def harmonic_mean_params(points, closed=False):
    """Harmonic mean of ES, CL and Cent (2.22); closed: of their intervals."""
    if closed:
        return _interval_means(points, lambda d: 3.0 / (1.0 / d[0] + 1.0 / d[1] + 1.0 / d[2]))
    es, cl, ce = _means_inputs(points, closed)
    with np.errstate(divide="ignore"):
        s = 3.0 / (1.0 / es + 1.0 / cl + 1.0 / ce)
    s[..., 0] = 0.0
    s[..., -1] = 1.0
    return s


def ca_params(points, closed=False):
    """Circular arc (2.23)-(2.25)."""
    return params_from_intervals(ca_arc_lengths(points, closed))


def point_only_params(method, points, closed=False):
    """Parameters of a point-only method (ES, CL, Cent, Geom, Harm, CA, CO): its domain
    test, then its function (:mod:`nurbs_wb.core.methods`); a stack of curves goes curve
    by curve for the methods that are not vectorised."""
    from nurbs_wb.core import methods
    rec = methods.get("param", method)
    if rec.family != "point":
        raise InputError("%r is not a point-only parameterisation" % (method,))
    Q = np.asarray(points, dtype=float)
    if Q.ndim > 2 and not rec.vectorised:      # stack of curves: one at a time
        return np.array([point_only_params(method, q, closed) for q in Q])
    if rec.domain is not None:
        rec.domain(Q, closed)
    return rec.function(Q, closed)


def custom_params(custom, n_params):
    """User parameters (strictly increasing, finite) affinely mapped onto [0, 1]."""
    if custom is None:
        raise InputError("the Custom parameterisation needs the parameter values "
                         "(one per point, plus one for the return to the start if closed)")
    s = np.asarray(custom, dtype=float).ravel()
    if s.shape != (n_params,):
        raise InputError("Custom parameters: expected %d values, got %d" % (n_params, s.size))
    if not np.all(np.isfinite(s)):
        raise InputError("Custom parameters contain NaN or inf")
    if np.any(np.diff(s) <= 0):
        k = int(np.flatnonzero(np.diff(s) <= 0)[0])
        raise InputError("Custom parameters must be strictly increasing (values %d and %d "
                         "are %s, %s)" % (k, k + 1, s[k], s[k + 1]))
    out = (s - s[0]) / (s[-1] - s[0])
    out[-1] = 1.0
    return out


# ------------------------------------------------------------------ entry point
@renamed_options(old_positional=("method", "tangents", "closed", "custom", "chord_data"),
                 renamed={"method": "parameterisation", "custom": "parameters"})
def parameterise(points, *, parameterisation, tangents=None, closed=False, parameters=None,
                 chord_data=None, strict=True, label="curve"):
    """Parameters of ``points`` ((N, 3), validated by the caller) -> :class:`ParameterRecord`.

    ``parameterisation``: an identifier of :mod:`nurbs_wb.core.methods` (kind ``param``).
    ``tangents``: unit tangents (N, 3), required by the methods that need them (FSimp,
    W*); for CO they (or, if None, circle estimates) give the own end magnitudes (the W=0
    end values, docs/methods.md#decision-co-magnitudes).  ``parameters``: the values of
    Custom.
    Own end magnitudes are returned for open curves only.

    ``points`` may be a stack ``(B, N, 3)`` of curves with the same point count (and
    ``tangents`` then ``(B, N, 3)``): one vectorised call; ``parameters`` is ``(B, N)``,
    ``a``/``b`` ``(B, M)``, ``tau0``/``tau1`` arrays ``(B,)`` and each warning names
    its curve.  Custom is not available for stacks; CA and CO loop over the curves.
    ``chord_data``: ``(D, c2)`` of :func:`chord_rows` if already computed.
    ``strict=False``: a segment method's undefined segments take the fallback magnitudes
    (:func:`segment_magnitudes_with_fallback`; ``fallback`` mask and one warning per curve,
    whose ``where`` is ``"<label> <index>"`` in a stack) instead of raising.
    """
    from nurbs_wb.core import methods
    rec = methods.get("param", parameterisation)
    method = rec.id
    Q = np.asarray(points, dtype=float)
    if Q.ndim == 3 and (rec.family == "custom" or method == "CO"):
        return _parameterise_each(Q, method, tangents, closed, parameters)
    n_params = Q.shape[-2] + (1 if closed else 0)
    res = ParameterRecord(parameters=np.zeros(0))
    if rec.family == "custom":
        res.parameters = rec.function(parameters, n_params)
        return res
    if rec.family == "point":
        res.parameters = point_only_params(method, Q, closed)
        check_intervals(res.parameters, method)
        if rec.pairing == "Own" and not closed:
            try:
                res.tau0, res.tau1 = _co_own(Q, res.parameters, tangents)
            except MethodDomainError as exc:
                res.warnings.append(BuildWarning("CO has no own end magnitudes here (%s)"
                                                 % exc))
        return res
    if tangents is None:
        raise InputError("%s needs a unit tangent at every point" % method)
    if chord_data is None:
        chord_data = chord_rows(Q, closed)
    c, x, y, z = segment_cosines(chord_data[0], tangents, closed, chord_data[1])
    if strict:
        a, b = segment_magnitudes(method, c, x, y, z)
    else:
        a, b, fallback = segment_magnitudes_with_fallback(method, c, x, y, z)
        if fallback.any():
            res.fallback = fallback
            res.warnings.extend(fallback_warnings(method, fallback, closed, label))
    res.parameters, res.a, res.b = params_from_magnitudes(a, b, closed), a, b
    check_intervals(res.parameters, method)
    if not closed:
        d0 = res.parameters[..., 1] - res.parameters[..., 0]
        d1 = res.parameters[..., -1] - res.parameters[..., -2]
        res.tau0, res.tau1 = a[..., 0] / d0, b[..., -1] / d1
        if Q.ndim == 2:
            res.tau0, res.tau1 = float(res.tau0), float(res.tau1)
    return res


def fallback_warnings(method, fallback, closed=False, label="curve"):
    """One :class:`BuildWarning` per curve of the segments that took the fallback
    (``fallback``: mask ``(M,)`` or ``(B, M)``); segments and points counted from 1."""
    fallback = np.asarray(fallback, dtype=bool)
    rows = fallback[None] if fallback.ndim == 1 else fallback
    out = []
    for i, row in enumerate(rows):
        seg = np.flatnonzero(row)
        if not seg.size:
            continue
        n_points = row.size if closed else row.size + 1
        names = ", ".join("%d (points %d-%d)" % ((segment_points(k, n_points)[0],)
                                                 + segment_points(k, n_points))
                          for k in seg[:8]) + (", ..." if seg.size > 8 else "")
        where = ("segment %s of %d" % (names, segment_count(row.size)) if seg.size == 1 else
                 "%d of %d segments: %s" % (seg.size, segment_count(row.size), names))
        out.append(FallbackWarning(
            "%s is undefined on %s (a tangent turns too far from its chord there); the %s "
            "magnitudes were used there instead (docs/methods.md#decision-w-fallback)"
            % (method, where, FALLBACK_METHOD),
            "" if fallback.ndim == 1 else "%s %d" % (label, i),
            [point_number(k) - 1 for k in seg],
            None if fallback.ndim == 1 else i, label))
    return out


def _parameterise_each(Q, method, tangents, closed, custom):
    """:func:`parameterise` of a stack, one curve at a time (methods with per-curve logic)."""
    if method == "Custom":
        raise InputError("the Custom parameterisation takes one curve at a time")
    results = [parameterise(q, parameterisation=method, closed=closed,
                            tangents=None if tangents is None else tangents[i])
               for i, q in enumerate(Q)]
    out = ParameterRecord(parameters=np.array([r.parameters for r in results]))
    if results[0].tau0 is not None and all(r.tau0 is not None for r in results):
        out.tau0 = np.array([r.tau0 for r in results])
        out.tau1 = np.array([r.tau1 for r in results])
    out.warnings = [w.located("curve %d" % i) for i, r in enumerate(results, 1)
                    for w in r.warnings]
    return out


def _co_own(Q, params, tangents):
    """CO's own end magnitudes: W=0 end values with circle-derived tangents.

    The thesis does not define them (docs/methods.md#decision-co-magnitudes).

    Uses ``tangents`` (the ones in use) or, if None, the circle tangents of the first
    and last three points.  Only the two end segments are evaluated.
    """
    from nurbs_wb.core.tangents import estimate_tangents
    ends = []
    for sl in (slice(0, 3), slice(len(Q) - 3, len(Q))) if len(Q) > 2 else (slice(0, 2),) * 2:
        T = estimate_tangents(Q[sl]) if tangents is None else np.asarray(tangents)[sl]
        ends.append(segment_cosines(chords(Q[sl]), T))
    c, x, y, z = (np.array([ends[0][i][0], ends[1][i][-1]]) for i in range(4))
    a, b = segment_magnitudes("W0", c, x, y, z)
    d = np.diff(params)
    return float(a[0] / d[0]), float(b[1] / d[-1])


__getattr__ = renamed_module_names(globals(), {"ParamResult": "ParameterRecord"})

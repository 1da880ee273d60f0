"""Corner twist vectors for constrained surface interpolation (thesis §2.6, Ch.6).

A constrained surface (thesis (2.13)-(2.14)) needs the four corner twists
``S_uv``.  Corners are ordered and labelled as in :data:`CORNERS`:
``(a, b)`` = (u end, v end), 0 = first data row/column, 1 = last.

Methods (:data:`TWIST_METHODS`):

* ``zero`` (Ferguson): ``S_uv = 0``.
* ``adini`` (Barnhill, Brown & Klucewicz 1978; thesis (2.49)-(2.51)): the twist of
  the bilinearly blended Coons patch on the corner sub-patch, rescaled to the
  global parameters.  With the boundary curves of the sub-patch being data
  rows/columns, every quantity it needs is data: at local corner ``(a, b)``
  ``C_{u'v'} = c_1'(a) - c_0'(a) + d_1'(b) - d_0'(b) - (P00 - P10 - P01 + P11)``
  and ``c'`` = Δu·S_u, ``d'`` = Δv·S_v are the supplied cross-boundary
  derivatives, so ``S_uv[A] = C_{u'v'} / (Δu Δv)``.
* ``bessel`` (Barnhill et al. 1988).  Reading used here (docs/methods.md#twist-bessel):
  each bilinear patch of the data grid has the constant twist
  ``τ_ij = (Q_{i+1,j+1} - Q_{i+1,j} - Q_{i,j+1} + Q_ij) / (Δs_i Δt_j)``, attached to
  its parametric centre; the vertex twist is the tensor-product linear
  interpolation of the two nearest centres in each direction - at a corner this
  is a linear *extrapolation* from the first two patches in each direction (the
  twist analogue of the Bessel end tangent, the derivative of the parabola through
  three points).  It uses only the points and is exact for biquadratic data.  With
  a single span in a direction, that direction uses the one patch.
* ``improved`` (thesis §6.1; docs/methods.md#decision-twist-sign).  The corner
  sub-patch mid-point ``B_c`` is affine in the four twists with *scalar*
  coefficients: ``B_c(x) = B0_c + sum_c' G_cc' x_c'`` (``B0`` = zero-twist surface,
  ``G`` = 4×4 scalar influence matrix).  Hypothesis (6.1),
  ``T_A = (1-λ) T_C + λ x``, with ``T_C`` the twist at ``c`` that puts ``B_c`` on
  the Coons mid-point ``C_c`` given the other corners' improved twists, gives for
  each corner ``λ x_c - (1-λ) sum_{c'≠c} (G_cc'/G_cc) x_c' = T_A,c - (1-λ)(C_c - B0_c)/G_cc``
  - a 4×4 system with vector right-hand sides.  The thesis's norm ratio (6.3)
  loses the sign of ``1/G_cc`` (negative at corners (1,0) and (0,1),
  docs/thesis_errata.md#erratum-twist-gamma-sign) and
  is not used.  ``λ = λ_s`` (6.18) for ``s`` spans, or the limit (6.21).

``λ`` for ``s_u ≠ s_v`` spans (docs/methods.md#decision-twist-lambda-rectangular):
following the derivation of (6.13)-(6.18),
``λ = 1 - (1+α_u)(1+α_v)/4`` with ``α_s = 1/(4 - f_s)`` (the inner-vertex
propagation ratio of (6.15)); for ``s_u = s_v`` this is exactly (6.18).  When
both directions have one span, Improved ≡ Adini.

* ``given``: the user's own twists (``twists=`` of the surface builder; dragged in the
  3D edit mode), docs/methods.md#twist-given.
"""
from dataclasses import dataclass
from fractions import Fraction
import math

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.errors import InputError, NurbsError, SingularSystemError

TWIST_METHODS = _methods.ids("twist")
#: the twist methods that compute the twists from the data (all but ``given``)
COMPUTED_TWIST_METHODS = tuple(m.id for m in _methods.records("twist") if not m.needs)
CORNERS = ((0, 0), (1, 0), (0, 1), (1, 1))
CORNER_LABELS = ("u0v0", "u1v0", "u0v1", "u1v1")
LAMBDA_LIMIT = 0.5 * (3.0 * math.sqrt(3.0) - 4.0)   # (6.21)
F_LIMIT = 2.0 - math.sqrt(3.0)                        # (6.20)


def check_twist_method(method):
    """Return the identifier of ``method`` or raise :class:`InputError` listing the valid
    twist methods (:func:`nurbs_wb.core.methods.get`)."""
    return _methods.get("twist", method).id


# -- constants of the improved method (thesis (6.15)-(6.21), Appendix B) ------------
def _c_sequence(s):
    """``c_s`` of Table B1: ``c_1 = 0``, ``c_2 = 1``, ``c_s = 4 c_{s-1} - c_{s-2}``."""
    c = [0, 0, 1]
    for _ in range(3, s + 1):
        c.append(4 * c[-1] - c[-2])
    return c


def f_s(s, exact=False):
    """``f_s`` of (6.16): ``f_2 = 0``, ``f_s = 1/(4 - f_{s-1})``; ``s = inf`` -> (6.20).

    Computed exactly as ``c_{s-1}/c_s`` (Table B1, equal to the closed form
    (6.19)); ``exact=True`` returns a :class:`fractions.Fraction`.
    """
    if s == math.inf or s is None:
        if exact:
            raise InputError("the limit f = 2 - sqrt(3) is irrational; use exact=False")
        return F_LIMIT
    s = int(s)
    if s < 2:
        raise InputError("f_s is defined for s >= 2 spans (got %d)" % s)
    c = _c_sequence(s)
    val = Fraction(c[s - 1], c[s])
    return val if exact else float(val)


def f_s_closed_form(s):
    """(6.19)/(B11): ``((2+√3)^(s-1) - (2-√3)^(s-3)) / ((2+√3)^s - (2-√3)^(s-2))``, s >= 3."""
    a, b = 2.0 + math.sqrt(3.0), 2.0 - math.sqrt(3.0)
    return (a ** (s - 1) - b ** (s - 3)) / (a ** s - b ** (s - 2))


def lambda_s(s, exact=False):
    """``λ_s = (39 - 22 f_s + 3 f_s^2) / (4 (4 - f_s)^2)`` (6.18); ``s = inf`` -> (6.21)."""
    if s == math.inf or s is None:
        if exact:
            raise InputError("the limit λ = (3√3 - 4)/2 is irrational; use exact=False")
        return LAMBDA_LIMIT
    f = f_s(s, exact=True)
    val = (39 - 22 * f + 3 * f * f) / (4 * (4 - f) ** 2)
    return val if exact else float(val)


def _alpha(s):
    """Propagation ratio ``1/(4 - f_s)`` of (6.15) (0 for a single span)."""
    if s == math.inf:
        return 1.0 / (4.0 - F_LIMIT)
    if s < 2:
        return 0.0
    return 1.0 / (4.0 - f_s(s))


def lambda_spans(s_u, s_v, limit=False):
    """λ for ``s_u × s_v`` spans: (6.18) generalised (module docstring); ``limit`` -> (6.21)."""
    if limit:
        return LAMBDA_LIMIT
    if s_u == s_v and s_u >= 2:
        return lambda_s(s_u)
    return 1.0 - (1.0 + _alpha(s_u)) * (1.0 + _alpha(s_v)) / 4.0


# -- corner geometry ----------------------------------------------------------------
def corner_spans(n_rows, n_cols):
    """For each corner, ``((k0, k1), (l0, l1), ka, lb)``: its sub-patch's rows/columns
    and the grid indices of the corner vertex."""
    out = []
    for a, b in CORNERS:
        k0, k1 = (0, 1) if a == 0 else (n_rows - 2, n_rows - 1)
        l0, l1 = (0, 1) if b == 0 else (n_cols - 2, n_cols - 1)
        out.append(((k0, k1), (l0, l1), k0 if a == 0 else k1, l0 if b == 0 else l1))
    return out


def corner_midparams(s, t):
    """``(4, 2)`` parameters of the corner sub-patch mid-points."""
    R, C = len(s), len(t)
    return np.array([[0.5 * (s[k0] + s[k1]), 0.5 * (t[l0] + t[l1])]
                     for (k0, k1), (l0, l1), _, _ in corner_spans(R, C)])


def adini_twists(Q, Du, Dv, s, t):
    """Adini twists (4, 3) (thesis (2.49)-(2.51), rescaled to global parameters).

    ``Q`` (R, C, 3) data; ``Du`` (2, C, 3) = S_u on the first/last data row;
    ``Dv`` (R, 2, 3) = S_v on the first/last data column; ``s``, ``t`` parameters.
    """
    R, C = Q.shape[:2]
    out = np.zeros((4, 3))
    for c, ((k0, k1), (l0, l1), ka, lb) in enumerate(corner_spans(R, C)):
        a, b = CORNERS[c]
        du, dv = s[k1] - s[k0], t[l1] - t[l0]
        cross_u = (Du[a, l1] - Du[a, l0]) / dv        # (c_1'(a) - c_0'(a)) / (Δu Δv)
        cross_v = (Dv[k1, b] - Dv[k0, b]) / du        # (d_1'(b) - d_0'(b)) / (Δu Δv)
        corner = (Q[k0, l0] - Q[k1, l0] - Q[k0, l1] + Q[k1, l1]) / (du * dv)
        out[c] = cross_u + cross_v - corner
    return out


def _lin_weights(x, centres):
    """Linear inter/extrapolation weights of the two nearest ``centres`` at ``x``."""
    if len(centres) == 1:
        return [0], [1.0]
    i = int(np.clip(np.searchsorted(centres, x) - 1, 0, len(centres) - 2))
    w1 = (x - centres[i]) / (centres[i + 1] - centres[i])
    return [i, i + 1], [1.0 - w1, w1]


def bessel_twists(Q, s, t):
    """Bessel twists (4, 3): bilinear inter/extrapolation of the grid's bilinear-patch
    twists to the corners (module docstring)."""
    ds, dt = np.diff(s), np.diff(t)
    tau = (Q[1:, 1:] - Q[1:, :-1] - Q[:-1, 1:] + Q[:-1, :-1]) / (ds[:, None, None]
                                                              * dt[None, :, None])
    cu, cv = 0.5 * (s[1:] + s[:-1]), 0.5 * (t[1:] + t[:-1])
    out = np.zeros((4, 3))
    for c, (a, b) in enumerate(CORNERS):
        iu, wu = _lin_weights(s[-1] if a else s[0], cu)
        iv, wv = _lin_weights(t[-1] if b else t[0], cv)
        for i, wi in zip(iu, wu):
            for j, wj in zip(iv, wv):
                out[c] += wi * wj * tau[i, j]
    return out


def coons_midpoints(Q, s, t, iso_point):
    """Mid-points (4, 3) of the bilinearly blended Coons patches on the corner sub-patches.

    ``iso_point(u, v)`` evaluates the (any-twist) interpolant on data iso-curves,
    which do not depend on the twists (docs/methods.md#twists):
    ``C(½,½) = ½ (c_0 + c_1 + d_0 + d_1)(½)
    - ¼ (P00 + P10 + P01 + P11)`` (2.49).
    """
    R, C = Q.shape[:2]
    spans = corner_spans(R, C)
    uu, vv = [], []
    for (k0, k1), (l0, l1), _, _ in spans:
        um, vm = 0.5 * (s[k0] + s[k1]), 0.5 * (t[l0] + t[l1])
        uu += [um, um, s[k0], s[k1]]
        vv += [t[l0], t[l1], vm, vm]
    bound = np.asarray(iso_point(np.array(uu), np.array(vv))).reshape(4, 4, -1)  # one call
    out = np.zeros((4, 3))
    for c, ((k0, k1), (l0, l1), _, _) in enumerate(spans):
        out[c] = (0.5 * bound[c].sum(axis=0)
                  - 0.25 * (Q[k0, l0] + Q[k1, l0] + Q[k0, l1] + Q[k1, l1]))
    return out


def improved_twists(adini, coons_mid, zero_mid, influence, lam):
    """Improved twists (4, 3): the exact 4×4 scalar-influence system
    (docs/methods.md#decision-twist-sign).

    ``adini`` (4, 3) Adini twists; ``coons_mid`` (4, 3) Coons mid-points ``C_c``;
    ``zero_mid`` (4, 3) corner mid-points ``B0_c`` of the zero-twist surface;
    ``influence`` (4, 4) scalars ``G_cc'`` (mid-point of corner ``c`` for a unit twist
    at ``c'``, all other data zero); ``lam`` = λ.
    """
    G = np.asarray(influence, dtype=float)
    g = np.diag(G)
    if np.any(np.abs(g) <= 1e-300):
        raise SingularSystemError("a corner twist has no influence on its own corner "
                                  "mid-point; the improved twist is undefined")
    A = -(1.0 - lam) * G / g[:, None]
    np.fill_diagonal(A, lam)
    rhs = adini - (1.0 - lam) * (coons_mid - zero_mid) / g[:, None]
    if np.linalg.cond(A) > 1e12:
        raise SingularSystemError("the improved-twist system is singular for λ = %.6g on "
                                  "this grid; use the adini twist" % lam)
    return np.linalg.solve(A, rhs)


def twist_method_doc(method):
    """Deprecated: the registry's text, ``methods.get("twist", method).text``."""
    from nurbs_wb.deprecation import warn
    warn("twist.twist_method_doc() is deprecated; use methods.get('twist', id).text")
    return _methods.get("twist", method).text


# -- the methods as the surface builder calls them (registry functions) -------------------
@dataclass
class TwistInputs:
    """What a twist method may read: the constrained layout of the surface (its
    parameters, factorised systems and zero-twist solve), the grid and its
    cross-boundary derivatives, the Adini twists and the improved method's options."""
    layout: object                      # surface_interpolate.ConstrainedLayout
    points: np.ndarray                  # (R, C, 3)
    cross_u: np.ndarray                 # (2, C, 3)
    cross_v: np.ndarray                 # (R, 2, 3)
    adini: np.ndarray                   # (4, 3)
    lambda_limit: bool = False
    zero_poles: np.ndarray = None       # poles of the zero-twist surface, if known


def zero_method(inputs):
    """Zero twists (Ferguson)."""
    return np.zeros((4, 3)), None, []


def adini_method(inputs):
    """Adini twists (2.49)-(2.51)."""
    return inputs.adini, None, []


def bessel_method(inputs):
    """Bessel twists (see the module docstring)."""
    Q, layout = inputs.points, inputs.layout
    warnings = []
    if min(Q.shape[0], Q.shape[1]) < 3:
        warnings.append(BuildWarning(
            "Bessel twists: only one row of grid cells in one direction, so the twist cannot "
            "vary along it and is taken constant; Adini or improved twists are more accurate "
            "here"))
    return bessel_twists(Q, layout.s, layout.t), None, warnings


def given_method(inputs):
    """The user's own twists (docs/methods.md#twist-given): they are passed to the surface
    builder as ``twists``, which then calls no twist method; reaching this function means
    they were not given."""
    raise InputError("the given twist method needs the four corner twists (%s): pass "
                     "twists=..., or choose a method that computes them (%s)"
                     % (", ".join(CORNER_LABELS), ", ".join(COMPUTED_TWIST_METHODS)))


def improved_method(inputs):
    """Improved twists (thesis Ch.6, :func:`improved_twists`); Adini for a single patch,
    or where the 4x4 system is singular (with a warning)."""
    layout, Q, adini = inputs.layout, inputs.points, inputs.adini
    s, t = layout.s, layout.t
    su, sv = len(s) - 1, len(t) - 1
    if su == 1 and sv == 1:
        return adini, None, [BuildWarning("single patch: the improved twist equals the "
                                          "Adini twist")]
    warnings = []
    if layout.degree != (3, 3):
        warnings.append(BuildWarning("the improved twist's λ is derived for bicubic "
                                     "surfaces; degree %s uses it as an approximation"
                                     % (layout.degree,)))
    lam = lambda_spans(su, sv, limit=inputs.lambda_limit)
    zero_poles = inputs.zero_poles
    if zero_poles is None:
        zero_poles = layout.poles(Q, inputs.cross_u, inputs.cross_v, np.zeros((4, 3)))
    zero = layout.surface_from_poles(zero_poles)
    mid = corner_midparams(s, t)
    B0 = zero.evaluate(mid[:, 0], mid[:, 1])
    coons = coons_midpoints(Q, s, t, zero.evaluate)
    influence = layout.twist_influence()
    try:
        imp = improved_twists(adini, coons, B0, influence, lam)
    except NurbsError as exc:
        warnings.append(BuildWarning("%s; the Adini twists were used" % exc))
        return adini, lam, warnings
    return imp, lam, warnings

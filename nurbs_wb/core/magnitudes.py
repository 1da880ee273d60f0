"""End-derivative magnitudes ``tau_0, tau_M`` of a constrained interpolant (thesis §2.3,
§3.1.5; docs/methods.md#magnitudes, anchors ``mag-<id>``).

``C_u(0) = tau_0 t_0`` and ``C_u(1) = tau_M t_M`` with the parameter on [0, 1]:

* ``TCL`` (2.36): total chord length at both ends;
* ``TAL`` (2.37): total CA arc length (2.23)-(2.24) at both ends;
* ``FSimp`` (2.38)-(2.39): ``1.2 c_0 / Delta_0`` and ``1.2 c_{M-1} / Delta_{M-1}``;
* ``Own``: the parameterisation's own end values (3.4)-(3.5) (W family, FSimp;
  CO = W=0 end values, docs/methods.md#decision-co-magnitudes); for the point-only
  methods it is their thesis pairing (Table 4.1a): TCL for ES/CL/Cent/Geom/Harm, TAL
  for CA.  Custom
  parameters have no own magnitudes (:class:`InputError`);
* ``FO`` (3.31)-(3.37): force ``C''.t = 0`` at both ends, a 2x2 solve over three
  auxiliary splines ``(tau_0, tau_M) = (c,c), (0,c), (c,0)`` (``c`` = total chord);
  the three auxiliary splines and the final curve come from ONE factorisation and
  one 5-column solve (:func:`end_derivative_basis`: the constrained interpolant is
  affine in the end derivatives, (3.33)).
  If FO yields a non-positive magnitude (possible on very short or wild data) the
  Own (else TCL) values are used instead and a warning is recorded
  (docs/methods.md#decision-fo-fallback);
* ``Custom``: user values.
"""
from dataclasses import dataclass, replace

import numpy as np

from nurbs_wb.core import methods as _methods
from nurbs_wb.core.basis import basis_derivatives
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.deprecation import renamed_options
from nurbs_wb.core.parameterisation import ca_arc_lengths, chords, row_norms
from nurbs_wb.errors import InputError, SingularSystemError

MAGNITUDES = _methods.ids("mag")
#: Own magnitudes of the point-only parameterisations (thesis Table 4.1a pairings)
OWN_PAIRING = _methods.own_pairing()


def check_method(method):
    """Return the identifier of ``method`` or raise :class:`InputError` listing the valid
    names (:func:`nurbs_wb.core.methods.get`)."""
    return _methods.get("mag", method).id


def total_chord(points):
    """``sum ||Q_k - Q_{k-1}||`` (2.36)."""
    return float(row_norms(chords(points)).sum())


def end_second_derivative_rows(degree, knots):
    """Rows of ``C''`` at both domain ends: ``(first_pole_index (2,), coeffs (2, p+1))``."""
    knots = np.asarray(knots, dtype=float)
    n = len(knots) - degree - 1
    ends = np.array([knots[degree], knots[n]])
    first, ders = basis_derivatives(degree, knots, ends, 2)
    return first, ders[:, 2, :]


def end_derivative_basis(system, points):
    """One multi-RHS solve giving every constrained interpolant at once.

    Returns ``(PQ, G0, G1)``: the poles for zero end derivatives (as ``(3, n)``
    coordinate rows) and the
    responses ``(n,)`` to a unit value in the ``C_u(0)`` and ``C_u(1)`` rows, so
    that the interpolant with ``C_u(0) = d0``, ``C_u(1) = d1`` has poles
    ``PQ + G0 d0 + G1 d1`` (the system is linear, thesis (3.33); docs/methods.md#mag-fo).

    ``points`` may be a stack ``(B, N, 3)`` of curves sharing the parameters (the
    rows of a surface): still one solve, ``PQ`` is then ``(B, 3, n)``.
    """
    Q = np.asarray(points, dtype=float)
    single = Q.ndim == 2
    Qs = Q[None] if single else Q
    B, N = Qs.shape[:2]
    n, k = system.n, 3 * Qs.shape[0]
    # long curves: the unit responses come from short end blocks (BandedSystem.unit_responses)
    local = n >= 1024
    rhs = np.zeros((n, k if local else k + 2), order="F")   # LAPACK's layout: no copy
    data = Qs.transpose(1, 0, 2).reshape(N, k)   # column 3 b + j: coordinate j of curve b
    rhs[0, :k] = data[0]
    rhs[2:n - 2, :k] = data[1:-1]
    rhs[n - 1, :k] = data[-1]
    if not local:
        rhs[1, k] = 1.0
        rhs[n - 2, k + 1] = 1.0
    X = system.solve(rhs, overwrite=True).T      # (k [+ 2], n), contiguous rows
    G = system.unit_responses([1, n - 2]).T if local else X[k:]
    PQ = X[:k].reshape(B, 3, n)
    return (PQ[0] if single else PQ), G[0], G[1]


def poles_from_basis(basis, d0, d1):
    """Poles ``(n, 3)`` of the interpolant with end derivatives ``d0, d1`` (see above).

    Stacks: ``PQ`` (B, 3, n), ``d0``/``d1`` (B, 3) -> (B, n, 3)."""
    PQ, G0, G1 = basis                           # PQ is stored as (3, n) coordinate rows
    out = PQ + np.asarray(d0, dtype=float)[..., :, None] * G0
    out += np.asarray(d1, dtype=float)[..., :, None] * G1
    return np.swapaxes(out, -1, -2)


FO_SINGULAR = ("FO: the 2x2 end-orthogonality system is singular for these points and "
               "tangents; use Own or TCL magnitudes")


def fo_magnitudes_many(basis, knots, degree, totals, t0, t1):
    """FO end magnitudes of a stack of curves sharing parameters and knots.

    ``basis`` from :func:`end_derivative_basis` of the stack (``PQ`` (B, 3, n));
    ``totals`` (B,) total chords ``c``; ``t0``, ``t1`` (B, 3) unit end tangents.
    Returns ``(tau0, tau1)`` arrays (B,), NaN where the 2x2 system (3.36)-(3.37) is
    singular.  Only the end poles of the auxiliary splines
    ``(tau_0, tau_M) = (c,c), (0,c), (c,0)`` are formed.
    """
    PQ, G0, G1 = basis
    c = np.asarray(totals, dtype=float)
    t0, t1 = np.asarray(t0, float), np.asarray(t1, float)
    first, rows = end_second_derivative_rows(degree, knots)
    p = degree
    D = np.empty((2, 3, c.shape[0]))
    for end, t in ((0, t0), (1, t1)):
        sl = slice(first[end], first[end] + p + 1)
        # C''(end) . t of the spline with C'(0) = phi c t0, C'(1) = psi c t1 is affine in
        # (phi, psi): q.t + phi c g0 (t0.t) + psi c g1 (t1.t)
        qt = np.einsum("bjk,k,bj->b", PQ[..., sl], rows[end], t)
        g0 = c * (rows[end] @ G0[sl]) * np.einsum("bj,bj->b", t0, t)
        g1 = c * (rows[end] @ G1[sl]) * np.einsum("bj,bj->b", t1, t)
        D[end] = qt + g0 + g1, qt + g1, qt + g0      # (phi, psi) = (1,1), (0,1), (1,0)
    (d00, d01, d02), (d10, d11, d12) = D
    # D(phi, psi) = D11 + (phi-1)(D11 - D01) + (psi-1)(D11 - D10)  (3.36)-(3.37)
    A = np.empty((c.shape[0], 2, 2))
    A[:, 0, 0], A[:, 0, 1], A[:, 1, 0], A[:, 1, 1] = d00 - d01, d00 - d02, d10 - d11, d10 - d12
    det = A[:, 0, 0] * A[:, 1, 1] - A[:, 0, 1] * A[:, 1, 0]
    scale = np.maximum(1e-300, np.abs(A).max(axis=(1, 2)) ** 2)
    bad = ~np.isfinite(det) | (np.abs(det) <= 1e-14 * scale)
    A[bad] = np.eye(2)
    sol = np.linalg.solve(A, -np.stack([d00, d10], axis=1)[:, :, None])[:, :, 0]
    tau0, tau1 = (1.0 + sol[:, 0]) * c, (1.0 + sol[:, 1]) * c
    tau0[bad] = tau1[bad] = np.nan
    return tau0, tau1


def fo_magnitudes(basis, knots, degree, points, t0, t1, total=None):
    """FO end magnitudes (3.31)-(3.37) -> ``(tau0, tau1)``.

    The three auxiliary splines ``(tau_0, tau_M) = (c,c), (0,c), (c,0)`` are taken
    from ``basis`` (:func:`end_derivative_basis`, one factorisation and one solve
    for all of them and for the final curve); only their end poles are formed
    (:func:`fo_magnitudes_many` with one curve).  ``total``: the total chord of
    ``points`` if already known.
    """
    PQ, G0, G1 = basis
    tau0, tau1 = fo_magnitudes_many((PQ[None], G0, G1), knots, degree,
                                    np.array([total_chord(points) if total is None
                                              else float(total)]),
                                    np.asarray(t0, float)[None], np.asarray(t1, float)[None])
    if np.isnan(tau0[0]):
        raise SingularSystemError(FO_SINGULAR)
    return float(tau0[0]), float(tau1[0])


def fo_magnitudes_reference(points, params, knots, degree, t0, t1):
    """FO (3.31)-(3.37) the plain way, beside the fused :func:`fo_magnitudes_many`: the
    three auxiliary interpolants ``(tau_0, tau_M) = (c,c), (0,c), (c,0)`` built in full,
    their ``C''.t`` at both ends, the 2x2 system (3.36)-(3.37) -> ``(tau0, tau1)``."""
    from nurbs_wb.core.bspline import BSplineCurve
    from nurbs_wb.core.interpolate import assemble_rhs, curve_system
    Q = np.asarray(points, dtype=float)
    c = total_chord(Q)
    system, U = curve_system(params, degree=degree, knots=knots, constrained=True)
    ends = np.array([U[degree], U[-degree - 1]])
    D = {}
    for phi, psi in ((1, 1), (0, 1), (1, 0)):
        poles = system.solve(assemble_rhs(Q, np.array([phi * c * t0, psi * c * t1])))
        dd = BSplineCurve(degree, U, poles).derivatives(ends, 2)[:, 2]
        D[phi, psi] = (dd[0] @ t0, dd[1] @ t1)
    A = np.array([[D[1, 1][e] - D[0, 1][e], D[1, 1][e] - D[1, 0][e]] for e in (0, 1)])
    dphi, dpsi = np.linalg.solve(A, -np.array(D[1, 1]))
    return (1.0 + dphi) * c, (1.0 + dpsi) * c


@dataclass
class MagnitudeInputs:
    """What a magnitude method may read (``Method.needs`` says which it does)."""
    points: np.ndarray                  # (N, 3)
    parameters: np.ndarray              # (N,)
    parameterisation: str = "Custom"
    parameter_record: object = None     # ParameterRecord of the parameterisation, if any
    t0: np.ndarray = None               # unit end tangents
    t1: np.ndarray = None
    basis: tuple = None                 # end_derivative_basis(system, points) (FO)
    knots: np.ndarray = None
    degree: int = 3
    end_magnitudes: object = None       # Custom values
    total: float = None                 # total chord (2.36), if known

    @property
    def intervals(self):
        return np.diff(np.asarray(self.parameters, dtype=float))


def tcl_magnitudes(inputs):
    """TCL (2.36): the total chord length at both ends."""
    c = total_chord(inputs.points) if inputs.total is None else float(inputs.total)
    return c, c


def tal_magnitudes(inputs):
    """TAL (2.37): the total CA arc length at both ends."""
    length = float(ca_arc_lengths(inputs.points).sum())
    return length, length


def fsimp_end_magnitudes(inputs):
    """FSimp (2.38)-(2.39): ``1.2 c_0 / Delta_0`` and ``1.2 c_{M-1} / Delta_{M-1}``."""
    d = inputs.intervals
    c = row_norms(chords(inputs.points[[0, 1, -2, -1]]))
    return 1.2 * c[0] / d[0], 1.2 * c[2] / d[-1]


def own_magnitudes(inputs):
    """Own: the parameterisation's own end values (3.4)-(3.5), else its thesis pairing
    (Table 4.1a: TCL or TAL); Custom parameters have none (:class:`InputError`)."""
    rec = inputs.parameter_record
    if rec is not None and rec.tau0 is not None:
        return rec.tau0, rec.tau1
    pairing = _methods.own_pairing()
    if inputs.parameterisation not in pairing:
        raise InputError("the %s parameterisation has no own derivative magnitudes; "
                         "choose one of TCL, TAL, FSimp, FO, Custom" % inputs.parameterisation)
    return _methods.get("mag", pairing[inputs.parameterisation]).function(inputs)


def custom_magnitudes(inputs):
    """Custom: two finite positive values."""
    custom = inputs.end_magnitudes
    if custom is None:
        raise InputError("Custom magnitudes need end_magnitudes=(tau0, tau1) or full "
                         "end derivative vectors in end_tangents")
    tau = np.asarray(custom, dtype=float).ravel()
    if tau.shape != (2,) or not np.all(np.isfinite(tau)) or np.any(tau <= 0):
        raise InputError("end_magnitudes must be two finite positive numbers, got %s"
                         % (custom,))
    return float(tau[0]), float(tau[1])


def fo_end_magnitudes(inputs):
    """FO (3.31)-(3.37) from the end-derivative basis (:func:`fo_magnitudes`)."""
    if inputs.basis is None or inputs.knots is None:
        raise ValueError("FO needs basis=end_derivative_basis(system, points) and the knots")
    return fo_magnitudes(inputs.basis, inputs.knots, inputs.degree, inputs.points,
                         inputs.t0, inputs.t1, inputs.total)


@renamed_options(
    old_positional=("params", "parameterisation", "param_result", "t0", "t1", "basis",
                    "knots", "degree", "custom", "total"),
    renamed={"params": "parameters", "param_result": "parameter_record",
             "custom": "end_magnitudes"})
def end_magnitudes(method, points, *, parameters, t0=None, t1=None, parameterisation="Custom",
                   parameter_record=None, basis=None, knots=None, degree=3,
                   end_magnitudes=None, total=None):
    """``(tau0, tau1, warnings)`` for an open constrained interpolant (see module doc).

    ``method``: a magnitude identifier (:mod:`nurbs_wb.core.methods`, kind ``mag``); its
    function reads the :class:`MagnitudeInputs` built from the keywords.  ``total``: the
    total chord (2.36) of ``points`` if already known.  FO giving a non-positive value
    falls back to Own (else TCL), with a warning."""
    rec = _methods.get("mag", method)
    inputs = MagnitudeInputs(np.asarray(points, dtype=float), parameters, parameterisation,
                             parameter_record, t0, t1, basis, knots, degree, end_magnitudes,
                             total)
    tau0, tau1 = rec.function(inputs)
    warnings = []
    if rec.id == "FO" and (tau0 <= 0 or tau1 <= 0):
        try:        # (the Own pairing measures the total chord itself, as it always did)
            alt, name = own_magnitudes(replace(inputs, total=None)), "Own"
        except InputError:
            alt, name = tcl_magnitudes(inputs), "TCL"
        warnings.append(BuildWarning("FO gave non-positive end magnitudes (%.4g, %.4g); %s "
                                     "magnitudes used instead" % (tau0, tau1, name)))
        tau0, tau1 = alt[0], alt[1]
    return tau0, tau1, warnings

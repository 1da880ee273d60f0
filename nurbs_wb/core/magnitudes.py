"""End-derivative magnitudes ``tau_0, tau_M`` of a constrained interpolant (spec §4).

``C_u(0) = tau_0 t_0`` and ``C_u(1) = tau_M t_M`` with the parameter on [0, 1]:

* ``TCL`` (2.36): total chord length at both ends;
* ``TAL`` (2.37): total CA arc length (2.23)-(2.24) at both ends;
* ``FSimp`` (2.38)-(2.39): ``1.2 c_0 / Delta_0`` and ``1.2 c_{M-1} / Delta_{M-1}``;
* ``Own``: the parameterisation's own end values (3.4)-(3.5) (W family, FSimp,
  CO = W=0 end values, spec §4); for the point-only methods it is their thesis
  pairing (Table 4.1a): TCL for ES/CL/Cent/Geom/Harm, TAL for CA.  Custom
  parameters have no own magnitudes (:class:`InputError`);
* ``FO`` (3.31)-(3.37): force ``C''.t = 0`` at both ends, a 2x2 solve over three
  auxiliary splines ``(tau_0, tau_M) = (c,c), (0,c), (c,0)`` (``c`` = total chord);
  the three auxiliary right-hand sides and the final curve share ONE factorisation.
  If FO yields a non-positive magnitude (possible on very short or wild data) the
  Own (else TCL) values are used instead and a warning is recorded;
* ``Custom``: user values.
"""
import numpy as np

from nurbs_wb.core.bspline import ders_basis_funs, find_span
from nurbs_wb.core.parameterisation import ca_arc_lengths, chords
from nurbs_wb.errors import InputError, SingularSystemError

MAGNITUDES = ("TCL", "TAL", "FSimp", "Own", "FO", "Custom")
#: Own magnitudes of the point-only parameterisations (thesis Table 4.1a pairings)
OWN_PAIRING = {"ES": "TCL", "CL": "TCL", "Cent": "TCL", "Geom": "TCL", "Harm": "TCL",
               "CA": "TAL"}


def check_method(method):
    """Return ``method`` or raise :class:`InputError` listing the valid names."""
    if method not in MAGNITUDES:
        raise InputError("unknown derivative-magnitude method %r; valid: %s"
                         % (method, ", ".join(MAGNITUDES)))
    return method


def total_chord(points):
    """``sum ||Q_k - Q_{k-1}||`` (2.36)."""
    return float(np.linalg.norm(chords(points), axis=1).sum())


def end_second_derivative_rows(degree, knots):
    """Rows of ``C''`` at both domain ends: ``(first_pole_index (2,), coeffs (2, p+1))``."""
    knots = np.asarray(knots, dtype=float)
    n = len(knots) - degree - 1
    ends = np.array([knots[degree], knots[n]])
    span = find_span(degree, knots, ends)
    ders = ders_basis_funs(span, ends, degree, knots, 2)
    return span - degree, ders[:, 2, :]


def fo_magnitudes(system, knots, degree, points, t0, t1, rhs_builder):
    """FO end magnitudes (3.31)-(3.37) -> ``(tau0, tau1)``.

    ``system``: the factorised constrained system; ``rhs_builder(points,
    end_derivatives)`` its right-hand side layout (see
    :func:`nurbs_wb.core.interpolate.assemble_rhs`).  The three auxiliary splines
    are solved as nine columns of one call.
    """
    c = total_chord(points)
    t0, t1 = np.asarray(t0, float), np.asarray(t1, float)
    combos = ((c, c), (0.0, c), (c, 0.0))       # (phi, psi) = (1,1), (0,1), (1,0)
    rhs = np.concatenate([rhs_builder(points, np.array([a * t0, b * t1])) for a, b in combos],
                         axis=1)
    poles = system.solve(rhs).reshape(system.n, 3, 3)      # (n, spline, xyz)
    first, rows = end_second_derivative_rows(degree, knots)
    p = degree
    d0 = np.einsum("j,jsd->sd", rows[0], poles[first[0]:first[0] + p + 1]) @ t0
    d1 = np.einsum("j,jsd->sd", rows[1], poles[first[1]:first[1] + p + 1]) @ t1
    # D(phi, psi) = D11 + (phi-1)(D11 - D01) + (psi-1)(D11 - D10)  (3.36)-(3.37)
    A = np.array([[d0[0] - d0[1], d0[0] - d0[2]], [d1[0] - d1[1], d1[0] - d1[2]]])
    rhs2 = -np.array([d0[0], d1[0]])
    det = np.linalg.det(A)
    if not np.isfinite(det) or abs(det) <= 1e-14 * max(1.0, np.abs(A).max() ** 2):
        raise SingularSystemError("FO: the 2x2 end-orthogonality system is singular for "
                                  "these points and tangents; use Own or TCL magnitudes")
    dphi, dpsi = np.linalg.solve(A, rhs2)
    return float((1.0 + dphi) * c), float((1.0 + dpsi) * c)


def end_magnitudes(method, points, params, parameterisation, param_result, t0, t1,
                   system=None, knots=None, degree=3, custom=None, rhs_builder=None):
    """``(tau0, tau1, warnings)`` for an open constrained interpolant (see module doc)."""
    check_method(method)
    Q = np.asarray(points, dtype=float)
    d = np.diff(np.asarray(params, dtype=float))
    warnings = []
    if method == "Own":
        if param_result is not None and param_result.tau0 is not None:
            return param_result.tau0, param_result.tau1, warnings
        if parameterisation not in OWN_PAIRING:
            raise InputError("the %s parameterisation has no own derivative magnitudes; "
                             "choose one of TCL, TAL, FSimp, FO, Custom" % parameterisation)
        method = OWN_PAIRING[parameterisation]
    if method == "TCL":
        c = total_chord(Q)
        return c, c, warnings
    if method == "TAL":
        length = float(ca_arc_lengths(Q).sum())
        return length, length, warnings
    if method == "FSimp":
        c = np.linalg.norm(chords(Q[[0, 1, -2, -1]]), axis=1)
        return 1.2 * c[0] / d[0], 1.2 * c[2] / d[-1], warnings
    if method == "Custom":
        if custom is None:
            raise InputError("Custom magnitudes need end_magnitudes=(tau0, tau1) or full "
                             "end derivative vectors in end_tangents")
        tau = np.asarray(custom, dtype=float).ravel()
        if tau.shape != (2,) or not np.all(np.isfinite(tau)) or np.any(tau <= 0):
            raise InputError("end_magnitudes must be two finite positive numbers, got %r"
                             % (custom,))
        return float(tau[0]), float(tau[1]), warnings
    tau0, tau1 = fo_magnitudes(system, knots, degree, Q, t0, t1, rhs_builder)
    if tau0 <= 0 or tau1 <= 0:
        try:
            alt = end_magnitudes("Own", Q, params, parameterisation, param_result, t0, t1)
            name = "Own"
        except InputError:
            alt, name = end_magnitudes("TCL", Q, params, parameterisation, param_result,
                                       t0, t1), "TCL"
        warnings.append("FO gave non-positive end magnitudes (%.4g, %.4g); %s magnitudes "
                        "used instead" % (tau0, tau1, name))
        tau0, tau1 = alt[0], alt[1]
    return tau0, tau1, warnings

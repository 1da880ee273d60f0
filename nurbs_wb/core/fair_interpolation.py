"""Fair interpolation: the interpolant through fixed points whose free quantities minimise
a fairness energy (docs/methods.md#fair-interpolation).

The thesis's methods choose the parameter intervals (ES .. W2c, CO, (2.18)-(3.30)) and the
end-derivative magnitudes (TCL .. FO, (2.36)-(3.37)) by formula.  Here they are chosen by
minimising the geometric energy of the constrained interpolant (thesis (2.6)-(2.8), natural
knots) - ``int kappa^2 ds`` (``bending``) or ``int (d kappa/ds)^2 ds`` (``variation``),
:mod:`nurbs_wb.core.fair_energy` - over

* the log intervals ``log Delta_k`` (normalised to a total of 1), directly for up to
  ``FULL_INTERVALS`` intervals, else through a cubic B-spline correction in the index with
  ``FULL_INTERVALS`` coefficients;
* the log end magnitudes ``log tau_0``, ``log tau_M`` (open curves),

by L-BFGS-B (scipy) from the best of the thesis's methods on the same data (every
parameterisation with its thesis pairing and with FO), so the result's energy is never
above any of theirs.  The end tangent directions are those the thesis's methods use (given,
or estimated by the circle rule).  Closed curves: the intervals only (periodic
interpolant).  The result still interpolates every point.
"""
from dataclasses import dataclass, field
from typing import Dict, List

import numpy as np

from nurbs_wb.core.fair_energy import curve_energies
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning
from nurbs_wb.errors import InputError, NurbsError

FAIR_ENERGIES = ("bending", "variation")
FREE = ("both", "intervals", "magnitudes")
#: at most this many interval variables; more intervals share a smooth correction
FULL_INTERVALS = 40
#: L-BFGS-B iterations
MAX_ITERATIONS = 60
#: the thesis methods the record names first (the others follow)
HEADLINE = ("W1+FO", "CL+TCL", "CA+TAL")


@dataclass
class FairInterpolationRecord:
    """Energies of the thesis's methods and of the optimum on the same points."""
    energy: str
    optimum: float
    start: str                          # the thesis method the optimisation started from
    methods: Dict[str, float]           # "W1+FO" -> energy (NaN: not applicable here)
    parameters: np.ndarray
    tau0: float = None
    tau1: float = None
    evaluations: int = 0
    max_interpolation_error: float = 0.0
    warnings: List[BuildWarning] = field(default_factory=list)

    def summary(self):
        parts = ["%s %.6g" % (k, self.methods[k]) for k in HEADLINE if k in self.methods]
        return "%s: optimum %.6g (from %s); %s" % (self.energy, self.optimum, self.start,
                                                  ", ".join(parts))


def _energy_value(curve, energy):
    e = curve_energies(curve)
    return e.bending if energy == "bending" else e.variation


def thesis_candidates():
    """``[(name, parameterisation, magnitudes)]``: every parameterisation of the registry
    (curves, not Custom) with its thesis pairing, and with FO."""
    from nurbs_wb.core import methods
    out = []
    for m in methods.records("param", "curve"):
        if m.family == "custom":
            continue
        for mag in dict.fromkeys([m.pairing or "TCL", "FO"]):
            out.append(("%s+%s" % (m.id, mag), m.id, mag))
    return out


class _Problem:
    """The interpolant as a function of the free variables."""

    def __init__(self, Q, degree, closed, T, energy, free, base_params, tau):
        self.Q, self.degree, self.closed, self.T = Q, degree, closed, T
        self.energy, self.free = energy, free
        d = np.diff(base_params)
        self.log_d0 = np.log(d)
        self.tau0 = tau
        nd = d.size
        self.use_intervals = free in ("both", "intervals")
        self.use_mags = free in ("both", "magnitudes") and not closed
        if not self.use_intervals:
            self.B = np.zeros((nd, 0))
        elif nd <= FULL_INTERVALS:
            self.B = np.eye(nd)
        else:
            self.B = _smooth_basis(nd, FULL_INTERVALS)
        self.n_vars = self.B.shape[1] + (2 if self.use_mags else 0)
        self.evaluations = 0

    def unpack(self, z):
        k = self.B.shape[1]
        y = self.log_d0 + self.B @ z[:k]
        d = np.exp(y - y.max())
        s = np.concatenate([[0.0], np.cumsum(d)])
        s /= s[-1]
        tau = None if self.closed else (
            self.tau0 * np.exp(z[k:k + 2]) if self.use_mags else self.tau0)
        return s, tau

    def curve(self, z):
        from nurbs_wb.core.interpolate import interpolate_curve
        s, tau = self.unpack(z)
        if self.closed:
            return interpolate_curve(self.Q, degree=self.degree, closed=True,
                                     parameters=s)[0]
        return interpolate_curve(self.Q, degree=self.degree, parameters=s,
                                 magnitudes="Custom", end_magnitudes=tuple(tau),
                                 end_tangents=self.T)[0]

    def __call__(self, z):
        self.evaluations += 1
        try:
            return _energy_value(self.curve(z), self.energy)
        except NurbsError:
            return np.inf


def _smooth_basis(n, k):
    """``(n, k)`` cubic B-spline basis over the indices 0 .. n-1 (a smooth correction)."""
    from nurbs_wb.core.basis import basis_matrix
    from nurbs_wb.core.bspline import clamped_knots
    inner = np.linspace(0.0, 1.0, k - 2)[1:-1]
    U = clamped_knots(3, inner)
    return basis_matrix(3, U, np.linspace(0.0, 1.0, n))[0]


def fair_interpolate(points, *, energy="bending", degree=3, free="both", closed=False,
                     end_tangents=None, tangent_method="circle", progress=None):
    """Interpolant of ``points`` minimising ``energy`` -> ``(curve, FairInterpolationRecord)``.

    ``energy``: ``bending`` (``int kappa^2 ds``) or ``variation``
    (``int (d kappa/ds)^2 ds``); ``free``: ``both``, ``intervals`` or ``magnitudes``
    (closed curves: intervals); ``end_tangents``: (2, 3) directions, else estimated with
    ``tangent_method`` (as the thesis's methods do).
    """
    from scipy.optimize import minimize

    from nurbs_wb.core.interpolate import interpolate_curve, unit_tangents, validate_points
    if energy not in FAIR_ENERGIES:
        raise InputError("unknown energy %r; use one of %s" % (energy, ", ".join(FAIR_ENERGIES)))
    if free not in FREE:
        raise InputError("free must be one of %s, got %r" % (", ".join(FREE), free))
    if closed and free == "magnitudes":
        raise InputError("a closed curve has no end magnitudes: use free='intervals'")
    if isinstance(degree, bool) or int(degree) != degree or not 2 <= int(degree) <= 7:
        raise InputError("the degree must be a whole number from 2 to 7, got %r" % (degree,))
    prog = as_progress(progress)
    Q, warnings = validate_points(points, closed)
    if Q.shape[0] < 4:
        raise InputError("fair interpolation needs at least 4 points, got %d" % Q.shape[0])
    T = None
    if not closed:
        T_all = unit_tangents(Q, tangent_method=tangent_method)[0]
        T = np.array([T_all[0], T_all[-1]])
        if end_tangents is not None:
            E = np.asarray(end_tangents, dtype=float).reshape(2, -1)
            E = np.hstack([E, np.zeros((2, 3 - E.shape[1]))]) if E.shape[1] < 3 else E
            n = np.linalg.norm(E, axis=1)
            if not np.all(np.isfinite(n)) or np.any(n == 0):
                raise InputError("end_tangents must be two finite non-zero vectors")
            T = E / n[:, None]
    # the thesis's methods on these points
    table, best = {}, None
    cands = thesis_candidates()
    for k, (name, par, mag) in enumerate(cands):
        prog.update(0.2 * k / len(cands))
        try:
            if closed:
                if mag != "FO":
                    continue
                name = par
                curve, rec = interpolate_curve(Q, degree=degree, parameterisation=par,
                                               closed=True, tangent_method=tangent_method)
            else:
                curve, rec = interpolate_curve(Q, degree=degree, parameterisation=par,
                                               magnitudes=mag, end_tangents=T,
                                               tangent_method=tangent_method)
            value = _energy_value(curve, energy)
        except NurbsError:
            table[name] = float("nan")
            continue
        table[name] = value
        if np.isfinite(value) and (best is None or value < best[0]):
            best = (value, name, rec)
    if best is None:
        raise InputError("no thesis method interpolates these points; check the data")
    start_value, start_name, start_rec = best
    s0 = np.asarray(start_rec.parameters, dtype=float)
    tau = None if closed else np.array([start_rec.tau0, start_rec.tau1], dtype=float)
    problem = _Problem(Q, int(degree), closed, T, energy, free, s0, tau)
    z0 = np.zeros(problem.n_vars)
    f0 = problem(z0)
    total = [0]

    def callback(zk):
        total[0] += 1
        prog.span(0.2, 0.98).update(min(1.0, total[0] / MAX_ITERATIONS))

    z = z0
    if problem.n_vars:
        res = minimize(problem, z0, method="L-BFGS-B", callback=callback,
                       bounds=[(-6.0, 6.0)] * problem.n_vars,
                       options={"maxiter": MAX_ITERATIONS, "ftol": 1e-9})
        if np.isfinite(res.fun) and res.fun < f0:
            z = res.x
    curve = problem.curve(z)
    value = _energy_value(curve, energy)
    if not value <= start_value:                     # never worse than the thesis's best
        curve, value = problem.curve(z0), start_value
        z = z0
    s, tau_opt = problem.unpack(z)
    err = np.linalg.norm(curve.evaluate(s[:-1] if closed else s) - Q, axis=1).max()
    scale = max(1.0, float(np.abs(Q).max()))
    if err > 1e-10 * scale:
        raise NurbsError("internal: the fair interpolant misses a point by %.3g" % err)
    prog.done()
    rec = FairInterpolationRecord(energy=energy, optimum=float(value), start=start_name,
                                  methods=table, parameters=s,
                                  tau0=None if closed else float(tau_opt[0]),
                                  tau1=None if closed else float(tau_opt[1]),
                                  evaluations=problem.evaluations,
                                  max_interpolation_error=float(err),
                                  warnings=list(warnings))
    return curve, rec

"""Smoothing within a tolerance: the fairest curve whose distance to every point is at
most the tolerance (docs/methods.md#fair-smoothing).

For fixed knots and data parameters the problem

    minimise  E(P) = int |C^(r)(u)|^2 du     (r = 2 "curvature", r = 3 "jerk")
    subject to |C(u_k) - Q_k| <= tolerance for every point, and the end conditions,

is convex (a quadratic objective, second-order cone constraints, linear equalities).  It is
solved by the log-barrier method (Boyd & Vandenberghe, *Convex Optimization*, §11.3):
Newton steps on ``tau E(P) - sum_k log(t^2 - |r_k|^2)`` for increasing ``tau``, each step a
banded constrained least-squares system (:class:`~nurbs_wb.core.fit_system.QuadraticSystem`:
the barrier's Hessian is ``N_k^T (2/s_k I + 4 r_k r_k^T/s_k^2) N_k`` per point, a scaled
identity plus a rank-one term), so the cost stays linear in the number of points.  The
duality gap ``M / tau`` bounds the energy's distance to the optimum; the method stops
below ``GAP`` times the energy.  Then the parameters move to the foot points (which only
shortens the residuals, so the curve stays feasible) and the barrier runs again
(up to ``PARAMETER_ROUNDS`` times): every point ends within the tolerance by its true
distance.  Every round's curve is feasible, and the one returned is the round (or the start)
with the least *measured* energy (``int kappa^2 ds`` for ``curvature``, ``int (d kappa/ds)^2
ds`` for ``jerk``) when the energy is taken in its geometric form: its rounds linearise about
the previous curve and need not descend, so they stop after ``STALL_ROUNDS`` rounds without
a new least.  The parametric form keeps one functional, so its last round is returned.

Knots: by default those of :func:`~nurbs_wb.core.fit_tolerance.fit_curve` at
``FIT_FRACTION`` of the tolerance with ``REFINE`` more per span (its fit is the strictly
feasible start); or given.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.fair_energy import EnergyRecord, curve_energies, energy_order
from nurbs_wb.core.fit_system import QuadraticSystem, SplineSpace
from nurbs_wb.core.fit_tolerance import (Fitter, check_degree, check_tolerance, data_points,
                                         end_conditions, fit_state, initial_parameters)
from nurbs_wb.core.foot_points import nearest_points
from nurbs_wb.core.point_numbers import point_number
from nurbs_wb.core.progress import as_progress
from nurbs_wb.errors import InputError, NurbsError, SingularSystemError

#: default knots: those of the tolerance fit at this fraction of the tolerance, with
#: ``REFINE`` more in every span (evenly: the fit stays one of the candidates; the finer
#: space lets the optimum bend where the fit's few knots cannot)
FIT_FRACTION = 0.5
REFINE = 3
#: the barrier stops when the duality gap is below this fraction of the energy
GAP = 1e-3
#: barrier weight growth per centring
MU = 20.0
#: least-squares fits with parameter correction for the start on given knots
START_ROUNDS = 8
#: foot-point corrections of the parameters (each followed by a barrier solve), at most
PARAMETER_ROUNDS = 8
#: the rounds stop after this many without a new least measured energy
STALL_ROUNDS = 2
#: rounds of the parametric form (one functional, each round lowers it)
PARAMETRIC_ROUNDS = 4
MAX_NEWTON = 60
#: quadrature nodes per span of the geometric energy (its weight is not polynomial)
GEOMETRIC_NODES = 8
#: weight of the tangential part of the geometric energy
TANGENTIAL_ENERGY = 0.05
#: a centring ends when half the squared Newton decrement is below this
NEWTON_DECREMENT = 1e-6
#: barrier Hessians are ill-conditioned by nature near active points: accept any
#: positive pivots
BARRIER_PIVOTS = 1e-30


@dataclass
class SmoothRecord:
    """What :func:`smooth_curve` did, besides the curve."""
    parameters: np.ndarray
    distances: np.ndarray
    max_deviation: float
    tolerance: float
    n_poles: int
    degree: int
    closed: bool
    energy: str
    objective: float                 # the parametric energy minimised
    energies: EnergyRecord
    start_objective: float           # the same energy of the start (the fit)
    newton_steps: int
    gap: float                       # duality-gap bound on the objective
    warnings: List[str] = field(default_factory=list)
    #: measured energy (int k^2 ds or int (dk/ds)^2 ds) of the start and of every round
    round_energies: List[float] = field(default_factory=list)
    best_round: int = 0              # 0: the start itself was the least

    def summary(self):
        return ("%d poles, degree %d: max deviation %.3g (tolerance %.3g), %s energy %.6g "
                "(start %.6g)" % (self.n_poles, self.degree, self.max_deviation,
                                  self.tolerance, self.energy, self.objective,
                                  self.start_objective))


def _breaks(knots, closed):
    k = np.unique(np.asarray(knots, dtype=float).ravel())
    if not np.all(np.isfinite(k)):
        raise InputError("the knots must be finite")
    if closed:
        k = k[(k >= 0.0) & (k < 1.0)]
    else:
        k = np.unique(np.concatenate([[0.0], k[(k > 0.0) & (k < 1.0)], [1.0]]))
    return k


class Barrier:
    """The barrier problem on one space, for fixed data parameters.

    ``reference`` (a curve, optional) turns the parametric energy into its geometric
    form (docs/methods.md#fair-smoothing): at each quadrature node the derivative
    ``D = C^(r)`` is weighted by ``1 / |C_ref'|^(2r-1)`` and its component along the
    reference tangent ``T`` by ``TANGENTIAL_ENERGY`` only; for r = 3 the reference's
    ``3 s' s'' kappa N`` (speed change times curvature) is subtracted.  At ``C = C_ref``
    the energy is then ``int kappa^2 ds`` (r = 2) or ``int (d kappa/ds)^2 ds`` (r = 3),
    plus a small penalty on the speed's variation.
    """

    def __init__(self, space, Q, u, tol, order, constraints, reference=None):
        self.space, self.Q, self.t2 = space, Q, tol * tol
        self.idx, self.co = space.rows(u)
        gu, gw = space.gauss_sites(order, nodes=None if reference is None
                                   else GEOMETRIC_NODES)
        self.gidx, self.gco = space.rows(gu, order)
        self.gw = gw
        self.T = None
        self.target = None
        if reference is not None:
            d = reference.derivatives(space.wrap(gu), 2)
            d1, d2 = d[:, 1], d[:, 2]
            speed = np.maximum(np.linalg.norm(d1, axis=1), 1e-300)
            self.gw = gw / speed ** (2 * order - 1)
            self.T = d1 / speed[:, None]
            if order == 3:
                # the normal part of the third derivative is 3 s' s'' kappa N plus
                # s'^3 (d kappa/ds) N: the first term (speed change times curvature) is
                # taken from the reference, so that only the curvature variation counts
                perp = d2 - np.einsum("kd,kd->k", d2, self.T)[:, None] * self.T
                self.target = 3.0 * (np.einsum("kd,kd->k", d1, d2) / speed ** 2)[:, None] \
                    * perp
        self.C = constraints
        self.M = Q.shape[0]

    def residuals(self, P):
        return np.einsum("kj,kjd->kd", self.co, P[self.idx]) - self.Q

    def _derivs(self, P):
        """Energy derivatives at the nodes (less their target) and their weighted form
        ``B D``."""
        D = np.einsum("kj,kjd->kd", self.gco, P[self.gidx])
        if self.target is not None:
            D = D - self.target
        if self.T is None:
            return D, D
        along = np.einsum("kd,kd->k", self.T, D)
        return D, D - (1.0 - TANGENTIAL_ENERGY) * along[:, None] * self.T

    def energy(self, P):
        D, BD = self._derivs(P)
        return float(np.sum(self.gw * np.einsum("kd,kd->k", D, BD)))

    def _scatter(self, idx, co, V):
        g = np.zeros((self.space.n_poles, 3))
        for d in range(3):
            g[:, d] = np.bincount(idx.ravel(), (co * V[:, d:d + 1]).ravel(),
                                  minlength=self.space.n_poles)
        return g

    def phi(self, P, tau):
        r = self.residuals(P)
        s = self.t2 - np.einsum("kd,kd->k", r, r)
        if np.any(s <= 0):
            return np.inf
        return tau * self.energy(P) - float(np.sum(np.log(s)))

    def newton_step(self, P, tau):
        """``(step, decrement^2, gradient)`` of the barrier at ``P``."""
        r = self.residuals(P)
        rr = np.einsum("kd,kd->k", r, r)
        s = self.t2 - rr
        _, BD = self._derivs(P)
        grad = 2.0 * tau * self._scatter(self.gidx, self.gco, self.gw[:, None] * BD) \
            + self._scatter(self.idx, self.co, 2.0 * r / s[:, None])
        system = QuadraticSystem(self.space)
        system.add_rows(self.gidx, self.gco, 2.0 * tau * self.gw)
        if self.T is not None:
            system.add_rank_one(self.gidx, self.gco, self.T,
                                -2.0 * tau * self.gw * (1.0 - TANGENTIAL_ENERGY))
        system.add_rows(self.idx, self.co, 2.0 / s)
        norm = np.sqrt(rr)
        v = np.where(norm[:, None] > 0, r / np.maximum(norm, 1e-300)[:, None], 0.0)
        system.add_rank_one(self.idx, self.co, v, 4.0 * rr / s ** 2)
        system.add_gradient(-grad)
        step = system.solve(self.C, pivot_ratio=BARRIER_PIVOTS)
        return step, float(-np.sum(grad * step)), grad

    def max_step(self, P, step):
        """Largest ``alpha`` keeping every residual strictly inside the tolerance."""
        r = self.residuals(P)
        dr = np.einsum("kj,kjd->kd", self.co, step[self.idx])
        a = np.einsum("kd,kd->k", dr, dr)
        b = np.einsum("kd,kd->k", r, dr)
        s0 = self.t2 - np.einsum("kd,kd->k", r, r)
        with np.errstate(divide="ignore", invalid="ignore"):
            root = np.where(a > 0, (-b + np.sqrt(b * b + a * s0)) / a, np.inf)
        return float(np.min(root)) if root.size else np.inf

    def minimise(self, P, tau, progress, gap_target):
        """Barrier iterations from the strictly feasible ``P`` -> ``(P, tau, steps, gap)``."""
        steps = 0
        lo_tau = tau
        while True:
            for _ in range(MAX_NEWTON):
                step, dec2, grad = self.newton_step(P, tau)
                steps += 1
                if dec2 <= NEWTON_DECREMENT:
                    break
                f0 = self.phi(P, tau)
                alpha = min(1.0, 0.99 * self.max_step(P, step))
                slope = float(np.sum(grad * step))
                while alpha > 1e-12:
                    if self.phi(P + alpha * step, tau) <= f0 + 0.25 * alpha * slope:
                        break
                    alpha *= 0.5
                if alpha <= 1e-12:
                    break
                P = P + alpha * step
            gap = self.M / tau
            E = self.energy(P)
            target = gap_target * max(E, 1e-300)
            progress.update(min(1.0, np.log(tau / lo_tau)
                                / max(1e-300, np.log(max(self.M / target / lo_tau, 1.0 + 1e-9)))))
            if gap <= target or E <= 1e-300:
                return P, tau, steps, gap
            tau *= MU


def refined_space(space, refine):
    """``space`` with ``refine`` knots inserted evenly in every span."""
    if not refine:
        return space
    lo, hi = space.span_edges()
    extra = (lo[:, None] + (hi - lo)[:, None] * np.arange(1, refine + 1)[None, :]
             / (refine + 1)).ravel()
    b = np.concatenate([space.breaks, extra])
    return space.with_breaks(np.unique(np.mod(b, 1.0)) if space.periodic else np.sort(b))


def same_curve_poles(space, curve):
    """Poles of ``curve`` in a finer ``space`` that contains it (knot insertion done as a
    least-squares fit to samples of the curve, exact to round-off)."""
    lo, hi = space.span_edges()
    u = (lo[:, None] + (hi - lo)[:, None] * np.linspace(0.05, 0.95, 2 * space.degree + 2)
         [None, :]).ravel()
    system = QuadraticSystem(space)
    system.add_least_squares(u, curve.evaluate(space.wrap(u)))
    return system.solve()


def project_on_constraints(space, P, constraints):
    """The poles nearest to ``P`` that meet ``constraints`` exactly (removes the round-off
    the Newton steps accumulate on the end conditions)."""
    system = QuadraticSystem(space)
    n = space.n_poles
    system.add_rows(np.arange(n)[:, None], np.ones((n, 1)), np.ones(n), P)
    return system.solve(constraints)


def smooth_curve(points, tolerance, *, energy="curvature", degree=3, parameterisation="CL",
                 closed=False, ends=None, end_tangents=None, end_curvatures=None,
                 knots=None, refine=REFINE, parameters=None, geometric=None,
                 correct_parameters=True, progress=None):
    """Least-energy B-spline within ``tolerance`` of every point -> ``(curve, SmoothRecord)``.

    ``energy``: ``curvature`` (``int |C''|^2 du``) or ``jerk`` (``int |C'''|^2 du``);
    ``knots``: knot values on [0, 1] (their distinct values are used; closed: one period in
    [0, 1)), by default those of :func:`~nurbs_wb.core.fit_tolerance.fit_curve` at
    ``FIT_FRACTION * tolerance`` with ``refine`` (default :data:`REFINE`) more evenly in
    every span; ``geometric``: the energy in its geometric form (see
    :class:`Barrier`; the default: its rounds need not descend, and the round of least
    measured energy is returned), else the plain parametric energy; ``correct_parameters``:
    move the parameters to the foot points between barrier solves (else the problem is convex and
    its optimum is found); the other options as for ``fit_curve``.
    """
    p = check_degree(degree)
    r_order = energy_order(energy, p)
    if geometric is None:
        geometric = True
    tol = check_tolerance(tolerance)
    prog = as_progress(progress)
    Q, warnings = data_points(points, closed, p)
    ec = end_conditions(ends, end_tangents, end_curvatures, closed)
    fitter = Fitter(Q, ec, p, closed, tol)
    if knots is None:
        u = initial_parameters(Q, parameterisation, closed, parameters)
        start = fit_state(Fitter(Q, ec, p, closed, FIT_FRACTION * tol), u,
                          prog.span(0.0, 0.3))[0]
        space = refined_space(start.space, int(refine))
        poles = same_curve_poles(space, start.curve)
        u, d = fitter.correct(start.curve, start.u, slice(None))
    else:
        space = SplineSpace(p, _breaks(knots, closed), closed)
        u = initial_parameters(Q, parameterisation, closed, parameters)
        try:
            poles, u1, d = fitter.refit(space, u, rounds=START_ROUNDS)
            if d.max() >= tol:
                # better parameters from a tolerance fit, then the given knots again
                pilot = fit_state(Fitter(Q, ec, p, closed, tol), u, prog.span(0.0, 0.3),
                                  certify_removal=False)[0]
                poles, u1, d = fitter.refit(space, pilot.u, rounds=START_ROUNDS)
            u = u1
        except SingularSystemError as exc:
            raise InputError("these knots do not fit the data (%s); give knots with data "
                             "in every span" % exc) from None
        if d.max() >= tol:
            raise InputError("with these knots the least-squares fit stays %.3g from the "
                             "points, beyond the tolerance %.3g: give more knots or a larger "
                             "tolerance" % (d.max(), tol))
    C = fitter.constraints(space, poles)
    if C is not None:
        C = C.homogeneous()
    P = np.array(poles, dtype=float)
    steps = 0
    start_E = None
    gap = np.inf
    prog_b = prog.span(0.3, 0.97)
    tau = None
    rounds = (PARAMETER_ROUNDS if geometric else PARAMETRIC_ROUNDS) if correct_parameters else 1
    measured = [_measured_energy(space.curve(P), r_order)]
    best = (measured[0], P, u, 0, np.inf)
    for rnd in range(rounds):
        # the geometric form takes its reference from a smoothed curve: the first round
        # (from the fit, which follows the noise) is parametric
        barrier = Barrier(space, Q, space.wrap(u), tol, r_order, C,
                          space.curve(P) if geometric and rnd > 0 else None)
        if barrier.phi(P, 1.0) == np.inf:
            raise NurbsError("internal: the smoothing start is not strictly feasible")
        E0 = barrier.energy(P)
        if start_E is None:
            start_E = E0
        if E0 <= 1e-300:
            break
        if tau is None:
            tau = Q.shape[0] / E0
        else:
            tau = max(Q.shape[0] / E0, tau / MU ** 2)
        P, tau, n_steps, gap = barrier.minimise(
            P, tau, prog_b.span(rnd / rounds, (rnd + 1) / rounds), GAP)
        steps += n_steps
        curve = space.curve(P)
        if correct_parameters:
            u, d = fitter.correct(curve, u, slice(None))
        measured.append(_measured_energy(curve, r_order))
        if measured[-1] < best[0] or not geometric:
            # the parametric form descends one functional: its last round is its optimum
            best = (measured[-1], P, u, rnd + 1, gap)
        elif rnd + 1 - best[3] >= STALL_ROUNDS:
            break
    _, P, u, best_round, gap = best
    if C is not None:
        P = project_on_constraints(space, P, fitter.constraints(space, poles))
    curve = space.curve(P)
    _, d = nearest_points(Q, curve, space.wrap(u))
    if d.max() > tol * (1 + 1e-9):
        raise NurbsError("internal: smoothing left point %d at %.3g > tolerance %.3g"
                         % (point_number(np.argmax(d)), d.max(), tol))
    prog.done()
    obj = Barrier(space, Q, space.wrap(u), tol, r_order, None,
                  curve if geometric else None).energy(P)
    rec = SmoothRecord(parameters=u, distances=d, max_deviation=float(d.max()), tolerance=tol,
                       n_poles=space.n_poles, degree=p, closed=bool(closed), energy=energy,
                       objective=obj, energies=curve_energies(curve),
                       start_objective=float(start_E), newton_steps=steps, gap=float(gap),
                       warnings=warnings, round_energies=[float(m) for m in measured],
                       best_round=best_round)
    return curve, rec


def _measured_energy(curve, order):
    """The parameter-free energy a smoothing round is judged by (docs/methods.md#fair-energy)."""
    e = curve_energies(curve)
    return e.bending if order == 2 else e.variation

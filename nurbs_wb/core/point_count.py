"""Number of data points (thesis §5.5; docs/methods.md#point-count) and resampling of a
curve source.

* :func:`winding_rule_count` — the thesis rule (5.12) ``N = 1 + int(5ω/π)`` (one
  extra point per 36° of winding; ``factor=6`` gives Cripps–Lockyer (5.11)),
  applied to each convex section of an inflecting curve; the section counts are
  summed and the shared boundary points subtracted; ``extra_per_section=True``
  adds one point per section (for strongly varying curvature).
* :func:`resample` — space ``n`` points on a source, interpolate them with the
  curve core (exact unit tangents at the points, constrained cubic, natural
  knots; W1 + FO by default) and measure the positional and relative curvature
  errors against the source with :mod:`nurbs_wb.core.quality`.
* :func:`count_for_tolerance` — the smallest N whose interpolant meets a positional
  and/or relative curvature tolerance.
"""
from dataclasses import dataclass, field
from typing import List

import numpy as np

from nurbs_wb.core.limits import MAX_CURVE_POINTS, check_count
from nurbs_wb.core.progress import as_progress
from nurbs_wb.core.records import BuildWarning, Built
from nurbs_wb.core.spacing import space_points
from nurbs_wb.deprecation import renamed_field, renamed_module_names, renamed_options
from nurbs_wb.errors import InputError, MethodDomainError, NurbsError

#: ω within this many degrees below a multiple of 180°/factor counts as reaching it
#: (the thesis treats the Table 5.3 winding 179.97° as 180°,
#: docs/methods.md#decision-winding-tolerance).
ANGLE_TOLERANCE_DEG = 0.05


@dataclass
class WindingCountRecord:
    """Result of the winding rule: total ``n`` and the per-section data (radians)."""
    n: int
    section_windings: np.ndarray
    section_counts: List[int]
    factor: int
    extra_per_section: bool


def count_for_winding(omega, factor=5, angle_tol_deg=ANGLE_TOLERANCE_DEG):
    """``1 + int(factor ω / π)`` for one convex section (5.12); ω in radians (>= 0)."""
    om = abs(float(omega)) + np.radians(angle_tol_deg)
    return 1 + int(factor * om / np.pi)


def winding_rule_count(source, factor=5, extra_per_section=False,
                       angle_tol_deg=ANGLE_TOLERANCE_DEG, minimum=2):
    """Point count from the winding rule (5.12), per convex section
    (docs/methods.md#point-count-winding)."""
    w = np.abs(np.asarray(source.section_windings(), float))
    counts = [count_for_winding(x, factor, angle_tol_deg) + (1 if extra_per_section else 0)
              for x in w]
    n = sum(counts) - (len(counts) - 1)
    return WindingCountRecord(n=max(int(n), minimum), section_windings=w, section_counts=counts,
                        factor=factor, extra_per_section=extra_per_section)


@dataclass
class ResampleRecord:
    """Points spaced on a source, their interpolant and its errors."""
    n: int
    spacing_record: object          # SpacingRecord
    curve: object                   # BSplineCurve (also the first element of the result)
    curve_record: object            # CurveRecord
    positional: object              # quality.PositionalErrorRecord
    curvature: object               # quality.CurvatureErrorRecord or None
    warnings: List[BuildWarning] = field(default_factory=list)
    spacing = renamed_field("spacing_record")
    build = renamed_field("curve_record")

    @property
    def max_positional_error(self):
        return self.positional.max

    @property
    def max_curvature_error(self):
        return None if self.curvature is None else self.curvature.max_percent


@renamed_options(old_positional=("spacing", "parameterisation", "magnitudes", "knots",
                                 "degree", "samples", "curvature", "truth", "truth_lengths"))
def resample(source, n, *, spacing="cpd", parameterisation="W1", magnitudes="FO",
             knots="natural", degree=3, samples=129, curvature=True, truth=None,
             truth_lengths=None, progress=None, **interp_options):
    """Space ``n`` points by ``spacing``, interpolate, and measure the errors
    -> ``(BSplineCurve, ResampleRecord)``.

    The interpolant uses the exact source tangents at the points (thesis Chapter 5
    set-up).  Errors are measured against ``truth`` (default: the source) at the
    data arc lengths ``truth_lengths`` (default: the spacing's ξ_k) — pass both to
    compare a data-reduction result with the analytic curve.  ``progress``: passed to
    :func:`~nurbs_wb.core.spacing.space_points` (report and cancel).
    """
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.quality import curvature_error, positional_error
    pts, sp = space_points(source, n, spacing=spacing, progress=progress)
    curve, build = interpolate_curve(pts, degree=degree,
                                     parameterisation=parameterisation,
                                     magnitudes=magnitudes, knots=knots,
                                     tangents=sp.tangents, constrained=True,
                                     **interp_options)
    truth = source if truth is None else truth
    lengths = sp.lengths if truth_lengths is None else np.asarray(truth_lengths, float)
    pos = positional_error(curve, truth, build.parameters, lengths, samples=samples)
    cur = None
    warnings = list(sp.warnings) + list(build.warnings)
    if curvature:
        normal = truth.normal if truth.normal is not None else (0.0, 0.0, 1.0)
        cur = curvature_error(curve, truth, build.parameters, lengths, samples=samples,
                              positional=pos, normal=normal)
        if cur.straight or not cur.rho > 0:       # the one rule of quality.STRAIGHT
            cur = None
            warnings.append(BuildWarning("the source is straight: the relative curvature "
                                         "error is undefined"))
    return Built(curve, ResampleRecord(n=n, spacing_record=sp, curve=curve,
                                       curve_record=build, positional=pos, curvature=cur,
                                       warnings=warnings))


@dataclass
class ToleranceCountRecord:
    """Smallest N meeting the tolerances, with its resampling and the trials made."""
    n: int
    result: ResampleRecord
    trials: dict                    # n -> (positional max, curvature max %)
    met: bool


@renamed_options(old_positional=("positional_tol", "curvature_tol", "spacing",
                                 "parameterisation", "magnitudes", "n_min", "n_max"))
def count_for_tolerance(source, *, positional_tol=None, curvature_tol=None, spacing="cpd",
                        parameterisation="W1", magnitudes="FO", n_min=None, n_max=200,
                        progress=None, **options):
    """Smallest N whose interpolant meets ``positional_tol`` (absolute) and/or
    ``curvature_tol`` (relative, percent, thesis (4.9); ignored where it is undefined,
    i.e. on a straight source).

    Search: from ``n_min`` (default: the winding-rule count minus 2, at least 3)
    the count is doubled until the tolerances hold, then bisected between the
    last failing and the first passing count; if ``n_min`` already passes, the
    count is stepped down while the next lower count also passes.  The errors are not
    strictly monotone in N, so "smallest" is with respect to this search.  If even ``n_max`` fails,
    returns ``met=False`` with the ``n_max`` result.  Every count is resampled once (the
    trials are remembered).  ``progress`` (:class:`~nurbs_wb.core.progress.Progress`) is told
    after each trial (the search makes at most about ``2 log2(n_max)`` of them) and may
    cancel.
    """
    if positional_tol is None and curvature_tol is None:
        raise InputError("give a positional and/or a curvature tolerance")
    for name, v in (("positional", positional_tol), ("curvature", curvature_tol)):
        if v is not None and not (np.isfinite(v) and v > 0):
            raise InputError("the %s tolerance must be a positive number, got %s" % (name, v))
    n_max = check_count(n_max, MAX_CURVE_POINTS, "n_max", "give a smaller maximum count")
    trials = _ToleranceTrials(
        lambda n: resample(source, n, spacing=spacing, parameterisation=parameterisation,
                           magnitudes=magnitudes, curvature=curvature_tol is not None,
                           **options)[1], positional_tol, curvature_tol,
        as_progress(progress), 2 * max(1, int(np.ceil(np.log2(max(int(n_max), 2))))))
    if n_min is None:
        n_min = max(3, winding_rule_count(source).n - 2)
    n, met = _smallest_passing(trials, max(2, int(n_min)), int(n_max))
    trials.progress.done()
    return ToleranceCountRecord(n=n, result=trials.cache[n], trials=trials.errors, met=met)


class _ToleranceTrials:
    """Resample at a count once, remember its errors, and say whether it passes."""

    def __init__(self, build, positional_tol, curvature_tol, progress, expected):
        self.build, self.positional_tol, self.curvature_tol = build, positional_tol, curvature_tol
        self.cache, self.errors, self.first_error = {}, {}, None
        self.progress, self.expected = progress, expected

    def run(self, n):
        if n not in self.cache:
            self.progress.update(min(len(self.cache) / self.expected, 0.95),
                                 "trying %d points" % n)
            try:
                r = self.build(n)
                self.errors[n] = (r.max_positional_error, r.max_curvature_error)
                self.cache[n] = r
            except MethodDomainError:
                raise           # the method can never apply to this source: say so
            except NurbsError as exc:
                self.errors[n] = (np.inf, np.inf)
                self.cache[n] = None
                self.first_error = self.first_error or exc
        return self.cache[n]

    def ok(self, n):
        r = self.run(n)
        if r is None:
            return False
        if self.positional_tol is not None and not r.max_positional_error <= self.positional_tol:
            return False
        if self.curvature_tol is not None and r.max_curvature_error is not None and \
                not r.max_curvature_error <= self.curvature_tol:
            return False
        return True


def _smallest_passing(trials, lo, n_max):
    """``(n, met)`` by the search of :func:`count_for_tolerance`."""
    ok = trials.ok
    if ok(lo):
        hi = lo
        while hi > 3 and ok(hi - 1):
            hi -= 1
        return hi, True
    hi = lo
    while True:
        if hi >= n_max:
            met = ok(n_max)
            if trials.cache[n_max] is None and all(r is None for r in trials.cache.values()):
                raise trials.first_error     # nothing could be built: report why
            return n_max, met
        lo, hi = hi, min(2 * hi, n_max)
        if ok(hi):
            break
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            hi = mid
        else:
            lo = mid
    return hi, True


__getattr__ = renamed_module_names(globals(), {
    "WindingCount": "WindingCountRecord", "Resampled": "ResampleRecord",
    "ToleranceCount": "ToleranceCountRecord"})

"""Cross-check of an interpolated surface against OpenCASCADE's grid interpolant.

``Part.BSplineSurface().interpolate(grid_of_vectors)`` (``GeomAPI_PointsToBSplineSurface``,
bicubic C2 with its own chord-length parameters and end conditions) through the same
grid is a different construction, so the comparison is a shape deviation
(:func:`nurbs_wb.core.deviation.surface_deviation`): our surface is sampled inside its
sub-patches (at most :data:`MAX_SAMPLES` parameters per direction), each sample is
projected onto OCC's surface converted to the core (Gauss-Newton from the point with the
corresponding parameters: OCC passes through the grid at its distinct knots), and the
largest deviations are refined locally; all in numpy (docs/methods.md#decision-crosscheck-measure).
"""
import numpy as np

from nurbs_wb.core.deviation import surface_deviation
from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.fc.convert import surface_from_part
from nurbs_wb.fc.crosscheck import CrossCheckRecord, occ_interpolant  # noqa: F401
from nurbs_wb.fc.jobs import run_job

#: sample parameters per direction (two per sub-patch until thinned to this many)
MAX_SAMPLES = 128


def occ_grid_parameters(grid, occ_surface, size):
    """``(u, v)`` at which OCC's grid interpolant passes through ``grid`` (its distinct
    knots, checked), or None."""
    R, C = grid.shape[:2]
    a, b = np.array(occ_surface.knots_u), np.array(occ_surface.knots_v)
    a, b = np.unique(a), np.unique(b)
    if len(a) != R or len(b) != C:
        return None
    i = np.unique(np.linspace(0, R - 1, min(R, 33)).round().astype(int))   # checked on a
    j = np.unique(np.linspace(0, C - 1, min(C, 33)).round().astype(int))   # thinned grid
    gap = np.linalg.norm(occ_surface.evaluate_grid(a[i], b[j]) - grid[np.ix_(i, j)], axis=2)
    return (a, b) if gap.max() <= 1e-9 * size else None


def surface_crosscheck(grid, surface, build, max_samples=MAX_SAMPLES):
    """:class:`~nurbs_wb.fc.crosscheck.CrossCheckRecord` (mode ``"occ-defaults"``) of our
    ``surface`` (core ``BSplineSurface``; ``build``: its ``SurfaceBuild``) against OCC's.
    If OCC refuses the grid, the deviations are NaN and ``note`` holds its message.
    """
    Q = np.asarray(grid, dtype=float)
    size = max(box_diagonal(Q.reshape(-1, 3)), np.finfo(float).tiny)
    nan = float("nan")
    try:
        occ = occ_interpolant(Q)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the surface
        return CrossCheckRecord.failed(exc)
    theirs = surface_from_part(occ)
    ours_params = (np.asarray(build.parameters_u), np.asarray(build.parameters_v))
    theirs_params = occ_grid_parameters(Q, theirs, size)
    if theirs_params is None:    # start from our parameters mapped onto OCC's domain
        (u0, u1), (v0, v1) = theirs.domain
        theirs_params = (u0 + (u1 - u0) * ours_params[0], v0 + (v1 - v0) * ours_params[1])
    dev = run_job(lambda progress: surface_deviation(       # numpy only: may run in a thread
        surface, ours_params, theirs, theirs_params, max_per_direction=max_samples),
        "Cross-checking against OCC", threadsafe=True)
    if not np.isfinite(dev.max):
        return CrossCheckRecord(nan, nan, "occ-failed", "projection onto the OCC surface "
                                "failed", occ, samples=int(dev.samples))
    return CrossCheckRecord(dev.max, dev.max / size, "occ-defaults",
                            "OCC defaults (its own parameters and end conditions): shape "
                            "deviation of %d samples" % int(dev.samples), occ,
                            mean_deviation=dev.mean, samples=int(dev.samples))

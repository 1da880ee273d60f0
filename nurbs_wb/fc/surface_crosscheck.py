"""Cross-check of an interpolated surface against OpenCASCADE's grid interpolant.

``Part.BSplineSurface().interpolate(grid_of_vectors)`` (``GeomAPI_PointsToBSplineSurface``,
bicubic C2 with its own chord-length parameters and end conditions) through the same
grid is a different construction, so the comparison is a shape deviation: our surface
is sampled on the data iso-lines and the sub-patch mid-lines (parameters ``s_k`` and
``(s_k + s_{k+1})/2``, thinned to at most :data:`MAX_SAMPLES` per direction) and each
sample is projected onto OCC's surface (``parameter`` + ``value``).
"""
import numpy as np

import FreeCAD
import Part

from nurbs_wb.fc.convert import to_vectors

MAX_SAMPLES = 25


def occ_interpolant(grid):
    """``Part.BSplineSurface`` interpolating ``grid`` (R, C, 3) with OCC's defaults."""
    bs = Part.BSplineSurface()
    bs.interpolate([to_vectors(row) for row in np.asarray(grid, dtype=float)])
    return bs


def _sample_params(p, limit):
    mids = 0.5 * (p[1:] + p[:-1])
    allp = np.sort(np.concatenate([p, mids]))
    if len(allp) > limit:
        allp = allp[np.unique(np.linspace(0, len(allp) - 1, limit).round().astype(int))]
    return allp


def surface_crosscheck(grid, surface, build, max_samples=MAX_SAMPLES):
    """``dict(max_deviation, relative_deviation, mean_deviation, samples, note, occ_surface)``.

    ``surface``: our core ``BSplineSurface``; ``build``: its ``SurfaceBuild``.  If OCC
    refuses the grid, the deviations are NaN and ``note`` holds its message.
    """
    Q = np.asarray(grid, dtype=float)
    size = max(float(np.linalg.norm(np.ptp(Q.reshape(-1, 3), axis=0))), np.finfo(float).tiny)
    nan = float("nan")
    try:
        occ = occ_interpolant(Q)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the surface
        return dict(max_deviation=nan, relative_deviation=nan, mean_deviation=nan, samples=0,
                    note="OCC interpolation failed: %s" % exc, occ_surface=None)
    us = _sample_params(np.asarray(build.parameters_u), max_samples)
    vs = _sample_params(np.asarray(build.parameters_v), max_samples)
    pts = surface.evaluate_grid(us, vs).reshape(-1, 3)
    dist = np.empty(len(pts))
    for i, p in enumerate(pts):
        v = FreeCAD.Vector(*p)
        try:
            a, b = occ.parameter(v)
            dist[i] = (occ.value(a, b) - v).Length
        except Exception:
            dist[i] = nan
    ok = np.isfinite(dist)
    if not ok.any():
        return dict(max_deviation=nan, relative_deviation=nan, mean_deviation=nan,
                    samples=int(len(pts)), note="projection onto the OCC surface failed",
                    occ_surface=occ)
    dmax = float(dist[ok].max())
    return dict(max_deviation=dmax, relative_deviation=dmax / size,
                mean_deviation=float(dist[ok].mean()), samples=int(ok.sum()),
                note="OCC defaults (its own parameters and end conditions): shape deviation "
                     "of %d samples" % int(ok.sum()), occ_surface=occ)

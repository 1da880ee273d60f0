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

from nurbs_wb.fc.crosscheck import CrossCheckRecord, occ_interpolant  # noqa: F401

MAX_SAMPLES = 25


def _sample_params(p, limit):
    mids = 0.5 * (p[1:] + p[:-1])
    allp = np.sort(np.concatenate([p, mids]))
    if len(allp) > limit:
        allp = allp[np.unique(np.linspace(0, len(allp) - 1, limit).round().astype(int))]
    return allp


def surface_crosscheck(grid, surface, build, max_samples=MAX_SAMPLES):
    """:class:`~nurbs_wb.fc.crosscheck.CrossCheckRecord` (mode ``"occ-defaults"``) of our
    ``surface`` (core ``BSplineSurface``; ``build``: its ``SurfaceBuild``) against OCC's.
    If OCC refuses the grid, the deviations are NaN and ``note`` holds its message.
    """
    Q = np.asarray(grid, dtype=float)
    size = max(float(np.linalg.norm(np.ptp(Q.reshape(-1, 3), axis=0))), np.finfo(float).tiny)
    nan = float("nan")
    try:
        occ = occ_interpolant(Q)
    except Exception as exc:  # Part.OCCError and friends: report, don't fail the surface
        return CrossCheckRecord.failed(exc)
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
        return CrossCheckRecord(nan, nan, "occ-failed", "projection onto the OCC surface "
                                "failed", occ, samples=int(len(pts)))
    dmax = float(dist[ok].max())
    return CrossCheckRecord(dmax, dmax / size, "occ-defaults",
                            "OCC defaults (its own parameters and end conditions): shape "
                            "deviation of %d samples" % int(ok.sum()), occ,
                            mean_deviation=float(dist[ok].mean()), samples=int(ok.sum()))

"""OCC checks of surfaces built through curves: how far each curve is from the surface,
or (:func:`iso_curve_deviations`, what the section and network surfaces report) from the
surface's iso-curve it is meant to lie on.

Points are taken on the curve by OCC (``Part.Edge.discretize`` or ``Part.BSplineCurve``
evaluation) and projected onto the Part surface (docs/methods.md#surface-sections): either
by OCC alone (``GeomAPI_ProjectPointOnSurf`` via ``Surface.parameter``; slow on large
surfaces, ~25 ms a point at 118 x 118 poles), or -- when the core surface is given -- from
the nearest point of a grid of the core surface, polished by Gauss-Newton steps on OCC's
own evaluation of the Part surface (``value``, ``getDN``; wrapping round a closed
direction) after vectorised Gauss-Newton steps on the core surface
(:func:`nurbs_wb.core.deviation.project_to_surface`) have brought it close.  Either way the
distance is OCC's; the core only supplies the starting point.
"""
import numpy as np
import Part

from nurbs_wb.core.deviation import project_to_surface, surface_evaluator
from nurbs_wb.core.scale import column_ranges
from nurbs_wb.fc.convert import curve_to_part, to_array

#: points per curve for the check
SAMPLES = 60
#: core grid (per direction) giving the starting points, and Gauss-Newton steps at most
GRID, ITERATIONS = 61, 30


def edge_samples(edge_or_curve, n=SAMPLES):
    """``n`` points along a ``Part.Edge``, a Part curve or a core curve (evaluated by OCC)."""
    if hasattr(edge_or_curve, "poles") and hasattr(edge_or_curve, "knots"):
        edge_or_curve = curve_to_part(edge_or_curve)
    if isinstance(edge_or_curve, Part.Shape):
        return to_array(edge_or_curve.discretize(Number=n))
    c = edge_or_curve
    u = np.linspace(c.FirstParameter, c.LastParameter, n)
    return to_array([c.value(float(x)) for x in u])


def distances_to_surface(surface, points, core=None):
    """Distance of each point to its projection on ``surface`` (a Part surface): OCC's
    projection, or with ``core`` (the core surface ``surface`` was made from) Gauss-Newton
    on OCC's evaluation from the nearest point of a core grid."""
    from FreeCAD import Vector
    P = np.asarray(points, dtype=float)
    out = np.empty(len(P))
    if core is None:
        for k, p in enumerate(P):
            v = Vector(*p)
            u, w = surface.parameter(v)
            out[k] = (surface.value(u, w) - v).Length
        return out
    (u0, u1), (v0, v1) = core.domain
    us, vs = np.linspace(u0, u1, GRID), np.linspace(v0, v1, GRID)
    G3 = core.evaluate_grid(us, vs)
    tol = 1e-9 * max(column_ranges(G3.reshape(-1, 3)).max(), 1e-300)
    closed = (np.abs(G3[0] - G3[-1]).max() <= tol, np.abs(G3[:, 0] - G3[:, -1]).max() <= tol)
    G = G3.reshape(-1, 3)
    idx = np.argmin((G * G).sum(axis=1)[None, :] - 2.0 * (P @ G.T), axis=1)   # nearest
    start_u, start_w = project_to_surface(surface_evaluator(core), core.domain, P,
                                          us[idx // GRID], vs[idx % GRID])[:2]

    def into(x, lo, hi, wrap):
        return lo + np.mod(x - lo, hi - lo) if wrap else min(max(x, lo), hi)
    for k, p in enumerate(P):
        u, w = float(start_u[k]), float(start_w[k])
        for _ in range(ITERATIONS):
            r = np.array(surface.value(u, w)) - p
            su, sv = np.array(surface.getDN(u, w, 1, 0)), np.array(surface.getDN(u, w, 0, 1))
            J = np.stack([su, sv], axis=1)
            try:
                du, dw = -np.linalg.solve(J.T @ J, J.T @ r)
            except np.linalg.LinAlgError:
                break
            u, w = into(u + du, u0, u1, closed[0]), into(w + dw, v0, v1, closed[1])
            if abs(du) + abs(dw) <= 1e-15 * (u1 - u0 + v1 - v0):
                break
        out[k] = np.linalg.norm(np.array(surface.value(u, w)) - p)
    return out


def curve_deviations(surface, curves, n=SAMPLES, core=None):
    """Largest distance of each curve (edges, Part or core curves) to ``surface``
    (:func:`distances_to_surface`; ``core``: the core surface, for fast projection)."""
    if isinstance(surface, Part.Shape):
        surface = surface.Faces[0].Surface
    samples = [edge_samples(c, n) for c in curves]
    if not samples:
        return np.zeros(0)
    d = distances_to_surface(surface, np.vstack(samples), core)    # one grid for all curves
    ends = np.cumsum([len(p) for p in samples])[:-1]
    return np.array([part.max() for part in np.split(d, ends)])


def iso_curve_deviations(surface, curves, params, fixed, n=SAMPLES):
    """Largest distance of each curve to the ``surface``'s iso-curve at its parameter:
    ``fixed`` ``"u"``: curve ``k`` lies on ``surface.uIso(params[k])`` (``u = params[k]``),
    ``"v"``: on ``surface.vIso(params[k])``.  OCC evaluates that iso-curve and projects the curve's ``n`` points onto
    it (``Part.Curve.parameter``: the nearest of its extrema), so a surface that folds back
    near a curve cannot be mistaken for a miss, as a projection onto the whole surface can
    (docs/methods.md#decision-iso-curve-check)."""
    from FreeCAD import Vector
    if isinstance(surface, Part.Shape):
        surface = surface.Faces[0].Surface
    out = []
    for curve, t in zip(curves, params):
        iso = surface.uIso(float(t)) if fixed == "u" else surface.vIso(float(t))
        d = 0.0
        for p in edge_samples(curve, n):
            v = Vector(*p)
            d = max(d, (iso.value(iso.parameter(v)) - v).Length)
        out.append(d)
    return np.array(out)


def size_of(curves):
    """Largest bounding-box extent of the curves' sample points (the scale of 'relative')."""
    P = np.vstack([edge_samples(c, 20) for c in curves])
    return float(column_ranges(P).max())

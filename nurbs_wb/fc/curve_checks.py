"""OCC checks of surfaces built through curves: how far each curve is from the surface.

Points are taken on the curve by OCC (``Part.Edge.discretize`` or ``Part.BSplineCurve``
evaluation) and projected onto the Part surface by OCC (``GeomAPI_ProjectPointOnSurf`` via
``Surface.parameter``), so the measure depends on neither our parameterisation nor our
evaluation (docs/methods.md#surface-sections).
"""
import numpy as np
import Part

from nurbs_wb.fc.convert import curve_to_part, to_array

#: points per curve for the check
SAMPLES = 60


def edge_samples(edge_or_curve, n=SAMPLES):
    """``n`` points along a ``Part.Edge``, a Part curve or a core curve (evaluated by OCC)."""
    if hasattr(edge_or_curve, "poles") and hasattr(edge_or_curve, "knots"):
        edge_or_curve = curve_to_part(edge_or_curve)
    if isinstance(edge_or_curve, Part.Shape):
        return to_array(edge_or_curve.discretize(Number=n))
    c = edge_or_curve
    u = np.linspace(c.FirstParameter, c.LastParameter, n)
    return to_array([c.value(float(x)) for x in u])


def distances_to_surface(surface, points):
    """Distance of each point to its OCC projection on ``surface`` (a Part surface)."""
    from FreeCAD import Vector
    out = np.empty(len(points))
    for k, p in enumerate(np.asarray(points, dtype=float)):
        v = Vector(*p)
        u, w = surface.parameter(v)
        out[k] = (surface.value(u, w) - v).Length
    return out


def curve_deviations(surface, curves, n=SAMPLES):
    """Largest distance of each curve (edges, Part or core curves) to ``surface``."""
    if isinstance(surface, Part.Shape):
        surface = surface.Faces[0].Surface
    return np.array([distances_to_surface(surface, edge_samples(c, n)).max() for c in curves])


def size_of(curves):
    """Largest bounding-box extent of the curves' sample points (the scale of 'relative')."""
    P = np.vstack([edge_samples(c, 20) for c in curves])
    return float(np.ptp(P, axis=0).max())

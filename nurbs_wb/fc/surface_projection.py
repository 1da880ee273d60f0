"""Points projected onto OCC surfaces, fast and to round-off (docs/methods.md#fill-neighbours).

``Surface.parameter`` is exact and quick on elementary surfaces but builds a sampling grid
on every call for B-spline surfaces (seconds on a 20 × 20 patch).  :class:`SurfaceProjector`
uses it for elementary surfaces only; on B-spline and Bézier surfaces it samples the
surface once on a grid (OCC ``value``), starts from the nearest grid point (or a given
guess) and refines with Gauss–Newton steps on OCC's first derivatives (``getDN``).
Everything is evaluated by OCC.
"""
import numpy as np

import FreeCAD

#: grid points per direction for the starting guess
GRID = 41
#: Gauss–Newton steps
STEPS = 8


def _vec(v):
    return np.array([v.x, v.y, v.z], dtype=float)


class SurfaceProjector:
    """Projection of points onto one (untrimmed) ``Part`` surface."""

    def __init__(self, surface):
        self.surface = surface
        self.spline = type(surface).__name__ in ("BSplineSurface", "BezierSurface")
        self.bounds = surface.bounds()
        self._grid = None

    def rough_distance(self, point):
        """Distance to the nearest point of the sampling grid (B-spline surfaces; for
        choosing among surfaces before projecting), or the exact one otherwise."""
        p = _vec(point) if isinstance(point, FreeCAD.Vector) else np.asarray(point, float)
        if not self.spline:
            return self.distance(p)
        self._start(p)
        return float(np.min(np.linalg.norm(self._grid[2] - p, axis=-1)))

    def _start(self, p):
        if self._grid is None:
            u0, u1, v0, v1 = self.bounds
            us, vs = np.linspace(u0, u1, GRID), np.linspace(v0, v1, GRID)
            pts = np.array([[_vec(self.surface.value(float(u), float(v))) for v in vs]
                            for u in us])
            self._grid = (us, vs, pts)
        us, vs, pts = self._grid
        i, j = np.unravel_index(np.argmin(np.linalg.norm(pts - p, axis=-1)), pts.shape[:2])
        return us[i], vs[j]

    def uv(self, point, guess=None):
        """Parameters of the foot point of ``point`` (Vector or 3-array)."""
        p = _vec(point) if isinstance(point, FreeCAD.Vector) else np.asarray(point, float)
        s = self.surface
        if not self.spline:
            return s.parameter(FreeCAD.Vector(*p))
        u, v = self._start(p) if guess is None else guess
        u0, u1, v0, v1 = self.bounds
        for _ in range(STEPS):
            r = _vec(s.value(u, v)) - p
            su, sv = _vec(s.getDN(u, v, 1, 0)), _vec(s.getDN(u, v, 0, 1))
            A = np.array([[su @ su, su @ sv], [su @ sv, sv @ sv]])
            try:
                du, dv = np.linalg.solve(A, -np.array([su @ r, sv @ r]))
            except np.linalg.LinAlgError:
                break
            u = float(min(max(u + du, u0), u1))
            v = float(min(max(v + dv, v0), v1))
            if abs(du) + abs(dv) < 1e-15 * (1 + abs(u) + abs(v)):
                break
        return u, v

    def distance(self, point, guess=None):
        u, v = self.uv(point, guess)
        p = _vec(point) if isinstance(point, FreeCAD.Vector) else np.asarray(point, float)
        return float(np.linalg.norm(_vec(self.surface.value(u, v)) - p))

    def normal(self, point, guess=None):
        """Unit normal at the foot point of ``point``."""
        u, v = self.uv(point, guess)
        return _vec(self.surface.normal(u, v))

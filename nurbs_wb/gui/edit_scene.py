"""The Coin side of the 3D edit mode: the view's projections and the session's nodes.

* :class:`ViewGeometry`: screen positions of model points and the pointer's line through a
  screen position, from FreeCAD's ``View3DInventor`` (``getPointOnScreen``, ``getPoint``,
  the camera), in Coin's pixel coordinates (origin bottom left), the ones its events carry.
* :class:`EditScene`: one ``SoSeparator`` added to the view's scene graph holding the
  preview (curve polylines, control polygon or net, curvature comb teeth and envelope) and,
  in an ``SoAnnotation`` drawn over everything, the handles: markers (``SoMarkerSet``, so
  they keep their size on screen) for the data points, the selected ones, and the tangent or
  twist handles with their lines.  Every update replaces the coordinates of one node, from
  single-precision numpy arrays through fields looked up once (a Python list per update, or
  a field lookup per access, would cost more than the rebuild itself).
"""
import numpy as np

from nurbs_wb.gui.vp_base import markers_switch, polyline_switch, show

#: colours of the edit mode
PREVIEW_RGB = (0.05, 0.15, 0.55)
FAILED_RGB = (0.85, 0.05, 0.05)
POLYGON_RGB = (0.9, 0.35, 0.0)
TEETH_RGB = (0.35, 0.55, 1.0)
ENVELOPE_RGB = (0.9, 0.1, 0.1)
HANDLE_RGB = (0.1, 0.2, 0.9)
SELECTED_RGB = (1.0, 0.8, 0.0)
VECTOR_RGB = (0.0, 0.6, 0.2)


class ViewGeometry:
    """Projections of one 3D view (``FreeCADGui.ActiveDocument.ActiveView``)."""

    def __init__(self, view):
        self.view = view

    def screen(self, points):
        """``(K, 2)`` Coin pixel positions of model points ``(K, 3)``."""
        import FreeCAD
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        return np.array([self.view.getPointOnScreen(FreeCAD.Vector(*p)) for p in pts],
                        dtype=float).reshape(-1, 2)

    def view_direction(self):
        d = self.view.getViewDirection()
        return np.array([d.x, d.y, d.z])

    def ray(self, position):
        """``(origin, unit direction)`` of the pointer's line at a Coin pixel position."""
        x, y = (int(round(c)) for c in position)
        p = self.view.getPoint(x, y)
        on_plane = np.array([p.x, p.y, p.z])
        if self.view.getCameraType() == "Perspective":
            eye = np.array(self.view.getCameraNode().position.getValue().getValue())
            d = on_plane - eye
            return eye, d / np.linalg.norm(d)
        return on_plane, self.view_direction()

    def pixel_size(self, at):
        """Model length of one pixel near the model point ``at`` (for screen radii)."""
        a = self.screen([at])[0]
        o, d = self.ray(a)
        o2, _ = self.ray(a + np.array([50.0, 0.0]))
        return float(np.linalg.norm((o2 - o) - np.dot(o2 - o, d) * d)) / 50.0


class _Points:
    """The ``point`` field of an ``SoCoordinate3`` (and the ``numVertices`` of its
    ``SoLineSet``), filled from arrays."""

    def __init__(self, coords, lines=None):
        self.points = coords.point
        self.counts = None if lines is None else lines.numVertices

    def set(self, xyz, counts=None):
        xyz = np.ascontiguousarray(np.asarray(xyz, dtype=np.float32).reshape(-1, 3))
        if len(xyz):
            self.points.setValues(0, len(xyz), xyz)
        self.points.setNum(len(xyz))
        if self.counts is not None:
            c = np.ascontiguousarray(np.asarray(counts if len(xyz) else [], dtype=np.int32))
            if len(c):
                self.counts.setValues(0, len(c), c)
            self.counts.setNum(len(c))


class EditScene:
    """The nodes of one edit session (see the module docstring)."""

    def __init__(self, scene_graph):
        from pivy import coin
        self.graph = scene_graph
        self.root = coin.SoSeparator()
        self.switches = []

        def lines(rgb, **style):
            switch, coords, lineset = polyline_switch(coin, rgb, **style)
            self.switches.append(switch)
            return switch, _Points(coords, lineset)

        def markers(rgb, kind):
            switch, coords = markers_switch(coin, rgb, kind)
            self.switches.append(switch)
            return switch, _Points(coords)

        self.curves_switch, self.curves = lines(PREVIEW_RGB, line_width=2.5)
        self.curves_rgb = self.curves_switch.getChild(0).getChild(0).rgb
        self.polygon_switch, self.polygon = lines(POLYGON_RGB, line_width=1.0, pattern=0xF0F0,
                                                  marker="SQUARE_FILLED_5_5")
        self.teeth_switch, self.teeth = lines(TEETH_RGB, line_width=1.0)
        self.envelope_switch, self.envelope = lines(ENVELOPE_RGB, line_width=1.0)
        for switch in self.switches:
            self.root.addChild(switch)
        top = coin.SoAnnotation()
        first_top = len(self.switches)
        self.vectors_switch, self.vectors = lines(VECTOR_RGB, line_width=2.0)
        self.tips_switch, self.tips = markers(VECTOR_RGB, "DIAMOND_FILLED_9_9")
        self.handles_switch, self.handle_points = markers(HANDLE_RGB, "CIRCLE_FILLED_9_9")
        self.selected_switch, self.selected_points = markers(SELECTED_RGB, "CIRCLE_FILLED_9_9")
        for switch in self.switches[first_top:]:
            top.addChild(switch)
        self.root.addChild(top)
        for switch in self.switches:
            show(switch, True)
        self._failed = None
        self.graph.addChild(self.root)

    def remove(self):
        if self.root is not None and self.graph.findChild(self.root) >= 0:
            self.graph.removeChild(self.root)
        self.root = None

    # -- updates ------------------------------------------------------------------------
    def set_curves(self, polylines, failed=False):
        """The preview curves: ``(M, 3)`` polylines, or one ``(K, M, 3)`` array of K of
        them; red when the rebuild failed (the last good ones are shown)."""
        self.curves.set(*_stacked(polylines))
        if failed != self._failed:
            self.curves_rgb.setValue(*(FAILED_RGB if failed else PREVIEW_RGB))
            self._failed = failed

    def set_polygon(self, polylines):
        self.polygon.set(*_stacked(polylines))

    def set_comb(self, points, tips, counts, stride=1):
        """Comb teeth (point -> tip, every ``stride``-th sample) and the envelope (the tips
        of each combed curve: ``counts`` samples each, stacked)."""
        p, t = np.asarray(points).reshape(-1, 3), np.asarray(tips).reshape(-1, 3)
        teeth = np.empty((2 * len(p[::stride]), 3))
        teeth[0::2], teeth[1::2] = p[::stride], t[::stride]
        self.teeth.set(teeth, np.full(len(teeth) // 2, 2))
        self.envelope.set(t, [int(n) for n in counts if n > 0])

    def set_handles(self, points, selected=()):
        pts = np.asarray(points, dtype=float).reshape(-1, 3)
        self.handle_points.set(pts)
        self.selected_points.set(pts[[k for k in selected if 0 <= k < len(pts)]])

    def set_vectors(self, bases, tips):
        """Tangent or twist handles: a line from each base to its tip, a marker at the tip."""
        b, t = np.asarray(bases).reshape(-1, 3), np.asarray(tips).reshape(-1, 3)
        lines = np.empty((2 * len(b), 3))
        lines[0::2], lines[1::2] = b, t
        self.vectors.set(lines, np.full(len(b), 2))
        self.tips.set(t)

    def show_comb(self, visible):
        if visible != getattr(self, "_comb_shown", None):
            show(self.teeth_switch, visible)
            show(self.envelope_switch, visible)
            self._comb_shown = visible

    def show_polygon(self, visible):
        show(self.polygon_switch, visible)


def _stacked(polylines):
    """``(xyz (N, 3), counts)`` of several polylines for one ``SoLineSet``."""
    if isinstance(polylines, np.ndarray) and polylines.ndim == 3:
        k, m = polylines.shape[:2]
        return polylines.reshape(-1, 3), np.full(k, m) if m > 1 else []
    lines = [np.asarray(p, dtype=float).reshape(-1, 3) for p in polylines]
    lines = [p for p in lines if len(p) > 1]
    if not lines:
        return np.zeros((0, 3)), []
    return np.vstack(lines), [len(p) for p in lines]

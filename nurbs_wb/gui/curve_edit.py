"""Edit mode of an interpolated curve in the 3D view (docs/methods.md#editing): data-point
handles dragged in a plane (sketch points through the sketch's solver), the curve, its
control polygon and its curvature comb rebuilt for every step; a point typed in the panel,
inserted where the curve is clicked or deleted from its handle's menu.
"""
import time

import numpy as np

from nurbs_wb.core import editing as ed
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.gui.edit_session import (COMB_FRACTION, MAX_SAMPLES, MAX_TEETH, PICK_RADIUS,
                                       SAMPLES_PER_SPAN, EditSession, Handle)


class CurveEditSession(EditSession):
    """Edit mode of an interpolated curve: data-point handles, insert, delete."""

    noun = "point"

    def __init__(self, obj, **kw):
        super().__init__(obj, **kw)
        from nurbs_wb.fc.edit_sources import curve_edit_source
        self.source = curve_edit_source(obj, editable_points(obj))
        if self.source.kind == "sketch":
            self.plane_mode = "sketch"
        self.points = np.zeros((0, 3))
        self.work = None
        self.curve = None
        self.comb_scale = None

    # -- data ---------------------------------------------------------------------------------
    def refresh(self):
        from nurbs_wb.fc.edit_sources import curve_edit_source
        self.points = editable_points(self.obj)
        self.source = curve_edit_source(self.obj, self.points)
        self.work = self.points.copy()
        self.comb_scale = None
        t0 = time.perf_counter()
        self.rebuild_preview()
        self.rebuild_time = time.perf_counter() - t0

    def sketch_normal(self, handle):
        from nurbs_wb.fc.edit_sources import sketch_normal
        sketch = self.source.sketch_of(handle.key) if handle.kind == "point" else None
        return None if sketch is None else sketch_normal(sketch)

    def _build(self, points):
        from nurbs_wb.core.interpolate import interpolate_curve
        from nurbs_wb.features.interpolated_curve import method_keywords
        return interpolate_curve(points, **method_keywords(self.obj, points))

    def rebuild_preview(self):
        from nurbs_wb.fc.comb_data import curve_comb, scale_for_size
        pts = self.work
        failed = False
        try:
            self.curve, self.record = self._build(pts)
            self.error = ""
        except NurbsError as exc:
            self.error, failed = str(exc), True
        self._handles = None
        if self.scene is None:
            return
        if self.curve is not None:
            u = ed.span_samples(self.curve.span_parameters(), SAMPLES_PER_SPAN, MAX_SAMPLES)
            comb = curve_comb(self.curve, u, 1.0)
            if self.comb_scale is None:
                size = float(np.linalg.norm(np.ptp(pts, axis=0))) if len(pts) else 1.0
                self.comb_scale = scale_for_size(size, comb, COMB_FRACTION)
            tips = comb.points - self.comb_scale * (comb.points - comb.tips)
            self.scene.set_curves([comb.points], failed)
            self.scene.set_comb(comb.points, tips, [len(tips)],
                                stride=max(1, int(np.ceil(len(u) / MAX_TEETH))))
            poles = self.curve.poles
            if self.curve.periodic or (self.record is not None and self.record.closed):
                poles = np.vstack([poles, poles[:1]])
            self.scene.set_polygon([poles])
        self.scene.show_comb(self.show_comb)
        self.show_handles()

    def show_handles(self):
        self._handles = None
        if self.scene is None:
            return
        sel = [self.selected[1]] if self.selected and self.selected[0] == "point" else []
        self.scene.set_handles(self.work, sel)
        self._handles = None

    def make_handles(self):
        return [Handle("point", k, p) for k, p in enumerate(self.work)]

    # -- a drag -------------------------------------------------------------------------------
    def begin(self, handle):
        if self.source.kind == "embed":
            if not self._embedding_allowed(self.source.reason):
                return False
            self._embed()
        self.work = self.points.copy()
        return True

    def _embed(self):
        from nurbs_wb.fc.edit_sources import EditSource, embed_curve_points
        embed_curve_points(self.obj, self.points)
        self.source = EditSource("typed")

    def drag_to(self, handle, target):
        from nurbs_wb.fc.edit_sources import move_sketch_point, read_sketch_points
        k = handle.key
        if self.source.kind == "sketch":
            reached = move_sketch_point(self.source.refs[k], target)
            self.work = read_sketch_points(self.source)
            return reached
        self.work = ed.moved_point(self.work, k, target)
        return self.work[k]

    def write(self):
        from nurbs_wb.fc.edit_sources import set_typed_points
        if self.source.kind == "typed":
            set_typed_points(self.obj, self.work)

    # -- edits of one step -------------------------------------------------------------------
    def set_position(self, index, position):
        """Move data point ``index`` to the model ``position`` (typed in the panel): one
        undo step; returns where it went (a sketch's constraints may stop it)."""
        from nurbs_wb.fc.edit_sources import move_sketch_point, set_typed_points
        reached = []

        def change():
            if self.source.kind == "sketch":
                reached.append(move_sketch_point(self.source.refs[index], position))
                return True
            if self.source.kind == "embed":
                if not self._embedding_allowed(self.source.reason):
                    return False
                self._embed()
            new = ed.moved_point(self.points, index, position)
            set_typed_points(self.obj, new)
            reached.append(new[index])
        self.selected = ("point", index)
        return reached[0] if self.edit("Move point", change) else None

    def _typed_change(self, new_points, why):
        from nurbs_wb.fc.edit_sources import set_typed_points

        def change():
            if self.source.kind != "typed":
                reason = self.source.reason or why
                if not self._embedding_allowed(reason):
                    return False
                self._embed()
            set_typed_points(self.obj, new_points)
        return change

    def min_points(self):
        closed, constrained = bool(self.obj.Closed), bool(self.obj.Constrained)
        return 2 if constrained and not closed else int(self.obj.Degree) + 1

    def insert_at(self, u):
        """Insert a data point at curve parameter ``u`` (one undo step); returns its index."""
        if self.curve is None:
            raise InputError("the curve has no valid preview to insert on")
        new, k = ed.inserted_point(self.points, list(self.obj.DataParameters), u,
                                   self.curve.evaluate(float(u)), bool(self.obj.Closed))
        self.selected = ("point", k)
        ok = self.edit("Insert point",
                       self._typed_change(new, "a point cannot be inserted into the sketch's "
                                               "geometry order"))
        return k if ok else None

    def delete(self, index):
        """Delete data point ``index`` (one undo step)."""
        new = ed.deleted_point(self.points, index, self.min_points())
        self.selected = None
        return self.edit("Delete point",
                         self._typed_change(new, "a point cannot be deleted from the sketch "
                                                 "here"))

    def parameter_at(self, position):
        """Curve parameter under the pixel ``position`` within :data:`PICK_RADIUS`, or None."""
        if self.curve is None:
            return None
        origin, direction = self.geometry.ray(position)
        u, dist = ed.parameter_near_ray(self.curve, origin, direction)
        px = self.geometry.pixel_size(self.curve.evaluate(u))
        return u if dist <= PICK_RADIUS * px else None

    def context_actions(self, position):
        h = self.pick(position)
        if h is not None:
            self.selected = (h.kind, h.key)
            self.show_handles()
            return [("Delete point %d" % (h.key + 1), lambda: self.delete(h.key))]
        u = self.parameter_at(position)
        if u is not None:
            return [("Insert a point here", lambda: self.insert_at(u))]
        return []


def editable_points(obj):
    """(N, 3) data points of the curve as its source gives them now (those of the last good
    build, ``DataPoints``, when the source cannot be read); a closed curve's closing repeat
    of the first point is left out, as the build leaves it out."""
    from nurbs_wb.fc.convert import to_array
    from nurbs_wb.fc.points import COINCIDENT
    from nurbs_wb.features.interpolated_curve import source_points
    try:
        pts = np.asarray(source_points(obj), dtype=float)
    except NurbsError:
        pts = to_array(obj.DataPoints)
    if obj.Closed and len(pts) > 2 and np.linalg.norm(pts[-1] - pts[0]) <= COINCIDENT:
        pts = pts[:-1]
    return pts

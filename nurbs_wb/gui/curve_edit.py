"""Edit mode of an interpolated curve in the 3D view (docs/methods.md#editing): data-point
handles dragged in a plane (sketch points through the sketch's solver), the curve, its
control polygon and its curvature comb rebuilt for every step; a point typed in the panel,
inserted where the curve is clicked or deleted from its handle's menu.

Tangent handles: the selected point and every point whose tangent is given show a handle
``C'(s_k) * mean interval / 3`` (docs/methods.md#decision-handle-scales).  Dragging its tip
sets the direction and the derivative magnitude there and makes the tangent given (a point
constraint; an open curve's end: a typed end tangent with Custom end magnitudes); the
handle's menu estimates it again.
"""
import time

import numpy as np

from nurbs_wb.core import editing as ed
from nurbs_wb.core.scale import box_diagonal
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
        self.curve = self.record = None
        self.built = None               # the points the preview was built through
        self.comb_scale = None
        self.tangent = None             # (index, unit tangent, magnitude) while dragged

    # -- data ---------------------------------------------------------------------------------
    def refresh(self):
        from nurbs_wb.fc.edit_sources import curve_edit_source
        self.points = editable_points(self.obj)
        self.source = curve_edit_source(self.obj, self.points)
        self.work = self.points.copy()
        self.comb_scale = None
        t0 = time.perf_counter()
        self.rebuild_preview()
        self.note_rebuild(time.perf_counter() - t0)

    def sketch_normal(self, handle):
        from nurbs_wb.fc.edit_sources import sketch_normal
        sketch = self.source.sketch_of(handle.key)
        return None if sketch is None else sketch_normal(sketch)

    def _build(self, points):
        """The core curve through ``points`` with the object's methods and conditions (and
        the tangent being dragged); the points it passes (an end matched to an edge moves
        onto it) are kept in ``built``."""
        from nurbs_wb.core.interpolate import interpolate_curve
        from nurbs_wb.core.point_numbers import numbered_as_given
        from nurbs_wb.features.interpolated_curve import interpolation_inputs
        pts, kw, _, _, numbering = interpolation_inputs(self.obj, points)
        if self.tangent is not None:
            k, t, tau = self.tangent
            if numbering is not None:               # repeated points dropped as the object does
                k = numbering.kept_number(k + 1) - 1
            other = None
            if self.record is not None and not kw.get("closed"):
                other = self.record.tau1 if k == 0 else self.record.tau0
            kw = ed.keywords_with_tangent(kw, k, len(pts), t, tau, other)
        with numbered_as_given(numbering):
            curve, record = interpolate_curve(pts, **kw)
        self.built = pts
        return curve, record

    def rebuild_preview(self):
        from nurbs_wb.fc.comb_data import curve_comb, edit_comb_scale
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
            size = box_diagonal(pts) if len(pts) else 1.0
            self.comb_scale = edit_comb_scale(self.comb_scale, size, comb, COMB_FRACTION)
            tips = comb.points - (self.comb_scale or 1.0) * (comb.points - comb.tips)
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
        sel = [self.selected[1]] if self.selected and self.selected[0] in ("point", "tangent") \
            else []
        self.scene.set_handles(self.work, sel)
        bases, tips = self.tangent_vectors()
        self.scene.set_vectors(bases, tips)

    def make_handles(self):
        handles = [Handle("point", k, p) for k, p in enumerate(self.work)]
        return handles + [Handle("tangent", k, tip)
                          for k, tip in zip(self.tangent_indices(), self.tangent_vectors()[1])]

    # -- tangent handles ------------------------------------------------------------------
    def tangent_indices(self):
        """Data points showing a tangent handle: those with a given tangent, the selected
        one and the one being dragged."""
        from nurbs_wb.fc.edit_sources import given_tangents
        n = len(self.work)
        shown = set(given_tangents(self.obj, n))
        if self.selected and self.selected[0] in ("point", "tangent"):
            shown.add(self.selected[1])
        if self.tangent is not None:
            shown.add(self.tangent[0])
        return sorted(k for k in shown if 0 <= k < n)

    def parameter_of(self, index):
        """Curve parameter of data point ``index`` in the preview (the record's parameters
        start at the seam of a closed curve)."""
        s = self.record.parameters
        seam = int(getattr(self.record, "seam", 0) or 0)
        return float(s[(index - seam) % (len(s) - 1 if self.record.closed else len(s))])

    def tangent_vectors(self):
        """``(bases, tips)`` of the tangent handles (:func:`tangent_indices`)."""
        if self.curve is None or self.record is None or self.built is None \
                or len(self.built) != len(self.work):
            return np.zeros((0, 3)), np.zeros((0, 3))
        ks = self.tangent_indices()
        s = self.record.parameters
        u = np.array([self.parameter_of(k) for k in ks])
        bases = self.built[ks] if ks else np.zeros((0, 3))
        if not ks:
            return bases, bases
        d = self.curve.derivative(u)
        return bases, bases + np.array([ed.tangent_handle(x, s) for x in d])

    # -- a drag -------------------------------------------------------------------------------
    def begin(self, handle):
        if handle.kind == "tangent":       # tangents live in the curve object itself
            self.tangent = None
            self.selected = ("point", handle.key)
            return self.record is not None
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
        if handle.kind == "tangent":
            base = self.built[k]
            t, tau = ed.derivative_from_handle(np.asarray(target) - base,
                                               self.record.parameters)
            self.tangent = (k, t, tau)
            return np.asarray(target, dtype=float)
        if self.source.kind == "sketch":
            reached = move_sketch_point(self.source.refs[k], target)
            self.work = read_sketch_points(self.source)
            return reached
        self.work = ed.moved_point(self.work, k, target)
        return self.work[k]

    def transaction_name(self, handle):
        return "Set tangent" if handle.kind == "tangent" else "Move point"

    def changed(self):
        return self.tangent is not None or not np.array_equal(self.work, self.points)

    def write(self):
        from nurbs_wb.fc.edit_sources import set_point_tangent, set_typed_points
        if self.tangent is not None:
            k, t, tau = self.tangent
            self.tangent = None
            set_point_tangent(self.obj, k, len(self.work), t, tau)
        elif self.source.kind == "typed":
            set_typed_points(self.obj, self.work)

    def abort(self):
        self.tangent = None
        return super().abort()

    def estimate_tangent(self, index):
        """The tangent at data point ``index`` is estimated again (one undo step)."""
        from nurbs_wb.fc.edit_sources import clear_point_tangent
        return self.edit("Estimate tangent",
                         lambda: clear_point_tangent(self.obj, index, len(self.points)))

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
        from nurbs_wb.fc.edit_sources import given_tangents
        h = self.pick(position)
        if h is not None:
            self.selected = ("point", h.key)
            self.show_handles()
            actions = [("Delete point %d" % (h.key + 1), lambda: self.delete(h.key))]
            if h.key in given_tangents(self.obj, len(self.points)):
                actions.append(("Estimate the tangent at point %d again" % (h.key + 1),
                                lambda: self.estimate_tangent(h.key)))
            return actions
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

"""Edit mode of an interpolated surface in the 3D view (docs/methods.md#editing): grid-point
handles that move a point, its row or its column; with Twist = given, the four corner twists
as handles (docs/methods.md#decision-handle-scales).  For every step the surface is rebuilt
from the core and the preview shows the iso-curves through the data rows and columns, the
control net and the curvature combs of the dragged point's row and column.
"""
import time

import numpy as np

from nurbs_wb.core import editing as ed
from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.core.twist import CORNERS
from nurbs_wb.errors import NurbsError
from nurbs_wb.gui.edit_session import COMB_FRACTION, EditSession, Handle

#: iso-curve samples per knot span, and per iso-curve at most
SAMPLES_PER_SPAN, MAX_SAMPLES = 6, 400


class SurfaceEditSession(EditSession):
    """Edit mode of an interpolated surface (see the module docstring)."""

    noun = "grid point"

    def __init__(self, obj, **kw):
        super().__init__(obj, **kw)
        self.selection = "point"          # what a grid handle moves (core.editing.SELECTIONS)
        self.drag_twists = False          # presses grab the twist handles, not grid points
        self.grid = self.work = None
        self.twists = self.work_twists = None
        self.surface = self.record = None
        self.comb_scale = None
        self._drag_start = None

    # -- data ---------------------------------------------------------------------------------
    def refresh(self):
        from nurbs_wb.fc.convert import to_array
        from nurbs_wb.fc.edit_sources import surface_edit_source
        obj = self.obj
        self.source = surface_edit_source(obj)
        R, C = int(obj.Rows), int(obj.Columns)
        self.grid = to_array(obj.GridPoints).reshape(R, C, 3)
        self.work = self.grid.copy()
        self.twists = (to_array(obj.GivenTwists).reshape(-1, 3)
                       if self.twists_editable() else None)
        self.work_twists = None if self.twists is None else self.twists.copy()
        self.comb_scale = None
        t0 = time.perf_counter()
        self.rebuild_preview()
        self.note_rebuild(time.perf_counter() - t0)

    def twists_editable(self):
        """True when the corner twists are handles (Twist = given, constrained)."""
        obj = self.obj
        return (str(obj.Twist) == "given" and bool(obj.Constrained)
                and len(obj.GivenTwists) == 4)

    def _build(self):
        from nurbs_wb.core.surface_interpolate import interpolate_surface
        from nurbs_wb.features.interpolated_surface import method_keywords
        kw = method_keywords(self.obj)
        if self.work_twists is not None:
            kw["twists"] = self.work_twists
        return interpolate_surface(self.work, **kw)

    def rebuild_preview(self):
        failed = False
        try:
            self.surface, self.record = self._build()
            self.error = ""
        except NurbsError as exc:
            self.error, failed = str(exc), True
        if self.scene is not None and self.surface is not None:
            self._show_surface(failed)
        self.show_handles()

    def _iso_samples(self, knots):
        return ed.span_samples(np.unique(knots), SAMPLES_PER_SPAN, MAX_SAMPLES)

    def _show_surface(self, failed):
        from nurbs_wb.fc.comb_data import combine, comb_from_derivatives, edit_comb_scale
        surf, rec = self.surface, self.record
        s, t = np.asarray(rec.parameters_u), np.asarray(rec.parameters_v)
        fu, fv = self._iso_samples(surf.knots_u), self._iso_samples(surf.knots_v)
        i, j = self._comb_lines()
        rows, cols, rj, cj = ed.surface_preview(surf, s, t, fu, fv, i, j)
        self.scene.set_curves(list(rows) + list(cols), failed)
        poles = surf.poles
        self.scene.set_polygon(list(poles) + list(poles.transpose(1, 0, 2)))
        # the combs of the row u = s_i (along v) and the column v = t_j (along u)
        comb = combine([comb_from_derivatives(rj[0], rj[1], rj[2], 1.0),
                        comb_from_derivatives(cj[0], cj[1], cj[2], 1.0)])
        size = box_diagonal(self.work.reshape(-1, 3))
        self.comb_scale = edit_comb_scale(self.comb_scale, size, comb, COMB_FRACTION)
        tips = comb.points - (self.comb_scale or 1.0) * (comb.points - comb.tips)
        self.scene.set_comb(comb.points, tips, comb.counts, stride=2)
        self.scene.show_comb(self.show_comb)

    def _comb_lines(self):
        """Row and column whose iso-curves are combed: the selected grid point's (or the
        middle ones)."""
        R, C = self.work.shape[:2]
        if self.selected and self.selected[0] == "grid":
            return self.selected[1]
        return R // 2, C // 2

    def _corners(self):
        R, C = self.work.shape[:2]
        return [self.work[a * (R - 1), b * (C - 1)] for a, b in CORNERS]

    def twist_tips(self):
        """Model positions of the twist handles' tips (empty when twists are not edited)."""
        if self.work_twists is None or self.record is None:
            return np.zeros((0, 3))
        s, t = self.record.parameters_u, self.record.parameters_v
        return np.array([q + ed.twist_handle(tw, s, t)
                         for q, tw in zip(self._corners(), self.work_twists)])

    def make_handles(self):
        C = self.work.shape[1]
        grid = [Handle("grid", (k // C, k % C), p)
                for k, p in enumerate(self.work.reshape(-1, 3))]
        return grid + [Handle("twist", c, p) for c, p in enumerate(self.twist_tips())]

    def show_handles(self):
        self._handles = None
        if self.scene is None:
            return
        R, C = self.work.shape[:2]
        flat = self.work.reshape(-1, 3)
        tips = self.twist_tips()
        sel = []
        if self.selected and self.selected[0] == "grid":
            i, j = self.selected[1]
            sel = [a * C + b for a, b in ed.grid_selection((R, C), i, j, self.selection)]
        self.scene.set_handles(flat, sel)
        self.scene.set_vectors(self._corners() if len(tips) else np.zeros((0, 3)), tips)

    # -- a drag -------------------------------------------------------------------------------
    def begin(self, handle):
        if handle.kind == "grid" and self.source.kind == "embed":
            if not self._embedding_allowed(self.source.reason):
                return False
            self._embed()
        self.work = self.grid.copy()
        self.work_twists = None if self.twists is None else self.twists.copy()
        self._drag_start = np.array(handle.position, dtype=float)
        return True

    def _embed(self):
        from nurbs_wb.fc.edit_sources import EditSource, embed_surface_grid
        embed_surface_grid(self.obj)
        self.source = EditSource("typed")

    def drag_to(self, handle, target):
        target = np.asarray(target, dtype=float)
        if handle.kind == "twist":
            s, t = self.record.parameters_u, self.record.parameters_v
            corner = self._corners()[handle.key]
            self.work_twists = self.twists.copy()
            self.work_twists[handle.key] = ed.twist_from_handle(target - corner, s, t)
            return target
        i, j = handle.key
        sel = ed.grid_selection(self.grid.shape, i, j, self.selection)
        self.work = ed.moved_grid(self.grid, sel, target - self._drag_start)
        return self.work[i, j]

    def transaction_name(self, handle):
        return "Move twist" if handle.kind == "twist" else "Move grid point"

    def changed(self):
        return not np.array_equal(self.work, self.grid) or (
            self.work_twists is not None and not np.array_equal(self.work_twists, self.twists))

    def write(self):
        from nurbs_wb.fc.convert import to_vectors
        from nurbs_wb.fc.edit_sources import set_typed_grid
        if not np.array_equal(self.work, self.grid):
            set_typed_grid(self.obj, self.work)
        if self.work_twists is not None and not np.array_equal(self.work_twists, self.twists):
            self.obj.GivenTwists = to_vectors(self.work_twists)

    # -- edits of one step ----------------------------------------------------------------
    def set_position(self, key, position):
        """Move grid point ``key`` = (i, j) (and, with a row/column selection, its row or
        column by the same displacement) to ``position``: one undo step."""
        from nurbs_wb.fc.edit_sources import set_typed_grid
        i, j = key
        delta = np.asarray(position, dtype=float) - self.grid[i, j]
        new = ed.moved_grid(self.grid, ed.grid_selection(self.grid.shape, i, j,
                                                         self.selection), delta)

        def change():
            if self.source.kind == "embed":
                if not self._embedding_allowed(self.source.reason):
                    return False
                self._embed()
            set_typed_grid(self.obj, new)
        self.selected = ("grid", (i, j))
        return self.edit("Move grid point", change)

    def use_given_twists(self):
        """Twist becomes given (starting from the twists in use): one undo step."""
        if self.twists_editable():
            return True

        def change():
            if not self.obj.Constrained:
                from nurbs_wb.errors import InputError
                raise InputError("an unconstrained surface has no corner twists: turn "
                                 "Constrained on")
            self.obj.Twist = "given"
        return self.edit("Edit corner twists", change)

    def pick_kinds(self):
        """Twist handles start at their corner grid point (a small twist has a short
        handle), so a press grabs either kind, as the panel says."""
        return ("twist",) if self.drag_twists and self.twists is not None else ("grid",)

    def context_actions(self, position):
        h = self.pick(position, kinds=("grid",))
        if h is None:
            return []
        actions = []
        for mode in ed.SELECTIONS:
            if mode != self.selection:
                actions.append(("Drag moves the %s" % mode,
                                lambda m=mode: self._set_selection(m)))
        return actions

    def _set_selection(self, mode):
        self.selection = mode
        self.show_handles()

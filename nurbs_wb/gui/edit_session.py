"""The edit mode of interpolated curves and surfaces in the 3D view (docs/methods.md#editing).

An :class:`EditSession` shows the object's data points as handles that keep their size on
screen, and rebuilds a preview from the core for every pointer move while a handle is
dragged (curve, control polygon and curvature comb; surfaces: the iso-curves through the
data, the control net and the combs of the dragged point's row and column).  The object's
own display is hidden while the session runs (the preview is drawn instead) and comes back
when it stops.  What a move means is :mod:`nurbs_wb.core.editing`; where it is written,
:mod:`nurbs_wb.fc.edit_sources`.

Events come from Coin callbacks on the view (:meth:`EditSession.press`, ``move``,
``release``; the same methods are the API scripts and tests drive, with Coin pixel
positions); Esc during a drag (an application-wide key filter, so FreeCAD does not also
leave the edit) puts everything back.  Right-click gives the handle's (or the curve's)
context menu (:meth:`EditSession.context_actions`).

Undo: each drag, typed position, insertion or deletion is one transaction (whatever was
pending before is committed first); ``after_edit`` (the panel) is told after each.  A drag
step whose rebuild takes more than :data:`STEP_BUDGET` seconds (median of the drag's steps
so far) switches the rest of the drag to moving the handles only; the preview is then built
on release.  A drag that changed nothing (a fixed sketch point) leaves no undo step.
"""
import time
import weakref
from dataclasses import dataclass

import numpy as np

from nurbs_wb.core import editing as ed
from nurbs_wb.errors import InputError, NurbsError

#: px: a press this close to a handle grabs it; the pointer this close to a vertex snaps
PICK_RADIUS = 10.0
SNAP_RADIUS = 10.0
#: s: the per-step rebuild budget of live previews (30 steps a second)
STEP_BUDGET = 0.033
#: preview rebuild times kept for the median that decides live previews
REBUILDS_KEPT = 5
#: vertices of other shapes offered for snapping (the first ones found)
MAX_SNAP_VERTICES = 20000
#: curve preview samples per knot span, and in all
SAMPLES_PER_SPAN, MAX_SAMPLES = 12, 1200
#: teeth drawn at most (the envelope uses every sample)
MAX_TEETH = 600
#: the longest comb tooth, as a fraction of the data's size
COMB_FRACTION = 0.15

_SESSIONS = []


def live_sessions(obj=None):
    """The running sessions (of ``obj``)."""
    out = [r() for r in _SESSIONS]
    return [s for s in out if s is not None and s.active and (obj is None or s.obj is obj)]


def object_changed(obj):
    """Refresh the sessions of ``obj`` after a recompute outside a drag (view providers
    call this from ``updateData``)."""
    for session in live_sessions(obj):
        if session.drag is None and not session.writing:
            session.refresh()


def stop_sessions(obj=None):
    for session in live_sessions(obj):
        session.stop()


def ask_to_embed(obj, reason):
    """Ask once whether the object may switch to embedded points (True = yes)."""
    from PySide import QtGui
    answer = QtGui.QMessageBox.question(
        None, "Edit in the 3D view",
        "%s: %s.\n\nCopy the points into %s (embedded points) "
        "and edit them here? The link to the source is dropped (Undo brings it back)."
        % (obj.Label, reason, obj.Label), QtGui.QMessageBox.Yes | QtGui.QMessageBox.No)
    return answer == QtGui.QMessageBox.Yes


@dataclass
class Handle:
    """One handle: ``kind`` (``point``, ``grid``, ``twist``), ``key`` (point index, (i, j),
    corner index) and its model position."""
    kind: str
    key: object
    position: np.ndarray


class Drag:
    """A drag in progress: the handle, its plane, the pointer's start on the plane, the
    snap targets, whether the preview is rebuilt live and the step times."""

    def __init__(self, handle, plane, start_hit, snap_xy, snap_xyz, live):
        self.handle, self.plane, self.start_hit = handle, plane, start_hit
        self.snap_xy, self.snap_xyz, self.live = snap_xy, snap_xyz, live
        self.target = np.array(handle.position, dtype=float)
        self.times = []                 # s per step, wall clock
        self.cpu_times = []             # s per step, this process's CPU (load-independent)
        self.forced = False
        self.pixels = []                # pointer positions (press first), Coin pixels


class _EscapeFilter:
    """Application-wide key filter while dragging: Esc aborts the drag, and neither its
    press nor its release reaches FreeCAD (which would leave the edit)."""

    def __init__(self, session):
        from PySide import QtCore, QtGui
        state = self

        class Filter(QtCore.QObject):
            def eventFilter(inner, watched, event):         # noqa: N805
                kind = event.type()
                if kind not in (QtCore.QEvent.KeyPress, QtCore.QEvent.KeyRelease,
                                QtCore.QEvent.ShortcutOverride) \
                        or event.key() != QtCore.Qt.Key_Escape:
                    return False
                if kind == QtCore.QEvent.KeyPress and session.drag is not None:
                    state.swallow_release = True
                    session.abort()
                    return True
                if kind == QtCore.QEvent.KeyRelease and state.swallow_release:
                    if not event.isAutoRepeat():
                        state.swallow_release = False
                        state.remove()
                    return True
                return state.swallow_release or session.drag is not None
        self.swallow_release = False
        self.filter = Filter()
        self.app = QtGui.QApplication.instance()
        self.app.installEventFilter(self.filter)
        self.installed = True

    def remove(self):
        """Uninstall (later, after the Esc release, if an Esc is being swallowed)."""
        if self.installed and not self.swallow_release:
            self.app.removeEventFilter(self.filter)
            self.installed = False


class EditSession:
    """The edit mode of one object (see the module docstring); subclasses give the
    handles, the preview and the write-back."""

    noun = "point"

    def __init__(self, obj, view=None, ask=ask_to_embed, after_edit=None):
        import FreeCADGui
        from nurbs_wb.gui.edit_scene import ViewGeometry
        self.obj, self.doc = obj, obj.Document
        gui_doc = FreeCADGui.getDocument(self.doc.Name)
        self.view = view or gui_doc.ActiveView
        self.geometry = ViewGeometry(self.view)
        self.ask, self.after_edit = ask, after_edit
        self.embed_answer = None
        self.plane_mode, self.snap, self.show_comb = "view", True, True
        self.selected = None            # key of the selected handle
        self.drag = None
        self.writing = False
        self.live = True
        self.error = ""
        self.message = ""
        self.step_times = []            # of the last drag, seconds
        self.last_drag = None
        self.rebuild_time = 0.0         # s: the preview's rebuild (see note_rebuild)
        self._rebuilds = []
        self.release_time = 0.0         # s: write-back + document recompute of the last drag
        self.active = False
        self.observer = None            # called after each change (the panel's fields)
        self._handles = None
        self.scene = None
        self._callbacks = []
        self._escape = None

    # -- lifecycle ----------------------------------------------------------------------
    def start(self):
        from pivy import coin
        from nurbs_wb.gui.edit_scene import EditScene
        self.scene = EditScene(self.view.getSceneGraph())
        self._hide_object(True)
        for event, handler in ((coin.SoMouseButtonEvent, self._on_button),
                               (coin.SoLocation2Event, self._on_move)):
            cb = self.view.addEventCallbackPivy(event.getClassTypeId(), handler)
            self._callbacks.append((event, cb))
        self.active = True
        _SESSIONS[:] = [r for r in _SESSIONS if r() is not None] + [weakref.ref(self)]
        self.refresh()                  # the first one imports and builds the nodes
        self._rebuilds = []             # (and is not timed)
        self.refresh()
        self.live = self.live_expected()
        self.notify()
        return self

    def stop(self):
        if not self.active:
            return
        if self.drag is not None:
            self.after_edit = self.observer = None      # the panel is closing
            self.abort()
        self.active = False
        for event, cb in self._callbacks:
            try:
                self.view.removeEventCallbackPivy(event.getClassTypeId(), cb)
            except Exception:       # the view is gone already (document closed)
                pass
        self._callbacks = []
        if self.scene is not None:
            try:
                self.scene.remove()
            except Exception:
                pass
            self.scene = None
        self._hide_object(False)

    def _hide_object(self, hidden):
        """Hide (or show again) the object's own display and overlays, not its
        Visibility property (nothing goes into the undo history)."""
        vobj = getattr(self.obj, "ViewObject", None)
        if vobj is None:
            return
        try:
            switch = vobj.SwitchNode
        except Exception:
            return
        if hidden:
            self._shown_mode = switch.whichChild.getValue()
            switch.whichChild = -1
            for name in ("poles_switch", "points_switch", "handles_switch"):
                node = getattr(vobj.Proxy, name, None)
                if node is not None:
                    node.whichChild = -1
        else:
            if vobj.Visibility:
                switch.whichChild = getattr(self, "_shown_mode", 0)
            apply = getattr(vobj.Proxy, "apply_switches", None)
            if apply is not None:
                apply(vobj)

    def live_expected(self):
        """True when the preview's rebuild (measured after every change) fits the step
        budget: the next drag rebuilds the preview live."""
        return self.rebuild_time <= STEP_BUDGET

    def note_rebuild(self, seconds):
        """Record a preview rebuild's time: ``rebuild_time`` is the median of the last
        few (one slow one, on a busy machine, does not turn live previews off)."""
        self._rebuilds = (self._rebuilds + [seconds])[-REBUILDS_KEPT:]
        self.rebuild_time = float(np.median(self._rebuilds))

    @property
    def handles(self):
        """The :class:`Handle` list (made when asked for, after each change)."""
        if self._handles is None:
            self._handles = self.make_handles()
        return self._handles

    def make_handles(self):
        """The handles of the working data."""
        raise NotImplementedError

    def notify(self):
        if self.observer is not None:
            self.observer()

    # -- what subclasses give -------------------------------------------------------------
    def refresh(self):
        """Re-read the object and rebuild the preview and the handles."""
        raise NotImplementedError

    def begin(self, handle):
        """A drag of ``handle`` starts (inside its transaction); False refuses it."""
        raise NotImplementedError

    def drag_to(self, handle, target):
        """Move ``handle`` towards ``target``; returns where it went."""
        raise NotImplementedError

    def rebuild_preview(self):
        """Rebuild the preview from the working data (timed by the caller)."""
        raise NotImplementedError

    def show_handles(self):
        """Update only the handles (steps of a drag that is not live)."""
        raise NotImplementedError

    def write(self):
        """Write the working data into the object (end of a drag)."""
        raise NotImplementedError

    def sketch_normal(self, handle):
        """The sketch normal of a handle that is a sketch point, else None."""
        return None

    def transaction_name(self, handle):
        """The undo step's name of a drag of ``handle``."""
        return "Move %s" % self.noun

    def changed(self):
        """True when the drag so far changed the working data (release writes it)."""
        return True

    def context_actions(self, position):
        """``[(text, callable)]`` of the context menu at a Coin pixel position."""
        return []

    def pick_kinds(self):
        """The handle kinds a press grabs (None: all)."""
        return None

    # -- picking --------------------------------------------------------------------------
    def pick(self, position, kinds=None):
        """The handle within :data:`PICK_RADIUS` of the pixel ``position`` nearest to it."""
        handles = [h for h in self.handles if kinds is None or h.kind in kinds]
        if not handles:
            return None
        xy = self.geometry.screen([h.position for h in handles])
        k = ed.nearest_within(position, xy, PICK_RADIUS)
        return None if k is None else handles[k]

    def handle(self, kind, key):
        for h in self.handles:
            if h.kind == kind and h.key == key:
                return h
        raise InputError("there is no %s handle %r" % (kind, key))

    # -- events -------------------------------------------------------------------------------
    def _on_button(self, event_cb):
        from pivy import coin
        ev = event_cb.getEvent()
        pos = ev.getPosition().getValue()
        down = ev.getState() == coin.SoButtonEvent.DOWN
        handled = False
        if ev.getButton() == coin.SoMouseButtonEvent.BUTTON1:
            handled = self.press(pos) if down else self.release(pos)
        elif ev.getButton() == coin.SoMouseButtonEvent.BUTTON2 and down and self.drag is None:
            actions = self.context_actions(pos)
            if actions:
                self._menu(actions)
                handled = True
        if handled:
            event_cb.setHandled()

    def _on_move(self, event_cb):
        if self.drag is not None:
            self.move(event_cb.getEvent().getPosition().getValue())
            event_cb.setHandled()

    def _menu(self, actions):
        from PySide import QtGui
        menu = QtGui.QMenu()
        for text, function in actions:
            menu.addAction(text).triggered.connect(function)
        menu.exec_(QtGui.QCursor.pos())

    # -- dragging -------------------------------------------------------------------------------
    def press(self, position):
        """Grab the handle under the pixel ``position``; True if one was grabbed."""
        if not self.active or self.drag is not None:
            return False
        h = self.pick(position, self.pick_kinds())
        if h is None:
            return False
        self.selected = (h.kind, h.key)
        plane = ed.drag_plane(self._plane_mode_for(h), h.position,
                              self.geometry.view_direction(), self.sketch_normal(h))
        hit = plane.intersect(*self.geometry.ray(position))
        self._open(self.transaction_name(h))
        try:
            if not self.begin(h):
                self._abort()
                self.refresh()
                return True
        except NurbsError as exc:
            self._abort()
            self.message = str(exc)
            return True
        snap_xy, snap_xyz = self._snap_targets() if self.snap else (np.zeros((0, 2)),
                                                                      np.zeros((0, 3)))
        self.live = self.live_expected()
        self.drag = Drag(h, plane, h.position if hit is None else hit, snap_xy, snap_xyz,
                         self.live)
        self.drag.pixels.append(tuple(position))
        self.step_times = self.drag.times
        self._escape = _EscapeFilter(self)
        self._pause_selection(True)
        self.message = ""
        self.show_handles()
        self.notify()
        return True

    def _plane_mode_for(self, handle):
        if self.plane_mode == "sketch" and self.sketch_normal(handle) is None:
            return "view"
        return self.plane_mode

    def target_for(self, position):
        """Model position the dragged handle goes to for the pointer at pixel ``position``
        (a snap target, or the pointer's displacement in the drag plane)."""
        d = self.drag
        if len(d.snap_xy):
            k = ed.nearest_within(position, d.snap_xy, SNAP_RADIUS)
            if k is not None:
                return d.snap_xyz[k]
        hit = d.plane.intersect(*self.geometry.ray(position))
        if hit is None:
            return d.target
        return d.handle.position + (hit - d.start_hit)

    def move(self, position):
        """One drag step to the pixel ``position``: move, rebuild, update the scene."""
        if self.drag is None:
            return False
        self.drag.pixels.append(tuple(position))
        self.drag_step(self.target_for(position))
        self.notify()
        return True

    def drag_step(self, target):
        """One drag step to the model position ``target`` (the dragger's API)."""
        d = self.drag
        t0, c0 = time.perf_counter(), time.process_time()
        d.target = np.asarray(self.drag_to(d.handle, np.asarray(target, dtype=float)))
        if d.live:
            self.rebuild_preview()
        else:
            self.show_handles()
        d.times.append(time.perf_counter() - t0)
        d.cpu_times.append(time.process_time() - c0)
        if (d.live and not d.forced and len(d.times) >= 3
                and float(np.median(d.times)) > STEP_BUDGET):
            d.live = False          # too slow for live previews: the rest on release
            self.live = False
        return d.target

    def release(self, position=None):
        """End the drag: write, recompute, one undo step."""
        if self.drag is None:
            return False
        if position is not None:
            self.move(position)
        if not self.drag.times or not self.changed():     # a click, or nothing moved
            return self.abort()
        self._end_drag()
        self.writing = True
        t0 = time.perf_counter()
        try:
            self.write()
            self.doc.recompute()
        finally:
            self.writing = False
            self.release_time = time.perf_counter() - t0
        self._commit()
        self.refresh()
        self.notify()
        return True

    def abort(self):
        """Esc: undo everything since the drag began."""
        if self.drag is None:
            return False
        self._end_drag()
        self._abort()
        self.refresh()
        self.notify()
        return True

    def _end_drag(self):
        if self._escape is not None:
            self._escape.remove()
            self._escape = None
        self._pause_selection(False)
        self.last_drag, self.drag = self.drag, None

    def _pause_selection(self, paused):
        """FreeCAD's selection node handles a button release over another object before
        the event callbacks see it: it is switched off (and its highlighting, and the
        preselection of whatever was under the press is cleared) while a handle is
        dragged."""
        try:
            root = self.view.getSceneGraph()
            fields = [root.getField(n) for n in ("selectionMode", "highlightMode")]
        except Exception:
            return
        if paused:
            import FreeCADGui
            FreeCADGui.Selection.clearPreselection()    # else drawn where the press was
            self._selection_fields = [(f, f.getValue()) for f in fields if f is not None]
            for f, _ in self._selection_fields:
                f.set("OFF")
        else:
            for f, value in getattr(self, "_selection_fields", []):
                f.setValue(value)
            self._selection_fields = []

    def drag_handle(self, kind, key, targets, live=None):
        """Drag a handle through the model positions ``targets`` and release it (scripts
        and tests; the same path as the mouse's, without the pointer's plane).
        ``live``: None decides as a mouse drag does; True rebuilds the preview at every
        step whatever it costs (to measure it), False never."""
        self.selected = (kind, key)
        self._handles = None            # a handle shown for the selection (a tangent's)
        h = self.handle(kind, key)
        self._open(self.transaction_name(h))
        if not self.begin(h):
            self._abort()
            return None
        self.live = self.live_expected() if live is None else bool(live)
        self.drag = Drag(h, ed.drag_plane("view", h.position, self.geometry.view_direction()),
                         h.position, np.zeros((0, 2)), np.zeros((0, 3)), self.live)
        self.drag.forced = live is not None
        self.step_times = self.drag.times
        reached = h.position
        for t in targets:
            reached = self.drag_step(t)
        self.release()
        return reached

    # -- snapping -------------------------------------------------------------------------------
    def _snap_targets(self):
        """``(screen (K, 2), model (K, 3))`` vertices of the other visible shapes."""
        import Part
        skip = {self.obj.Name} | {o.Name for o in self.obj.InListRecursive}
        pts = []
        for o in self.doc.Objects:
            vobj = getattr(o, "ViewObject", None)
            if o.Name in skip or vobj is None or not vobj.Visibility:
                continue
            if not hasattr(o, "Shape") or o.isDerivedFrom("App::Part"):
                continue
            try:
                shape = Part.getShape(o)
            except Exception:
                continue
            pts.extend((v.X, v.Y, v.Z) for v in shape.Vertexes[:MAX_SNAP_VERTICES - len(pts)])
            if len(pts) >= MAX_SNAP_VERTICES:
                break
        xyz = np.array(pts, dtype=float).reshape(-1, 3)
        return self.geometry.screen(xyz), xyz

    # -- transactions ---------------------------------------------------------------------------
    def _open(self, name):
        self.doc.commitTransaction()        # what was pending (the panel's settings)
        self.doc.openTransaction(name)

    def _commit(self):
        import FreeCAD
        self.doc.commitTransaction()
        FreeCAD.closeActiveTransaction(False)       # (see _abort)
        if self.after_edit is not None:
            self.after_edit()

    def _abort(self):
        import FreeCAD
        self.doc.abortTransaction()
        # and the application's: else the next change made outside a transaction (a
        # deferred job's) would be recorded under this drag's name
        FreeCAD.closeActiveTransaction(True)
        self.doc.recompute()
        if self.after_edit is not None:
            self.after_edit()

    def edit(self, name, change):
        """One undo step ``name``: ``change()`` (False: nothing to do), recompute."""
        self._open(name)
        try:
            done = change()
        except NurbsError as exc:
            self._abort()
            self.message = str(exc)
            self.refresh()
            self.notify()
            return False
        if done is False:
            self._abort()
            self.refresh()
            self.notify()
            return False
        self.writing = True
        try:
            self.doc.recompute()
        finally:
            self.writing = False
        self._commit()
        self.message = ""
        self.refresh()
        self.notify()
        return True

    def _embedding_allowed(self, reason):
        """Ask once (per session) whether the object may embed its points."""
        if self.embed_answer is None:
            self.embed_answer = bool(self.ask(self.obj, reason))
        if not self.embed_answer:
            self.message = ("Not edited: %s. Allow embedded points to edit them here."
                            % reason)
        return self.embed_answer

    # -- reports ------------------------------------------------------------------------------
    def step_summary(self):
        """``"median x ms, max y ms over n steps"`` of the last drag ('' before one)."""
        if not self.step_times:
            return ""
        t = np.array(self.step_times) * 1e3
        return "median %.1f ms, max %.1f ms over %d step%s%s" % (
            float(np.median(t)), float(t.max()), len(t), "" if len(t) == 1 else "s",
            "" if self.live else " (preview on release)")

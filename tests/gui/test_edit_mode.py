"""GUI: the 3D edit mode of interpolated curves and surfaces (docs/methods.md#editing).

Drags by real mouse events on the viewer and by the session's own API; the source (typed
points, a sketch through its solver, a Points object or a file switching to embedded
points) changes by the dragged amount or as far as the constraints allow; the curve passes
through the new point; one undo restores everything; insert/delete change the count;
numeric entry; Esc; snapping; principal planes; grid points, rows and given twists of
surfaces; the per-step times at 200 points and 30x30 (printed); screenshots in
out/screenshots/edit_mode_curve.png and edit_mode_surface.png.
"""
import os
import tempfile

import numpy as np

import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector
PTS = [(0, 0, 0), (10, 8, 0), (22, 11, 0), (34, 7, 0), (45, -2, 0), (57, -8, 0), (70, -4, 0),
       (80, 5, 0)]


def arr(vectors):
    return np.array([[v.x, v.y, v.z] for v in vectors], dtype=float)


def distance_to_shape(obj, point):
    return obj.Shape.distToShape(Part.Vertex(V(*[float(x) for x in point])))[0]


def coin_to_qt(view, xy):
    """Qt widget position of a Coin pixel position (origin bottom left, device pixels)."""
    vp = view.graphicsView().viewport()
    dpr = vp.devicePixelRatioF()
    height = view.getSize()[1]
    return (xy[0] / dpr, (height - 1 - xy[1]) / dpr)


_LAST_PRESS = [0.0]


def send_mouse(view, kind, coin_xy):
    """A Qt mouse event (``press``, ``move``, ``release``, left button) on the viewport.

    FreeCAD's navigation holds back a press that follows the previous one within the
    double-click interval (until its release), so presses are spaced further apart."""
    import time
    from PySide import QtCore, QtGui
    vp = view.graphicsView().viewport()
    if kind == "press":
        wait = QtGui.QApplication.doubleClickInterval() / 1000.0 + 0.05
        time.sleep(max(0.0, _LAST_PRESS[0] + wait - time.time()))
        _LAST_PRESS[0] = time.time()
        QtGui.QApplication.sendEvent(vp, QtGui.QMouseEvent(
            QtCore.QEvent.MouseMove, QtCore.QPointF(*coin_to_qt(view, coin_xy)),
            QtCore.Qt.NoButton, QtCore.Qt.NoButton, QtCore.Qt.NoModifier))
    types = {"press": QtCore.QEvent.MouseButtonPress, "move": QtCore.QEvent.MouseMove,
             "release": QtCore.QEvent.MouseButtonRelease}
    button = QtCore.Qt.NoButton if kind == "move" else QtCore.Qt.LeftButton
    buttons = QtCore.Qt.NoButton if kind == "release" else QtCore.Qt.LeftButton
    event = QtGui.QMouseEvent(types[kind], QtCore.QPointF(*coin_to_qt(view, coin_xy)), button,
                              buttons, QtCore.Qt.NoModifier)
    QtGui.QApplication.sendEvent(vp, event)
    guihelpers.process_events()


def send_key(view, key):
    from PySide import QtCore, QtGui
    vp = view.graphicsView().viewport()
    for kind in (QtCore.QEvent.KeyPress, QtCore.QEvent.KeyRelease):
        QtGui.QApplication.sendEvent(vp, QtGui.QKeyEvent(kind, key, QtCore.Qt.NoModifier))
    guihelpers.process_events()


def print_timing(what, session):
    """Print the last drag's step times (rebuild + scene update, no GL drawing; wall clock
    and this process's CPU time, which a loaded machine inflates less), the preview's
    rebuild and the release's write-back + recompute; returns the steps (ms, wall)."""
    times = np.array(session.step_times) * 1e3
    cpu = np.array(session.last_drag.cpu_times) * 1e3
    print("\nEDIT MODE TIMING %s: rebuild + scene update per drag step: median %.2f ms "
          "(CPU %.2f ms), min %.2f ms, max %.2f ms over %d steps; preview rebuild (median "
          "of the last few) %.2f ms; release (write-back + document recompute) %.1f ms; load average "
          "%.1f" % (what, np.median(times), np.median(cpu), times.min(), times.max(),
                    len(times), 1e3 * session.rebuild_time, 1e3 * session.release_time,
                    os.getloadavg()[0]))
    return times


class EditModeBase(guihelpers.GuiTestCase):

    command_module = "nurbs_wb.gui.edit_commands"

    def setUp(self):
        super().setUp()
        self.view = FreeCADGui.ActiveDocument.ActiveView
        self.asked = []

    def settle(self, top=True):
        if top:
            self.view.viewTop()
        else:
            self.view.viewIsometric()
        self.view.fitAll()
        for _ in range(3):
            guihelpers.process_events()

    def start(self, obj, top=True):
        """Edit mode of ``obj`` through the command; returns (section, session)."""
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(obj)
        cmd = self.commands["NurbsWB_EditPoints"]
        self.assertTrue(cmd.IsActive())
        FreeCADGui.runCommand("NurbsWB_EditPoints")
        guihelpers.process_events()
        from nurbs_wb.gui.edit_session import live_sessions
        sessions = live_sessions(obj)
        self.assertEqual(len(sessions), 1)
        session = sessions[0]
        session.ask = lambda o, reason: self.asked.append(reason) or True
        self.settle(top)
        from nurbs_wb.gui.taskpanel_base import open_panel
        section = open_panel().edit_section
        # the section fits a task panel of 264 px (less the panel's margins)
        self.assertLessEqual(section.box.minimumSizeHint().width(), 264 - 24)
        return section, session

    def undo_once(self):
        self.doc.undo()
        self.doc.recompute()
        guihelpers.process_events()

    def expected_drag(self, session, start_xy, end_xy, anchor, normal):
        """Independent pointer displacement in the plane (anchor, normal) between two
        Coin pixel positions: FreeCAD's rays, a numpy plane intersection."""
        def hit(xy):
            p = self.view.getPoint(int(xy[0]), int(xy[1]))
            d = self.view.getViewDirection()
            o, d = np.array([p.x, p.y, p.z]), np.array([d.x, d.y, d.z])
            return o + np.dot(anchor - o, normal) / np.dot(d, normal) * d
        return hit(end_xy) - hit(start_xy)


class CurveEditGui(EditModeBase):

    document_name = "CurveEditGui"

    def typed_curve(self, pts=PTS, name="Typed", **kw):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        obj = make_interpolated_curve(points=pts, doc=self.doc, name=name, **kw)
        self.doc.recompute()
        return obj

    def test_mouse_drag_moves_a_typed_point_in_the_view_plane_one_undo(self):
        obj = self.typed_curve()
        section, session = self.start(obj)
        self.assertTrue(section.box.isChecked())
        before, shape_before = arr(obj.TypedPoints), obj.Shape.copy()
        k = 3
        start = self.view.getPointOnScreen(V(*before[k]))
        end = (start[0] + 40, start[1] + 25)
        send_mouse(self.view, "press", start)
        self.assertIsNotNone(session.drag)
        send_mouse(self.view, "move", ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2))
        send_mouse(self.view, "move", end)
        send_mouse(self.view, "release", end)
        self.assertIsNone(session.drag)
        after = arr(obj.TypedPoints)
        moved = after[k] - before[k]
        pixels = session.last_drag.pixels           # as Coin received them
        self.assertLess(np.abs(np.subtract(pixels[0], start)).max(), 2)
        self.assertLess(np.abs(np.subtract(pixels[-1], end)).max(), 2)
        expected = self.expected_drag(session, pixels[0], pixels[-1], before[k],
                                      np.array([0, 0, 1.0]))
        # FreeCAD's rays are single precision: 2e-5 of the coordinates
        np.testing.assert_allclose(moved, expected, atol=2e-5 * np.abs(before).max())
        self.assertGreater(np.linalg.norm(moved), 1.0)
        self.assertAlmostEqual(moved[2], 0.0, places=9)               # in the view plane
        np.testing.assert_array_equal(np.delete(after, k, 0), np.delete(before, k, 0))
        self.assertLess(distance_to_shape(obj, after[k]), 1e-7)       # through the new point
        self.assertTrue(obj.isValid())
        self.assertGreater(len(session.step_times), 0)
        self.undo_once()
        np.testing.assert_array_equal(arr(obj.TypedPoints), before)
        self.assertTrue(obj.Shape.isSame(shape_before) or
                        obj.Shape.distToShape(shape_before)[0] < 1e-12)
        self.assertLess(distance_to_shape(obj, before[k]), 1e-7)

    def test_a_drag_the_method_cannot_build_is_reported_and_undone(self):
        obj = self.typed_curve(strict=True)               # strict W1: fails for a sharp turn
        section, session = self.start(obj)
        before = arr(obj.TypedPoints)
        bad = before[1] + np.array([25.0, -30.0, 0.0])
        with guihelpers.expected_errors():
            session.drag_handle("point", 1, [bad])
        self.assertFalse(obj.isValid())
        self.assertIn("W1", session.error)
        self.assertIn("W1", section.status.text())
        from nurbs_wb.gui.taskpanel_base import open_panel
        self.assertIn("ERROR", open_panel().info.toPlainText())
        np.testing.assert_allclose(session.handles[1].position, bad)   # where it was put
        self.undo_once()
        self.assertTrue(obj.isValid())
        np.testing.assert_array_equal(arr(obj.TypedPoints), before)
        self.assertEqual(session.error, "")

    def test_tangent_handles_set_direction_and_magnitude_one_undo(self):
        from nurbs_wb.core import editing as ed
        obj = self.typed_curve()
        section, session = self.start(obj)
        n = obj.NumberOfPoints
        edge0 = obj.Shape.Edges[0].copy()
        # a click on point 4 selects it and shows its tangent handle
        xy = self.view.getPointOnScreen(V(*PTS[3]))
        send_mouse(self.view, "press", xy)
        send_mouse(self.view, "release", xy)
        self.assertEqual(session.selected, ("point", 3))
        self.assertEqual(len(obj.TangentPoints), 0)
        bases, tips = session.tangent_vectors()
        self.assertEqual(len(tips), 1)
        s = list(obj.DataParameters)
        d0 = obj.Shape.Edges[0].Curve.getD1(s[3])[1]
        np.testing.assert_allclose(tips[0] - bases[0],
                                   ed.tangent_handle(np.array(d0), s), atol=1e-6)
        # drag the tip with the mouse: the point's tangent becomes given
        start = self.view.getPointOnScreen(V(*tips[0]))
        end = (start[0] + 25, start[1] + 30)
        send_mouse(self.view, "press", start)
        self.assertEqual(session.drag.handle.kind, "tangent")
        send_mouse(self.view, "move", end)
        send_mouse(self.view, "release", end)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(list(obj.TangentPoints), [4])
        self.assertEqual(self.doc.UndoNames[0], "Set tangent")
        vp = obj.ViewObject.Proxy               # the object's own handles: hidden meanwhile
        self.assertEqual(vp.handles_switch.whichChild.getValue(), -1)
        handle = session.last_drag.target - bases[0]
        t, tau = ed.derivative_from_handle(handle, s)
        np.testing.assert_allclose(arr(obj.PointTangents)[0], t, atol=1e-9)
        self.assertAlmostEqual(obj.PointMagnitudes[0], 3.0 * np.linalg.norm(handle) * (n - 1))
        # the object's curve (OCC's evaluation) has that derivative at the point
        d = np.array(obj.Shape.Edges[0].Curve.getD1(obj.DataParameters[3])[1])
        np.testing.assert_allclose(d, tau * t, rtol=1e-7, atol=1e-7 * tau)
        for p in PTS:
            self.assertLess(distance_to_shape(obj, p), 1e-7)
        np.testing.assert_allclose(session.tangent_vectors()[1][0], session.last_drag.target,
                                   atol=1e-7)              # the handle stays where it went
        # an end: typed tangent and Custom magnitudes, the other end unchanged
        d_end = np.array(obj.Shape.Edges[0].Curve.getD1(1.0)[1])
        tip0 = np.array(PTS[0]) + np.array([2.0, 4.0, 0.0])
        session.drag_handle("tangent", 0, [tip0])
        self.assertEqual((obj.StartFrom, obj.Magnitudes), ("Typed", "Custom"))
        t0, tau0 = ed.derivative_from_handle(tip0 - np.array(PTS[0]), s)
        np.testing.assert_allclose(np.array(obj.Shape.Edges[0].Curve.getD1(0.0)[1]),
                                   tau0 * t0, rtol=1e-7, atol=1e-7 * tau0)
        np.testing.assert_allclose(np.array(obj.Shape.Edges[0].Curve.getD1(1.0)[1]), d_end,
                                   rtol=1e-7, atol=1e-7 * np.linalg.norm(d_end))
        # estimated again from the handle's menu; one undo per step back to the start
        hxy = self.view.getPointOnScreen(V(*PTS[3]))
        actions = dict(session.context_actions(hxy))
        actions["Estimate the tangent at point 4 again"]()
        self.assertEqual(len(obj.TangentPoints), 0)
        for _ in range(3):
            self.undo_once()
        self.assertEqual((len(obj.TangentPoints), obj.StartFrom, obj.Magnitudes),
                         (0, "Estimated", "FO"))
        self.assertLess(obj.Shape.Edges[0].distToShape(edge0)[0], 1e-12)
        np.testing.assert_allclose(np.array(obj.Shape.Edges[0].Curve.getD1(s[3])[1]),
                                   np.array(d0), rtol=1e-9)

    def test_escape_puts_a_drag_back_and_keeps_the_panel(self):
        obj = self.typed_curve()
        section, session = self.start(obj)
        before = arr(obj.TypedPoints)
        start = self.view.getPointOnScreen(V(*before[2]))
        other = self.typed_curve([(0, 40, 0), (20, 45, 0), (40, 40, 0)], name="Other")
        undo_count = self.doc.UndoCount
        FreeCADGui.Selection.setPreselection(other, "Edge1")     # as a hover leaves it
        self.assertEqual(FreeCADGui.Selection.getPreselection().ObjectName, "Other")
        self.assertTrue(session.press(start))
        self.assertEqual(FreeCADGui.Selection.getPreselection().ObjectName, "")  # not drawn
        session.move((start[0] + 30, start[1] - 20))
        self.assertFalse(np.allclose(session.work, before))
        send_key(self.view, __import__("PySide").QtCore.Qt.Key_Escape)
        self.assertIsNone(session.drag)
        np.testing.assert_array_equal(arr(obj.TypedPoints), before)
        np.testing.assert_array_equal(session.work, before)
        self.assertTrue(FreeCADGui.Control.activeDialog())
        self.assertTrue(session.active)
        self.assertEqual(self.doc.UndoCount, undo_count, self.doc.UndoNames)

    def test_principal_plane_and_snapping(self):
        obj = self.typed_curve([(x, y, 3.0 * np.sin(x / 20.0)) for x, y, _ in PTS],
                               parameterisation="CL", magnitudes="TCL")
        marker = self.doc.addObject("Part::Vertex", "Target")
        marker.X, marker.Y, marker.Z = 30.0, 30.0, 5.0
        self.doc.recompute()
        section, session = self.start(obj, top=False)
        section.plane.setCurrentIndex(2)                     # XY plane
        section.snap.setChecked(False)
        before = arr(obj.TypedPoints)
        start = self.view.getPointOnScreen(V(*before[4]))
        send_mouse(self.view, "press", start)
        send_mouse(self.view, "move", (start[0] - 30, start[1] + 40))
        send_mouse(self.view, "release", (start[0] - 30, start[1] + 40))
        after = arr(obj.TypedPoints)
        self.assertGreater(np.linalg.norm(after[4] - before[4]), 1.0)
        self.assertAlmostEqual(after[4][2], before[4][2], places=9)   # z kept in XY
        # snapping: released near the vertex, the point lands on it exactly
        section.snap.setChecked(True)
        start = self.view.getPointOnScreen(V(*after[1]))
        target = self.view.getPointOnScreen(V(30.0, 30.0, 5.0))
        send_mouse(self.view, "press", start)
        self.assertIsNotNone(session.drag)
        self.assertGreater(len(session.drag.snap_xy), 0)
        send_mouse(self.view, "move", (target[0] + 3, target[1] - 2))
        send_mouse(self.view, "release", (target[0] + 3, target[1] - 2))
        np.testing.assert_allclose(arr(obj.TypedPoints)[1], [30.0, 30.0, 5.0], atol=1e-12)
        self.assertLess(distance_to_shape(obj, (30.0, 30.0, 5.0)), 1e-7)

    def test_sketch_points_move_through_the_solver(self):
        import Sketcher
        sk = self.doc.addObject("Sketcher::SketchObject", "Profile")
        sk.Placement = FreeCAD.Placement(V(0, 0, 5), FreeCAD.Rotation(V(1, 0, 0), 30))
        pts = [V(0, 0, 0), V(20, 10, 0), V(40, 12, 0), V(60, 0, 0)]
        for a, b in zip(pts[:-1], pts[1:]):
            sk.addGeometry(Part.LineSegment(a, b))
        sk.addConstraint(Sketcher.Constraint("Coincident", 0, 2, 1, 1))
        sk.addConstraint(Sketcher.Constraint("Coincident", 1, 2, 2, 1))
        sk.addConstraint(Sketcher.Constraint("DistanceX", -1, 1, 0, 1, 0.0))   # start fixed
        sk.addConstraint(Sketcher.Constraint("DistanceY", -1, 1, 0, 1, 0.0))
        sk.addConstraint(Sketcher.Constraint("Horizontal", 2))                  # last segment
        self.doc.recompute()
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        obj = make_interpolated_curve(sk, doc=self.doc, parameterisation="CL",
                                      magnitudes="TCL")
        self.doc.recompute()
        section, session = self.start(obj)
        self.assertEqual(session.source.kind, "sketch")
        self.assertEqual(session.plane_mode, "sketch")
        glob = sk.getGlobalPlacement()
        before = arr(obj.DataPoints)
        solved = [np.array(sk.getPoint(0, 1)), np.array(sk.getPoint(0, 2)),
                  np.array(sk.getPoint(1, 2)), np.array(sk.getPoint(2, 2))]
        # a free point: goes exactly where it is dragged (in the sketch plane)
        target = np.array(glob.multVec(V(22, 16, 0)))
        reached = session.drag_handle("point", 1, [before[1] + 0.5 * (target - before[1]),
                                                   target])
        np.testing.assert_allclose(reached, target, atol=1e-9)
        np.testing.assert_allclose(np.array(sk.getPoint(0, 2)), (22, 16, 0), atol=1e-9)
        np.testing.assert_allclose(np.array(sk.getPoint(1, 1)), (22, 16, 0), atol=1e-9)
        self.assertLess(distance_to_shape(obj, target), 1e-7)
        # the fixed start does not move: the handle shows where it stayed, no undo step
        steps = self.doc.UndoCount
        reached = session.drag_handle("point", 0, [np.array(glob.multVec(V(-5, 7, 0)))])
        np.testing.assert_allclose(reached, before[0], atol=1e-9)
        np.testing.assert_allclose(session.handles[0].position, before[0], atol=1e-9)
        self.assertEqual(self.doc.UndoCount, steps)
        self.assertEqual(self.doc.UndoNames[0], "Move point")
        # the horizontal segment's end moves only as far as that allows: along x
        reached = session.drag_handle("point", 3, [np.array(glob.multVec(V(70, 9, 0)))])
        local = glob.inverse().multVec(V(*reached))
        self.assertAlmostEqual(local.x, 70.0, places=6)
        self.assertAlmostEqual(local.y, np.array(sk.getPoint(2, 1))[1], places=6)
        self.assertAlmostEqual(sk.getPoint(2, 2).y, sk.getPoint(2, 1).y, places=9)
        self.assertLess(distance_to_shape(obj, reached), 1e-7)
        # one undo per drag
        self.undo_once()
        np.testing.assert_allclose(np.array(sk.getPoint(2, 2)), solved[3], atol=1e-9)
        self.undo_once()
        np.testing.assert_allclose(np.array(sk.getPoint(0, 2)), solved[1], atol=1e-9)
        np.testing.assert_allclose(arr(obj.DataPoints), before, atol=1e-9)

    def test_points_object_and_file_switch_to_embedded_points_asking_once(self):
        import Points
        cloud = self.doc.addObject("Points::Feature", "Cloud")
        cloud.Points = Points.Points([V(*p) for p in PTS])
        self.doc.recompute()
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        obj = make_interpolated_curve(cloud, doc=self.doc, name="FromCloud")
        self.doc.recompute()
        section, session = self.start(obj)
        self.assertEqual(session.source.kind, "embed")
        before = arr(obj.DataPoints)
        delta = np.array([1.5, -2.0, 0.0])
        session.drag_handle("point", 2, [before[2] + delta])
        session.drag_handle("point", 5, [before[5] - delta])
        self.assertEqual(len(self.asked), 1)
        self.assertIn("Cloud", self.asked[0])
        self.assertEqual(len(obj.Source), 0)
        expected = before.copy()
        expected[2] += delta
        expected[5] -= delta
        np.testing.assert_allclose(arr(obj.TypedPoints), expected, atol=1e-12)
        self.assertLess(distance_to_shape(obj, expected[2]), 1e-7)
        self.undo_once()
        self.undo_once()
        self.assertEqual(obj.Source[0][0].Name, "Cloud")
        self.assertEqual(len(obj.TypedPoints), 0)
        np.testing.assert_allclose(arr(obj.DataPoints), before, atol=1e-12)
        # refused: nothing changes
        FreeCADGui.Control.closeDialog()
        path = os.path.join(tempfile.mkdtemp(), "pts.csv")
        with open(path, "w") as f:
            f.write("\n".join("%g,%g,%g" % p for p in PTS))
        filed = make_interpolated_curve(file=path, doc=self.doc, name="FromFile")
        self.doc.recompute()
        section, session = self.start(filed)
        session.ask = lambda o, reason: self.asked.append(reason) and False
        self.assertIsNone(session.drag_handle("point", 1, [np.array(PTS[1]) + 3.0]))
        self.assertEqual(filed.PointsFile, path)
        self.assertIn("embedded", session.message)
        session.embed_answer = None
        session.ask = lambda o, reason: True
        session.drag_handle("point", 1, [np.array(PTS[1]) + 3.0])
        self.assertEqual(filed.PointsFile, "")
        np.testing.assert_allclose(arr(filed.TypedPoints)[1], np.array(PTS[1]) + 3.0)

    def test_insert_delete_and_numeric_entry(self):
        obj = self.typed_curve()
        section, session = self.start(obj)
        n = obj.NumberOfPoints
        s = list(obj.DataParameters)
        u = 0.5 * (s[2] + s[3])
        on_curve = obj.Shape.Edges[0].Curve.value(u)
        k = session.insert_at(u)
        self.assertEqual((k, obj.NumberOfPoints), (3, n + 1))
        np.testing.assert_allclose(arr(obj.TypedPoints)[3], np.array(on_curve), atol=1e-9)
        # the context menu of the curve offers the insertion there, of a handle the deletion
        xy = self.view.getPointOnScreen(obj.Shape.Edges[0].Curve.value(0.5 * (s[5] + s[6])))
        texts = [t for t, _ in session.context_actions(xy)]
        self.assertEqual(texts, ["Insert a point here"])
        hxy = self.view.getPointOnScreen(V(*arr(obj.TypedPoints)[4]))
        actions = session.context_actions(hxy)
        self.assertEqual([t for t, _ in actions], ["Delete point 5"])
        actions[0][1]()
        self.assertEqual(obj.NumberOfPoints, n, session.message)
        self.undo_once()
        self.assertEqual(obj.NumberOfPoints, n + 1)
        self.undo_once()
        self.assertEqual(obj.NumberOfPoints, n)
        np.testing.assert_allclose(arr(obj.TypedPoints), np.array(PTS, dtype=float))
        # numeric entry of the selected point in the panel
        session.selected = ("point", 6)
        section.update_fields()
        self.assertEqual(section.label.text(), "Point 7 of %d" % n)
        self.assertAlmostEqual(section.spins[0].value(), PTS[6][0])
        for spin, x in zip(section.spins, (71.25, -6.5, 2.0)):
            spin.setValue(x)
        self.assertTrue(section.apply_position())
        np.testing.assert_allclose(arr(obj.TypedPoints)[6], (71.25, -6.5, 2.0))
        self.assertLess(distance_to_shape(obj, (71.25, -6.5, 2.0)), 1e-7)
        # the panel's buttons: insert after the selected point, delete it
        session.selected = ("point", 1)
        self.assertEqual(section.insert_after_selected(), 2)
        self.assertEqual(obj.NumberOfPoints, n + 1)
        session.selected = ("point", 2)
        self.assertTrue(section.delete_selected())
        self.assertEqual(obj.NumberOfPoints, n)
        # too few points: refused with a message, nothing deleted
        FreeCADGui.Control.closeDialog()
        two = self.typed_curve(PTS[:2], name="Two", parameterisation="CL", magnitudes="TCL")
        section, session = self.start(two)
        session.selected = ("point", 0)
        self.assertFalse(section.delete_selected())
        self.assertEqual(two.NumberOfPoints, 2)
        self.assertIn("at least 2", session.message)

    def test_settings_and_drags_are_undo_steps_of_their_own_and_cancel_keeps_them(self):
        obj = self.typed_curve()
        section, session = self.start(obj)
        before = arr(obj.TypedPoints)
        session.drag_handle("point", 4, [before[4] + np.array([0.0, 3.0, 0.0])])
        from nurbs_wb.gui.taskpanel_base import open_panel
        panel = open_panel()
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("CL"))
        guihelpers.process_events()
        self.assertEqual(obj.Parameterisation, "CL")
        panel.ends.set_property("EndCondition", "Free")        # the end section's too
        self.assertEqual(obj.EndCondition, "Free")
        self.undo_once()
        self.assertEqual(obj.EndCondition, "Tangent")
        self.undo_once()                                       # the setting, then the drag
        self.assertEqual(obj.Parameterisation, "W1")
        np.testing.assert_allclose(arr(obj.TypedPoints)[4], before[4] + [0, 3, 0])
        self.undo_once()
        np.testing.assert_allclose(arr(obj.TypedPoints), before)
        self.doc.redo()
        self.doc.redo()
        self.doc.recompute()
        self.assertEqual(obj.Parameterisation, "CL")
        panel.reject()                                         # Cancel keeps the edits
        guihelpers.process_events()
        self.assertEqual(obj.Parameterisation, "CL")
        np.testing.assert_allclose(arr(obj.TypedPoints)[4], before[4] + [0, 3, 0])
        from nurbs_wb.gui.edit_session import live_sessions
        self.assertEqual(live_sessions(obj), [])
        self.assertTrue(obj.ViewObject.SwitchNode.whichChild.getValue() >= 0)

    def test_a_repeated_point_is_dropped_by_the_preview_as_by_the_object(self):
        pts = list(PTS[:4]) + [PTS[3]] + list(PTS[4:])           # point 5 repeats point 4
        obj = self.typed_curve(pts)
        self.assertTrue(obj.isValid())
        section, session = self.start(obj)
        self.assertEqual(session.error, "")
        self.assertIsNotNone(session.curve)
        p = arr(obj.TypedPoints)
        session.drag_handle("point", 6, [p[6] + [0.0, 2.0 * i, 0.0] for i in range(1, 4)],
                            live=True)
        self.assertEqual(session.error, "")
        self.assertTrue(obj.isValid())
        np.testing.assert_allclose(arr(obj.TypedPoints)[6], p[6] + [0.0, 6.0, 0.0])
        self.assertLess(distance_to_shape(obj, p[6] + [0.0, 6.0, 0.0]), 1e-7)
        self.assertTrue(any("point 5 repeats" in w for w in obj.Warnings), obj.Warnings)

    def test_the_comb_stays_in_view_when_a_drag_bends_the_curve_tight(self):
        from nurbs_wb.fc.comb_data import COMB_GROWTH
        from nurbs_wb.gui.edit_session import COMB_FRACTION
        obj = self.typed_curve(parameterisation="CL")
        section, session = self.start(obj)
        session.show_comb = True

        def longest_tooth():
            teeth = np.array([tuple(v) for v in session.scene.teeth.points.getValues()])
            return float(np.linalg.norm(teeth[1::2] - teeth[0::2], axis=1).max())

        def size():
            return float(np.linalg.norm(np.ptp(session.work, axis=0)))
        session.rebuild_preview()
        first_scale, first = session.comb_scale, longest_tooth()
        self.assertLess(first, 1.01 * COMB_FRACTION * size())
        at_release = []          # the comb of the last drag step (a release rebuilds it)
        release = session.release

        def noted_release():
            at_release.append((session.comb_scale, longest_tooth(), size()))
            return release()
        session.release = noted_release
        p = arr(obj.TypedPoints)
        session.drag_handle("point", 3, [p[3] + [0.0, 0.5, 0.0]], live=True)
        self.assertEqual(at_release[-1][0], first_scale)     # a small change: teeth compare
        session.rebuild_preview()
        first_scale = session.comb_scale
        p = arr(obj.TypedPoints)
        bend = [p[3] + (p[4] - p[3]) * f + [0.0, 25.0 * f, 0.0] for f in np.linspace(0, 0.8, 12)]
        session.drag_handle("point", 3, bend, live=True)
        scale, tooth, extent = at_release[-1]
        self.assertNotEqual(scale, first_scale)               # the tight bend rescaled it
        self.assertLessEqual(tooth, COMB_GROWTH * COMB_FRACTION * extent * (1 + 1e-6))

    def test_timing_200_points_and_screenshot(self):
        t = np.linspace(0.0, 4.0 * np.pi, 200)
        pts = np.c_[t * 6.0, 15.0 * np.sin(t) * (1 + t / 10.0), 2.0 * np.cos(t / 2.0)]
        obj = self.typed_curve([tuple(p) for p in pts], parameterisation="CL",
                               magnitudes="TCL")
        section, session = self.start(obj, top=False)
        k = 100
        targets = [pts[k] + np.array([0.0, 0.3 * i, 0.1 * i]) for i in range(1, 31)]
        session.drag_handle("point", k, targets, live=True)
        self.assertEqual(len(print_timing("curve 200 points, point drag", session)), 30)
        np.testing.assert_allclose(arr(obj.TypedPoints)[k], targets[-1])
        session.selected = ("point", k)                      # its tangent handle
        tip = session.handle("tangent", k).position
        session.drag_handle("tangent", k, [tip + [0.0, 0.05 * i, 0.0] for i in range(1, 21)],
                            live=True)
        self.assertEqual(len(print_timing("curve 200 points, tangent drag", session)), 20)
        self.assertEqual(list(obj.TangentPoints), [k + 1])
        # screenshot: a smaller curve with a selected handle and its comb
        FreeCADGui.Control.closeDialog()
        small = self.typed_curve(name="Shown")
        obj.ViewObject.Visibility = False
        section, session = self.start(small, top=True)
        session.selected = ("point", 3)
        session.show_handles()
        guihelpers.process_events()
        path = os.path.join(guihelpers.out_dir("screenshots"), "edit_mode_curve.png")
        self.view.saveImage(path, 900, 600, "White")
        self.assertGreater(os.path.getsize(path), 5000)


class SurfaceEditGui(EditModeBase):

    document_name = "SurfaceEditGui"

    def grid(self, R=5, C=6):
        u, v = np.meshgrid(np.linspace(0, 40, R), np.linspace(0, 50, C), indexing="ij")
        return np.dstack([u, v, 6.0 * np.sin(u / 15.0) * np.cos(v / 20.0)])

    def typed_surface(self, grid=None, **kw):
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        obj = make_interpolated_surface(grid=self.grid() if grid is None else grid,
                                        doc=self.doc, name="Grid", **kw)
        self.doc.recompute()
        return obj

    def face_distance(self, obj, point):
        return distance_to_shape(obj, point)

    def test_grid_point_row_and_column_drags(self):
        obj = self.typed_surface()
        section, session = self.start(obj, top=False)
        g0 = arr(obj.GridPoints).reshape(5, 6, 3)
        delta = np.array([1.0, -2.0, 3.0])
        session.drag_handle("grid", (2, 3), [g0[2, 3] + 0.5 * delta, g0[2, 3] + delta])
        g1 = arr(obj.TypedGrid).reshape(5, 6, 3)
        changed = np.argwhere(np.any(g1 != g0, axis=2))
        self.assertEqual(changed.tolist(), [[2, 3]])
        np.testing.assert_allclose(g1[2, 3] - g0[2, 3], delta)
        self.assertLess(self.face_distance(obj, g1[2, 3]), 1e-7)
        section.selection.setCurrentIndex(1)                    # rows
        session.drag_handle("grid", (1, 4), [g1[1, 4] + delta])
        g2 = arr(obj.TypedGrid).reshape(5, 6, 3)
        np.testing.assert_allclose(g2[1] - g1[1], np.tile(delta, (6, 1)))
        np.testing.assert_array_equal(np.delete(g2, 1, 0), np.delete(g1, 1, 0))
        section.selection.setCurrentIndex(2)                    # columns
        session.set_position((3, 0), g2[3, 0] - delta)          # typed: the column moves
        g3 = arr(obj.TypedGrid).reshape(5, 6, 3)
        np.testing.assert_allclose(g3[:, 0] - g2[:, 0], np.tile(-delta, (5, 1)))
        for p in g3.reshape(-1, 3)[::5]:
            self.assertLess(self.face_distance(obj, p), 1e-7)
        for _ in range(3):
            self.undo_once()
        np.testing.assert_allclose(arr(obj.TypedGrid).reshape(5, 6, 3), g0)

    def test_transposed_file_grid_embeds_and_given_twists_are_dragged(self):
        from nurbs_wb.core import editing as ed
        from nurbs_wb.fc.convert import surface_from_part
        from nurbs_wb.io.grid_file import write_grid
        path = os.path.join(tempfile.mkdtemp(), "grid.csv")
        write_grid(path, self.grid())
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        obj = make_interpolated_surface(file=path, doc=self.doc, transpose=True)
        self.doc.recompute()
        section, session = self.start(obj, top=False)
        used = arr(obj.GridPoints).reshape(obj.Rows, obj.Columns, 3)
        session.drag_handle("grid", (1, 1), [used[1, 1] + [0.0, 0.0, 4.0]])
        self.assertEqual((obj.GridFile, obj.Transpose), ("", False))
        self.assertEqual(len(self.asked), 1)
        now = arr(obj.GridPoints).reshape(obj.Rows, obj.Columns, 3)
        np.testing.assert_allclose(now[1, 1], used[1, 1] + [0, 0, 4.0])
        # given twists: the switch keeps the surface, the handle sets the twist
        twists = arr(obj.Twists)
        section.twists.setChecked(True)
        self.assertTrue(session.drag_twists)
        self.assertEqual(obj.Twist, "given")
        np.testing.assert_allclose(arr(obj.GivenTwists), twists)
        tips = session.twist_tips()
        self.assertEqual(len(tips), 4)
        # a press at the corner grabs its twist handle now (by mouse, in the view plane)
        start = self.view.getPointOnScreen(V(*tips[3]))
        send_mouse(self.view, "press", start)
        self.assertEqual(session.drag.handle.kind, "twist")
        session.abort()
        session.drag_handle("twist", 3, [tips[3] + [0.0, 0.0, 2.5]])
        s, t = list(obj.ParametersU), list(obj.ParametersV)
        expected = ed.twist_from_handle(tips[3] + [0, 0, 2.5] - now[-1, -1], s, t)
        np.testing.assert_allclose(arr(obj.GivenTwists)[3], expected, rtol=1e-9)
        surf = surface_from_part(obj.Shape.Faces[0].Surface)
        np.testing.assert_allclose(surf.twist(s[-1], t[-1]), expected, rtol=1e-6, atol=1e-6)
        np.testing.assert_allclose(arr(obj.GivenTwists)[:3], twists[:3])
        self.undo_once()
        np.testing.assert_allclose(arr(obj.GivenTwists), twists)

    def test_timing_30x30_and_screenshot(self):
        obj = self.typed_surface(self.grid(30, 30))
        section, session = self.start(obj, top=False)
        g = arr(obj.GridPoints).reshape(30, 30, 3)
        targets = [g[15, 12] + np.array([0.0, 0.0, 0.2 * i]) for i in range(1, 21)]
        session.drag_handle("grid", (15, 12), targets, live=True)
        self.assertEqual(len(print_timing("surface 30x30, grid point drag", session)), 20)
        np.testing.assert_allclose(arr(obj.TypedGrid).reshape(30, 30, 3)[15, 12], targets[-1])
        # above the budget the drag moves the handles only and rebuilds on release
        FreeCADGui.Control.closeDialog()
        obj.ViewObject.Visibility = False
        big = self.typed_surface(self.grid(70, 70))
        section, session = self.start(big, top=False)
        session.rebuild_time = 1.0                   # as measured for a slow rebuild
        g = arr(big.GridPoints).reshape(70, 70, 3)
        session.drag_handle("grid", (30, 30), [g[30, 30] + [0, 0, 0.1 * i] for i in range(1, 11)])
        self.assertFalse(session.live)
        self.assertIn("preview on release", session.step_summary())
        self.assertEqual(len(print_timing("surface 70x70 (preview on release)", session)), 10)
        self.assertLess(self.face_distance(big, g[30, 30] + [0, 0, 1.0]), 1e-7)
        big.ViewObject.Visibility = False
        FreeCADGui.Control.closeDialog()
        shown = self.typed_surface(twist="improved")
        section, session = self.start(shown, top=False)
        section.twists.setChecked(True)
        tips = session.twist_tips()
        for c, lift in enumerate((6.0, -5.0, 5.0, -6.0)):
            session.drag_handle("twist", c, [tips[c] + [0.0, 0.0, lift]])
        session.selected = ("grid", (2, 3))
        session.rebuild_preview()
        guihelpers.process_events()
        path = os.path.join(guihelpers.out_dir("screenshots"), "edit_mode_surface.png")
        self.view.saveImage(path, 900, 600, "White")
        self.assertGreater(os.path.getsize(path), 5000)

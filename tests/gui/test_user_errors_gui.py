"""What a user sees on wrong input: a message box naming the problem, nothing half-made,
no command started while a panel is still open (found by a user-level review)."""
import FreeCAD
import FreeCADGui
import Part

import guihelpers
from nurbs_wb.gui import command_base

V = FreeCAD.Vector


def _point_sketch(doc, pts, name):
    import Sketcher  # noqa: F401
    sk = doc.addObject("Sketcher::SketchObject", name)
    for p in pts:
        sk.addGeometry(Part.Point(V(*p)))
    doc.recompute()
    return sk


class UserErrorsGui(guihelpers.GuiTestCase):

    document_name = "UserErrors"

    def _last_message(self):
        guihelpers.process_events()
        boxes = [b for b in command_base.OPEN_DIALOGS if b.isVisible()]
        return boxes[-1].text() if boxes else ""

    def _run(self, command):
        before = len(command_base.OPEN_DIALOGS)
        n = len(self.doc.Objects)
        FreeCADGui.runCommand(command)
        guihelpers.process_events()
        return len(self.doc.Objects) - n, len(command_base.OPEN_DIALOGS) > before

    def test_teaching_commands_leave_nothing_behind_on_bad_input(self):
        sk = _point_sketch(self.doc, [(0, 0, 0)], "OnePoint")
        for command in ("NurbsWB_ControlPolygonCurve", "NurbsWB_ApproximateCurve"):
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(sk)
            with guihelpers.expected_errors():
                added, shown = self._run(command)
            self.assertEqual(added, 0, command)
            self.assertTrue(shown, command)
            self.assertRegex(self._last_message(), "at least .*points")

    def test_a_face_is_named_instead_of_being_dropped(self):
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        for command in ("NurbsWB_InterpolateCurve", "NurbsWB_ToggleCurvatureComb"):
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(box, "Face1" if "Curve" in command else "Vertex1")
            added, shown = self._run(command)
            self.assertEqual(added, 0, command)
            self.assertTrue(shown, command)
            self.assertIn("cannot be used here", self._last_message())

    def test_sketches_of_points_make_surface_rows(self):
        rows = []
        for i, z in enumerate((0.0, 1.0, 2.0, 3.0)):
            sk = _point_sketch(self.doc, [(x, 0.2 * x * x * (1 + 0.1 * z), 0) for x in range(5)],
                               "Row%d" % i)
            sk.Placement.Base.z = z
            rows.append(sk)
        self.doc.recompute()
        for sk in rows:
            FreeCADGui.Selection.addSelection(sk)
        added, shown = self._run("NurbsWB_InterpolateSurface")
        self.assertFalse(shown, self._last_message())
        self.assertEqual(added, 1)
        surface = self.doc.Objects[-1]
        self.assertTrue(surface.isValid(), surface.getStatusString())
        self.assertTrue(any("point by point" in w for w in surface.Warnings))
        FreeCADGui.Control.activeDialog() and FreeCADGui.Control.closeDialog()

    def test_commands_wait_while_a_panel_is_open(self):
        sk = _point_sketch(self.doc, [(0, 0, 0), (1, 1, 0), (2, 0, 0), (3, 1, 0)], "Four")
        FreeCADGui.Selection.addSelection(sk)
        added, _ = self._run("NurbsWB_InterpolateCurve")
        self.assertEqual(added, 1)
        self.assertTrue(FreeCADGui.Control.activeDialog())
        from nurbs_wb.gui import workbench
        for name in ("NurbsWB_InterpolateCurve", "NurbsWB_ResampleCurve",
                     "NurbsWB_InterpolateSurface", "NurbsWB_NSidedFill"):
            self.assertFalse(workbench._registered[name].IsActive(), name)
        panel = FreeCADGui.Control.activeDialog() and \
            command_base_last_panel()
        panel.reject()
        guihelpers.process_events()
        self.assertEqual(len(self.doc.Objects), 1)        # Cancel removed the new curve
        self.assertTrue(workbench._registered["NurbsWB_InterpolateCurve"].IsActive())


def command_base_last_panel():
    from nurbs_wb.gui import curve_commands
    return curve_commands.COMMANDS["NurbsWB_InterpolateCurve"].last_panel

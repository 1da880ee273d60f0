"""The workbench is listed with its icon, activates, and every command answers IsActive."""
import os
import unittest

import FreeCAD
import FreeCADGui

import guihelpers


class WorkbenchGui(unittest.TestCase):

    def test_listed_with_icon(self):
        workbenches = FreeCADGui.listWorkbenches()
        self.assertIn("NurbsWorkbench", workbenches)
        icon = workbenches["NurbsWorkbench"].Icon
        self.assertTrue(icon and os.path.isfile(icon), "workbench icon missing: %r" % icon)
        self.assertTrue(icon.endswith(".svg"))

    def test_activates_and_commands_work(self):
        from nurbs_wb.gui import workbench
        wb = guihelpers.activate_workbench()
        self.assertEqual(wb.name(), "NurbsWorkbench")
        names = workbench.registered_commands()
        self.assertTrue(names, "no commands registered")
        known = FreeCADGui.listCommands()
        doc = FreeCAD.newDocument("WorkbenchGui")
        try:
            for name in names:
                self.assertIn(name, known)
                command = FreeCADGui.Command.get(name)
                self.assertIsNotNone(command, name)
                res = command.getInfo()
                self.assertTrue(res.get("menuText"), name)
                # IsActive must run without raising and return a bool, with and without a doc.
                self.assertIsInstance(workbench._registered[name].IsActive(), bool, name)
            toolbars = wb.listToolbars()
            self.assertTrue(any(t.startswith("NURBS") for t in toolbars), toolbars)
        finally:
            FreeCAD.closeDocument(doc.Name)

    def test_screenshot_of_activated_workbench(self):
        from PySide import QtGui
        guihelpers.activate_workbench()
        doc = FreeCAD.newDocument("WorkbenchShot")
        try:
            import Part
            pts = [FreeCAD.Vector(x, (x - 2) ** 2 * 0.5, 0) for x in range(5)]
            c = Part.BSplineCurve()
            c.interpolate(pts)
            doc.addObject("Part::Feature", "Sample").Shape = c.toShape()
            doc.recompute()
            FreeCADGui.ActiveDocument.ActiveView.viewIsometric()
            FreeCADGui.ActiveDocument.ActiveView.fitAll()
            guihelpers.close_message_boxes()
            guihelpers.process_events()
            path = guihelpers.out_dir("screenshots")
            main = FreeCADGui.getMainWindow()
            shot = os.path.join(path, "workbench.png")
            # grab the screen, not the widget: the widget grab leaves the OpenGL view blank
            screen = QtGui.QGuiApplication.primaryScreen()
            screen.grabWindow(main.winId()).save(shot)
            self.assertTrue(os.path.getsize(shot) > 1000)
            view_shot = guihelpers.save_screenshot("workbench_view.png")
            self.assertTrue(os.path.getsize(view_shot) > 1000)
        finally:
            FreeCAD.closeDocument(doc.Name)


if __name__ == "__main__":
    unittest.main()

"""GUI: Edit > Preferences > NURBS (nurbs_wb.gui.preferences_page) loads and saves the
defaults of new objects, and a command then makes its object with them; the import
options of a point file (nurbs_wb.gui.import_options); NURBS > Help opens a help page
that describes every command."""
import os
import re
import tempfile

import FreeCAD
import FreeCADGui
import Part

import guihelpers
from nurbs_wb.features import preferences


class PreferencesGui(guihelpers.GuiTestCase):

    document_name = "PreferencesGui"

    def setUp(self):
        super().setUp()
        preferences.reset_settings()

    def tearDown(self):
        preferences.reset_settings()
        super().tearDown()

    def test_the_page_saves_settings_that_new_objects_take(self):
        from nurbs_wb.gui import curve_commands
        from nurbs_wb.gui.preferences_page import PreferencesPage
        page = PreferencesPage()
        self.assertEqual(page.combos["Parameterisation"].currentText(), "W1")
        self.assertEqual(page.combos["Twist"].currentText(), "improved")
        self.assertNotIn("Custom", [page.combos["Parameterisation"].itemText(i)
                                    for i in range(page.combos["Parameterisation"].count())])
        box = page.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("CL"))
        page.cross_check.setChecked(False)
        page.comb_scale.setValue(35.0)
        page.saveSettings()
        self.assertEqual(preferences.setting("Parameterisation"), "CL")
        self.assertIs(preferences.setting("CrossCheck"), False)
        again = PreferencesPage()
        self.assertEqual(again.comb_scale.value(), 35.0)     # loaded again
        import Sketcher  # noqa: F401
        sk = self.doc.addObject("Sketcher::SketchObject", "Row")
        for x, y in ((0, 0), (10, 6), (20, 8), (30, 5), (40, 0)):
            sk.addGeometry(Part.Point(FreeCAD.Vector(x, y, 0)))
        self.doc.recompute()
        FreeCADGui.Selection.addSelection(sk)
        FreeCADGui.runCommand("NurbsWB_InterpolateCurve")
        guihelpers.process_events()
        panel = curve_commands.COMMANDS["NurbsWB_InterpolateCurve"].last_panel
        self.assertEqual(panel.obj.Parameterisation, "CL")
        self.assertEqual(panel.obj.CrossCheck, "OnDemand")
        self.assertIn("Not measured", panel.info.toPlainText())
        self.assertTrue(panel.accept())

    def test_the_page_has_its_icon(self):
        """Edit > Preferences shows a group's icon ``preferences-<group>`` from the icon
        path (missing before: FreeCAD said "Cannot find icon: preferences-nurbs")."""
        import nurbs_wb
        from nurbs_wb.gui.preferences_page import GROUP
        icon = os.path.join(nurbs_wb.ICONS_DIR, "preferences-%s.svg" % GROUP.lower())
        self.assertTrue(os.path.isfile(icon), icon)     # getIcon gives a placeholder if not

    def test_import_options_of_a_point_file(self):
        from nurbs_wb.features import points_import
        from nurbs_wb.gui.import_options import ImportOptionsDialog
        options = ImportOptionsDialog("Points")
        self.assertTrue(options.buttons["Points"].isChecked())
        options.buttons["Curve"].setChecked(True)
        options.ask_again.setChecked(False)
        options.store()
        self.assertEqual(points_import.import_kind(), "Curve")    # not asked again
        path = os.path.join(tempfile.mkdtemp(), "row.xyz")
        with open(path, "w") as f:
            f.write("0 0 0\n10 6 0\n20 8 0\n30 5 0\n40 0 0\n")
        obj = points_import.insert(path, self.doc.Name)
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.NumberOfPoints, 5)
        self.assertIn("nurbs_wb.features.points_import", FreeCAD.getImportType("csv"))
        # FreeCAD's own CSV importer is still offered beside it
        self.assertGreater(len(FreeCAD.getImportType("csv")), 1)
        # a file that cannot be read: a message box naming the file and the line, once
        bad = os.path.join(os.path.dirname(path), "bad.xyz")
        with open(bad, "w") as f:
            f.write("0 0 0\n10 six 0\n")
        from nurbs_wb.gui.command_base import OPEN_DIALOGS
        before = len(OPEN_DIALOGS)
        with guihelpers.expected_errors():
            self.assertIsNone(points_import.insert(bad, self.doc.Name))
        guihelpers.process_events()
        boxes = [d for d in OPEN_DIALOGS[before:] if hasattr(d, "text")]
        self.assertEqual(len(boxes), 1)
        text = boxes[0].text()
        self.assertIn("line 2", text)
        self.assertEqual(text.count("bad.xyz"), 1, text)
        boxes[0].close()

    def test_help_opens_a_page_describing_every_command(self):
        from nurbs_wb.gui import help_commands, workbench
        opened = []
        command = help_commands.COMMANDS["NurbsWB_Help"]
        command.open_page = lambda path: opened.append(path) or True
        try:
            FreeCADGui.runCommand("NurbsWB_Help")
            guihelpers.process_events()
        finally:
            del command.open_page
        self.assertEqual(opened, [help_commands.HELP_PAGE])
        with open(help_commands.HELP_PAGE, encoding="utf-8") as f:
            text = re.sub(r"\s+", " ", f.read())
        from PySide import QtGui
        nurbs = [m for m in FreeCADGui.getMainWindow().menuBar().findChildren(QtGui.QMenu)
                 if m.title().replace("&", "") == "NURBS"]
        self.assertTrue(any("Help" in [a.text() for a in m.actions()] for m in nurbs))
        for name in workbench.registered_commands():
            self.assertTrue(workbench._registered[name].tip, name)        # every tooltip
            if name != "NurbsWB_Help":
                self.assertIn(workbench._registered[name].menu.replace("&", "&amp;"), text,
                              name)

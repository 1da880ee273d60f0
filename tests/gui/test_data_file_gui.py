"""GUI: a reopened document does not read a data file outside its folder until the user
confirms it with *Re-link data file*; the confirmation is this user's (FreeCAD parameters),
so the next opening reads the file without asking."""
import os

import FreeCAD
import FreeCADGui

import guihelpers
from nurbs_wb.tempdirs import temporary_folder

PTS = [(0, 0, 0), (1, 1, 0), (2, 0, 0), (3, 1, 0)]
SENTINEL = [(0, 0, 0), (1, 7.77, 0), (2, 0, 0), (3, 7.77, 0), (4, 0, 0)]


def _write(path, pts):
    with open(path, "w") as fh:
        fh.write("x,y,z\n" + "\n".join("%r,%r,%r" % tuple(p) for p in pts) + "\n")


class DataFileGui(guihelpers.GuiTestCase):

    command_module = "nurbs_wb.gui.data_file_commands"

    def setUp(self):
        super().setUp()
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        top = temporary_folder("gui")
        for sub in ("proj", "secret"):
            os.makedirs(os.path.join(top, sub))
        self.secret = os.path.join(top, "secret", "private.csv")
        _write(self.secret, PTS)
        self.path = os.path.join(top, "proj", "doc.FCStd")
        self.doc.saveAs(self.path)
        make_interpolated_curve(file=self.secret, doc=self.doc, parameterisation="CL")
        self.doc.save()

    def tearDown(self):
        from nurbs_wb.fc import data_files
        data_files.forget(self.secret)
        super().tearDown()

    def _reopen(self):
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.openDocument(self.path)
        FreeCADGui.Selection.clearSelection()
        return self.doc.getObject("InterpolatedCurve")

    def test_relink_confirms_the_outside_file(self):
        from PySide import QtGui
        from nurbs_wb.features.data_file import needs_confirmation
        from nurbs_wb.fc import data_files
        data_files.forget(self.secret)          # as for another user of the document
        _write(self.secret, SENTINEL)
        curve = self._reopen()
        self.assertTrue(needs_confirmation(curve))
        self.doc.recompute()
        self.assertNotIn(7.77, {round(v.y, 6) for v in curve.DataPoints})   # not read
        asked = []
        original = QtGui.QMessageBox.question
        QtGui.QMessageBox.question = staticmethod(
            lambda *a, **k: asked.append(a[2]) or QtGui.QMessageBox.Yes)
        try:
            FreeCADGui.runCommand("NurbsWB_RelinkDataFile")
            guihelpers.process_events()
        finally:
            QtGui.QMessageBox.question = original
        self.assertEqual(len(asked), 1)
        self.assertIn(os.path.realpath(self.secret), os.path.realpath(
            asked[0].split("\n")[1]))
        self.assertFalse(needs_confirmation(curve))
        self.assertTrue(curve.isValid())
        self.assertIn(7.77, {round(v.y, 6) for v in curve.DataPoints})      # read now
        self.assertTrue(data_files.is_confirmed(self.secret))
        self.doc.save()
        _write(self.secret, [(x, 3.33 * y, z) for x, y, z in SENTINEL])
        curve = self._reopen()                  # confirmed by this user: read on opening
        self.assertFalse(needs_confirmation(curve))
        self.doc.recompute()
        self.assertTrue(curve.isValid())
        self.assertIn(round(3.33 * 7.77, 6), {round(v.y, 6) for v in curve.DataPoints})

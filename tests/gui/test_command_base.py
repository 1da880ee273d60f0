"""GUI: the file dialogs of the commands (nurbs_wb.gui.command_base.ask_open_file) open in
the folder used last, kept in FreeCAD's parameter store; the first time in the home folder."""
import os
import tempfile

import guihelpers
from nurbs_wb.gui import command_base


class FileDialogGui(guihelpers.GuiTestCase):

    document_name = "FileDialogGui"

    def setUp(self):
        super().setUp()
        from PySide import QtGui
        self.params = command_base.FreeCAD.ParamGet(command_base.PARAMETERS)
        self.params.RemString("LastFolder")
        self.saved = QtGui.QFileDialog.getOpenFileName
        self.asked = []
        self.answer = ""

        def fake(parent, caption, folder, file_filter):
            self.asked.append(folder)
            return self.answer, file_filter

        QtGui.QFileDialog.getOpenFileName = staticmethod(fake)

    def tearDown(self):
        from PySide import QtGui
        QtGui.QFileDialog.getOpenFileName = self.saved
        self.params.RemString("LastFolder")
        super().tearDown()

    def test_the_dialog_opens_where_the_last_file_was_chosen(self):
        folder = tempfile.mkdtemp()
        self.answer = os.path.join(folder, "points.csv")
        self.assertEqual(command_base.ask_open_file("Points", "*.csv"), self.answer)
        self.assertEqual(self.asked[-1], os.path.expanduser("~"))
        self.assertEqual(self.params.GetString("LastFolder"), folder)
        self.answer = ""                                  # cancelled: the folder stays
        self.assertEqual(command_base.ask_open_file("Points", "*.csv"), "")
        self.assertEqual(self.asked[-1], folder)
        self.assertEqual(command_base.last_folder(), folder)

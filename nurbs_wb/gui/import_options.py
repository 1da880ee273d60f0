"""The import options of a point file (File > Open / Import of CSV, TXT, XYZ): a Points
object or an interpolated curve (:mod:`nurbs_wb.features.points_import`)."""
from nurbs_wb.features import preferences
from nurbs_wb.gui.translation import tr

#: kind -> the choice's text
CHOICES = (("Points", "A Points object (the file's points, as read now)"),
           ("Curve", "An interpolated curve through the points (follows the file)"))


class ImportOptionsDialog:
    """The dialog; ``dialog``, its radio buttons ``buttons`` (by kind) and ``ask_again``."""

    def __init__(self, kind):
        from PySide import QtGui
        import FreeCADGui
        self.dialog = QtGui.QDialog(FreeCADGui.getMainWindow())
        self.dialog.setWindowTitle(tr("Import a point file"))
        layout = QtGui.QVBoxLayout(self.dialog)
        layout.addWidget(QtGui.QLabel(tr("Import the points as:")))
        self.buttons = {}
        for key, text in CHOICES:
            button = QtGui.QRadioButton(tr(text))
            button.setChecked(key == kind)
            layout.addWidget(button)
            self.buttons[key] = button
        self.ask_again = QtGui.QCheckBox(tr("Ask on each import (else: Edit > Preferences > "
                                            "NURBS)"))
        self.ask_again.setChecked(True)
        layout.addWidget(self.ask_again)
        box = QtGui.QDialogButtonBox(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)
        box.accepted.connect(self.dialog.accept)
        box.rejected.connect(self.dialog.reject)
        layout.addWidget(box)

    def chosen(self):
        """The kind checked now."""
        return next(k for k, b in self.buttons.items() if b.isChecked())

    def store(self):
        """Remember the choice (and whether to ask again) as the import options."""
        preferences.set_setting("PointFileImport", self.chosen())
        preferences.set_setting("AskPointFileImport", self.ask_again.isChecked())


def ask_import_kind(kind):
    """Ask how to import a point file (``kind`` preselected): the kind, or None if the
    user cancelled."""
    options = ImportOptionsDialog(kind)
    if not options.dialog.exec_():
        return None
    options.store()
    return options.chosen()

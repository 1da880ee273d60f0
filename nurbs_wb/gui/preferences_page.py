"""Edit > Preferences > NURBS: the defaults of new objects (docs/design.md#conv-preferences).

A Python preference page (``FreeCADGui.addPreferencePage(PreferencesPage, "NURBS")``):
FreeCAD shows ``form`` and calls :meth:`~PreferencesPage.loadSettings` and
:meth:`~PreferencesPage.saveSettings`, which read and write
:mod:`nurbs_wb.features.preferences`.  The method choices come from the registry
(:mod:`nurbs_wb.core.methods`), without the ones that need data typed per object (Custom).
"""
from nurbs_wb.core import methods
from nurbs_wb.features import preferences
from nurbs_wb.gui.translation import tr

#: (setting, label, method kind, scope) of the combo boxes
METHOD_SETTINGS = (
    ("Parameterisation", "Parameterisation", "param", "curve"),
    ("Magnitudes", "End magnitudes", "mag", "curve"),
    ("Knots", "Knots", "knots", "curve"),
    ("Twist", "Corner twist (surfaces)", "twist", "surface"),
    ("Spacing", "Spacing (resampled curves)", "spacing", "resample"),
)


def default_choices(kind, scope):
    """The methods a new object can start with (not Custom: it needs data per object)."""
    return [m for m in methods.records(kind, scope) if m.id != "Custom"]


class PreferencesPage:
    """The NURBS page of FreeCAD's preferences dialog."""

    def __init__(self, parent=None):
        from PySide import QtCore, QtGui
        self.form = QtGui.QWidget(parent)
        self.form.setWindowTitle(tr("NURBS"))
        layout = QtGui.QFormLayout(self.form)
        note = QtGui.QLabel(tr("Defaults of new objects. Objects already in a document keep "
                               "their settings; the task panels change them per object."))
        note.setWordWrap(True)
        layout.addRow(note)
        self.combos = {}
        for name, label, kind, scope in METHOD_SETTINGS:
            box = QtGui.QComboBox()
            for i, m in enumerate(default_choices(kind, scope)):
                box.addItem(m.id)
                box.setItemData(i, tr(m.label), QtCore.Qt.ToolTipRole)
            box.setToolTip(tr(preferences.SETTINGS[name][2].capitalize()))
            layout.addRow(tr(label), box)
            self.combos[name] = box
        self.comb_scale = QtGui.QDoubleSpinBox()
        self.comb_scale.setRange(1.0, 100.0)
        self.comb_scale.setSuffix(" %")
        self.comb_scale.setToolTip(tr("Longest tooth of a new curvature comb, as a share of "
                                      "the size of the shape it is drawn on"))
        layout.addRow(tr("Curvature comb scale"), self.comb_scale)
        self.cross_check = QtGui.QCheckBox(tr("Cross-check new curves and surfaces with "
                                              "OpenCASCADE"))
        self.cross_check.setToolTip(tr("Compare each recompute with OpenCASCADE's "
                                       "interpolant (off: faster)"))
        layout.addRow(self.cross_check)
        from nurbs_wb.gui.import_options import CHOICES
        self.import_kind = QtGui.QComboBox()
        for key, text in CHOICES:
            self.import_kind.addItem(tr(text), key)
        self.import_kind.setToolTip(tr("What File > Open and File > Import make of a CSV, "
                                       "TXT or XYZ point file"))
        layout.addRow(tr("Point files"), self.import_kind)
        self.ask_import = QtGui.QCheckBox(tr("Ask on each import of a point file"))
        layout.addRow(self.ask_import)
        self.loadSettings()

    def loadSettings(self):  # noqa: N802 (FreeCAD's name)
        for name, box in self.combos.items():
            index = box.findText(str(preferences.setting(name)))
            box.setCurrentIndex(max(index, 0))
        self.comb_scale.setValue(preferences.setting("CombScale"))
        self.cross_check.setChecked(preferences.setting("CrossCheck"))
        self.import_kind.setCurrentIndex(
            max(self.import_kind.findData(preferences.setting("PointFileImport")), 0))
        self.ask_import.setChecked(preferences.setting("AskPointFileImport"))

    def saveSettings(self):  # noqa: N802 (FreeCAD's name)
        for name, box in self.combos.items():
            preferences.set_setting(name, box.currentText())
        preferences.set_setting("CombScale", self.comb_scale.value())
        preferences.set_setting("CrossCheck", self.cross_check.isChecked())
        preferences.set_setting("PointFileImport", self.import_kind.currentData())
        preferences.set_setting("AskPointFileImport", self.ask_import.isChecked())


#: the page's group in Edit > Preferences; FreeCAD shows the icon ``preferences-<group in
#: lower case>`` of its icon path beside it (``resources/icons/preferences-nurbs.svg``)
GROUP = "NURBS"


def register():
    """Add the page to Edit > Preferences (group :data:`GROUP`)."""
    import FreeCADGui
    FreeCADGui.addPreferencePage(PreferencesPage, GROUP)

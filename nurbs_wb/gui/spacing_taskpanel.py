"""Task panel of the resampled curve: spacing, point count and interpolation options
with a live preview (every change recomputes the object) and the measured errors.

OK / Cancel is one undo step: the panel runs inside a transaction opened by the
command (new object: Cancel removes it) or by itself on edit (Cancel restores).
"""
COMBOS = (("Spacing", "Spacing method"), ("CountMode", "Point count"),
          ("Parameterisation", "Parameterisation"), ("Magnitudes", "End magnitudes"))


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = []
    if not obj.isValid():
        lines.append("ERROR: %s" % (obj.getStatusString() or "invalid"))
        lines.append("(the last good result is kept)")
        lines.append("")
    lines.append("%d points (%s spacing, count: %s)" % (obj.PointCount, obj.Spacing,
                                                        obj.CountMode))
    lines.append("Max positional error: %.4g" % obj.MaxPositionalError)
    if obj.MaxCurvatureError >= 0:
        lines.append("Max relative curvature error: %.3f %%" % obj.MaxCurvatureError)
    lines.append("Spacing condition: %.3g" % obj.Condition)
    lines.append("Source evaluated as: %s" % obj.SourceKind)
    for w in obj.Warnings:
        lines.append("Warning: %s" % w)
    return "\n".join(lines)


class ResampleTaskPanel:
    """``self.form`` + accept/reject for resampled curves."""

    last_instance = None

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        ResampleTaskPanel.last_instance = self
        self.obj = obj
        self.doc = obj.Document
        self.new = new
        self.via_edit = via_edit
        if not new:
            self.doc.openTransaction("Edit %s" % obj.Label)
        self.form = QtGui.QWidget()
        self.form.setWindowTitle("Resampled curve")
        layout = QtGui.QFormLayout(self.form)
        self.combos = {}
        for prop, label in COMBOS:
            box = QtGui.QComboBox()
            box.addItems(list(obj.getEnumerationsOfProperty(prop)))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.setCurrentIndex(box.findText(str(getattr(obj, prop))))
            box.currentIndexChanged.connect(lambda _i, p=prop: self._combo_changed(p))
            layout.addRow(label, box)
            self.combos[prop] = box
        self.count = QtGui.QSpinBox()
        self.count.setRange(2, 10000)
        self.count.setValue(int(obj.Count))
        self.count.setToolTip(obj.getDocumentationOfProperty("Count"))
        self.count.valueChanged.connect(lambda v: self.set_property("Count", int(v)))
        layout.addRow("Count (fixed)", self.count)
        self.extra = QtGui.QCheckBox("One extra point per convex section (winding)")
        self.extra.setChecked(bool(obj.ExtraPerSection))
        self.extra.toggled.connect(lambda v: self.set_property("ExtraPerSection", bool(v)))
        layout.addRow(self.extra)
        self.tols = {}
        for prop, label in (("PositionalTolerance", "Positional tolerance"),
                            ("CurvatureTolerance", "Curvature tolerance %")):
            box = QtGui.QDoubleSpinBox()
            box.setDecimals(8)
            box.setRange(0.0, 1e6)
            box.setSingleStep(1e-4 if prop == "PositionalTolerance" else 0.5)
            box.setValue(float(getattr(obj, prop)))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.editingFinished.connect(lambda p=prop: self._tol_changed(p))
            layout.addRow(label, box)
            self.tols[prop] = box
        self.info = QtGui.QPlainTextEdit()
        self.info.setReadOnly(True)
        self.info.setMinimumHeight(140)
        layout.addRow(self.info)
        self.update_info()

    def _combo_changed(self, prop):
        self.set_property(prop, self.combos[prop].currentText())

    def _tol_changed(self, prop):
        self.set_property(prop, float(self.tols[prop].value()))

    def set_property(self, prop, value):
        """Set one property and recompute (live preview; failures keep the last shape)."""
        if getattr(self.obj, prop) != value:
            setattr(self.obj, prop, value)
            self.obj.recompute()
        self.update_info()

    def update_info(self):
        self.info.setPlainText(summary_text(self.obj))

    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)

    def accept(self):
        self.doc.recompute()
        if not self.obj.isValid():
            from PySide import QtGui
            QtGui.QMessageBox.warning(self.form, "Resampled curve",
                                      "The points cannot be placed with these settings:\n%s\n"
                                      "Change an option or Cancel." % self.obj.getStatusString())
            self.update_info()
            return False
        self.doc.commitTransaction()
        self._close()
        return True

    def reject(self):
        self.doc.abortTransaction()
        self.doc.recompute()
        self._close()
        return True

    def _close(self):
        import FreeCADGui
        if self.via_edit:
            FreeCADGui.ActiveDocument.resetEdit()
        else:
            FreeCADGui.Control.closeDialog()

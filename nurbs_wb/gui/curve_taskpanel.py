"""Task panel of the interpolated curve: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the data parameters, end magnitudes, the OCC cross-check and the warnings, or
the error message of an invalid build.  OK / Cancel is ONE undo step: the panel
runs inside a document transaction opened by the command (new object: Cancel
removes it) or by ``setEdit`` (existing object: Cancel restores every property).
"""
from nurbs_wb.features.interpolated_curve import ENUMERATIONS

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "End magnitudes"),
          ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"),
          ("EndTangentMode", "End tangents"))
CHECKS = (("Constrained", "Constrained (end derivatives)"), ("Closed", "Closed (periodic)"))


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = []
    if not obj.isValid():
        lines.append("ERROR: %s" % (obj.getStatusString() or "invalid"))
        lines.append("(the last good curve is kept)")
        lines.append("")
    lines.append("%d data points" % obj.NumberOfPoints)
    params = ", ".join("%.6g" % s for s in obj.DataParameters)
    lines.append("Parameters: %s" % params)
    if len(obj.EndMagnitudes):
        lines.append("End magnitudes: tau0 = %.6g, tauM = %.6g" % tuple(obj.EndMagnitudes))
    else:
        lines.append("End magnitudes: none (unconstrained or closed)")
    lines.append("Tangents: %s" % obj.TangentSource)
    lines.append("OCC cross-check: %s" % obj.CrossCheckMode)
    lines.append("  max deviation %.3g (relative %.3g)" % (obj.CrossCheckDeviation,
                                                          obj.CrossCheckRelative))
    if obj.CrossCheckPoleDifference >= 0:
        lines.append("  pole difference (relative) %.3g" % obj.CrossCheckPoleDifference)
    for w in obj.Warnings:
        lines.append("Warning: %s" % w)
    return "\n".join(lines)


class CurveTaskPanel:
    """``self.form`` + accept/reject for :class:`InterpolatedCurve` objects."""

    last_instance = None   # the most recent panel (for scripts and tests)

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        CurveTaskPanel.last_instance = self
        self.obj = obj
        self.doc = obj.Document
        self.new = new
        self.via_edit = via_edit
        if not new:  # the command opened the transaction of a new object already
            self.doc.openTransaction("Edit %s" % obj.Label)
        self.form = QtGui.QWidget()
        self.form.setWindowTitle("Interpolated curve")
        layout = QtGui.QFormLayout(self.form)
        self.combos = {}
        for prop, label in COMBOS:
            box = QtGui.QComboBox()
            box.addItems(list(ENUMERATIONS[prop]))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.setCurrentIndex(box.findText(str(getattr(obj, prop))))
            box.currentIndexChanged.connect(lambda _i, p=prop: self._combo_changed(p))
            layout.addRow(label, box)
            self.combos[prop] = box
        self.degree = QtGui.QSpinBox()
        self.degree.setRange(1, 25)
        self.degree.setValue(int(obj.Degree))
        self.degree.setToolTip(obj.getDocumentationOfProperty("Degree"))
        self.degree.valueChanged.connect(self._degree_changed)
        layout.addRow("Degree", self.degree)
        self.checks = {}
        for prop, label in CHECKS:
            box = QtGui.QCheckBox(label)
            box.setChecked(bool(getattr(obj, prop)))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.toggled.connect(lambda _v, p=prop: self._check_changed(p))
            layout.addRow(box)
            self.checks[prop] = box
        self.polygon = QtGui.QCheckBox("Show control polygon")
        vobj = getattr(obj, "ViewObject", None)
        self.polygon.setChecked(bool(getattr(vobj, "ShowControlPolygon", False)))
        self.polygon.toggled.connect(self._polygon_toggled)
        layout.addRow(self.polygon)
        self.info = QtGui.QPlainTextEdit()
        self.info.setReadOnly(True)
        self.info.setMinimumHeight(160)
        layout.addRow(self.info)
        self.update_info()

    # -- live preview ------------------------------------------------------------------
    def _combo_changed(self, prop):
        self.set_property(prop, self.combos[prop].currentText())

    def _check_changed(self, prop):
        self.set_property(prop, self.checks[prop].isChecked())

    def _degree_changed(self, value):
        self.set_property("Degree", int(value))

    def _polygon_toggled(self, value):
        vobj = getattr(self.obj, "ViewObject", None)
        if vobj is not None:
            vobj.ShowControlPolygon = bool(value)

    def set_property(self, prop, value):
        """Set one property and recompute (a failed build keeps the last good shape)."""
        if getattr(self.obj, prop) != value:
            setattr(self.obj, prop, value)
            self.obj.recompute()
        self.update_info()

    def update_info(self):
        self.info.setPlainText(summary_text(self.obj))

    # -- buttons -----------------------------------------------------------------------
    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)

    def accept(self):
        self.doc.recompute()
        if not self.obj.isValid():
            from PySide import QtGui
            QtGui.QMessageBox.warning(self.form, "Interpolated curve",
                                      "The curve cannot be built with these settings:\n%s\n"
                                      "Change a method or Cancel." % self.obj.getStatusString())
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

"""Task panel of the interpolated surface: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the grid size, parameters, the corner twists used (next to Adini's), λ, the
OCC cross-check and the warnings, or the error of an invalid build.  OK / Cancel is
ONE undo step: the panel runs inside a document transaction opened by the command
(new object: Cancel removes it) or by ``setEdit`` (existing object: Cancel restores
every property).
"""
import FreeCAD

from nurbs_wb.features.interpolated_surface import ENUMERATIONS

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "Cross-derivative magnitudes"),
          ("Twist", "Twist vectors"), ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"),
          ("RowMode", "Rows from sketches/wires"))
CHECKS = (("Constrained", "Constrained (cross-boundary derivatives + twists)"),
          ("LambdaLimit", "Improved twist: limit λ (6.21)"), ("Transpose", "Swap u and v"))
_ACTIVE = []   # the panel on screen (FreeCAD holds it; kept here for scripts and tests)


def active_panel():
    """The :class:`SurfaceTaskPanel` currently shown, or None."""
    import FreeCADGui
    if _ACTIVE and FreeCADGui.Control.activeDialog():
        return _ACTIVE[-1]
    return None


SPINS = (("DegreeU", "Degree u", 1, 25), ("DegreeV", "Degree v", 1, 25),
         ("PointsPerRow", "Points per row (0 = auto)", 0, 10000))


def _vec(v):
    return "(%.6g, %.6g, %.6g)" % (v.x, v.y, v.z)


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = []
    if not obj.isValid():
        lines.append("ERROR: %s" % (obj.getStatusString() or "invalid"))
        lines.append("(the last good surface is kept)")
        lines.append("")
    lines.append("Grid: %d rows x %d columns" % (obj.Rows, obj.Columns))
    lines.append("Parameters u: %s" % ", ".join("%.4g" % s for s in obj.ParametersU))
    lines.append("Parameters v: %s" % ", ".join("%.4g" % s for s in obj.ParametersV))
    if len(obj.Twists):
        lines.append("Twists (%s):" % obj.Twist)
        adini = list(obj.AdiniTwists)
        for k, (lab, t) in enumerate(zip(obj.TwistCorners, obj.Twists)):
            extra = "   adini %s" % _vec(adini[k]) if k < len(adini) and obj.Twist != "adini" \
                else ""
            lines.append("  %s %s%s" % (lab, _vec(t), extra))
        if obj.Lambda >= 0:
            lines.append("  lambda = %.7g" % obj.Lambda)
    else:
        lines.append("Twists: none (unconstrained)")
    lines.append("OCC cross-check: max deviation %.3g (relative %.3g)"
                 % (obj.CrossCheckDeviation, obj.CrossCheckRelative))
    lines.append("  %s" % obj.CrossCheckNote)
    for w in obj.Warnings:
        lines.append("Warning: %s" % w)
    return "\n".join(lines)


class SurfaceTaskPanel:
    """``self.form`` + accept/reject for :class:`InterpolatedSurface` objects."""

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        self.obj = obj
        self.doc = obj.Document
        self.new = new
        self.via_edit = via_edit
        if not new:  # the command opened the transaction of a new object already
            self.doc.openTransaction("Edit %s" % obj.Label)
        self.form = QtGui.QWidget()
        self.form.setWindowTitle("Interpolated surface")
        layout = QtGui.QFormLayout(self.form)
        self.combos, self.checks, self.spins = {}, {}, {}
        for prop, label in COMBOS:
            box = QtGui.QComboBox()
            box.addItems(list(ENUMERATIONS[prop]))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.setCurrentIndex(box.findText(str(getattr(obj, prop))))
            box.currentIndexChanged.connect(lambda _i, p=prop: self._combo_changed(p))
            layout.addRow(label, box)
            self.combos[prop] = box
        for prop, label, lo, hi in SPINS:
            spin = QtGui.QSpinBox()
            spin.setRange(lo, hi)
            spin.setValue(int(getattr(obj, prop)))
            spin.setToolTip(obj.getDocumentationOfProperty(prop))
            spin.valueChanged.connect(lambda v, p=prop: self.set_property(p, int(v)))
            layout.addRow(label, spin)
            self.spins[prop] = spin
        for prop, label in CHECKS:
            box = QtGui.QCheckBox(label)
            box.setChecked(bool(getattr(obj, prop)))
            box.setToolTip(obj.getDocumentationOfProperty(prop))
            box.toggled.connect(lambda _v, p=prop: self._check_changed(p))
            layout.addRow(box)
            self.checks[prop] = box
        self.net = QtGui.QCheckBox("Show control net and data points")
        vobj = getattr(obj, "ViewObject", None)
        self.net.setChecked(bool(getattr(vobj, "ShowControlNet", False)))
        self.net.toggled.connect(self._net_toggled)
        layout.addRow(self.net)
        self.info = QtGui.QPlainTextEdit()
        self.info.setReadOnly(True)
        self.info.setMinimumHeight(180)
        layout.addRow(self.info)
        self.update_info()
        _ACTIVE[:] = [self]

    # -- live preview ------------------------------------------------------------------
    def _combo_changed(self, prop):
        self.set_property(prop, self.combos[prop].currentText())

    def _check_changed(self, prop):
        self.set_property(prop, self.checks[prop].isChecked())

    def _net_toggled(self, value):
        vobj = getattr(self.obj, "ViewObject", None)
        if vobj is not None and "ShowControlNet" in vobj.PropertiesList:
            vobj.ShowControlNet = bool(value)
            vobj.ShowDataPoints = bool(value)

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
            QtGui.QMessageBox.warning(self.form, "Interpolated surface",
                                      "The surface cannot be built with these settings:\n%s\n"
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

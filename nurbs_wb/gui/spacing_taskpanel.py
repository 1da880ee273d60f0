"""Task panel of the resampled curve: spacing, point count and interpolation options
with a live preview (every change recomputes the object) and the measured errors.

OK / Cancel is one undo step: the panel runs inside a transaction opened by the
command (new object: Cancel removes it) or by itself on edit (Cancel restores).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel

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


class ResampleTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for resampled curves."""

    last_instance = None
    title = "Resampled curve"
    invalid_message = "The points cannot be placed with these settings:\n%s\n" \
                      "Change an option or Cancel."

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        super().__init__(obj, new, via_edit)
        ResampleTaskPanel.last_instance = self
        layout = QtGui.QFormLayout(self.form)
        self.combos = self.add_combos(layout, COMBOS)
        self.count = self.add_spins(layout, (("Count", "Count (fixed)", 2, 10000),))["Count"]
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
        layout.addRow(self.add_info(140))
        self.update_info()

    def _tol_changed(self, prop):
        self.set_property(prop, float(self.tols[prop].value()))

    def summary(self):
        return summary_text(self.obj)

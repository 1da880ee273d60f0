"""Task panel of the interpolated curve: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the data parameters, end magnitudes, the OCC cross-check and the warnings, or
the error message of an invalid build.  OK / Cancel is ONE undo step: the panel
runs inside a document transaction opened by the command (new object: Cancel
removes it) or by ``setEdit`` (existing object: Cancel restores every property).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel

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


class CurveTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedCurve` objects."""

    last_instance = None   # the most recent panel (for scripts and tests)
    title = "Interpolated curve"
    invalid_message = "The curve cannot be built with these settings:\n%s\n" \
                      "Change a method or Cancel."

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        super().__init__(obj, new, via_edit)
        CurveTaskPanel.last_instance = self
        layout = QtGui.QFormLayout(self.form)
        self.combos = self.add_combos(layout, COMBOS)
        self.degree = self.add_spins(layout, (("Degree", "Degree", 1, 25),))["Degree"]
        self.checks = self.add_checks(layout, CHECKS)
        self.polygon = QtGui.QCheckBox("Show control polygon")
        vobj = getattr(obj, "ViewObject", None)
        self.polygon.setChecked(bool(getattr(vobj, "ShowControlPolygon", False)))
        self.polygon.toggled.connect(self._polygon_toggled)
        layout.addRow(self.polygon)
        layout.addRow(self.add_info(160))
        self.update_info()

    def _polygon_toggled(self, value):
        vobj = getattr(self.obj, "ViewObject", None)
        if vobj is not None:
            vobj.ShowControlPolygon = bool(value)

    def summary(self):
        return summary_text(self.obj)

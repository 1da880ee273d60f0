"""Task panel of the interpolated surface: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the grid size, parameters, the corner twists used (next to Adini's), λ, the
OCC cross-check and the warnings, or the error of an invalid build.  OK / Cancel is
ONE undo step: the panel runs inside a document transaction opened by the command
(new object: Cancel removes it) or by ``setEdit`` (existing object: Cancel restores
every property).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel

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


class SurfaceTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedSurface` objects."""

    title = "Interpolated surface"
    invalid_message = "The surface cannot be built with these settings:\n%s\n" \
                      "Change a method or Cancel."

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        super().__init__(obj, new, via_edit)
        layout = QtGui.QFormLayout(self.form)
        self.combos = self.add_combos(layout, COMBOS)
        self.spins = self.add_spins(layout, SPINS)
        self.checks = self.add_checks(layout, CHECKS)
        self.net = QtGui.QCheckBox("Show control net and data points")
        vobj = getattr(obj, "ViewObject", None)
        self.net.setChecked(bool(getattr(vobj, "ShowControlNet", False)))
        self.net.toggled.connect(self._net_toggled)
        layout.addRow(self.net)
        layout.addRow(self.add_info(180))
        self.update_info()
        _ACTIVE[:] = [self]

    def _net_toggled(self, value):
        vobj = getattr(self.obj, "ViewObject", None)
        if vobj is not None and "ShowControlNet" in vobj.PropertiesList:
            vobj.ShowControlNet = bool(value)
            vobj.ShowDataPoints = bool(value)

    def summary(self):
        return summary_text(self.obj)

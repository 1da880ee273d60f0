"""Task panel of the interpolated curve: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the data parameters, end magnitudes, the OCC cross-check and the warnings, or
the error message of an invalid build.  OK / Cancel is ONE undo step: the panel
runs inside a document transaction opened by the command (new object: Cancel
removes it) or by ``setEdit`` (existing object: Cancel restores every property).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, crosscheck_text, summary_with_status
from nurbs_wb.gui.translation import tr

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "End magnitudes"),
          ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"))
CHECKS = (("Constrained", "Constrained (end derivatives)"), ("Closed", "Closed (periodic)"))


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = [tr("%d data points") % obj.NumberOfPoints,
             tr("Parameters: %s") % ", ".join("%.6g" % s for s in obj.DataParameters)]
    if len(obj.EndMagnitudes):
        lines.append(tr("End magnitudes: tau0 = %.6g, tauM = %.6g") % tuple(obj.EndMagnitudes))
    else:
        lines.append(tr("End magnitudes: none (unconstrained or closed)"))
    lines.append(tr("Tangents: %s") % tangent_source_text(obj.TangentSource))
    lines.append(tr("OCC cross-check (%s): %s") % (obj.CrossCheckMode.split(" ")[0],
                                                   crosscheck_text(obj, "curve")))
    lines += [tr("Join %s") % line for line in obj.Continuity]
    return summary_with_status(obj, lines, "curve")


def tangent_source_text(source):
    """Where the tangents came from, in words: ``"estimated:circle"`` -> "estimated: tangent
    of the circle through three consecutive points" (the registry's label)."""
    from nurbs_wb.core import methods
    given, _, method = source.partition("estimated:")
    try:
        how = tr(methods.get("tangent", method).label) if method else ""
    except Exception:           # an identifier of another version: show it as it is
        how = method
    if given == "given+":
        return tr("given where typed, else estimated: %s") % how
    if method:
        return tr("estimated: %s") % how
    return {"given": tr("given at every point"), "none": tr("not needed (no end or point "
                                                            "tangents used)")}.get(source, source)


class CurveTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedCurve` objects."""

    title, subject = "Interpolated curve", "curve"
    COMBOS, CHECKS = COMBOS, CHECKS
    SPINS = (("Degree", "Degree", 1, 25),)
    OVERLAY = ("Show control polygon", ("ShowControlPolygon",))
    INFO_HEIGHT = 160

    def __init__(self, obj, new=False, via_edit=False):
        self.ends = None
        super().__init__(obj, new, via_edit)
        self.build_form()
        self.degree, self.polygon = self.spins["Degree"], self.overlay
        from nurbs_wb.gui.curve_edit import CurveEditSession
        from nurbs_wb.gui.edit_section import add_edit_section
        self.edit_section = add_edit_section(self, CurveEditSession)

    def add_controls(self, layout):
        """The end-condition section (:mod:`nurbs_wb.gui.end_conditions_section`)."""
        from nurbs_wb.gui.end_conditions_section import EndConditionsSection
        self.ends = EndConditionsSection(self)
        layout.addRow(self.ends.widget)

    def update_info(self):
        super().update_info()
        if self.ends is not None:
            self.ends.load()

    def summary(self):
        return summary_text(self.obj)

    def accept(self):
        done = super().accept()
        if done and self.ends is not None:
            self.ends.close()
        return done

    def reject(self):
        if self.ends is not None:
            self.ends.close()
        return super().reject()

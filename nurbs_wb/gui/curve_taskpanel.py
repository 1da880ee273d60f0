"""Task panel of the interpolated curve: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the data parameters, end magnitudes, the OCC cross-check, the segments that took the
W0RP fallback (docs/methods.md#decision-w-fallback) and the warnings, or the error message
of an invalid build.  OK / Cancel is ONE undo step: the panel runs inside a document
transaction opened by the command (new object: Cancel removes it) or by ``setEdit``
(existing object: Cancel restores every property).

Every choice can be completed here: Custom parameters shows a table of the values (one per
point, filled with the parameters in use), Custom magnitudes the two end values, and the end
conditions their section (:mod:`nurbs_wb.gui.end_conditions_section`).  Options that do not
apply are disabled (``APPLIES``): a closed curve has no end derivatives (no Constrained, end
magnitudes) and periodic knots; the end magnitudes need an end that is not free; Strict
only concerns the W methods.
"""
from nurbs_wb.core import methods
from nurbs_wb.core.records import counted_ranges
from nurbs_wb.gui.taskpanel_base import (ObjectTaskPanel, crosscheck_text, strict_applies,
                                         summary_with_status)
from nurbs_wb.gui.taskpanel_base import parameterisation_of as _param
from nurbs_wb.gui.translation import tr

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "End magnitudes"),
          ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"))
CHECKS = (("Constrained", "Constrained ends"), ("Closed", "Closed (periodic)"),
          ("Strict", "Strict (no fallback)"))



def _end_magnitudes_apply(obj):
    """An open constrained curve with at least one end that is not free."""
    ends = (getattr(obj, "StartCondition", "Tangent"), getattr(obj, "EndCondition", "Tangent"))
    return bool(obj.Constrained) and not bool(obj.Closed) and any(e != "Free" for e in ends)


#: when each option applies (the others' controls are disabled)
APPLIES = {
    "Constrained": lambda obj: not obj.Closed,
    "Magnitudes": _end_magnitudes_apply,
    "CustomEndMagnitudes": lambda obj: _end_magnitudes_apply(obj) and obj.Magnitudes == "Custom",
    "Knots": lambda obj: not obj.Closed,
    "TangentMethod": lambda obj: _param(obj).needs_tangents or _end_magnitudes_apply(obj),
    "Strict": strict_applies,
}


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = [tr("%d data points") % obj.NumberOfPoints,
             tr("Parameters: %s") % ", ".join("%.6g" % s for s in obj.DataParameters)]
    if len(obj.EndMagnitudes):
        lines.append(tr("End magnitudes: start %.6g, end %.6g") % tuple(obj.EndMagnitudes))
    else:
        lines.append(tr("End magnitudes: none (unconstrained or closed)"))
    fallback = list(getattr(obj, "FallbackSegments", []))
    if fallback:
        lines.append((tr("W0RP used on segment %s (%s is undefined there)") if len(fallback) == 1
                      else tr("W0RP used on segments %s (%s is undefined there)")) % (
            counted_ranges(fallback), obj.Parameterisation))
    lines.append(tr("Tangents: %s") % tangent_source_text(obj.TangentSource))
    lines.append(tr("OCC cross-check (%s): %s") % (obj.CrossCheckMode.split(" ")[0],
                                                   crosscheck_text(obj, "curve")))
    lines += [tr("Join %s") % line for line in obj.Continuity]
    return summary_with_status(obj, lines, "curve")


def tangent_source_text(source):
    """Where the tangents came from, in words: ``"estimated:circle"`` -> "estimated: tangent
    of the circle through three consecutive points" (the registry's label)."""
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


def resized(values, n):
    """``n`` increasing values spread like ``values`` (linear in the index)."""
    import numpy as np
    if len(values) == n:
        return [float(v) for v in values]
    x = np.linspace(0.0, 1.0, len(values))
    return [float(v) for v in np.interp(np.linspace(0.0, 1.0, n), x, values)]


class CurveTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedCurve` objects."""

    title, subject = "Interpolated curve", "curve"
    COMBOS, CHECKS, APPLIES = COMBOS, CHECKS, APPLIES
    CUSTOM_TABLES = (("CustomParameters", "DataParameters",
                      "s, one per point (closed: one more, back to the first)"),)
    CUSTOM_FIELDS = ("Magnitudes", "CustomEndMagnitudes", "EndMagnitudes",
                     ("Start magnitude", "End magnitude"))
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
        """The end-condition section (:mod:`nurbs_wb.gui.end_conditions_section`); the
        Custom parameters' table comes from ``CUSTOM_TABLES``, the Custom end magnitudes'
        fields from ``CUSTOM_FIELDS``."""
        from nurbs_wb.gui.end_conditions_section import EndConditionsSection
        self.parameters_table = self.parameter_tables["CustomParameters"]
        self.magnitude_spins = self.custom_spins
        self.ends = EndConditionsSection(self)
        layout.addRow(self.ends.widget)

    # -- edits --------------------------------------------------------------------------
    def set_property(self, prop, value):
        """Closing or opening the curve resizes custom parameters to the new count."""
        if prop == "Closed" and len(self.obj.CustomParameters) and self.obj.NumberOfPoints:
            # a closed curve has one parameter more (the return to the first point)
            n = int(self.obj.NumberOfPoints) + (1 if value else 0)
            self.obj.CustomParameters = resized(list(self.obj.CustomParameters), n)
        super().set_property(prop, value)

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

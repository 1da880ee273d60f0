"""Task panel of the resampled curve: spacing, point count and interpolation options
with a live preview (every change recomputes the object) and the measured errors.

OK / Cancel is one undo step: the panel runs inside a transaction opened by the
command (new object: Cancel removes it) or by itself on edit (Cancel restores).

Only the fields of the chosen count mode are enabled: Count (fixed), the extra-point
option (winding), the tolerances (tolerance).  A tolerance of 0 means "not used" in the
feature; outside tolerance mode the panel shows defaults (:func:`default_tolerances`),
applied when tolerance mode is chosen with both tolerances 0 (in tolerance mode the
fields show the values in use, 0 as "not used").  Recomputes run under a
busy cursor (the tolerance search tries many point counts).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, strict_applies, summary_with_status
from nurbs_wb.gui.translation import property_tip, tr

#: count mode -> the panel fields it uses
MODE_FIELDS = {"fixed": ("Count",), "winding": ("ExtraPerSection",),
               "tolerance": ("PositionalTolerance", "CurvatureTolerance")}
#: relative curvature error (%) shown/applied when CurvatureTolerance is 0
DEFAULT_CURVATURE_TOLERANCE = 5.0
#: positional tolerance shown/applied when PositionalTolerance is 0, per unit source length
DEFAULT_POSITIONAL_FRACTION = 1e-3

COMBOS = (("Spacing", "Spacing method"), ("CountMode", "Point count"),
          ("Parameterisation", "Parameterisation"), ("Magnitudes", "End magnitudes"))


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = [tr("%d points (%s spacing, count: %s)") % (obj.PointCount, obj.Spacing, obj.CountMode),
             tr("Max positional error: %.4g") % obj.MaxPositionalError]
    if obj.MaxCurvatureError >= 0:
        lines.append(tr("Max relative curvature error: %.3f %%") % obj.MaxCurvatureError)
    lines.append(tr("Spacing condition: %.3g") % obj.Condition)
    lines.append(tr("Source evaluated as: %s") % obj.SourceKind)
    return summary_with_status(obj, lines, "result")


def default_tolerances(obj):
    """``{property: value}``: the object's tolerances, 0 ("not used") replaced by a default
    (positional: 1e-3 of the source edge's length; curvature: 5 %)."""
    size = 0.0
    try:
        from nurbs_wb.fc.edge_source import linked_edge
        src_obj, subs = obj.Source
        size = float(linked_edge(src_obj, subs).Length)
    except Exception:            # no/broken source: fall back to the result's size
        shape = getattr(obj, "Shape", None)
        if shape is not None and not shape.isNull():
            size = float(shape.BoundBox.DiagonalLength)
    positional = DEFAULT_POSITIONAL_FRACTION * size if size > 0 else 1e-3
    values = {"PositionalTolerance": float(obj.PositionalTolerance),
              "CurvatureTolerance": float(obj.CurvatureTolerance)}
    defaults = {"PositionalTolerance": float("%.2g" % positional),
                "CurvatureTolerance": DEFAULT_CURVATURE_TOLERANCE}
    return {p: (v if v > 0 else defaults[p]) for p, v in values.items()}


class ResampleTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for resampled curves."""

    title, subject, fix = "Resampled curve", "resampled curve", "Change an option or Cancel."
    COMBOS = COMBOS
    SPINS = (("Count", "Count (fixed)", 2, 10000),)
    CHECKS = (("ExtraPerSection", "Extra point per section"),
              ("Strict", "Strict (no fallback)"))
    APPLIES = {"Strict": strict_applies}

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()
        self.count, self.extra = self.spins["Count"], self.checks["ExtraPerSection"]
        self.fields = dict(self.tols, Count=self.count, ExtraPerSection=self.extra)
        self.enable_fields()

    def add_controls(self, layout):
        """The tolerance fields (0 = not used; see the module docstring)."""
        from PySide import QtGui
        obj = self.obj
        self.tols = {}
        shown = (default_tolerances(obj) if str(obj.CountMode) != "tolerance" else
                 {p: float(getattr(obj, p)) for p in MODE_FIELDS["tolerance"]})
        for prop, label in (("PositionalTolerance", "Positional tolerance"),
                            ("CurvatureTolerance", "Curvature tolerance %")):
            box = QtGui.QDoubleSpinBox()
            box.setDecimals(6 if prop == "PositionalTolerance" else 3)
            box.setRange(0.0, 1e6)
            box.setSpecialValueText("not used")      # 0 = not used by the feature
            box.setSingleStep(1e-4 if prop == "PositionalTolerance" else 0.5)
            box.setValue(shown[prop])
            box.setToolTip(property_tip(obj, prop))
            box.editingFinished.connect(lambda p=prop: self._tol_changed(p))
            layout.addRow(label, box)
            self.tols[prop] = box

    def enable_fields(self):
        """Enable the fields of the current count mode only (see ``MODE_FIELDS``)."""
        used = MODE_FIELDS.get(str(self.obj.CountMode), ())
        for prop, widget in self.fields.items():
            widget.setEnabled(prop in used)

    def set_property(self, prop, value):
        """Entering tolerance mode with both tolerances 0 first applies the shown defaults
        (the feature would refuse two zeros); the base previews under a busy cursor."""
        if prop == "CountMode" and value == "tolerance" and getattr(self.obj, prop) != value:
            if self.obj.PositionalTolerance <= 0 and self.obj.CurvatureTolerance <= 0:
                for p, box in self.tols.items():
                    setattr(self.obj, p, float(box.value()))
        super().set_property(prop, value)
        if prop == "CountMode":
            if value == "tolerance":   # show what is applied (0 = "not used")
                for p, box in self.tols.items():
                    box.setValue(float(getattr(self.obj, p)))
            self.enable_fields()

    def _tol_changed(self, prop):
        if str(self.obj.CountMode) != "tolerance":
            return    # the field is disabled outside tolerance mode
        self.set_property(prop, float(self.tols[prop].value()))

    def summary(self):
        return summary_text(self.obj)

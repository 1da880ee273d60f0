"""Task panel of the blend curve: the two edges (picked in the 3D view), the continuity at
each end, the end speeds and the degree, with a live preview and the measured continuity,
curvature variation and length (docs/methods.md#blend).  Custom end speeds are typed in
their two fields (enabled for Custom only, filled with the speeds in use when Custom is
chosen).  OK / Cancel is one undo step (:class:`~nurbs_wb.gui.taskpanel_base.ObjectTaskPanel`)."""
from nurbs_wb.gui.end_conditions_section import EdgePicker, edge_label, pick_button
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, summary_with_status
from nurbs_wb.gui.translation import tr

COMBOS = (("StartContinuity", "Start"), ("EndContinuity", "End"),
          ("StartVertex", "Start vertex"), ("EndVertex", "End vertex"),
          ("Magnitudes", "End speeds"))


def summary_text(obj):
    """The report of the last build (or the error of an invalid one)."""
    lines = [tr("Degree %d, end speeds %s") % (obj.DegreeUsed, ", ".join(
        "%.4g" % t for t in obj.EndSpeeds)),
        tr("Curvature variation %.4g, length %.4g") % (obj.CurvatureVariation,
                                                       float(obj.BlendLength))]
    lines += list(obj.Continuity)
    return summary_with_status(obj, lines, "blend")


class BlendTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for blend curves."""

    title, subject = "Blend curve", "blend"
    fix = "Change the continuity, the degree or the edges, or Cancel."
    COMBOS = COMBOS
    SPINS = (("Degree", "Degree", 0, 25),)
    CUSTOM_FIELDS = ("Magnitudes", "CustomMagnitudes", "EndSpeeds",
                     ("Start speed", "End speed"))
    APPLIES = {"CustomMagnitudes": lambda obj: obj.Magnitudes == "Custom"}
    INFO_HEIGHT = 110

    def __init__(self, obj, new=False, via_edit=False):
        self.pickers = []
        super().__init__(obj, new, via_edit)
        self.build_form()
        self.spins["Degree"].setSpecialValueText("lowest")      # Degree 0

    def add_controls(self, layout):
        from PySide import QtGui
        self.edge_labels, self.pick_buttons = {}, {}
        for prop, text in (("StartEdge", tr("From")), ("EndEdge", tr("To"))):
            row = QtGui.QWidget()
            lay = QtGui.QHBoxLayout(row)
            lay.setContentsMargins(0, 0, 0, 0)
            label = QtGui.QLabel(edge_label(getattr(self.obj, prop)))
            label.setMinimumWidth(40)
            button = pick_button(QtGui)
            button.setCheckable(True)
            button.setToolTip(tr("Pick the edge in the 3D view"))
            picker = EdgePicker({self.obj.Name}, lambda link, p=prop: self.picked(p, link))
            button.toggled.connect(lambda on, k=picker: k.start() if on else k.stop())
            lay.addWidget(label, 1)
            lay.addWidget(button)
            layout.addRow(text, row)
            self.edge_labels[prop], self.pick_buttons[prop] = label, button
            self.pickers.append(picker)

    def picked(self, prop, link):
        button = self.pick_buttons[prop]
        button.blockSignals(True)
        button.setChecked(False)
        button.blockSignals(False)
        self.set_property(prop, link)
        self.edge_labels[prop].setText(edge_label(getattr(self.obj, prop)))

    def summary(self):
        return summary_text(self.obj)

    def _stop(self):
        for p in self.pickers:
            p.stop()

    def accept(self):
        done = super().accept()
        if done:
            self._stop()
        return done

    def reject(self):
        self._stop()
        return super().reject()

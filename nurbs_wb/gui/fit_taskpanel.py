"""Task panels of the fitted and the faired curve: tolerance, energy, degree, end
conditions, with a live preview, the pole count, a deviation plot (one bar per data point,
the tolerance as a red line; the view colours the points the same way) and, on demand,
OCC's ``approximate`` at the same tolerance side by side.
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, summary_with_status
from nurbs_wb.gui.translation import CONTEXT, QT_TRANSLATE_NOOP


def fit_summary(obj):
    """Plain-text report of the last fit (or the error of an invalid one)."""
    lines = ["%d poles, degree %d, %d data points" % (obj.NumberOfPoles, obj.Degree,
                                                      obj.NumberOfDataPoints),
             "max deviation %.4g (tolerance %.4g)" % (obj.MaxDeviation, obj.Tolerance),
             "bending energy %.6g, curvature variation %.6g" % (obj.Bending,
                                                               obj.CurvatureVariation),
             "time %.3g s" % obj.Seconds]
    if obj.OCCPoles >= 0:
        lines += ["OCC approximate (same tolerance and degree, C2): %d poles, true max "
                  "deviation %.4g, %.3g s" % (obj.OCCPoles, obj.OCCMaxDeviation,
                                              obj.OCCSeconds)]
    else:
        lines += ["OCC approximate: not run (CrossCheck %s)" % obj.CrossCheck]
    return summary_with_status(obj, lines, "curve")


def fair_summary(obj):
    """Plain-text report of the last fairing (an original with corners has no energies
    before: the lines say why instead of a number)."""
    from nurbs_wb.core.fair_energy import energy_text
    lines = ["%d poles; max deviation %.4g (tolerance %.4g)" % (obj.NumberOfPoles,
                                                               obj.MaxDeviation,
                                                               obj.Tolerance),
             "curvature variation %s -> %s" % (energy_text(obj.VariationBefore),
                                               energy_text(obj.VariationAfter)),
             "bending energy %s -> %s" % (energy_text(obj.BendingBefore),
                                          energy_text(obj.BendingAfter))]
    return summary_with_status(obj, lines, "curve")


def deviation_plot():
    """A widget drawing one bar per data point (its deviation) and the tolerance line."""
    from PySide import QtCore, QtGui

    class DeviationPlot(QtGui.QWidget):
        def __init__(self):
            super().__init__()
            self.deviations, self.tolerance = [], 0.0
            self.setMinimumHeight(90)
            self.setToolTip("Deviation of each data point (bars) and the tolerance (red)")

        def set_data(self, deviations, tolerance):
            self.deviations, self.tolerance = list(deviations), float(tolerance)
            self.update()

        def paintEvent(self, _event):
            painter = QtGui.QPainter(self)
            w, h = self.width(), self.height()
            painter.fillRect(0, 0, w, h, QtGui.QColor(255, 255, 255))
            top = max([self.tolerance] + self.deviations) or 1.0
            n = len(self.deviations)
            for i, d in enumerate(self.deviations):
                x = int(i * (w - 1) / max(1, n - 1))
                f = min(1.0, d / self.tolerance) if self.tolerance > 0 else 0.0
                painter.setPen(QtGui.QColor(int(255 * min(1, 2 * f)),
                                            int(255 * min(1, 2 * (1 - f))), 30))
                painter.drawLine(x, h - 1, x, h - 1 - int((h - 4) * d / top))
            y = h - 1 - int((h - 4) * self.tolerance / top)
            painter.setPen(QtGui.QPen(QtGui.QColor(220, 0, 0), 1, QtCore.Qt.DashLine))
            painter.drawLine(0, y, w, y)
            painter.end()

    return DeviationPlot()


class ToleranceMixin:
    """A tolerance field (a line edit that accepts any positive number)."""

    def add_tolerance(self, layout):
        from PySide import QtGui
        self.tolerance = QtGui.QLineEdit("%.6g" % self.obj.Tolerance)
        validator = QtGui.QDoubleValidator(1e-12, 1e12, 12, self.tolerance)
        self.tolerance.setValidator(validator)
        self.tolerance.setToolTip(self.obj.getDocumentationOfProperty("Tolerance"))
        self.tolerance.editingFinished.connect(self.tolerance_changed)
        layout.addRow("Tolerance", self.tolerance)

    def tolerance_changed(self):
        try:
            value = float(self.tolerance.text())
        except ValueError:
            return
        if value > 0:
            self.set_property("Tolerance", value)


def _open(obj):
    return not obj.Closed


#: ``(property, label, end condition property, the conditions that use it)``: the typed
#: end vectors of the fitted curve's panel, shown while their end's condition uses them
END_VECTORS = (
    ("StartTangent", QT_TRANSLATE_NOOP(CONTEXT, "Start tangent"), "StartCondition", ("G1", "G2")),
    ("StartCurvature", QT_TRANSLATE_NOOP(CONTEXT, "Start curvature"), "StartCondition", ("G2",)),
    ("EndTangent", QT_TRANSLATE_NOOP(CONTEXT, "End tangent"), "EndCondition", ("G1", "G2")),
    ("EndCurvature", QT_TRANSLATE_NOOP(CONTEXT, "End curvature"), "EndCondition", ("G2",)))


#: the end conditions in the words of the interpolated curve's panel (Free, Tangent (G1),
#: Curvature (G2)); G0 is the fit's own "through the end point"
END_TEXTS = {"free": QT_TRANSLATE_NOOP(CONTEXT, "Free"),
             "G0": QT_TRANSLATE_NOOP(CONTEXT, "Through the point (G0)"),
             "G1": QT_TRANSLATE_NOOP(CONTEXT, "Tangent (G1)"),
             "G2": QT_TRANSLATE_NOOP(CONTEXT, "Curvature (G2)")}


class FitTaskPanel(ToleranceMixin, ObjectTaskPanel):
    """Panel of :class:`~nurbs_wb.features.fitted_curve.FittedCurve` objects."""

    title, subject = "Fitted curve", "fitted curve"
    fix = "Use a larger tolerance, another degree or other end conditions, or Cancel."
    COMBOS = (("Energy", "Energy"), ("Parameterisation", "Parameterisation"),
              ("StartCondition", "Start"), ("EndCondition", "End"),
              ("CrossCheck", "OCC cross-check"))
    SPINS = (("Degree", "Degree", 2, 7),)
    CHECKS = (("Closed", "Closed (periodic)"),)
    CUSTOM_TABLES = (("CustomParameters", "DataParameters", "start parameters, one per point"),)
    OVERLAY = ("Show control polygon", ("ShowControlPolygon",))
    INFO_HEIGHT = 120
    APPLIES = {"StartCondition": _open, "EndCondition": _open}
    COMBO_TEXTS = {"StartCondition": END_TEXTS, "EndCondition": END_TEXTS}

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()

    def add_controls(self, layout):
        from PySide import QtGui
        self.add_tolerance(layout)
        self.plot = deviation_plot()
        layout.addRow(self.plot)
        from nurbs_wb.gui.translation import tr
        self.occ_button = QtGui.QPushButton(tr("Compare with OCC now"))
        self.occ_button.setToolTip(tr("Run OCC's approximate at the same tolerance and degree "
                                      "(slow for many points)"))
        self.occ_button.clicked.connect(lambda: self.set_property("CrossCheck", "On"))
        layout.addRow(self.occ_button)
        self.add_end_vectors(layout)

    # -- typed end vectors (G1, G2 ends) -----------------------------------------------------
    def add_end_vectors(self, layout):
        """One vector field (x, y, z) per ``END_VECTORS`` entry (``self.end_vectors``)."""
        from PySide import QtGui
        from nurbs_wb.gui.end_conditions_section import (CURVATURE_DECIMALS,
                                                          TANGENT_DECIMALS, vector_row)
        from nurbs_wb.gui.taskpanel_base import StackedRows
        from nurbs_wb.gui.translation import property_tip, tr
        self.end_vectors, self.end_vector_rows = {}, {}
        rows = StackedRows()            # hidden vectors leave no gap
        for prop, label, _cond, _uses in END_VECTORS:
            field, spins = vector_row(QtGui, property_tip(self.obj, prop),
                                      CURVATURE_DECIMALS if "Curvature" in prop
                                      else TANGENT_DECIMALS)
            text = QtGui.QLabel(tr(label))
            self.end_vector_rows[prop] = rows.add(text, field)
            for spin in spins:
                spin.editingFinished.connect(lambda p=prop, sp=spins: self._vector_edited(p, sp))
            self.end_vectors[prop] = (text, field, spins)
        layout.addRow(rows.widget)
        self._show_end_vectors()

    def _vector_edited(self, prop, spins):
        import FreeCAD
        self.set_property(prop, FreeCAD.Vector(*[s.value() for s in spins]))

    def _show_end_vectors(self):
        """Show the vectors the end conditions use, with the object's values."""
        for prop, _label, cond, uses in END_VECTORS:
            _text, _field, spins = self.end_vectors[prop]
            shown = not self.obj.Closed and str(getattr(self.obj, cond)) in uses
            self.end_vector_rows[prop].setVisible(shown)
            v = getattr(self.obj, prop)
            for spin, x in zip(spins, (v.x, v.y, v.z)):
                if not spin.hasFocus():
                    spin.blockSignals(True)
                    spin.setValue(x)
                    spin.blockSignals(False)

    def set_property(self, prop, value):
        """Choosing G1 or G2 for an end fills the end's vectors that are still zero with
        the curve's own tangent and curvature there, so that the choice builds at once."""
        if prop in ("StartCondition", "EndCondition") and value in ("G1", "G2"):
            from nurbs_wb.gui.end_conditions_section import end_vectors_to_fill
            for name, vector in end_vectors_to_fill(self.obj, prop[:-len("Condition")]):
                setattr(self.obj, name, vector)
        super().set_property(prop, value)

    def update_enabled(self):
        super().update_enabled()
        if getattr(self, "end_vectors", None):
            self._show_end_vectors()

    def update_info(self):
        super().update_info()
        if hasattr(self, "plot"):
            self.plot.set_data(self.obj.Deviations, self.obj.Tolerance)
        box = getattr(self, "combos", {}).get("CrossCheck")
        if box is not None and box.itemData(box.currentIndex()) != self.obj.CrossCheck:
            box.blockSignals(True)
            box.setCurrentIndex(box.findData(self.obj.CrossCheck))
            box.blockSignals(False)

    def summary(self):
        return fit_summary(self.obj)


class FairTaskPanel(ToleranceMixin, ObjectTaskPanel):
    """Panel of :class:`~nurbs_wb.features.faired_curve.FairedCurve` objects."""

    title, subject = "Faired curve", "faired curve"
    fix = "Use a larger tolerance, Refine or a lower end continuity, or Cancel."
    COMBOS = (("Energy", "Energy"), ("StartContinuity", "Start kept"),
              ("EndContinuity", "End kept"))
    COMBO_TEXTS = {"StartContinuity": END_TEXTS, "EndContinuity": END_TEXTS}
    SPINS = (("Refine", "Knots added per span", 0, 3),)
    OVERLAY = ("Show control polygon", ("ShowControlPolygon",))
    INFO_HEIGHT = 90

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()

    def add_controls(self, layout):
        self.add_tolerance(layout)

    def summary(self):
        return fair_summary(self.obj)

"""Task panel of the face analysis: map, colours, range, stripes, reference, legend
(docs/methods.md#analysis-maps).

Every change sets a property and recomputes (live preview); the legend under the
controls shows the range's colours with its end values; OK / Cancel is one undo step
(see :mod:`nurbs_wb.gui.taskpanel_base`).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, summary_with_status
from nurbs_wb.gui.translation import property_tip, tr


def summary_text(obj):
    src = ["%s%s" % (o.Label, "." + ",".join(s) if s else "") for o, s in obj.Source]
    lines = [tr("%s on %s") % (obj.Mode, ", ".join(src) or "nothing"),
             tr("%d vertices") % obj.Vertices]
    if obj.Mode != "Zebra":
        lines.append(tr("values from %.6g to %.6g") % (obj.Minimum, obj.Maximum))
        lines.append(tr("colour range from %.6g to %.6g (%s)")
                     % (obj.UsedMin, obj.UsedMax, "automatic" if obj.AutoRange else "given"))
    if obj.Mode == "Deviation":
        ref = ["%s%s" % (o.Label, "." + ",".join(s) if s else "") for o, s in obj.Reference]
        lines.append(tr("reference: %s") % (", ".join(ref) or "none (pick one)"))
    return summary_with_status(obj, lines, "map")


def selected_links(prefixes):
    """``PropertyLinkSubList`` value of the selection (whole objects as ``(obj, "")``)."""
    from nurbs_wb.fc.links import grouped_links, link_sub_list
    from nurbs_wb.gui.command_base import selection_links
    return link_sub_list(grouped_links(selection_links(prefixes)))


class AnalysisTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`FaceAnalysis` objects."""

    title, subject = "Face analysis", "analysis"
    fix = "Change the map, the range, the faces or the reference, or Cancel."
    COMBOS = (("Mode", "Map"), ("ColourScheme", "Colours"))
    CHECKS = (("AutoRange", "Automatic range"), ("SymmetricRange", "Automatic range about 0"))
    SPINS = (("Stripes", "Zebra stripe pairs", 1, 200),)
    INFO_HEIGHT = 110
    #: options of the other maps are disabled (taskpanel_base.ObjectTaskPanel.APPLIES)
    APPLIES = {"Stripes": lambda obj: obj.Mode == "Zebra",
               "ColourScheme": lambda obj: obj.Mode != "Zebra",
               "SymmetricRange": lambda obj: bool(obj.AutoRange) and obj.Mode != "Zebra"}

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()

    def add_controls(self, layout):
        from PySide import QtGui
        self.range_edits = {}
        for prop, label in (("RangeMin", "Range minimum"), ("RangeMax", "Range maximum"),
                            ("ClipPercent", "Clip % at each end")):
            edit = QtGui.QLineEdit("%.6g" % getattr(self.obj, prop))
            edit.setToolTip(property_tip(self.obj, prop))
            edit.editingFinished.connect(lambda p=prop, e=edit: self.set_float(p, e))
            layout.addRow(label, edit)
            self.range_edits[prop] = edit
        self.use_faces = QtGui.QPushButton(tr("Analyse the selected faces"))
        self.use_faces.clicked.connect(self.take_selected_faces)
        layout.addRow(self.use_faces)
        self.use_reference = QtGui.QPushButton(tr("Deviation from the selection"))
        self.use_reference.setToolTip(tr("Map the distance to the selected faces or points"))
        self.use_reference.clicked.connect(self.take_selected_reference)
        layout.addRow(self.use_reference)
        from nurbs_wb.gui.analysis_panel import scaled_pixmap_label
        self.legend = scaled_pixmap_label()       # follows the pane's width
        self.legend.setMinimumHeight(24)
        layout.addRow(tr("Legend"), self.legend)

    def set_float(self, prop, edit):
        try:
            value = float(edit.text())
        except ValueError:
            edit.setText("%.6g" % getattr(self.obj, prop))
            return
        if prop in ("RangeMin", "RangeMax") and self.obj.AutoRange:
            self.obj.AutoRange = False
            self.checks["AutoRange"].setChecked(False)
        self.set_property(prop, value)

    def take_selected_faces(self):
        links = selected_links(("Face",))
        if links:
            self.set_property("Source", links)

    def take_selected_reference(self):
        links = selected_links(("Face", "Vertex"))
        if links:
            self.obj.Mode = "Deviation"
            self.combos["Mode"].setCurrentIndex(self.combos["Mode"].findText("Deviation"))
            self.set_property("Reference", links)

    def update_info(self):
        super().update_info()
        if hasattr(self, "legend"):
            self.legend.set_image(legend_pixmap(self.obj))

    def summary(self):
        return summary_text(self.obj)


def legend_pixmap(obj, width=260, height=36):
    """A colour bar with the range's end values (a stripe sample for zebra stripes)."""
    from PySide import QtCore, QtGui
    from nurbs_wb.core.analysis_maps import legend
    pix = QtGui.QPixmap(width, height)
    pix.fill(QtGui.QColor(255, 255, 255))
    painter = QtGui.QPainter(pix)
    bar = QtCore.QRect(0, 0, width, height // 2)
    if obj.Mode == "Zebra":
        n = 2 * max(1, int(obj.Stripes))
        for i in range(n):
            c = 0 if i % 2 == 0 else 255
            painter.fillRect(i * width // n, 0, width // n + 1, height // 2,
                             QtGui.QColor(c, c, c))
    else:
        grad = QtGui.QLinearGradient(0, 0, width, 0)
        vals, cols = legend(obj.UsedMin, obj.UsedMax, obj.ColourScheme.lower(), ticks=9)
        for i, c in enumerate(cols):
            grad.setColorAt(i / (len(cols) - 1.0), QtGui.QColor(*[int(255 * x) for x in c]))
        painter.fillRect(bar, QtGui.QBrush(grad))
        painter.setPen(QtGui.QColor(0, 0, 0))
        painter.drawText(2, height - 4, "%.4g" % obj.UsedMin)
        text = "%.4g" % obj.UsedMax
        painter.drawText(width - 8 * len(text) - 2, height - 4, text)
    painter.end()
    return pix

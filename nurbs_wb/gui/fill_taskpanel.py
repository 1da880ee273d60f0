"""Task panel of the N-sided fill: boundary edges, neighbour faces, scheme, centre, split
parameters, live results.

Every change is first tried with the pure :func:`~nurbs_wb.features.nsided_fill.build_fill`
(or :func:`~nurbs_wb.features.nsided_fill.build_multispan`);
settings that cannot be filled are shown as an error and not applied (the object stays
valid), others set the properties and recompute (live preview).  The panel shows α, β, the
determinant and the measured continuity; options that do not apply are disabled (the
centre fields without a custom centre, the other schemes while there are neighbour faces).
OK / Cancel is ONE
undo step: the transaction is opened by the command (new object: Cancel removes it) or by
the panel itself when editing an existing object (Cancel restores every property).
"""
import FreeCAD

from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, summary_with_status
from nurbs_wb.gui.translation import property_tip, tr


def summary_text(obj, pending_error=None):
    """Plain-text report of the last build (or the error of an invalid one).

    ``pending_error``: the message of settings the panel refused to apply.
    """
    before = [] if not pending_error else [
        "ERROR: %s" % pending_error,
        "(these settings were not applied; the fill below is the last good one)", ""]
    names = ["%s.%s" % (o.Label, s) for o, subs in obj.Edges for s in subs]
    lines = [tr("%d boundary edges: %s") % (len(names), ", ".join(names) or "none")]
    faces = ["%s.%s" % (o.Label, s) for o, subs in obj.Faces for s in subs]
    if faces:
        lines.append(tr("neighbour faces: %s") % ", ".join(faces))
    if obj.NumberOfSides:
        lines.append(tr("G1 factors at the centre, per patch: first %s; second %s")
                     % (", ".join("%.4g" % a for a in obj.Alphas),
                        ", ".join("%.4g" % b for b in obj.Betas)))
        lines.append(tr("centre system: %s") % (
            tr("solvable for any fill (odd number of sides)") if abs(obj.Determinant) > 1e-9
            else tr("singular (even number of sides): solved where the spokes allow it")))
        lines.append(tr("internal edges: max gap %.3g, max normal angle %.3g deg "
                        "(initial patches %.3g deg)") % (obj.MaxInternalC0Gap,
                                                     obj.MaxInternalG1AngleDeg,
                                                     obj.InitialMaxG1AngleDeg))
        lines.append(tr("boundary: max deviation from the edges %.3g") % obj.MaxBoundaryDeviation)
        lines.append(tr("split parameters used: %s")
                     % ", ".join("%.6g" % s for s in obj.UsedSplitParameters))
        c = obj.UsedCentre
        lines.append(tr("centre used: (%.6g, %.6g, %.6g)") % (c.x, c.y, c.z))
        lines.append(tr("G2: %s") % obj.G2Diagnostic)
        if obj.Scheme == "Multi-span":
            lines.append(tr("multi-span: degree %d, poles per patch %s") % (obj.Degree, ", ".join(
                "%dx%d" % (a, b) for a, b in zip(obj.PatchPoles[::2], obj.PatchPoles[1::2]))))
            if obj.MaxNeighbourG1AngleDeg >= 0:
                lines.append(tr("neighbour faces: max normal angle %.3g deg (OCC); per edge: %s")
                             % (obj.MaxNeighbourG1AngleDeg, ", ".join(
                                 "-" if a < 0 else "%.2g" % a
                                 for a in obj.NeighbourG1AnglesDeg)))
    return summary_with_status(obj, lines, "shape", before)


def selected_face_links():
    """``PropertyLinkSubList`` value of the selected faces."""
    import FreeCADGui
    links = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        subs = [s for s in sel.SubElementNames if s.startswith("Face")]
        if subs:
            links.append((sel.Object, tuple(subs)))
    return links


def selected_edge_links():
    """``PropertyLinkSubList`` value of the selected edges (pick order per object)."""
    import FreeCADGui
    links = []
    for sel in FreeCADGui.Selection.getSelectionEx():
        subs = [s for s in sel.SubElementNames if s.startswith("Edge")]
        if subs:
            links.append((sel.Object, tuple(subs)))
    return links


def selected_vertex():
    """The first selected vertex's point, or None."""
    import FreeCADGui
    for sel in FreeCADGui.Selection.getSelectionEx():
        for sub, shape in zip(sel.SubElementNames, sel.SubObjects):
            if sub.startswith("Vertex"):
                return shape.Point
    return None


def parse_splits(text):
    """Split parameters from ``"0.4, 0.6, 0.5"`` (empty -> [])."""
    text = text.replace(";", ",").strip()
    if not text:
        return []
    return [float(t) for t in text.split(",") if t.strip()]


class FillTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`NSidedFill` objects."""

    title, subject, fix = "N-sided fill", "fill", "Change the edges or options, or Cancel."

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        super().__init__(obj, new, via_edit)
        self.error = None
        layout = QtGui.QVBoxLayout(self.form)
        layout.addWidget(self._edges_box())
        layout.addWidget(self._faces_box())
        layout.addWidget(self._options_box())
        layout.addWidget(self.add_info(180))
        self.update_info()

    def _edges_box(self):
        from PySide import QtGui
        edges_box = QtGui.QGroupBox(tr("Boundary edges"))
        el = QtGui.QVBoxLayout(edges_box)
        self.use_selection = QtGui.QPushButton(tr("Use the selected edges"))
        self.use_selection.clicked.connect(self.take_selected_edges)
        el.addWidget(QtGui.QLabel(tr("N edges forming a closed loop (odd N; N = 4 only with "
                                     "collinear opposite spokes)")))
        el.addWidget(self.use_selection)
        return edges_box

    def _faces_box(self):
        from PySide import QtGui
        box = QtGui.QGroupBox(tr("Neighbour faces"))
        box.setToolTip(tr("Faces the fill is G1 to (the Multi-span scheme)"))
        fl = QtGui.QVBoxLayout(box)
        self.scheme = QtGui.QComboBox()
        self.scheme.addItems(list(self.obj.getEnumerationsOfProperty("Scheme")))
        self.scheme.setCurrentIndex(self.scheme.findText(self.obj.Scheme))
        self.scheme.setToolTip(property_tip(self.obj, "Scheme"))
        self.scheme.currentIndexChanged.connect(
            lambda _i: self.try_apply(Scheme=self.scheme.currentText()))
        fl.addWidget(self.scheme)
        row = QtGui.QVBoxLayout()          # one above the other: the pane is narrow
        self.use_faces = QtGui.QPushButton(tr("Use the selected faces"))
        self.use_faces.clicked.connect(self.take_selected_faces)
        self.no_faces = QtGui.QPushButton(tr("No faces"))
        self.no_faces.clicked.connect(lambda: self.try_apply(Faces=[]))
        row.addWidget(self.use_faces)
        row.addWidget(self.no_faces)
        fl.addLayout(row)
        return box

    def take_selected_faces(self):
        links = selected_face_links()
        if links:
            self.scheme.blockSignals(True)
            self.scheme.setCurrentIndex(self.scheme.findText("Multi-span"))
            self.scheme.blockSignals(False)
            self.try_apply(Faces=links, Scheme="Multi-span")

    def _options_box(self):
        from PySide import QtGui
        obj = self.obj
        opt = QtGui.QGroupBox(tr("Options"))
        form = QtGui.QFormLayout(opt)
        self.custom_centre = QtGui.QCheckBox(tr("Custom centre"))
        self.custom_centre.setChecked(bool(obj.UseCentre))
        self.custom_centre.toggled.connect(self._centre_changed)
        form.addRow(self.custom_centre)
        self.centre = []
        for axis, value in zip("xyz", (obj.Centre.x, obj.Centre.y, obj.Centre.z)):
            box = QtGui.QDoubleSpinBox()
            box.setRange(-1e9, 1e9)
            box.setDecimals(6)
            box.setValue(value)
            box.valueChanged.connect(self._centre_changed)
            self.centre.append(box)
            form.addRow(tr("Centre %s") % axis, box)
        for box in self.centre:
            box.setEnabled(self.custom_centre.isChecked())
        self.centre_from_vertex = QtGui.QPushButton(tr("Centre at selected vertex"))
        self.centre_from_vertex.setToolTip(tr("Use the selected vertex as the centre"))
        self.centre_from_vertex.clicked.connect(self.take_selected_vertex)
        form.addRow(self.centre_from_vertex)
        self.splits = QtGui.QLineEdit(", ".join("%.6g" % s for s in obj.SplitParameters))
        self.splits.setPlaceholderText(tr("0.5 each (one value per edge, comma separated)"))
        self.splits.editingFinished.connect(self._splits_changed)
        form.addRow(tr("Split parameters"), self.splits)
        return opt

    # -- edits ---------------------------------------------------------------------
    def try_apply(self, **props):
        """Set ``props`` on the object if the fill can be built with them; else show why."""
        import numpy as np
        from nurbs_wb.errors import InputError, NurbsError
        from nurbs_wb.features.nsided_fill import build_fill, build_multispan
        obj = self.obj
        edges = props.get("Edges", obj.Edges)
        faces = props.get("Faces", obj.Faces)
        scheme = props.get("Scheme", obj.Scheme)
        use = props.get("UseCentre", obj.UseCentre)
        c = props.get("Centre", obj.Centre)
        centre = np.array([c.x, c.y, c.z]) if use else None
        split = props.get("SplitParameters", list(obj.SplitParameters))
        try:
            if scheme == "Multi-span":
                build_multispan(edges, faces, centre, split or None, int(obj.Samples),
                                float(obj.Tolerance), float(np.radians(obj.AngleToleranceDeg)))
            elif faces:
                raise InputError("neighbour faces need the Multi-span scheme")
            else:
                build_fill(edges, centre, split or None, max(3, int(obj.Samples)))
        except NurbsError as exc:
            self.error = str(exc)
            self.update_info()
            return False
        self.error = None
        for name, value in props.items():
            setattr(obj, name, value)
        self.recompute()
        return True

    def take_selected_edges(self):
        links = selected_edge_links()
        if links:
            self.try_apply(Edges=links)

    def take_selected_vertex(self):
        p = selected_vertex()
        if p is not None:
            for box, v in zip(self.centre, (p.x, p.y, p.z)):
                box.blockSignals(True)
                box.setValue(v)
                box.blockSignals(False)
            self.custom_centre.blockSignals(True)
            self.custom_centre.setChecked(True)
            self.custom_centre.blockSignals(False)
            self._centre_changed()

    def _centre_changed(self, *args):
        for box in self.centre:          # the fields apply to a custom centre only
            box.setEnabled(self.custom_centre.isChecked())
        self.try_apply(UseCentre=self.custom_centre.isChecked(),
                       Centre=FreeCAD.Vector(*[b.value() for b in self.centre]))

    def _splits_changed(self):
        try:
            values = parse_splits(self.splits.text())
        except ValueError:
            self.error = "split parameters must be numbers separated by commas"
            self.update_info()
            return
        self.try_apply(SplitParameters=values)

    def recompute(self):
        self.obj.touch()
        self.doc.recompute()
        self.update_info()

    def summary(self):
        return summary_text(self.obj, self.error)

    def update_enabled(self):
        """Neighbour faces need the Multi-span scheme: while there are faces the other
        schemes are disabled, and *No faces* while there are none."""
        super().update_enabled()
        faces = bool(len(self.obj.Faces))
        model = self.scheme.model()
        for i in range(self.scheme.count()):
            item = model.item(i)
            if item is not None:
                item.setEnabled(not faces or self.scheme.itemText(i) == "Multi-span")
        self.no_faces.setEnabled(faces)

    def warn_invalid(self, message):
        from nurbs_wb.gui.command_base import report_error
        report_error(message, self.title)

"""The end-condition section of the interpolated curve's task panel (docs/methods.md#constraints).

A self-contained widget (:class:`EndConditionsSection`, ``.widget``) that the curve panel
places in its form: for each end a condition (Free, Tangent G1, Tangent + curvature G2) and
its source (Estimated from the points, Typed vectors, an adjacent Edge picked in the 3D
view), the typed tangent and curvature fields, the picked edge with its *Pick* button, and
the measured continuity of the join; then the closed curve's seam point and the point
constraints that the panel can complete (construction lines of the source sketch, edges
picked as tangents).  Every change sets the object's property and recomputes through the
panel (live preview).  It fits the 264 px wide Combo View: one column, vector fields as
three narrow spin boxes.

Picking: *Pick* waits for the next edge selected in the 3D view (a FreeCAD selection
observer; an edge already selected is taken at once); Esc or a second click on *Pick*
cancels.
"""
from nurbs_wb.features.curve_conditions import CONDITIONS, SOURCES
from nurbs_wb.gui.translation import CONTEXT, QT_TRANSLATE_NOOP, property_tip, tr

#: condition -> text of its combo item
CONDITION_TEXT = {"Free": QT_TRANSLATE_NOOP(CONTEXT, "Free"),
                  "Tangent": QT_TRANSLATE_NOOP(CONTEXT, "Tangent (G1)"),
                  "Curvature": QT_TRANSLATE_NOOP(CONTEXT, "Curvature (G2)")}
SOURCE_TEXT = {"Estimated": QT_TRANSLATE_NOOP(CONTEXT, "Estimated"),
               "Typed": QT_TRANSLATE_NOOP(CONTEXT, "Typed"),
               "Edge": QT_TRANSLATE_NOOP(CONTEXT, "Adjacent edge")}
_FIELD_WIDTH = 62


def compact_combo(QtGui, combo, chars=10):
    """Let ``combo`` shrink below its longest item (the Combo View is 264 px wide)."""
    combo.setSizeAdjustPolicy(QtGui.QComboBox.AdjustToMinimumContentsLengthWithIcon)
    combo.setMinimumContentsLength(chars)
    return combo


#: decimals of the typed vectors: a tangent is a direction, a curvature vector 1/radius
#: (radius 10 m: 1e-4)
TANGENT_DECIMALS, CURVATURE_DECIMALS = 6, 8


def vector_row(QtGui, tip, decimals=TANGENT_DECIMALS):
    """``(widget, [x, y, z] spin boxes)``: the three spin boxes one above the other (side by
    side they would be too narrow to show their values in the 264 px Combo View)."""
    row = QtGui.QWidget()
    lay = QtGui.QVBoxLayout(row)
    lay.setContentsMargins(0, 0, 0, 0)
    lay.setSpacing(2)
    spins = []
    for axis in "xyz":
        spin = QtGui.QDoubleSpinBox()
        spin.setRange(-1e6, 1e6)
        spin.setDecimals(decimals)
        spin.setPrefix("%s " % axis)
        spin.setButtonSymbols(QtGui.QAbstractSpinBox.NoButtons)
        spin.setToolTip("%s (%s)" % (tip, axis))
        lay.addWidget(spin)
        spins.append(spin)
    return row, spins


def pick_button(QtGui, text=None):
    """A narrow checkable *Pick* button (``text``: translated, default *Pick*)."""
    button = QtGui.QPushButton(text or tr("Pick"))
    button.setCheckable(True)
    button.setMinimumWidth(0)
    button.setMaximumWidth(64)
    return button


def _nonzero(v):
    return (v.x, v.y, v.z) != (0.0, 0.0, 0.0)


def edge_label(link):
    """``Label.EdgeN`` of a ``PropertyLinkSub`` value, or ``(none)``."""
    if not link or link[0] is None:
        return tr("(none)")
    obj, subs = link[0], list(link[1] or [])
    return "%s.%s" % (obj.Label, subs[0]) if subs else obj.Label


def end_vectors_to_fill(obj, end):
    """``[(property, vector)]``: the tangent and the curvature vector (the principal normal
    times the curvature; none at a straight end) of ``obj``'s curve at
    its ``end`` (``"Start"``/``"End"``) for the properties ``<end>Tangent`` /
    ``<end>Curvature`` that are still zero, so that a G1/G2 choice builds at once from the
    curve as it is."""
    import FreeCAD
    shape = getattr(obj, "Shape", None)
    if shape is None or shape.isNull() or not shape.Edges:
        return []
    edge = shape.Edges[0]
    u = edge.LastParameter if end == "End" else edge.FirstParameter
    out = []
    if not _nonzero(getattr(obj, end + "Tangent")):
        out.append((end + "Tangent", edge.tangentAt(u)))
    if not _nonzero(getattr(obj, end + "Curvature")):
        try:
            n, k = edge.normalAt(u), edge.curvatureAt(u)
            out.append((end + "Curvature", FreeCAD.Vector(n.x * k, n.y * k, n.z * k)))
        except Exception:      # a straight end has no normal: zero curvature
            pass
    return out


class EdgePicker:
    """Waits for the next edge picked in the 3D view and hands ``(obj, [sub])`` to
    ``on_pick``; a FreeCAD selection observer while active."""

    def __init__(self, exclude, on_pick):
        self.exclude, self.on_pick, self.active = exclude, on_pick, False

    def start(self, take_selected=True):
        """Wait for a pick; ``take_selected``: an edge already selected is taken at once."""
        import FreeCADGui
        for sel in FreeCADGui.Selection.getSelectionEx() if take_selected else ():
            for sub in sel.SubElementNames:
                if self._take(sel.Object, sub):
                    return
        if not self.active:
            FreeCADGui.Selection.addObserver(self)
            self.active = True

    def stop(self):
        import FreeCADGui
        if self.active:
            FreeCADGui.Selection.removeObserver(self)
            self.active = False

    def _take(self, obj, sub):
        if obj is None or obj.Name in self.exclude or not str(sub).startswith("Edge"):
            return False
        self.stop()
        self.on_pick((obj, [str(sub)]))
        return True

    # FreeCAD's selection observer interface
    def addSelection(self, doc, name, sub, pnt=None):
        import FreeCAD
        document = FreeCAD.getDocument(doc)
        self._take(document.getObject(name) if document else None, sub)

    def removeSelection(self, doc, name, sub):
        pass

    def setSelection(self, doc):
        pass

    def clearSelection(self, doc):
        pass


class EndControls:
    """The controls of one end (``"Start"`` or ``"End"``)."""

    def __init__(self, section, end):
        from PySide import QtGui
        self.section, self.end = section, end
        obj = section.obj
        from nurbs_wb.gui.taskpanel_base import StackedRows
        self.box = QtGui.QGroupBox(end)
        outer = QtGui.QVBoxLayout(self.box)
        outer.setContentsMargins(4, 4, 4, 4)
        choices = QtGui.QWidget()
        form = QtGui.QFormLayout(choices)
        form.setFieldGrowthPolicy(QtGui.QFormLayout.AllNonFixedFieldsGrow)
        form.setContentsMargins(0, 0, 0, 0)
        outer.addWidget(choices)
        # the rows shown for some choices only: hidden, they leave no gap
        optional = StackedRows()
        outer.addWidget(optional.widget)
        #: row -> its widget (shown or hidden as a whole)
        self.row_widgets = {}
        self.condition = compact_combo(QtGui, QtGui.QComboBox())
        for c in CONDITIONS:
            self.condition.addItem(tr(CONDITION_TEXT[c]), c)
        self.condition.setToolTip(property_tip(obj, end + "Condition"))
        form.addRow(tr("Condition"), self.condition)
        self.source = compact_combo(QtGui, QtGui.QComboBox())
        for s in SOURCES:
            self.source.addItem(tr(SOURCE_TEXT[s]), s)
        self.source.setToolTip(property_tip(obj, end + "From"))
        form.addRow(tr("From"), self.source)
        self.tangent_row, self.tangent = vector_row(QtGui, tr("typed tangent direction"))
        # the row labels are made here (not by addRow): a wrapper of a label the layout made
        # is invalidated when a wrapper of an ancestor (the task pane's dock) is released
        self.rows = {"tangent": (QtGui.QLabel(tr("Tangent")), self.tangent_row)}
        self.row_widgets["tangent"] = optional.add(*self.rows["tangent"])
        self.curvature_row, self.curvature = vector_row(
            QtGui, tr("typed curvature vector (towards the centre, 1/radius)"),
            CURVATURE_DECIMALS)
        self.rows["curvature"] = (QtGui.QLabel(tr("Curvature")), self.curvature_row)
        self.row_widgets["curvature"] = optional.add(*self.rows["curvature"])
        edge_row = QtGui.QWidget()
        lay = QtGui.QHBoxLayout(edge_row)
        lay.setContentsMargins(0, 0, 0, 0)
        self.edge = QtGui.QLabel()
        self.edge.setMinimumWidth(40)
        self.pick = pick_button(QtGui)
        self.pick.setToolTip(tr("Pick the adjacent edge in the 3D view (it must touch the "
                                "curve's first point)") if end == "Start" else
                             tr("Pick the adjacent edge in the 3D view (it must touch the "
                                "curve's last point)"))
        lay.addWidget(self.edge, 1)
        lay.addWidget(self.pick)
        self.rows["edge"] = (QtGui.QLabel(tr("Edge")), edge_row)
        self.row_widgets["edge"] = optional.add(*self.rows["edge"])
        self.join = QtGui.QLabel()
        self.join.setWordWrap(True)
        self.join_row = optional.add(None, self.join)
        self.picker = EdgePicker({obj.Name}, self.picked)
        self.load()
        self.condition.currentIndexChanged.connect(lambda _i: self.changed(
            "Condition", self.condition.itemData(self.condition.currentIndex())))
        self.source.currentIndexChanged.connect(lambda _i: self.changed(
            "From", self.source.itemData(self.source.currentIndex())))
        for spin in self.tangent:
            spin.editingFinished.connect(lambda: self.vector_changed("Tangent", self.tangent))
        for spin in self.curvature:
            spin.editingFinished.connect(lambda: self.vector_changed("Curvature",
                                                                     self.curvature))
        self.pick.toggled.connect(self.pick_toggled)

    # -- object -> controls --------------------------------------------------------------
    def load(self):
        obj, end = self.section.obj, self.end
        for combo, prop in ((self.condition, "Condition"), (self.source, "From")):
            combo.blockSignals(True)
            combo.setCurrentIndex(combo.findData(str(getattr(obj, end + prop))))
            combo.blockSignals(False)
        for spins, prop in ((self.tangent, "Tangent"), (self.curvature, "Curvature")):
            v = getattr(obj, end + prop)
            for spin, x in zip(spins, (v.x, v.y, v.z)):
                spin.blockSignals(True)
                spin.setValue(x)
                spin.blockSignals(False)
        self.edge.setText(edge_label(getattr(obj, end + "Edge")))
        self.show_rows()
        lines = [ln for ln in obj.Continuity if ln.startswith(self.end.lower() + ":")]
        self.join.setText(lines[0] if lines else "")
        self.join_row.setVisible(bool(lines))

    def show_rows(self):
        cond = self.condition.itemData(self.condition.currentIndex())
        src = self.source.itemData(self.source.currentIndex())
        free = cond == "Free"
        self.source.setEnabled(not free)
        visible = {"tangent": not free and src == "Typed",
                   "curvature": cond == "Curvature" and src == "Typed",
                   "edge": not free and src == "Edge"}
        for key, row in self.row_widgets.items():
            row.setVisible(visible[key])

    # -- controls -> object --------------------------------------------------------------
    def changed(self, prop, value):
        """A combo changed.  ``From = Typed`` starts from the curve's current tangent and
        curvature where nothing is typed yet; ``From = Edge`` without an edge waits for one
        to be picked (the property is set with the edge)."""
        self.show_rows()
        obj, end = self.section.obj, self.end
        if prop == "From" and value == "Edge" and getattr(obj, end + "Edge") is None:
            self.pick.setChecked(True)
            return
        pairs = [(end + prop, value)]
        source = value if prop == "From" else str(getattr(obj, end + "From"))
        if source == "Typed":
            pairs = self.current_vectors() + pairs
        self.section.set_properties(pairs)

    def current_vectors(self):
        """``[(property, vector)]``: the curve's tangent (and curvature) at this end for the
        typed fields that are still zero."""
        return end_vectors_to_fill(self.section.obj, self.end)

    def vector_changed(self, prop, spins):
        import FreeCAD
        self.section.set_property(self.end + prop,
                                  FreeCAD.Vector(*[s.value() for s in spins]))

    def pick_toggled(self, on):
        if on:
            self.picker.start()
        else:
            self.picker.stop()
            self.load()          # a pick given up: show the object's values again

    def picked(self, link):
        """An edge was picked: link it and take the end's values from it."""
        self.pick.blockSignals(True)
        self.pick.setChecked(False)
        self.pick.blockSignals(False)
        self.section.set_properties([(self.end + "Edge", link), (self.end + "From", "Edge")]
                                    + ([(self.end + "Condition", "Tangent")]
                                       if getattr(self.section.obj, self.end + "Condition")
                                       == "Free" else []))

    def close(self):
        self.picker.stop()


class EndConditionsSection:
    """The end-condition section of one interpolated curve's panel (see the module doc).

    ``panel`` is the :class:`~nurbs_wb.gui.taskpanel_base.ObjectTaskPanel` that owns the
    object (its ``set_property`` recomputes and refreshes the panel)."""

    def __init__(self, panel):
        from PySide import QtGui
        self.panel, self.obj = panel, panel.obj
        self.widget = QtGui.QWidget()
        outer = QtGui.QVBoxLayout(self.widget)
        outer.setContentsMargins(0, 0, 0, 0)
        self.ends = [EndControls(self, end) for end in ("Start", "End")]
        for e in self.ends:
            outer.addWidget(e.box)
        seam_row = QtGui.QWidget()
        lay = QtGui.QHBoxLayout(seam_row)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.addWidget(QtGui.QLabel(tr("Seam point")))
        self.seam = QtGui.QSpinBox()
        self.seam.setRange(1, 1000000)
        self.seam.setToolTip(property_tip(self.obj, "Seam"))
        lay.addWidget(self.seam, 1)
        self.seam_row = seam_row
        outer.addWidget(seam_row)
        self.points_box = QtGui.QGroupBox(tr("Tangents at points"))
        form = QtGui.QVBoxLayout(self.points_box)
        self.sketch_lines = QtGui.QCheckBox(tr("Sketch construction lines"))
        self.sketch_lines.setToolTip(property_tip(self.obj, "SketchTangents"))
        form.addWidget(self.sketch_lines)
        row = QtGui.QWidget()
        rl = QtGui.QHBoxLayout(row)
        rl.setContentsMargins(0, 0, 0, 0)
        self.pick_tangent = QtGui.QPushButton(tr("Pick edge"))
        self.pick_tangent.setCheckable(True)
        self.pick_tangent.setToolTip(property_tip(self.obj, "TangentEdges"))
        self.clear_tangents = QtGui.QPushButton(tr("Clear"))
        rl.addWidget(self.pick_tangent)
        rl.addWidget(self.clear_tangents)
        form.addWidget(row)
        self.with_curvature = QtGui.QCheckBox(tr("Edges set curvature too"))
        self.with_curvature.setToolTip(
            property_tip(self.obj, "TangentEdgesCurvature"))
        form.addWidget(self.with_curvature)
        self.points_info = QtGui.QLabel()
        self.points_info.setWordWrap(True)
        form.addWidget(self.points_info)
        outer.addWidget(self.points_box)
        self.tangent_picker = EdgePicker({self.obj.Name}, self.tangent_edge_picked)
        self.load()
        self.seam.editingFinished.connect(lambda: self.set_property("Seam", self.seam.value()))
        self.sketch_lines.toggled.connect(lambda v: self.set_property("SketchTangents", bool(v)))
        self.with_curvature.toggled.connect(
            lambda v: self.set_property("TangentEdgesCurvature", bool(v)))
        self.pick_tangent.toggled.connect(
            lambda on: self.tangent_picker.start() if on else self.tangent_picker.stop())
        self.clear_tangents.clicked.connect(lambda: self.set_property("TangentEdges", []))

    def load(self):
        """Show the object's current values (after any recompute)."""
        obj = self.obj
        open_curve = not bool(obj.Closed)
        for e in self.ends:
            e.load()
            e.box.setEnabled(open_curve and bool(obj.Constrained))
        self.seam_row.setVisible(not open_curve)
        self.seam.blockSignals(True)
        self.seam.setValue(int(obj.Seam))
        self.seam.blockSignals(False)
        for box, prop in ((self.sketch_lines, "SketchTangents"),
                          (self.with_curvature, "TangentEdgesCurvature")):
            box.blockSignals(True)
            box.setChecked(bool(getattr(obj, prop)))
            box.blockSignals(False)
        n_edges = sum(len(subs or [""]) for _o, subs in obj.TangentEdges)
        self.points_info.setText(tr("%d tangent edge(s), %d typed point tangent(s); %d "
                                    "handle(s) shown") % (n_edges, len(obj.TangentPoints),
                                            len(obj.HandleBases)))

    def tangent_edge_picked(self, link):
        links = list(self.obj.TangentEdges) + [link]
        self.set_property("TangentEdges", links)
        self.tangent_picker.start(take_selected=False)     # keep picking until released

    def set_property(self, prop, value):
        self.set_properties([(prop, value)])

    def set_properties(self, pairs):
        """Set the properties and recompute once (through the panel), then reload."""
        from nurbs_wb.gui.command_base import busy_cursor
        with busy_cursor():
            for prop, value in pairs:
                setattr(self.obj, prop, value)
            self.obj.recompute()
        self.panel.update_info()
        self.load()

    def close(self):
        """Stop any pending pick (the panel is closing)."""
        for e in self.ends:
            e.close()
        self.tangent_picker.stop()

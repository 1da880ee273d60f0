"""The "Edit in 3D view" section of the curve and surface task panels: one checkable group
box (the mode switch) at the top of the panel, built in one place, with the drag plane,
snapping, the comb, the selected point's coordinates (typed and applied), and the curve's
insert/delete or the surface's row/column selection and given twists.

While the switch is on, an edit session (:mod:`nurbs_wb.gui.curve_edit`,
:mod:`nurbs_wb.gui.surface_edit`) runs in the 3D view and no panel transaction stays open:
switching it on commits what the panel changed so far (one undo step), each edit in the
view is one undo step, and so is each setting changed in the panel meanwhile.  Edit > Undo
then steps back through them while the panel is open.  Switching it off opens the panel's
transaction again, so Cancel reverts the settings changed after that (OK and Cancel keep the
edits made in the view).
"""
from nurbs_wb.core import editing as ed
from nurbs_wb.errors import NurbsError

PLANE_LABELS = (("view", "View plane"), ("sketch", "Sketch plane"), ("XY", "XY plane"),
                ("XZ", "XZ plane"), ("YZ", "YZ plane"))


def add_edit_section(panel, session_class):
    """Insert an :class:`EditSection` at the top of ``panel``'s form; returns it."""
    return EditSection(panel, session_class)


class EditSection:
    """The mode switch and its controls (see the module docstring)."""

    def __init__(self, panel, session_class):
        from PySide import QtGui
        self.panel, self.obj = panel, panel.obj
        self.session_class = session_class
        self.session = None
        self.surface = session_class.__name__.startswith("Surface")
        box = self.box = QtGui.QGroupBox("Edit in 3D view")
        box.setCheckable(True)
        box.setChecked(False)
        box.setToolTip("Drag the data points in the 3D view; right-click a handle (or the "
                       "curve) for more. Esc during a drag puts it back. Each edit is one "
                       "undo step.")
        form = QtGui.QFormLayout(box)
        self.plane = QtGui.QComboBox()
        for mode, label in PLANE_LABELS:
            self.plane.addItem(label, mode)
        self.plane.setToolTip("The plane a dragged handle moves in (through the handle)")
        form.addRow("Drag in", self.plane)
        row = QtGui.QHBoxLayout()
        self.snap = QtGui.QCheckBox("Snap")
        self.snap.setChecked(True)
        self.snap.setToolTip("Snap to vertices of other visible shapes within 10 px")
        self.comb = QtGui.QCheckBox("Comb")
        self.comb.setChecked(True)
        self.comb.setToolTip("Show the curvature comb while editing")
        row.addWidget(self.snap)
        row.addWidget(self.comb)
        form.addRow(row)
        if self.surface:
            self.selection = QtGui.QComboBox()
            self.selection.addItems([m.capitalize() for m in ed.SELECTIONS])
            self.selection.setToolTip("What dragging a grid point moves: the point, its row "
                                      "or its column")
            form.addRow("Moves", self.selection)            # a short label: 240 px
            self.twists = QtGui.QPushButton("Drag corner twists")
            self.twists.setCheckable(True)
            self.twists.setToolTip("Presses grab the four corner twist handles instead of grid "
                                   "points; Twist becomes given, starting from the twists in "
                                   "use (a handle is twist x mean du x mean dv / 9)")
            form.addRow(self.twists)
        self.label = QtGui.QLabel("No point selected")
        form.addRow(self.label)
        self.spins = []
        for axis in "XYZ":
            spin = QtGui.QDoubleSpinBox()
            spin.setRange(-1e9, 1e9)
            spin.setDecimals(4)
            spin.setToolTip("%s of the selected point; Apply moves it there" % axis)
            form.addRow(axis, spin)
            self.spins.append(spin)
        self.apply = QtGui.QPushButton("Apply")
        self.apply.setToolTip("Move the selected point to the typed position")
        form.addRow(self.apply)
        buttons = QtGui.QHBoxLayout()           # a row of two fits the task panel's width
        if not self.surface:
            self.insert = QtGui.QPushButton("Insert")
            self.insert.setToolTip("Insert a point on the curve halfway (in parameter) to the "
                                   "next point; or right-click the curve")
            self.delete = QtGui.QPushButton("Delete")
            self.delete.setToolTip("Delete the selected point (or right-click its handle)")
            buttons.addWidget(self.insert)
            buttons.addWidget(self.delete)
            form.addRow(buttons)
        self.status = QtGui.QLabel("")
        self.status.setWordWrap(True)
        form.addRow(self.status)
        panel.form.layout().insertRow(0, box)
        self._connect()

    def _connect(self):
        self.box.toggled.connect(self.set_active)
        self.plane.currentIndexChanged.connect(self._options)
        self.snap.toggled.connect(self._options)
        self.comb.toggled.connect(self._options)
        self.apply.clicked.connect(self.apply_position)
        if self.surface:
            self.selection.currentIndexChanged.connect(self._options)
            self.twists.toggled.connect(self.drag_twists)
        else:
            self.insert.clicked.connect(self.insert_after_selected)
            self.delete.clicked.connect(self.delete_selected)

    # -- the switch -----------------------------------------------------------------------
    def set_active(self, on):
        """Start or stop the edit mode (the group box's check)."""
        if bool(on) != self.box.isChecked():
            self.box.setChecked(bool(on))       # comes back here through ``toggled``
            return
        if on and self.session is None:
            self._own_transactions(True)
            self.session = self.session_class(self.obj, ask=self.ask,
                                              after_edit=self._after_edit)
            self.session.observer = self.update_fields
            if self.session.plane_mode == "sketch":
                self.plane.setCurrentIndex(1)
            self._options()
            self.session.start()
        elif not on and self.session is not None:
            self.session.stop()
            self.session = None
            self._own_transactions(False)
        self.update_fields()

    #: ``(attribute of the panel or None, method)`` of the panel's setters: each call
    #: is one transaction while the edit mode is on (the panel's own ones and those of its
    #: end-condition section)
    SETTERS = ((None, "set_property"), ("ends", "set_properties"))

    def _own_transactions(self, on):
        """Edit mode on: commit the panel's transaction, and give each setting changed in
        the panel its own; off: open the panel's transaction again."""
        panel, doc = self.panel, self.panel.doc
        owners = [(panel if name is None else getattr(panel, name, None), method)
                  for name, method in self.SETTERS]
        owners = [(o, m) for o, m in owners if o is not None and hasattr(o, m)]
        if on:
            doc.commitTransaction()
            panel.new = False               # the creation (if any) is an undo step now
            for owner, method in owners:
                setattr(owner, method, self._one_transaction(getattr(type(owner), method),
                                                             owner))
        else:
            for owner, method in owners:
                owner.__dict__.pop(method, None)
            doc.openTransaction("Edit %s" % self.obj.Label)

    def _one_transaction(self, method, owner):
        doc, label = self.panel.doc, self.obj.Label

        def call(*args, **kwargs):
            doc.openTransaction("Edit %s" % label)
            try:
                return method(owner, *args, **kwargs)
            finally:
                doc.commitTransaction()
        return call

    def ask(self, obj, reason):
        from nurbs_wb.gui.edit_session import ask_to_embed
        return ask_to_embed(obj, reason)

    def close(self):
        """The panel closes: stop the session (nothing is pending in edit mode)."""
        if self.session is not None:
            self.session.stop()
            self.session = None
            for name, method in self.SETTERS:
                owner = self.panel if name is None else getattr(self.panel, name, None)
                if owner is not None:
                    owner.__dict__.pop(method, None)

    def _options(self, *_):
        s = self.session
        if s is None:
            return
        s.plane_mode = self.plane.itemData(self.plane.currentIndex())
        s.snap = self.snap.isChecked()
        s.show_comb = self.comb.isChecked()
        if self.surface:
            s.selection = ed.SELECTIONS[self.selection.currentIndex()]
        if s.scene is not None:
            s.scene.show_comb(s.show_comb)
            s.show_handles()

    def _after_edit(self):
        """After an edit in the view: the panel shows the new build."""
        self.panel.update_info()

    # -- fields -------------------------------------------------------------------------------
    def selected_point(self):
        """``(key, position)`` of the selected data point or grid point, or None."""
        s = self.session
        if s is None or not s.selected or s.selected[0] not in ("point", "grid"):
            return None
        for h in s.handles:
            if (h.kind, h.key) == s.selected:
                return h.key, h.position
        return None

    def update_fields(self):
        s = self.session
        picked = self.selected_point()
        if picked is None:
            self.label.setText("No point selected: click a handle" if s else "")
        else:
            key, pos = picked
            if self.surface:
                self.label.setText("Grid point row %d, column %d" % (key[0] + 1, key[1] + 1))
            else:
                self.label.setText("Point %d of %d" % (key + 1, len(s.work)))
            for spin, x in zip(self.spins, pos):
                spin.blockSignals(True)
                spin.setValue(float(x))
                spin.blockSignals(False)
        lines = []
        if s is not None:
            if s.message:
                lines.append(s.message)
            if s.error:
                lines.append("Preview: %s" % s.error)
            if s.step_summary():
                lines.append("Last drag: %s" % s.step_summary())
            elif not s.live:
                lines.append("Large data: the preview is built when you release the mouse")
        self.status.setText("\n".join(lines))

    # -- buttons ------------------------------------------------------------------------------
    def typed_position(self):
        return [spin.value() for spin in self.spins]

    def apply_position(self):
        picked = self.selected_point()
        if picked is None:
            return False
        ok = self.session.set_position(picked[0], self.typed_position())
        self.update_fields()
        return ok is not None and ok is not False

    def insert_after_selected(self):
        picked = self.selected_point()
        s = self.session
        if picked is None or s is None:
            return None
        k = picked[0]
        params = list(self.obj.DataParameters)
        if k + 1 >= len(params):
            k -= 1                      # after the last point of an open curve: before it
        try:
            index = s.insert_at(0.5 * (params[k] + params[k + 1]))
        except NurbsError as exc:
            s.message = str(exc)
            index = None
        self.update_fields()
        return index

    def delete_selected(self):
        picked = self.selected_point()
        if picked is None:
            return False
        try:
            ok = self.session.delete(picked[0])
        except NurbsError as exc:
            self.session.message = str(exc)
            ok = False
        self.update_fields()
        return ok

    def drag_twists(self, on):
        """The twist mode: Twist = given, presses grab the twist handles (True if on)."""
        s = self.session
        if s is None:
            return False
        ok = bool(on) and s.use_given_twists()
        s.drag_twists = ok
        if bool(on) != ok:
            self.twists.blockSignals(True)
            self.twists.setChecked(ok)
            self.twists.blockSignals(False)
        self.update_fields()
        return ok

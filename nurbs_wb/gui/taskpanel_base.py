"""The task panel of one object: live preview, summary text, OK / Cancel as ONE undo step.

Every edit sets a property at once and asks for a preview: the object is recomputed once
the edits pause (:mod:`nurbs_wb.gui.preview`; a failed build keeps the last good shape);
the summary below the controls shows the results or the error.  The transaction is
opened by the command that created the object (``new=True``: Cancel removes it) or by the
panel itself when an existing object is edited (Cancel restores every property).
A panel declares its controls as class data (``COMBOS``, ``SPINS``, ``CHECKS``, ``OVERLAY``;
:meth:`~ObjectTaskPanel.build_form` lays them out, :meth:`~ObjectTaskPanel.add_controls` adds
more), when each applies (``APPLIES``: the controls of options that do not apply to the
current settings are disabled) and its report with :meth:`~ObjectTaskPanel.summary` (see
:func:`summary_with_status`).  Panels fit the Combo View's default width
(:data:`COMBO_VIEW_WIDTH`, :func:`compact`); :func:`values_table` is the editable table of
a list of numbers (custom parameters), ``CUSTOM_FIELDS`` the fields of a Custom choice of a
fixed count of values (end magnitudes, end speeds).
"""
import weakref

from nurbs_wb.gui.translation import property_tip, tr

_OPEN = []      # weak reference to the panel shown last, while it is open


def panel_is_open():
    """True while one of these object panels is open: its transaction is still pending, so
    the workbench's creating commands wait until it is closed."""
    return open_panel() is not None


def open_panel():
    """The object panel shown last, while it is open; else None."""
    import FreeCADGui
    panel = _OPEN[0]() if _OPEN else None
    return panel if panel is not None and FreeCADGui.Control.activeDialog() else None


def parameterisation_of(obj):
    """The registry record (:mod:`nurbs_wb.core.methods`) of ``obj.Parameterisation``."""
    from nurbs_wb.core import methods
    return methods.get("param", str(obj.Parameterisation))


def strict_applies(obj):
    """*Strict* matters for a segment (W) parameterisation only: those are the methods that
    can be undefined on a segment (docs/methods.md#decision-w-fallback)."""
    return parameterisation_of(obj).family == "segment"


#: px, the width of FreeCAD's Combo View by default: every task panel fits it
COMBO_VIEW_WIDTH = 264
#: characters a combo box shows at least (its list shows the full texts)
COMBO_MIN_CHARS = 8
#: px a form row may need with its label beside its field (the pane's width less the task
#: box's frames, the form's margins and a vertical scroll bar)
ROW_WIDTH = COMBO_VIEW_WIDTH - 80


def _widest_row(layout):
    """The minimum width of a ``QFormLayout``'s labelled rows side by side: its widest label
    (the labels share one column) + the spacing + its widest field.  Reads the widgets only
    (``getWidgetPosition``, ``labelForField``): a ``QLayoutItem`` handed to Python may be
    deleted with its wrapper, which breaks the layout."""
    from PySide import QtGui
    parent = layout.parentWidget()
    labels, fields = [0], [0]
    for w in parent.findChildren(QtGui.QWidget) if parent is not None else ():
        row, role = layout.getWidgetPosition(w)
        if row < 0 or role != QtGui.QFormLayout.FieldRole:
            continue
        label = layout.labelForField(w)
        if label is None:
            continue
        labels.append(max(label.minimumSizeHint().width(), label.minimumWidth()))
        fields.append(max(w.minimumSizeHint().width(), w.minimumWidth()))
    return max(labels) + layout.horizontalSpacing() + max(fields)


def compact(form):
    """Make ``form`` fit a narrow task pane (:data:`COMBO_VIEW_WIDTH`, with room for a
    vertical scroll bar): form rows put a label above its field when the two need more than
    :data:`ROW_WIDTH` side by side (a form's minimum width counts both), combo boxes no
    longer ask for their widest item, labels and the summary text wrap.  Idempotent;
    returns ``form``."""
    from PySide import QtGui
    for layout in form.findChildren(QtGui.QFormLayout):
        layout.setFieldGrowthPolicy(QtGui.QFormLayout.AllNonFixedFieldsGrow)
    for box in form.findChildren(QtGui.QComboBox):
        box.setSizeAdjustPolicy(QtGui.QComboBox.AdjustToMinimumContentsLengthWithIcon)
        box.setMinimumContentsLength(COMBO_MIN_CHARS)
        box.view().setMinimumWidth(box.view().sizeHintForColumn(0))
    for label in form.findChildren(QtGui.QLabel):
        # a form row's label (its buddy is the field) is short and kept whole
        if label.buddy() is None and (label.pixmap() is None or label.pixmap().isNull()):
            label.setWordWrap(True)
    for layout in form.findChildren(QtGui.QFormLayout):
        layout.setRowWrapPolicy(QtGui.QFormLayout.WrapAllRows if _widest_row(layout) > ROW_WIDTH
                                else QtGui.QFormLayout.DontWrapRows)
    for text in form.findChildren(QtGui.QPlainTextEdit):
        text.setLineWrapMode(QtGui.QPlainTextEdit.WidgetWidth)
        text.setWordWrapMode(QtGui.QTextOption.WrapAtWordBoundaryOrAnywhere)
    form.setSizePolicy(QtGui.QSizePolicy.Preferred, QtGui.QSizePolicy.Preferred)
    form.setMinimumWidth(0)
    return form


class StackedRows:
    """Rows (a label above its field) that take no room while hidden: ``widget`` holds
    them one below the other (a ``QVBoxLayout`` skips hidden widgets, where Qt 5's
    ``QFormLayout`` keeps the spacing of a hidden row).  :meth:`add` returns the row's
    widget: hide it to hide the row."""

    def __init__(self, spacing=4):
        from PySide import QtGui
        self.widget = QtGui.QWidget()
        self.layout = QtGui.QVBoxLayout(self.widget)
        self.layout.setContentsMargins(0, 0, 0, 0)
        self.layout.setSpacing(spacing)

    def add(self, label, field):
        """A row of ``field`` under the ``QLabel`` ``label`` (None: no label)."""
        from PySide import QtGui
        row = QtGui.QWidget()
        lay = QtGui.QVBoxLayout(row)
        lay.setContentsMargins(0, 0, 0, 0)
        lay.setSpacing(2)
        for w in (label, field):
            if w is not None:
                lay.addWidget(w)
        self.layout.addWidget(row)
        return row


def values_table(values, header, rows=None):
    """An editable one-column ``QTableWidget`` of ``values`` (``rows`` rows, default
    ``len(values)``; missing values empty), rows numbered from 1, column ``header``."""
    from PySide import QtGui
    table = QtGui.QTableWidget(0, 1)
    table.setHorizontalHeaderLabels([header])
    table.horizontalHeader().setStretchLastSection(True)
    table.verticalHeader().setDefaultSectionSize(table.fontMetrics().height() + 6)
    table.setMinimumHeight(150)
    table.setMaximumHeight(220)
    fill_values_table(table, values, rows)
    return table


def fill_values_table(table, values, rows=None):
    """Show ``values`` in a :func:`values_table` (``rows`` rows, default ``len(values)``),
    without signalling an edit; nothing changes if it shows them already."""
    from PySide import QtGui
    n = len(values) if rows is None else int(rows)
    texts = ["%.10g" % values[i] if i < len(values) else "" for i in range(n)]
    shown = [table.item(i, 0).text() if table.item(i, 0) is not None else ""
             for i in range(table.rowCount())]
    if shown == texts:
        return
    table.blockSignals(True)
    table.setRowCount(n)
    table.setVerticalHeaderLabels([str(i + 1) for i in range(n)])
    for i, text in enumerate(texts):
        table.setItem(i, 0, QtGui.QTableWidgetItem(text))
    table.blockSignals(False)


def table_values(table):
    """The numbers of a :func:`values_table`; ``ValueError`` naming the first row (from 1)
    that is empty or not a number."""
    out = []
    for i in range(table.rowCount()):
        item = table.item(i, 0)
        text = item.text().strip() if item is not None else ""
        try:
            out.append(float(text))
        except ValueError:
            raise ValueError("row %d: %r is not a number" % (i + 1, text)) from None
    return out


def show_panel(panel):
    """:func:`compact` the panel's form and show it in the task pane."""
    import FreeCADGui
    compact(panel.form)
    FreeCADGui.Control.showDialog(panel)
    return panel


def combo_item_texts(obj, prop):
    """The plain-words label (:mod:`nurbs_wb.core.methods`, translated) of each choice of
    the method enumeration ``prop`` of ``obj``, in combo order; None for other properties.
    The feature module says which properties are methods (``METHOD_PROPERTIES``)."""
    import importlib
    proxy = getattr(obj, "Proxy", None)
    module = importlib.import_module(type(proxy).__module__) if proxy is not None else None
    kind = getattr(module, "METHOD_PROPERTIES", {}).get(prop)
    if kind is None:
        return None
    from nurbs_wb.core import methods
    from nurbs_wb.gui.translation import property_tip, tr
    return [tr(methods.get(kind, i).label) for i in obj.getEnumerationsOfProperty(prop)]


def crosscheck_text(obj, kind):
    """The cross-check of an interpolated curve or surface in plain words
    (:func:`nurbs_wb.fc.crosscheck.crosscheck_summary`), translated."""
    from nurbs_wb.fc.crosscheck import crosscheck_summary
    from nurbs_wb.gui.translation import property_tip, tr
    if "not computed" in "%s %s" % (getattr(obj, "CrossCheckMode", ""),
                                    getattr(obj, "CrossCheckNote", "")):
        mode = "off"                    # pending or on demand (CrossCheckState says which)
    elif "CrossCheckMode" in obj.PropertiesList:
        mode = obj.CrossCheckMode.split(" ")[0]
    else:
        mode = "occ-defaults" if obj.CrossCheckMeasured else "occ-failed"
    pole = getattr(obj, "CrossCheckPoleDifference", None)
    note = getattr(obj, "CrossCheckNote", "") or obj.CrossCheckMode.partition(" (")[2][:-1]
    return crosscheck_summary(mode, float(obj.CrossCheckDeviation), obj.CrossCheckRelative,
                              pole if pole is not None and pole >= 0 else None, note, kind, tr)


def summary_with_status(obj, lines, kept="shape", before=()):
    """The report of a panel: ``before``, the error of an invalid build (the last good
    ``kept`` stays), ``lines``, then the object's warnings."""
    head = list(before)
    if not obj.isValid():
        head += [tr("ERROR: %s") % (obj.getStatusString() or "invalid"),
                 tr("(the last good %s is kept)") % tr(kept), ""]
    return "\n".join(head + list(lines) + [tr("Warning: %s") % w for w in obj.Warnings])


class ObjectTaskPanel:
    """``self.form`` + accept/reject for one object (see the module docstring)."""

    #: window title, also the title of the warning shown on OK with an invalid build
    title = ""
    #: what the panel builds, and what to do when it cannot, in that warning
    subject, fix = "object", "Change a method or Cancel."
    #: ``(property, label)`` of the combo boxes, ``(property, label, min, max)`` of the spin
    #: boxes, ``(property, label)`` of the check boxes, in display order
    COMBOS = SPINS = CHECKS = ()
    #: ``{property: {value: text}}``: the words a combo shows for some values (the value
    #: itself otherwise; the item's data is always the value)
    COMBO_TEXTS = {}
    #: ``(label, view properties)``: a check box showing the view provider's overlay
    OVERLAY = None
    #: ``{property: predicate(obj)}``: the control of ``property`` is enabled only while the
    #: predicate holds (an option that does not apply to the current settings)
    APPLIES = {}
    #: ``(custom property, property of the values in use, title)``: the editable tables of
    #: a Custom parameterisation, shown while ``Parameterisation`` is Custom and filled with
    #: the values in use when Custom is chosen (so that it builds at once)
    CUSTOM_TABLES = ()
    #: ``(choice property, custom property, property of the values in use, labels)``: one
    #: number field per label for a Custom choice of a fixed count of values (end
    #: magnitudes), filled with the values in use when Custom is chosen (so that it builds at
    #: once); ``APPLIES[custom property]`` says when the fields are enabled
    CUSTOM_FIELDS = None
    #: minimum height of the summary text
    INFO_HEIGHT = 140
    #: the panel opened last, per class (for scripts and tests)
    last_instance = None

    def __init__(self, obj, new=False, via_edit=False):
        from PySide import QtGui
        self.obj = obj
        self.doc = obj.Document
        self.new = new
        self.via_edit = via_edit
        if not new:  # the command opened the transaction of a new object already
            self.doc.openTransaction("Edit %s" % obj.Label)
        from nurbs_wb.gui.echo import input_values
        self.inputs_before = input_values(obj)     # OK echoes what the panel changed
        self.form = QtGui.QWidget()
        self.form.setWindowTitle(tr(self.title))
        from nurbs_wb.gui.preview import Preview
        self.preview = Preview(self)
        _OPEN[:] = [weakref.ref(self)]
        type(self).last_instance = self

    def build_form(self):
        """The form from the class data: combos, spins, checks, :meth:`add_controls`, the
        overlay check box and the summary."""
        from PySide import QtGui
        layout = QtGui.QFormLayout(self.form)
        self.combos = self.add_combos(layout, self.COMBOS)
        self.spins = self.add_spins(layout, self.SPINS)
        self.checks = self.add_checks(layout, self.CHECKS)
        #: property (or name) -> its control(s), for :meth:`update_enabled`
        self.controls = dict(self.combos, **self.spins, **self.checks)
        self.table_error = None
        self.add_custom_tables(layout)
        self.add_custom_fields(layout)
        self.add_controls(layout)
        self.overlay = self.add_overlay(layout) if self.OVERLAY else None
        layout.addRow(self.add_info(self.INFO_HEIGHT))
        self.update_info()
        return layout

    def add_controls(self, layout):
        """More controls of a subclass, after the check boxes."""

    # -- Custom parameters ------------------------------------------------------------------
    def add_custom_tables(self, layout):
        """The ``CUSTOM_TABLES`` in one group box (``self.parameters_box``)."""
        from PySide import QtGui
        self.parameter_tables = {}
        if not self.CUSTOM_TABLES:
            return
        self.parameters_box = QtGui.QGroupBox("Custom parameters")
        box_layout = QtGui.QVBoxLayout(self.parameters_box)
        for prop, used, title in self.CUSTOM_TABLES:
            box_layout.addWidget(QtGui.QLabel(title))
            table = values_table(self._custom_values(prop, used), "value")
            table.setToolTip(self.obj.getDocumentationOfProperty(prop))
            table.itemChanged.connect(lambda _item, p=prop: self._table_edited(p))
            box_layout.addWidget(table)
            self.parameter_tables[prop] = table
        layout.addRow(self.parameters_box)

    def _custom_values(self, prop, used):
        custom = list(getattr(self.obj, prop))
        return custom if custom else list(getattr(self.obj, used))

    def _table_edited(self, prop):
        try:
            values = table_values(self.parameter_tables[prop])
        except ValueError as exc:
            self.table_error = "Custom parameters: %s" % exc
            self.update_info()
            return
        self.table_error = None
        self.set_property(prop, values)

    def fill_custom(self):
        """Choosing Custom: empty custom parameters take the values in use."""
        for prop, used, _ in self.CUSTOM_TABLES:
            if not len(getattr(self.obj, prop)):
                setattr(self.obj, prop, [float(x) for x in getattr(self.obj, used)])

    def _show_custom(self):
        if not self.parameter_tables:
            return
        custom = str(getattr(self.obj, "Parameterisation", "")) == "Custom"
        self.parameters_box.setVisible(custom)
        if custom and self.table_error is None:    # an unusable entry stays to be corrected
            for prop, used, _ in self.CUSTOM_TABLES:
                fill_values_table(self.parameter_tables[prop], self._custom_values(prop, used))

    # -- Custom values of a fixed count ------------------------------------------------------
    def add_custom_fields(self, layout):
        """The ``CUSTOM_FIELDS`` spin boxes (``self.custom_spins``)."""
        from PySide import QtGui
        self.custom_spins = []
        if not self.CUSTOM_FIELDS:
            return
        _choice, custom, _used, labels = self.CUSTOM_FIELDS
        for label, value in zip(labels, self._shown_custom_fields()):
            spin = QtGui.QDoubleSpinBox()
            spin.setRange(1e-9, 1e9)
            spin.setDecimals(6)
            spin.setToolTip(self.obj.getDocumentationOfProperty(custom))
            spin.setValue(value)
            spin.editingFinished.connect(self._custom_fields_edited)
            layout.addRow(tr(label), spin)
            self.custom_spins.append(spin)
        self.controls[custom] = self.custom_spins

    def _shown_custom_fields(self):
        """The custom values, else the values in use, else ones."""
        _choice, custom, used, labels = self.CUSTOM_FIELDS
        for values in (list(getattr(self.obj, custom)), list(getattr(self.obj, used))):
            if len(values) == len(labels):
                return [float(v) for v in values]
        return [1.0] * len(labels)

    def _custom_fields_edited(self):
        self.set_property(self.CUSTOM_FIELDS[1], [float(s.value()) for s in self.custom_spins])

    def _refresh_custom_fields(self):
        if not getattr(self, "custom_spins", None):
            return
        for spin, value in zip(self.custom_spins, self._shown_custom_fields()):
            if not spin.hasFocus():
                spin.blockSignals(True)
                spin.setValue(value)
                spin.blockSignals(False)

    def add_overlay(self, layout):
        """The ``OVERLAY`` check box: shows/hides the view properties it names."""
        from PySide import QtGui
        label, props = self.OVERLAY
        box = QtGui.QCheckBox(tr(label))
        vobj = getattr(self.obj, "ViewObject", None)
        box.setChecked(bool(getattr(vobj, props[0], False)))
        box.toggled.connect(self.show_overlay)
        layout.addRow(box)
        return box

    def show_overlay(self, value):
        vobj = getattr(self.obj, "ViewObject", None)
        for prop in self.OVERLAY[1]:
            if vobj is not None and prop in vobj.PropertiesList:
                setattr(vobj, prop, bool(value))

    # -- controls ----------------------------------------------------------------------
    def add_combos(self, layout, combos):
        """One combo box per ``(property, label)`` of an enumeration; returns them by name.
        Each item's data is the property's value, its text the value or, where the panel
        words it (``COMBO_TEXTS``), that text; the choices of a method enumeration show
        their registry text as item tooltips."""
        from PySide import QtCore, QtGui
        boxes = {}
        for prop, label in combos:
            box = QtGui.QComboBox()
            texts = self.COMBO_TEXTS.get(prop, {})
            for value in self.obj.getEnumerationsOfProperty(prop):
                box.addItem(tr(texts[value]) if value in texts else value, value)
            for i, tip in enumerate(combo_item_texts(self.obj, prop) or ()):
                box.setItemData(i, tip, QtCore.Qt.ToolTipRole)
            box.setToolTip(property_tip(self.obj, prop))
            box.setCurrentIndex(box.findData(str(getattr(self.obj, prop))))
            box.currentIndexChanged.connect(
                lambda _i, p=prop, b=box: self.set_property(p, b.itemData(b.currentIndex())))
            layout.addRow(tr(label), box)
            boxes[prop] = box
        return boxes

    def add_checks(self, layout, checks):
        """One check box per ``(property, label)`` of a boolean; returns them by name."""
        from PySide import QtGui
        boxes = {}
        for prop, label in checks:
            box = QtGui.QCheckBox(tr(label))
            box.setChecked(bool(getattr(self.obj, prop)))
            box.setToolTip(property_tip(self.obj, prop))
            box.toggled.connect(lambda v, p=prop: self.set_property(p, bool(v)))
            layout.addRow(box)
            boxes[prop] = box
        return boxes

    def add_spins(self, layout, spins):
        """One spin box per ``(property, label, min, max)`` of an integer; returns them."""
        from PySide import QtGui
        boxes = {}
        for prop, label, lo, hi in spins:
            spin = QtGui.QSpinBox()
            spin.setRange(lo, hi)
            spin.setValue(int(getattr(self.obj, prop)))
            spin.setToolTip(property_tip(self.obj, prop))
            spin.valueChanged.connect(lambda v, p=prop: self.set_property(p, int(v)))
            layout.addRow(tr(label), spin)
            boxes[prop] = spin
        return boxes

    def add_info(self, min_height):
        """The read-only summary text (added to the layout by the caller), filled now."""
        from PySide import QtGui
        self.info = QtGui.QPlainTextEdit()
        self.info.setReadOnly(True)
        self.info.setMinimumHeight(min_height)
        return self.info

    # -- live preview ------------------------------------------------------------------
    def set_property(self, prop, value):
        """Set one property now and preview it once the edits pause (see the module
        docstring); :meth:`flush_preview` previews at once.  Choosing Custom first fills in
        the values in use (``CUSTOM_TABLES``, ``CUSTOM_FIELDS``), so that the choice builds
        at once; the controls of the options that apply follow at once (``APPLIES``)."""
        if prop == "Parameterisation":
            self.table_error = None          # a table entry left unusable no longer matters
            if value == "Custom":
                self.fill_custom()
        if self.CUSTOM_FIELDS and prop == self.CUSTOM_FIELDS[0] and value == "Custom":
            custom, n = self.CUSTOM_FIELDS[1], len(self.CUSTOM_FIELDS[3])
            if len(getattr(self.obj, custom)) != n:
                setattr(self.obj, custom, self._shown_custom_fields())
        if getattr(self.obj, prop) != value:
            setattr(self.obj, prop, value)
            self.preview.request()
        self.update_enabled()

    def flush_preview(self):
        """Run the preview the edits asked for now."""
        self.preview.flush()

    def sync_widgets(self):
        """Show the properties' values in the combos, spins and checks (a cancelled
        recompute sets its inputs back)."""
        for prop, box in getattr(self, "combos", {}).items():
            if box.itemData(box.currentIndex()) != str(getattr(self.obj, prop)):
                box.blockSignals(True)
                box.setCurrentIndex(box.findData(str(getattr(self.obj, prop))))
                box.blockSignals(False)
        for prop, spin in getattr(self, "spins", {}).items():
            if spin.value() != int(getattr(self.obj, prop)):
                spin.blockSignals(True)
                spin.setValue(int(getattr(self.obj, prop)))
                spin.blockSignals(False)
        for prop, check in getattr(self, "checks", {}).items():
            if check.isChecked() != bool(getattr(self.obj, prop)):
                check.blockSignals(True)
                check.setChecked(bool(getattr(self.obj, prop)))
                check.blockSignals(False)

    def summary(self):
        """Plain-text report of the last build shown below the controls."""
        raise NotImplementedError

    def update_info(self):
        """Refresh the panel after a build (subclasses also reload their sections)."""
        self.update_summary()
        self.update_enabled()

    def update_summary(self):
        """Refresh the summary text only (a check queued by the recompute finished); an
        unusable entry of a custom table is named above it."""
        error = getattr(self, "table_error", None)
        text = self.summary()
        self.info.setPlainText("ERROR: %s\n\n%s" % (error, text) if error else text)

    def update_enabled(self):
        """Enable the controls of the options that apply (``APPLIES``)."""
        if hasattr(self, "parameter_tables"):
            self._show_custom()
        self._refresh_custom_fields()
        controls = getattr(self, "controls", {})
        for prop, applies in self.APPLIES.items():
            widgets = controls.get(prop)
            if widgets is None:
                continue
            for widget in widgets if isinstance(widgets, (list, tuple)) else [widgets]:
                widget.setEnabled(bool(applies(self.obj)))

    # -- buttons -----------------------------------------------------------------------
    def getStandardButtons(self):
        from PySide import QtGui
        return int(QtGui.QDialogButtonBox.Ok | QtGui.QDialogButtonBox.Cancel)

    def invalid_message(self):
        """Why OK is refused: the object's status and the fix."""
        return tr("The %s cannot be built with these settings:\n%s\n%s") % (
            tr(self.subject), self.obj.getStatusString(), tr(self.fix))

    def warn_invalid(self, message):
        """Tell why OK was refused (a warning box over the panel)."""
        from PySide import QtGui
        QtGui.QMessageBox.warning(self.form, tr(self.title), message)

    def accept(self):
        from nurbs_wb.gui.command_base import busy_cursor
        self.preview.close()            # the recompute below builds what is pending
        with busy_cursor():
            self.doc.recompute()
        if not self.obj.isValid():
            self.warn_invalid(self.invalid_message())
            self.update_info()
            from nurbs_wb.gui.preview import Preview
            self.preview = Preview(self)     # the panel stays open: previews go on
            return False
        from nurbs_wb.gui.echo import echo_changed_properties
        echo_changed_properties(self.obj, self.inputs_before)
        self.doc.commitTransaction()
        self._close()
        return True

    def reject(self):
        self.preview.close()
        if self.new:        # a replayed session removes it too (the undo step then drops it)
            from nurbs_wb.gui.echo import remove_object
            remove_object(self.obj)
        self.doc.abortTransaction()
        self.doc.recompute()
        self._close()
        return True

    def _close(self):
        import FreeCADGui
        section = getattr(self, "edit_section", None)
        if section is not None:
            section.close()             # the 3D edit mode ends with its panel
        _OPEN[:] = []
        if self.via_edit:
            FreeCADGui.ActiveDocument.resetEdit()
        else:
            FreeCADGui.Control.closeDialog()

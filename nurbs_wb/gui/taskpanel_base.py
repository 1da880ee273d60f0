"""The task panel of one object: live preview, summary text, OK / Cancel as ONE undo step.

Every edit sets a property at once and asks for a preview: the object is recomputed once
the edits pause (:mod:`nurbs_wb.gui.preview`; a failed build keeps the last good shape);
the summary below the controls shows the results or the error.  The transaction is
opened by the command that created the object (``new=True``: Cancel removes it) or by the
panel itself when an existing object is edited (Cancel restores every property).
A panel declares its controls as class data (``COMBOS``, ``SPINS``, ``CHECKS``, ``OVERLAY``;
:meth:`~ObjectTaskPanel.build_form` lays them out, :meth:`~ObjectTaskPanel.add_controls` adds
more) and its report with :meth:`~ObjectTaskPanel.summary` (see :func:`summary_with_status`).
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
    #: ``(label, view properties)``: a check box showing the view provider's overlay
    OVERLAY = None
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
        self.add_controls(layout)
        self.overlay = self.add_overlay(layout) if self.OVERLAY else None
        layout.addRow(self.add_info(self.INFO_HEIGHT))
        self.update_info()
        return layout

    def add_controls(self, layout):
        """More controls of a subclass, after the check boxes."""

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
        The choices of a method enumeration show their registry text as item tooltips."""
        from PySide import QtCore, QtGui
        boxes = {}
        for prop, label in combos:
            box = QtGui.QComboBox()
            box.addItems(list(self.obj.getEnumerationsOfProperty(prop)))
            for i, tip in enumerate(combo_item_texts(self.obj, prop) or ()):
                box.setItemData(i, tip, QtCore.Qt.ToolTipRole)
            box.setToolTip(property_tip(self.obj, prop))
            box.setCurrentIndex(box.findText(str(getattr(self.obj, prop))))
            box.currentIndexChanged.connect(
                lambda _i, p=prop, b=box: self.set_property(p, b.currentText()))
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
        docstring); :meth:`flush_preview` previews at once."""
        if getattr(self.obj, prop) != value:
            setattr(self.obj, prop, value)
            self.preview.request()

    def flush_preview(self):
        """Run the preview the edits asked for now."""
        self.preview.flush()

    def sync_widgets(self):
        """Show the properties' values in the combos, spins and checks (a cancelled
        recompute sets its inputs back)."""
        for prop, box in getattr(self, "combos", {}).items():
            if box.currentText() != str(getattr(self.obj, prop)):
                box.blockSignals(True)
                box.setCurrentIndex(box.findText(str(getattr(self.obj, prop))))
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

    def update_summary(self):
        """Refresh the summary text only (a check queued by the recompute finished)."""
        self.info.setPlainText(self.summary())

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

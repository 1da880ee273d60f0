"""What the workbench commands share: resources, the selection as links, error reports,
file dialogs, and "create an object in one undo step, then edit it in its task panel".
"""
import contextlib

import FreeCAD

import nurbs_wb
from nurbs_wb.errors import InputError, NurbsError

#: non-modal dialogs and message boxes kept alive (Qt would delete them otherwise)
OPEN_DIALOGS = []


class Command:
    """A command named ``name`` (also its icon), with ``menu`` text and ``tip``; active
    when a document is open (``needs_document``) and, with ``needs_selection``, when
    something is selected."""

    name = ""
    menu = ""
    tip = ""
    icon = None             # the icon's name when it is not the command's
    needs_document = True
    needs_selection = False

    def GetResources(self):
        # FreeCAD translates MenuText and ToolTip in the context of the command's name
        return {"Pixmap": nurbs_wb.icon_path(self.icon or self.name), "MenuText": self.menu,
                "ToolTip": self.tip}

    def IsActive(self):
        import FreeCADGui
        if self.needs_document and FreeCAD.ActiveDocument is None:
            return False
        from nurbs_wb.gui.taskpanel_base import panel_is_open
        if panel_is_open():
            return False     # finish the open task panel first (its transaction is pending)
        if self.needs_selection:
            return bool(FreeCADGui.Selection.getSelection())
        return True


def selection_links(prefixes=("Vertex", "Edge")):
    """``PropertyLinkSubList`` value of the selection, in pick order across objects.

    Whole objects give ``(obj, "")``; picked sub-elements whose names start with one of
    ``prefixes`` (None: any) give ``(obj, ["Vertex3", "Vertex1", ...])``.  Picks that
    alternate between objects give one entry per run (``[(A, [V1]), (B, [V1]), (A, [V2])]``):
    ``getSelectionEx`` would group them per object, a ``PropertyLinkSubList`` keeps the
    runs in order (it merges consecutive entries of one object only).
    """
    picks = ordered_picks()
    wanted = lambda s: bool(s) and (prefixes is None or s.startswith(prefixes))  # noqa: E731
    wrong = [(o, s) for o, s in picks if s and not wanted(s)]
    if wrong:
        obj, sub = wrong[0]
        raise InputError("%s.%s cannot be used here: select %s (or the whole object)"
                         % (obj.Label, sub, element_kinds(prefixes)))
    key = lambda o: (o.Document.Name, o.Name)  # noqa: E731
    with_subs = {key(o) for o, s in picks if wanted(s)}
    links, whole = [], set()
    for obj, sub in picks:
        if wanted(sub):
            if links and links[-1][1] != "" and key(links[-1][0]) == key(obj):
                links[-1][1].append(sub)
            else:
                links.append((obj, [sub]))
        elif key(obj) not in with_subs and key(obj) not in whole:
            whole.add(key(obj))
            links.append((obj, ""))
    return links


def element_kinds(prefixes):
    """``("Vertex", "Edge")`` -> ``"vertices or edges"`` (for messages)."""
    plural = {"Vertex": "vertices", "Edge": "edges", "Face": "faces"}
    return " or ".join(plural.get(p, p.lower() + "s") for p in prefixes)


def ordered_picks():
    """``[(obj, sub)]`` of the active document's selection, one per picked sub-element
    (``""`` for a whole object), in the order they were picked.

    ``Selection.getCompleteSelection`` lists the selection entries in pick order (one per
    sub-element); ``getSelectionEx`` is the fallback (grouped per object).
    """
    import FreeCADGui
    doc = FreeCAD.ActiveDocument
    picks = []
    try:
        entries = FreeCADGui.Selection.getCompleteSelection()
    except (AttributeError, TypeError):   # not in this FreeCAD version
        entries = None
    if entries is not None and all(hasattr(e, "SubElementNames") for e in entries):
        for e in entries:
            obj = e.Object
            if doc is not None and obj.Document.Name != doc.Name:
                continue
            for sub in (e.SubElementNames or ("",)):
                picks.append((obj, sub))
        return picks
    for sel in FreeCADGui.Selection.getSelectionEx():
        for sub in (sel.SubElementNames or ("",)):
            picks.append((sel.Object, sub))
    return picks


def selection_or_file(ask_file, title="NURBS workbench"):
    """``(links, path)``: the selection's links, or (nothing selected) ``(None, path)`` of a
    file chosen with ``ask_file()``; None if that dialog is cancelled or the selection holds
    something that cannot be used (reported)."""
    try:
        links = selection_links()
    except NurbsError as exc:
        report_error(str(exc), title)
        return None
    if links:
        return links, None
    path = ask_file()
    return (None, path) if path else None


@contextlib.contextmanager
def busy_cursor():
    """Wait cursor while the block runs (long recomputes in task panels); always restored."""
    from PySide import QtCore, QtGui
    QtGui.QApplication.setOverrideCursor(QtCore.Qt.WaitCursor)
    try:
        yield
    finally:
        QtGui.QApplication.restoreOverrideCursor()


def report_error(message, title="NURBS workbench"):
    """Report view + a non-modal message box (never blocks a script or a test).  The title
    (a command's menu text) is translated; ``message`` comes translated from the GUI or,
    from the core, in English (docs/design.md#conv-translation)."""
    from nurbs_wb.gui.translation import tr
    title = tr(title)
    FreeCAD.Console.PrintError("%s: %s\n" % (title, message))
    if FreeCAD.GuiUp:
        from PySide import QtGui
        import FreeCADGui
        box = QtGui.QMessageBox(QtGui.QMessageBox.Warning, title, str(message),
                                QtGui.QMessageBox.Ok, FreeCADGui.getMainWindow())
        box.setModal(False)
        box.show()
        OPEN_DIALOGS.append(box)


#: the workbench's group in FreeCAD's parameter store (Edit > Preferences, last folders)
PARAMETERS = "User parameter:BaseApp/Preferences/Mod/NurbsWB"


def last_folder(key="LastFolder"):
    """The folder the workbench's file dialogs opened last (FreeCAD's parameter store), or
    the user's home folder the first time."""
    folder = FreeCAD.ParamGet(PARAMETERS).GetString(key, "")
    import os
    return folder if folder and os.path.isdir(folder) else os.path.expanduser("~")


def remember_folder(path, key="LastFolder"):
    """Store the folder of ``path`` for the next file dialog."""
    import os
    if path:
        FreeCAD.ParamGet(PARAMETERS).SetString(key, os.path.dirname(os.path.abspath(path)))


def ask_open_file(caption, file_filter):
    """Path chosen in a file dialog (opened in the folder used last), or '' if cancelled."""
    from PySide import QtGui
    import FreeCADGui
    result = QtGui.QFileDialog.getOpenFileName(FreeCADGui.getMainWindow(), caption,
                                               last_folder(), file_filter)
    path = result[0] if isinstance(result, tuple) else result
    remember_folder(path)
    return path


def active_part_and_body():
    """``(App::Part, PartDesign::Body)`` active in the 3D view (either may be None)."""
    import FreeCADGui
    view = getattr(FreeCADGui.ActiveDocument, "ActiveView", None)
    get = getattr(view, "getActiveObject", None)
    if get is None:
        return None, None
    return get("part"), get("pdbody")


def create_by_factory(function, source=None, **keywords):
    """What a creating command makes: ``nurbs_wb.<function>(source=..., **keywords)`` run
    through the Python console (echoed, :func:`nurbs_wb.gui.echo.run_factory`), put into
    the active Part (:func:`add_to_active_part`).  Returns the object (or list)."""
    from nurbs_wb.gui.echo import run_factory
    result = run_factory(function, source, **keywords)
    add_to_active_part(result)
    return result


def add_to_active_part(result):
    """Put the new object (or list) ``result`` of the factory just run into the active
    ``App::Part`` (echoed, see
    :mod:`nurbs_wb.gui.echo`).  A PartDesign Body holds only PartDesign features, so with a
    Body active they go into the Part around it (or stay at the document's top level) and
    the Report view says so.  Returns the container used, or None."""
    from nurbs_wb.gui.echo import RESULT, object_code, run_command
    many = isinstance(result, (list, tuple))
    objects = [o for o in (result if many else [result]) if o is not None]
    part, body = active_part_and_body()
    if body is not None:
        outer = body.getParentGeoFeatureGroup()
        part = outer if outer is not None and outer.isDerivedFrom("App::Part") else None
        from nurbs_wb.gui.translation import tr
        where = (tr("into %s") % part.Label if part is not None
                 else tr("to the document's top level"))
        FreeCAD.Console.PrintMessage(
            tr("%s: a PartDesign Body holds only PartDesign features, so the new object went "
               "%s; use it in the body %s through a shape binder (Part Design > Create a "
               "shape binder)") % (", ".join(o.Label for o in objects), where, body.Label)
            + "\n")
    if part is None or not objects:
        return None
    method = "addObjects" if many else "addObject"
    run_command("%s.%s(%s)" % (object_code(part), method, RESULT))
    return part


def create_in_transaction(doc, title, build):
    """Open the transaction ``title`` and return ``build()`` (recomputed).

    A ``NurbsError`` aborts the transaction, is reported and gives None; any other error
    aborts and propagates.  On success the transaction stays open: commit it, or hand it
    to a task panel with :func:`edit_new_object`.
    """
    doc.openTransaction(title)
    try:
        obj = build()
        doc.recompute()
        invalid = [o for o in (obj if isinstance(obj, (list, tuple)) else [obj])
                   if o is not None and not o.isValid()]
        if invalid:
            raise NurbsError("%s: %s" % (invalid[0].Label, invalid[0].getStatusString()))
    except NurbsError as exc:
        doc.abortTransaction()
        doc.recompute()
        report_error(str(exc), title)
        return None
    except Exception:
        doc.abortTransaction()
        raise
    return obj


def edit_new_object(doc, obj, panel_class):
    """Show ``panel_class(obj, new=True)``, which finishes the open transaction (OK/Cancel).

    If another task panel is open the transaction is committed instead (no live editing)
    and None is returned -- unless the object is invalid (a draft): then the transaction is
    aborted and the error reported, so nothing is left behind.  Else the panel.
    """
    import FreeCADGui
    from nurbs_wb.gui.taskpanel_base import show_panel
    FreeCADGui.Selection.clearSelection()
    if FreeCADGui.Control.activeDialog():
        if obj.isValid():
            doc.commitTransaction()
        else:
            message = obj.getStatusString()
            doc.abortTransaction()
            doc.recompute()
            report_error("%s (close the open task panel to change the options)" % message)
        return None
    panel = panel_class(obj, new=True)
    show_panel(panel)
    return panel


def create_and_edit(doc, title, make, panel_class):
    """A creation command with a task panel: in the new transaction ``title``,
    ``make()`` adds the object (a factory called with ``draft=True``: kept even if its
    default methods cannot build it) and ``panel_class`` opens on it, showing the problem
    if there is one, so that the user can change the methods there; OK commits, Cancel
    removes it (:func:`edit_new_object`).  Returns ``(obj, panel)``; ``(None, None)`` if
    ``make`` refused its input (bad data: reported, transaction aborted, nothing created).
    """
    doc.openTransaction(title)
    try:
        obj = make()
        doc.recompute()
    except NurbsError as exc:
        doc.abortTransaction()
        doc.recompute()
        report_error(str(exc), title)
        return None, None
    except Exception:
        doc.abortTransaction()
        raise
    return obj, edit_new_object(doc, obj, panel_class)

"""File > Open / File > Import of CSV, TXT and XYZ point files (docs/design.md#conv-import).

A FreeCAD importer module (``open(filename)``, ``insert(filename, docname)``), registered by
the workbench's ``Init.py`` beside the Spreadsheet's CSV importer and the Points
workbench's formats: FreeCAD asks which one to use for a ``.csv``.  The file becomes

* ``"Points"``: a ``Points::Feature`` holding the file's points (a snapshot), or
* ``"Curve"``: an interpolated curve through them (``make_interpolated_curve(file=...)``,
  which follows the file when it changes); a curve the default methods cannot build is
  reported and the points are imported as a Points object instead.

Which one is the import option ``PointFileImport`` (Edit > Preferences > NURBS); with the
GUI up the options dialog (``nurbs_wb.gui.import_options``, named here as a string and
imported only then, like a view provider) asks each time unless "don't ask again" was
chosen.  The file format is the one of :func:`nurbs_wb.io.points_file.read_points`.
"""
import importlib
import os

import FreeCAD

from nurbs_wb.errors import NurbsError
from nurbs_wb.features import preferences
from nurbs_wb.fc.convert import to_vectors
from nurbs_wb.fc.importer_documents import document_named, new_document_for
from nurbs_wb.io.points_file import read_points

#: the filter FreeCAD shows in its Open/Import dialogs
FILE_TYPES = "Point files (*.csv *.txt *.xyz *.CSV *.TXT *.XYZ)"
#: what a point file can become
IMPORT_KINDS = ("Points", "Curve")
#: the GUI's options dialog: (module, function) returning a kind or None (cancelled)
OPTIONS_DIALOG = ("nurbs_wb.gui.import_options", "ask_import_kind")
#: the GUI's report of a file that cannot be imported: (module, function(message, title)),
#: the Report view line and a message box
ERROR_REPORT = ("nurbs_wb.gui.command_base", "report_error")


def import_kind():
    """``"Points"`` or ``"Curve"``: the import option, asked in the GUI if it should be."""
    kind = preferences.setting("PointFileImport")
    if FreeCAD.GuiUp and preferences.setting("AskPointFileImport"):
        module, function = OPTIONS_DIALOG
        kind = getattr(importlib.import_module(module), function)(kind)
    return kind if kind in IMPORT_KINDS or kind is None else IMPORT_KINDS[0]


def points_object(doc, points, label):
    """A ``Points::Feature`` holding ``points``."""
    import Points
    obj = doc.addObject("Points::Feature", "PointFile")
    obj.Label = label
    obj.Points = Points.Points(to_vectors(points))
    return obj


def import_points_file(filename, doc=None, kind=None):
    """Add the points of ``filename`` to ``doc`` as ``kind`` (see the module docstring;
    default: the import option).  Returns the new object, or None if the options dialog
    was cancelled.  A file that cannot be read raises its ``FileFormatError``."""
    doc = doc or FreeCAD.ActiveDocument or FreeCAD.newDocument()
    kind = kind or import_kind()
    if kind is None:
        return None
    label = os.path.splitext(os.path.basename(os.fspath(filename)))[0] or "Points"
    points = read_points(os.fspath(filename))
    obj = None
    if kind == "Curve":
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        try:
            obj = make_interpolated_curve(file=os.fspath(filename), doc=doc)
            obj.Label = label
        except NurbsError as exc:
            FreeCAD.Console.PrintWarning(
                "%s: no curve could be built with the default methods (%s); the points were "
                "imported as a Points object: select it and run Interpolate curve to choose "
                "other methods\n" % (label, exc))
    if obj is None:
        obj = points_object(doc, points, label)
    doc.recompute()
    return obj


def _imported(filename, doc):
    """:func:`import_points_file` for FreeCAD's importer calls: a file that cannot be read
    is reported in one line (it names the file and the bad lines), not as a traceback."""
    try:
        return import_points_file(filename, doc)
    except NurbsError as exc:
        name, message = os.path.basename(filename), str(exc)
        if name not in message:          # the reader's messages usually name the file
            message = "%s: %s" % (name, message)
        if FreeCAD.GuiUp:
            module, function = ERROR_REPORT
            getattr(importlib.import_module(module), function)(message, "Import a point file")
        else:
            FreeCAD.Console.PrintError(message + "\n")
        return None


def open(filename):  # noqa: A001  (FreeCAD importer API)
    """FreeCAD importer: a new document holding the points of ``filename``."""
    doc = new_document_for(filename, "Points")
    _imported(filename, doc)
    return doc


def insert(filename, docname):
    """FreeCAD importer: add the points of ``filename`` to the document ``docname``."""
    return _imported(filename, document_named(docname))

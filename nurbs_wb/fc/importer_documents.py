"""The documents of FreeCAD's importer hooks: ``open(filename)`` makes a new document named
after the file, ``insert(filename, docname)`` adds to the document ``docname`` (made if it
does not exist).  Shared by the workbench's importers (``fc/bpt_import``,
``features/points_import``)."""
import os

import FreeCAD


def new_document_for(filename, default="Unnamed"):
    """A new document named after ``filename`` (its stem; ``default`` if it has none)."""
    return FreeCAD.newDocument(os.path.splitext(os.path.basename(filename))[0] or default)


def document_named(docname):
    """The open document ``docname``, or a new one of that name."""
    try:
        return FreeCAD.getDocument(docname)
    except NameError:
        return FreeCAD.newDocument(docname)

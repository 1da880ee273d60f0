"""Data files of document objects: one resolution rule, one trust rule, stamps
(docs/methods.md#decision-file-safety).

* :func:`resolve_data_path` - the one function every object with a file property uses:
  ``~`` expanded, a relative path joined to the document's folder (an unsaved document:
  the working directory, where the path was typed this session).
* :func:`stored_path` - what the property holds: relative to the document's folder when
  the document has one (also with ``..``), else absolute; the document observer
  (:func:`install_save_observer`) rewrites every file property so when a document is
  saved, so a document and its files can move together.
* :func:`may_read` - whether a path saved in an *opened* document may be read: inside the
  document's folder tree (after resolving ``..`` and links), inside the workbench's own
  data folder, confirmed by this user (FreeCAD's user parameters, never the document;
  honoured with the GUI up), or allowed by the caller (:func:`allow_outside_files`,
  for headless scripts).  Paths set in this session are the user's choice and are
  confirmed (:func:`confirm`).
* files of the workbench's own data folder are stored as ``nurbswb-data:<name>``
  (:data:`DATA_PREFIX`), whatever the installation's folder.
* :func:`file_stamp` - ``"mtime_ns:size"`` of a file, saved with the object so a reopened
  document does not re-read an unchanged file.
"""
import hashlib
import os
from contextlib import contextmanager

import FreeCAD

#: FreeCAD parameter group holding this user's confirmed data files (realpath values).
CONFIRMED_GROUP = "User parameter:BaseApp/Preferences/Mod/NurbsWB/ConfirmedDataFiles"

_allowed = []           # stack of caller allowances: None = any path, else a set of realpaths


def document_folder(doc):
    """The folder of a saved document, or None."""
    name = getattr(doc, "FileName", "") if doc is not None else ""
    return os.path.dirname(os.path.abspath(name)) if name else None


#: Prefix of a property value naming a file of the workbench's own data folder (so a
#: document using e.g. the Utah teapot opens with any installation of the workbench).
DATA_PREFIX = "nurbswb-data:"


def resolve_data_path(path, doc=None):
    """Absolute, normalised path of a data file property value (module docstring)."""
    path = os.fspath(path)
    if path.startswith(DATA_PREFIX):
        return os.path.normpath(os.path.join(workbench_data_folders()[0],
                                             path[len(DATA_PREFIX):]))
    path = os.path.expanduser(path)
    if not os.path.isabs(path):
        folder = document_folder(doc)
        path = os.path.join(folder, path) if folder else os.path.abspath(path)
    return os.path.normpath(path)


def stored_path(path, doc=None, folder=None):
    """The property value of an absolute ``path``: relative to ``folder`` (default: the
    document's folder) when there is one and it is on the same drive, else absolute."""
    folder = folder or document_folder(doc)
    path = os.path.abspath(path)
    own = workbench_data_folders()[0]
    if _inside(path, own):
        return DATA_PREFIX + os.path.relpath(os.path.realpath(path),
                                             os.path.realpath(own)).replace(os.sep, "/")
    if folder:
        try:
            return os.path.relpath(path, folder)
        except ValueError:                          # another drive (Windows)
            pass
    return path


def _inside(path, folder):
    real, top = os.path.realpath(path), os.path.realpath(folder)
    try:
        return os.path.commonpath([real, top]) == top
    except ValueError:
        return False


def workbench_data_folders():
    """The workbench's own data folders (its resources)."""
    import nurbs_wb
    return [nurbs_wb.DATA_DIR]


def _key(real):
    return "f" + hashlib.sha1(real.encode("utf-8", "surrogatepass")).hexdigest()[:24]


def confirm(path):
    """Remember in this user's FreeCAD parameters that ``path`` may be read."""
    real = os.path.realpath(path)
    FreeCAD.ParamGet(CONFIRMED_GROUP).SetString(_key(real), real)


def forget(path):
    """Withdraw a confirmation of :func:`confirm`."""
    real = os.path.realpath(path)
    FreeCAD.ParamGet(CONFIRMED_GROUP).RemString(_key(real))


def is_confirmed(path):
    """True if this user confirmed ``path`` (:func:`confirm`)."""
    real = os.path.realpath(path)
    return FreeCAD.ParamGet(CONFIRMED_GROUP).GetString(_key(real), "") == real


@contextmanager
def allow_outside_files(paths=None):
    """Let documents opened inside the block read data files outside their folder:
    ``paths`` (an iterable) names the files allowed, None allows any (a headless caller
    that trusts its documents)."""
    _allowed.append(None if paths is None else {os.path.realpath(p) for p in paths})
    try:
        yield
    finally:
        _allowed.pop()


def _caller_allows(path):
    real = os.path.realpath(path)
    return any(a is None or real in a for a in _allowed)


def is_inside_document(path, doc):
    """True if ``path`` lies in the document's folder tree (links and ``..`` resolved)."""
    folder = document_folder(doc)
    return bool(folder) and _inside(path, folder)


def may_read(path, doc):
    """Whether a data file path saved in the opened document ``doc`` may be read."""
    if is_inside_document(path, doc):
        return True
    if any(_inside(path, f) for f in workbench_data_folders()):
        return True
    if _caller_allows(path):
        return True
    return bool(FreeCAD.GuiUp) and is_confirmed(path)


def migrated_value(value):
    """A saved absolute path into *a* workbench's ``resources/data`` folder (any
    installation, as saved by earlier versions) as the :data:`DATA_PREFIX` form when this
    installation has that file; else ``value`` unchanged."""
    norm = os.fspath(value).replace("\\", "/")
    mark = "/resources/data/"
    if not os.path.isabs(value) or mark not in norm:
        return value
    rel = norm.rsplit(mark, 1)[1]
    if os.path.isfile(os.path.join(workbench_data_folders()[0], rel)):
        return DATA_PREFIX + rel
    return value


def file_stamp(path):
    """``"mtime_ns:size"`` of ``path``, or ``""`` when it cannot be read."""
    try:
        st = os.stat(path)
    except (OSError, ValueError):
        return ""
    return "%d:%d" % (st.st_mtime_ns, st.st_size)


class _SaveObserver:
    """Rewrites the data file properties of a document relative to the folder it is being
    saved into (each object's proxy keeps the absolute path it resolved last)."""

    def slotStartSaveDocument(self, doc, filename):
        folder = os.path.dirname(os.path.abspath(filename))
        for obj in doc.Objects:
            hook = getattr(getattr(obj, "Proxy", None), "store_relative_paths", None)
            if hook is not None:
                hook(obj, folder)


_observer = None


def install_save_observer():
    """Register the document observer of :class:`_SaveObserver` once per process."""
    global _observer
    if _observer is None:
        _observer = _SaveObserver()
        FreeCAD.addDocumentObserver(_observer)
    return _observer

"""Objects that read a data file: one mixin for the curve, the approximated curve, the
surface and the Bézier patches (docs/methods.md#decision-file-safety).

A proxy declares ``DATA_FILE`` (its ``App::PropertyFile``) and ``EMBED`` (whether it offers
*EmbedPoints*), adds :func:`data_file_properties` to its table, and reads the file with
:meth:`DataFileMixin.read_data_file`, which

* resolves the path with :func:`nurbs_wb.fc.data_files.resolve_data_path` (relative to the
  document's folder);
* in a document opened from disk, reads a path saved in it only when
  :func:`~nurbs_wb.fc.data_files.may_read` allows it - otherwise nothing is read, the
  object keeps its saved data (the embedded copy, or its last shape) and ``DataFileStatus``
  says that the file needs confirmation and how to give it (*Re-link data file*);
* records the file's stamp (``DataFileStamp``, saved) so a reopened document whose file
  is unchanged does not recompute (:meth:`mustExecute`);
* with ``EmbedPoints`` on, keeps the data in the document (``EmbeddedPoints``) and reads
  the file only until it has a copy: the document then reopens without the file.

Paths are stored relative to the document when it is saved
(:meth:`DataFileMixin.store_relative_paths`, called by the save observer).
"""
import numpy as np

import FreeCAD

from nurbs_wb.errors import InputError
from nurbs_wb.fc import data_files

NEEDS_CONFIRMATION = "needs confirmation"


class FileNotConfirmed(InputError):
    """A data file saved in an opened document lies outside its folder and was not read."""


def data_file_properties(group, embed=True):
    """The property rows the mixin needs (``group``: where EmbedPoints shows)."""
    rows = [("App::PropertyString", "DataFileStamp", group,
             "Time stamp and size of the data file when it was last read"),
            ("App::PropertyString", "DataFileStatus", group,
             "Whether the data file was read, or why not")]
    if embed:
        rows += [("App::PropertyBool", "EmbedPoints", group,
                  "Keep the file's points in the document: it then reopens without the file"),
                 ("App::PropertyVectorList", "EmbeddedPoints", group,
                  "The embedded copy of the file's points"),
                 ("App::PropertyInteger", "EmbeddedColumns", group,
                  "Columns of an embedded grid (0: a list of points)")]
    return tuple(rows)


DATA_FILE_OUTPUTS = ("DataFileStatus",)
DATA_FILE_HIDDEN = ("DataFileStamp", "EmbeddedPoints", "EmbeddedColumns")


class DataFileMixin:
    """See the module docstring; mix in before :class:`~nurbs_wb.features.base.FeatureProxy`."""

    DATA_FILE = None
    EMBED = False
    LINKS = None            # a link property that takes precedence over the file

    def __init__(self, obj):
        super().__init__(obj)
        data_files.install_save_observer()

    # -- which file, and may it be read ----------------------------------------------------
    def uses_data_file(self, obj):
        """True when the object's data come from its file (set, and ``LINKS`` empty)."""
        return bool(getattr(obj, self.DATA_FILE, "")) and not (
            self.LINKS and len(getattr(obj, self.LINKS) or []))

    def data_file_path(self, obj):
        return data_files.resolve_data_path(getattr(obj, self.DATA_FILE), obj.Document)

    def _saved_in_document(self, obj):
        """True when the file property still holds the value the document was opened with."""
        restored = getattr(self, "_restored_file", None)
        return restored is not None and restored == getattr(obj, self.DATA_FILE)

    def may_read_data_file(self, obj):
        path = self.data_file_path(obj)
        if not self._saved_in_document(obj):
            return True                              # chosen in this session
        return data_files.may_read(path, obj.Document)

    def _embedded(self, obj):
        if not (self.EMBED and getattr(obj, "EmbedPoints", False)):
            return None
        pts = obj.EmbeddedPoints
        if not len(pts):
            return None
        a = np.array([[v.x, v.y, v.z] for v in pts], dtype=float)
        cols = int(obj.EmbeddedColumns)
        return a.reshape(-1, cols, 3) if cols > 0 else a

    def _refusal(self, obj):
        return ("%s: the data file %r is outside the document's folder and was not read "
                "(a document can only read files it was saved with, in its folder, unless "
                "you confirm them); use Re-link data file to confirm it or choose another "
                "file" % (obj.Label, getattr(obj, self.DATA_FILE)))

    def read_data_file(self, obj, reader):
        """The data of the object's file (or its embedded copy), read by ``reader(path)``;
        :class:`FileNotConfirmed` when it may not be read and nothing is embedded."""
        embedded = self._embedded(obj)
        if embedded is not None:
            self._pending = (obj.DataFileStamp, "embedded in the document", None)
            return embedded
        path = self.data_file_path(obj)
        if not self.may_read_data_file(obj):
            raise FileNotConfirmed(self._refusal(obj))
        if not self._saved_in_document(obj) and not data_files.is_inside_document(
                path, obj.Document):
            data_files.confirm(path)                 # the user chose it in this session
        data = reader(path)
        self._abs_path = path
        self._pending = (data_files.file_stamp(path), "read", data)
        return data

    # -- recompute ---------------------------------------------------------------------------
    def rebuild(self, obj):
        """The feature's rebuild (from a recompute or the factory), then the file's stamp
        and status (and the embedded copy) of what it read."""
        self._pending = None
        super().rebuild(obj)              # builds unless the inputs are unchanged
        if self._pending is not None:
            stamp, status, data = self._pending
            obj.DataFileStamp, obj.DataFileStatus = stamp, status
            if data is not None and self.EMBED and getattr(obj, "EmbedPoints", False):
                a = np.asarray(data, dtype=float)
                obj.EmbeddedColumns = int(a.shape[1]) if a.ndim == 3 else 0
                obj.EmbeddedPoints = [FreeCAD.Vector(*p) for p in a.reshape(-1, 3)]
        elif obj.DataFileStatus and not self.uses_data_file(obj):
            obj.DataFileStatus = ""

    def mustExecute(self, obj):
        """Recompute when the data file changed on disk since it was last read (never for
        an embedded copy or a file that needs confirmation: nothing is read then)."""
        if not self.uses_data_file(obj) or self._embedded(obj) is not None:
            return False
        if not self.may_read_data_file(obj):
            return False
        return data_files.file_stamp(self.data_file_path(obj)) != obj.DataFileStamp

    # -- document life -----------------------------------------------------------------------
    def onDocumentRestored(self, obj):
        super().onDocumentRestored(obj)
        value = getattr(obj, self.DATA_FILE)
        new = data_files.migrated_value(value) if value else value
        if new != value:
            self._rewriting = True
            try:
                setattr(obj, self.DATA_FILE, new)
            finally:
                self._rewriting = False
        self._restored_file = new
        data_files.install_save_observer()
        if self.uses_data_file(obj) and self._embedded(obj) is None \
                and not self.may_read_data_file(obj):
            obj.DataFileStatus = NEEDS_CONFIRMATION
            obj.purgeTouched()
            FreeCAD.Console.PrintWarning(self._refusal(obj) + "\n")

    def onChanged(self, obj, prop):
        parent = getattr(super(), "onChanged", None)
        if parent is not None:
            parent(obj, prop)
        if getattr(obj.Document, "Restoring", False) or "Restore" in obj.State \
                or getattr(self, "_rewriting", False):
            return
        if prop == self.DATA_FILE or (prop == "EmbedPoints" and not obj.EmbedPoints):
            if self.EMBED and "EmbeddedPoints" in obj.PropertiesList and len(obj.EmbeddedPoints):
                obj.EmbeddedPoints = []
        if prop == self.DATA_FILE:
            self._abs_path = None

    def relink(self, obj, path=None):
        """Confirm the current data file (``path=None``) or link ``path``; then rebuild."""
        if path is None:
            data_files.confirm(self.data_file_path(obj))
        else:
            setattr(obj, self.DATA_FILE, data_files.stored_path(path, obj.Document))
        self._restored_file = None
        obj.DataFileStatus = ""
        obj.touch()
        obj.Document.recompute([obj])

    def store_relative_paths(self, obj, folder):
        """Store the data file relative to ``folder`` (the document is being saved there)."""
        value = getattr(obj, self.DATA_FILE, "")
        if not value:
            return
        path = getattr(self, "_abs_path", None) or self.data_file_path(obj)
        new = data_files.stored_path(path, folder=folder)
        if new != value:
            touched = "Touched" in obj.State
            self._rewriting = True
            try:
                setattr(obj, self.DATA_FILE, new)
            finally:
                self._rewriting = False
            if getattr(self, "_restored_file", None) == value:
                self._restored_file = new
            self._abs_path = path
            if not touched:
                obj.purgeTouched()


def needs_confirmation(obj):
    """True for an object whose data file was not read because it needs confirmation."""
    return getattr(obj, "DataFileStatus", "") == NEEDS_CONFIRMATION


def data_file_objects(doc):
    """The objects of ``doc`` that read a data file (with the mixin)."""
    return [o for o in doc.Objects if isinstance(getattr(o, "Proxy", None), DataFileMixin)]


def read_object_file(obj, reader):
    """``reader(path)`` of ``obj``'s data file through its proxy's rules
    (:meth:`DataFileMixin.read_data_file`)."""
    proxy = getattr(obj, "Proxy", None)
    if not isinstance(proxy, DataFileMixin):
        raise InputError("%s does not read data files" % obj.Label)
    return proxy.read_data_file(obj, reader)


def file_property_value(path, doc):
    """The value a factory stores for a file the caller named: resolved (relative to the
    document's folder, or the working directory for an unsaved document), then stored
    relative to the document's folder when it has one."""
    return data_files.stored_path(data_files.resolve_data_path(path, doc), doc)


__all__ = ["DataFileMixin", "FileNotConfirmed", "data_file_properties", "needs_confirmation",
           "data_file_objects", "file_property_value", "read_object_file"]

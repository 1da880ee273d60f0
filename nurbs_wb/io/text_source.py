"""The one loader of the readers: a path or a file object (or explicit text) -> its text.

:func:`load_text` is shared by :mod:`nurbs_wb.io.points_file`, :mod:`nurbs_wb.io.bpt` and
:mod:`nurbs_wb.io.grid_file`, so they agree on:

* what they accept: a path (``str`` or ``os.PathLike``), a file object (anything with
  ``read()``, text or binary), or the content itself through the explicit ``text=``
  keyword (``str`` or ``bytes``);
* the encoding: UTF-8 (a byte-order mark is dropped); a file that is not valid UTF-8 is
  read as Latin-1 (every byte is a character, so nothing is lost and numbers parse);
* the errors: a missing or unreadable file is a :class:`~nurbs_wb.errors.FileFormatError`
  naming the path and the fix.

Earlier releases took the content as the first argument when it held a newline; that
still works for one release, with a deprecation warning.  Pure Python.
"""
import os

from nurbs_wb.deprecation import warn
from nurbs_wb.errors import FileFormatError


def decode(raw):
    """Text of file bytes: UTF-8 (BOM dropped), else Latin-1."""
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        return raw.decode("latin-1")


def load_text(source=None, *, text=None, what="file", looks_like_text=None, reader=None):
    """``(text, path or None)`` of a path, a file object or ``text``.

    ``what`` names the kind of file in messages (``"points file"``...).
    ``looks_like_text(str) -> bool``: how the old calls that passed the content as
    ``source`` are recognised (default: it holds a line break); ``reader``: the name of
    the calling function, for the deprecation message.
    """
    if text is not None:
        if source is not None:
            raise FileFormatError("give either a %s (path or file object) or text=, not both"
                                  % what)
        return (decode(text) if isinstance(text, (bytes, bytearray)) else str(text)), None
    if source is None:
        raise FileFormatError("no %s given: pass a path, a file object or text=" % what)
    if hasattr(source, "read"):
        content = source.read()
        name = getattr(source, "name", None)
        path = name if isinstance(name, str) else None
        return (decode(content) if isinstance(content, (bytes, bytearray)) else content), path
    if isinstance(source, (bytes, bytearray)):
        _old_call(reader, what)
        return decode(source), None
    if not isinstance(source, (str, os.PathLike)):
        raise FileFormatError("expected a file path, a file object or text=... for a %s, "
                              "got %s" % (what, type(source).__name__))
    path = os.fspath(source)
    legacy = looks_like_text or (lambda s: "\n" in s or "\r" in s)
    if isinstance(source, str) and not os.path.isfile(path) and legacy(source):
        _old_call(reader, what)
        return source, None
    try:
        with open(path, "rb") as fh:
            return decode(fh.read()), path
    except FileNotFoundError:
        raise FileFormatError("file not found; give an existing %s" % what, path=path)
    except OSError as exc:
        raise FileFormatError("cannot read the file (%s)" % exc.strerror, path=path)


def _old_call(reader, what):
    warn("%s(<the %s's content>) is deprecated; pass it as text=..." % (reader or "read",
                                                                         what), stacklevel=5)

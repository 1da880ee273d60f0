"""The one loader of the readers: a path or a file object (or explicit text) -> its text.

:func:`load_text` is shared by :mod:`nurbs_wb.io.points_file`, :mod:`nurbs_wb.io.bpt` and
:mod:`nurbs_wb.io.grid_file`, so they agree on:

* what they accept: a path (``str`` or ``os.PathLike``), a file object (anything with
  ``read()``, text or binary), or the content itself through the explicit ``text=``
  keyword (``str`` or ``bytes``);
* the encoding: a byte-order mark decides (UTF-8, UTF-16 LE/BE, UTF-32 LE/BE), as does
  UTF-16 without a mark (every other byte zero in the first line); otherwise UTF-8, and a
  file that is not valid UTF-8 is read as Latin-1 (every byte is a character, so nothing
  is lost and numbers parse);
* what a number is (:func:`parse_float`, :func:`parse_int`): ASCII digits, one sign, one
  decimal point and an exponent - not ``1_0``, not Arabic-Indic or full-width digits, not
  ``nan``/``inf`` (Python's ``float`` accepts them all);
* the errors: a missing or unreadable file, or one larger than :data:`MAX_FILE_BYTES`, is
  a :class:`~nurbs_wb.errors.FileFormatError` naming the path and the fix; messages quote
  at most the offending token (:func:`token_excerpt`), never whole lines of a file.

Earlier releases took the content as the first argument when it held a newline; that
still works for one release, with a deprecation warning.  Pure Python.
"""
import codecs
import os
import re

from nurbs_wb.deprecation import warn
from nurbs_wb.errors import FileFormatError

#: Largest file the readers load (a point, grid or patch file beyond it is refused).
MAX_FILE_BYTES = 1 << 30

_BOMS = ((codecs.BOM_UTF32_LE, "utf-32-le"), (codecs.BOM_UTF32_BE, "utf-32-be"),
         (codecs.BOM_UTF8, "utf-8"), (codecs.BOM_UTF16_LE, "utf-16-le"),
         (codecs.BOM_UTF16_BE, "utf-16-be"))
_FLOAT = re.compile(r"[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z", re.ASCII)
_INT = re.compile(r"[+-]?[0-9]+\Z", re.ASCII)
_MAX_TOKEN = 16


def decode(raw):
    """Text of file bytes: by byte-order mark (UTF-8/16/32), UTF-16 without one (zero
    bytes in every other place of the start), else UTF-8, else Latin-1."""
    raw = bytes(raw)
    for bom, encoding in _BOMS:
        if raw.startswith(bom):
            try:
                return raw[len(bom):].decode(encoding)
            except UnicodeDecodeError:
                raise FileFormatError("the file starts with a %s byte-order mark but is not "
                                      "valid %s; save it again as UTF-8" % (
                                          encoding.upper(), encoding.upper()))
    head = raw[:200]
    if len(head) >= 4 and len(raw) % 2 == 0:
        even, odd = head[0::2], head[1::2]
        for zeros, other, encoding in ((odd, even, "utf-16-le"), (even, odd, "utf-16-be")):
            if zeros.count(0) == len(zeros) and other.count(0) == 0:
                try:
                    return raw.decode(encoding)
                except UnicodeDecodeError:
                    break
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError:
        return raw.decode("latin-1")


def is_number(token):
    """Whether ``token`` is a number by :func:`parse_float`'s rule."""
    return bool(_FLOAT.match(token))


def parse_float(token):
    """``float(token)`` for ASCII decimal numbers only (sign, digits, one point,
    exponent); ``ValueError`` otherwise, also for values that overflow to inf."""
    if not _FLOAT.match(token):
        raise ValueError("not a number: %s" % token_excerpt(token))
    value = float(token)
    if value in (float("inf"), float("-inf")):
        raise ValueError("number out of range: %s" % token_excerpt(token))
    return value


def parse_int(token):
    """``int(token)`` for ASCII integers only (sign and digits); ``ValueError`` otherwise."""
    if not _INT.match(token) or len(token) > 30:
        raise ValueError("not an integer: %s" % token_excerpt(token))
    return int(token)


def number_problem(token):
    """What is wrong with ``token`` as a coordinate, for messages: ``"'b' is not a
    number"`` or ``"'nan' is a NaN or infinite coordinate"``."""
    t = str(token).strip().lower().lstrip("+-")
    if t in ("nan", "inf", "infinity") or (_FLOAT.match(str(token).strip())
                                           and not is_finite_number(token)):
        return "%s is a NaN or infinite coordinate" % token_excerpt(token)
    return "%s is not a number" % token_excerpt(token)


def is_finite_number(token):
    """Whether :func:`parse_float` accepts ``token``."""
    try:
        parse_float(token)
        return True
    except ValueError:
        return False


def token_excerpt(token):
    """``token`` quoted for a message, cut to a few characters (messages never quote more
    of a file than the offending token)."""
    token = str(token)
    return repr(token if len(token) <= _MAX_TOKEN else token[:_MAX_TOKEN] + "...")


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
        name = getattr(source, "name", None)
        path = name if isinstance(name, str) else None
        try:
            content = source.read(MAX_FILE_BYTES + 1)
        except UnicodeDecodeError as exc:
            raise FileFormatError("the file is not valid %s text; open it in binary mode "
                                  "or save it as UTF-8" % exc.encoding, path=path)
        except OSError as exc:
            raise FileFormatError("cannot read the file (%s)" % exc.strerror, path=path)
        _check_length(content, path)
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
            content = fh.read(MAX_FILE_BYTES + 1)
        _check_length(content, path)
        return decode(content), path
    except FileFormatError as exc:
        if exc.path:
            raise
        raise FileFormatError(str(exc), path=path)
    except FileNotFoundError:
        raise FileFormatError("file not found; give an existing %s" % what, path=path)
    except OSError as exc:
        raise FileFormatError("cannot read the file (%s)" % exc.strerror, path=path)


def _check_length(content, path):
    if len(content) > MAX_FILE_BYTES:
        raise FileFormatError("the file is larger than %d MB, the readers' limit; split it "
                              "or reduce the data" % (MAX_FILE_BYTES >> 20), path=path)


def _old_call(reader, what):
    warn("%s(<the %s's content>) is deprecated; pass it as text=..." % (reader or "read",
                                                                         what), stacklevel=5)

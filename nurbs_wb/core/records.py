"""What every core builder returns: ``(geometry, record)``, and the warnings in records.

* :class:`BuildWarning` - one warning: ``where`` (e.g. ``"column 3"``, empty when it
  concerns the whole input) and ``message``.  It *is* the text ``"where: message"`` (a
  ``str``), so it can be shown, stored in a FreeCAD string list or searched as before;
  code that needs the parts reads ``.where`` and ``.message`` - never parses the text.
* :class:`FallbackWarning` - a warning that names the segments that took a fallback
  method (``segments``, ``curve``, ``label``), so that records can list them.
* :class:`Built` - the ``(geometry, record)`` pair.  Builders that used to return a
  single result object (``space_points``, ``resample``) return it; reading the record's
  attributes on the pair still works for one release, with a deprecation warning.
"""
from nurbs_wb.deprecation import warn


class BuildWarning(str):
    """A warning of a build: ``where`` + ``message``; its text is ``"where: message"``."""

    def __new__(cls, message, where=""):
        where, message = str(where or ""), str(message)
        self = super().__new__(cls, "%s: %s" % (where, message) if where else message)
        self.where, self.message = where, message
        return self

    def located(self, where):
        """The same warning placed inside ``where`` (e.g. ``"row 2"``): an existing
        ``where`` becomes ``"row 2, curve 1"``."""
        return BuildWarning(self.message, "%s, %s" % (where, self.where) if self.where
                            else where)

    def __getnewargs__(self):
        return self.message, self.where

    def __repr__(self):
        return "BuildWarning(%r, where=%r)" % (self.message, self.where)


class FallbackWarning(BuildWarning):
    """A warning that some segments of a curve took a fallback method
    (docs/methods.md#decision-w-fallback): ``segments`` (0-based) of the curve ``curve``
    (0-based index in a stack of ``label`` curves, e.g. ``"column"``; None for one curve)."""

    def __new__(cls, message, where="", segments=(), curve=None, label=None):
        self = super().__new__(cls, message, where)
        self.segments = tuple(int(k) for k in segments)
        self.curve, self.label = curve, label
        return self

    def located(self, where):
        w = BuildWarning.located(self, where)
        return FallbackWarning(w.message, w.where, self.segments, self.curve, self.label)

    def __getnewargs__(self):
        return self.message, self.where, self.segments, self.curve, self.label


def counted_ranges(numbers):
    """``[1, 2, 3, 6, 8, 9]`` -> ``"1-3, 6, 8-9"`` (numbers as a user counts them, for
    messages that name many rows, columns or points at once)."""
    numbers = sorted({int(k) for k in numbers})
    runs, start = [], None
    for a, b in zip(numbers, numbers[1:] + [None]):
        start = a if start is None else start
        if b != a + 1:
            runs.append("%d" % a if start == a else "%d-%d" % (start, a))
            start = None
    return ", ".join(runs)


def as_warnings(items, where=""):
    """``[BuildWarning]`` from warnings or plain strings (strings get ``where``)."""
    return [w if isinstance(w, BuildWarning) else BuildWarning(w, where) for w in items]


class Built(tuple):
    """``(geometry, record)``; the record's attributes are readable on the pair for one
    release (deprecated: unpack it, ``geometry, record = builder(...)``)."""

    __slots__ = ()

    def __new__(cls, geometry, record):
        return super().__new__(cls, (geometry, record))

    @property
    def geometry(self):
        return self[0]

    @property
    def record(self):
        return self[1]

    def __getattr__(self, name):
        record = tuple.__getitem__(self, 1)
        if name.startswith("__") or not hasattr(record, name):
            raise AttributeError(name)
        warn("the result is now (geometry, %s): read .%s on the record "
             "(geometry, record = ...)" % (type(record).__name__, name), stacklevel=3)
        return getattr(record, name)

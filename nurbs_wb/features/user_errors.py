"""How a user error leaves a recompute: one plain line in the Report view, no traceback
(docs/design.md#errors).

FreeCAD reports an exception raised by a proxy's ``execute`` as
``<traceback><type>: <message>`` in the Report view and marks the object invalid with
``<message>`` (``obj.getStatusString()``).  For a :class:`~nurbs_wb.errors.NurbsError` -
input the user can fix - :func:`raise_user_error` raises instead an exception whose type
prints as the object's label and which switches the traceback off while FreeCAD formats
it: the Report view shows ``Label: message``, the object is invalid with the message as
before, and the traceback of the original error goes to the log
(``FreeCAD.Console.PrintLog``, shown when the Report view's log messages are on).

How: FreeCAD formats the error in one C++ call, in this order on 0.20.2 and on 1.0:
``str`` of the exception type, ``str`` of the value, the traceback (through CPython's
traceback printer, which honours ``sys.tracebacklimit``); then it releases the value.
``str`` of the type (its metaclass, :class:`_LabelledType`) sets
``sys.tracebacklimit = 0`` and the value's ``__del__`` restores the previous setting, so
the limit is off only while FreeCAD formats this one error.  Nothing else asks for
``str`` of an exception *type* (Python's tracebacks print ``__qualname__``), so the
error is shown normally anywhere else.  Python errors that are not a ``NurbsError`` (bugs)
keep FreeCAD's full traceback.
"""
import sys
import traceback

from nurbs_wb.errors import NurbsError

_UNSET = object()


class _LabelledType(type):
    """Metaclass: ``str(cls)`` is the object's label, and turns tracebacks off until the
    error (the instance) is released."""

    def __str__(cls):
        if "_saved_limit" not in cls.__dict__:
            cls._saved_limit = getattr(sys, "tracebacklimit", _UNSET)
        sys.tracebacklimit = 0
        return cls.heading


class _UserErrorBase(NurbsError):
    heading = ""

    def __del__(self):
        restore_traceback_limit(type(self))


def restore_traceback_limit(cls):
    """Undo what ``str(cls)`` did to ``sys.tracebacklimit`` (once)."""
    saved = cls.__dict__.get("_saved_limit", None)
    if saved is None:
        return
    cls._saved_limit = None
    if getattr(sys, "tracebacklimit", None) != 0:
        return                       # changed meanwhile by someone else: leave it
    if saved is _UNSET:
        del sys.tracebacklimit
    else:
        sys.tracebacklimit = saved


def user_error_type(heading):
    """A ``NurbsError`` class whose ``str`` is ``heading`` (see the module docstring)."""
    return _LabelledType("UserError", (_UserErrorBase,), {"heading": heading,
                                                          "__module__": __name__})


def raise_user_error(obj, exc):
    """Re-raise the ``NurbsError`` ``exc`` of ``obj``'s recompute so that FreeCAD reports
    ``obj.Label: message`` without a traceback (the traceback goes to the log)."""
    import FreeCAD
    label = getattr(obj, "Label", "") or getattr(obj, "Name", "") or "NURBS"
    FreeCAD.Console.PrintLog("%s: %s\n" % (label, "".join(
        traceback.format_exception(type(exc), exc, exc.__traceback__)).rstrip()))
    raise user_error_type(label)(str(exc)) from None

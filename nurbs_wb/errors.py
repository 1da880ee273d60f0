"""The project's exception types for user-facing errors.

Every input path raises a subclass of :class:`NurbsError` with a message that
names the problem and, where there is one, the fix.  Pure Python, usable from
the numerical core.
"""


class NurbsError(ValueError):
    """Base class of every user-facing error raised by the workbench."""


class InputError(NurbsError):
    """Bad input data: too few points, NaN/inf, coincident points, wrong shapes."""


class MethodDomainError(NurbsError):
    """A method was asked for outside the data it can handle (e.g. W2a beyond 36.9 deg)."""


class SingularSystemError(NurbsError):
    """The interpolation system is singular for the chosen knots/parameters."""


class FileFormatError(InputError):
    """A file could not be read; the message gives the line number."""

    def __init__(self, message, line=None, path=None):
        where = []
        if path:
            where.append(str(path))
        if line is not None:
            where.append("line %d" % line)
        prefix = (":".join(where) + ": ") if where else ""
        super().__init__(prefix + message)
        self.line = line
        self.path = path


class Cancelled(NurbsError):
    """The user stopped a long computation; nothing was changed."""


def deprecated(message, stacklevel=3):
    """Warn (``DeprecationWarning``) that a call form of the previous release goes away in
    the next one; ``message`` says what to write instead (:func:`nurbs_wb.deprecation.warn`,
    the one place that issues these warnings)."""
    from nurbs_wb.deprecation import warn
    warn(message, stacklevel=stacklevel + 1)

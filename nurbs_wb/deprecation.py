"""Old spellings that keep working for one release, with a :class:`DeprecationWarning`.

Saved macros must not break when an option is renamed or becomes keyword-only:

* :func:`renamed_options` - a function decorator: options passed positionally in the old
  order, or under their old names, are mapped to the new keyword-only names;
* :class:`renamed_field` - a record attribute under its old name;
* :func:`renamed_module_names` - a module ``__getattr__`` for renamed classes/functions.

Every warning starts with ``"nurbs_wb: "``, names the new spelling and ends with
:data:`SUFFIX`; :func:`warn` is the one place that issues them (``errors.deprecated`` and
the factories of :mod:`nurbs_wb.features.base` call it).  Pure stdlib.
"""
import functools
import inspect
import warnings

PREFIX = "nurbs_wb: "
SUFFIX = " (deprecated: this form goes away in the next release)"


def warn(message, stacklevel=3):
    """Issue a :class:`DeprecationWarning` (``stacklevel`` counted from the caller)."""
    warnings.warn(PREFIX + message + SUFFIX, DeprecationWarning, stacklevel=stacklevel)


def renamed_options(old_positional=(), renamed=None):
    """Decorator: accept the old call shapes of a function whose options are keyword-only.

    ``old_positional``: the names (old spelling) of the options that used to follow the
    positional data arguments, in their old order; ``renamed``: ``{old name: new name}``.
    """
    renamed = dict(renamed or {})

    def decorate(func):
        sig = inspect.signature(func)
        n_positional = sum(p.kind in (p.POSITIONAL_ONLY, p.POSITIONAL_OR_KEYWORD)
                           for p in sig.parameters.values())
        name = func.__name__

        @functools.wraps(func)
        def wrapper(*args, **kwargs):
            if len(args) > n_positional:
                extra = args[n_positional:]
                if len(extra) > len(old_positional):
                    raise TypeError("%s() takes %d positional arguments but %d were given"
                                    % (name, n_positional + len(old_positional), len(args)))
                names = [renamed.get(n, n) for n in old_positional[:len(extra)]]
                warn("%s(): pass %s by keyword (%s); positional options are deprecated"
                     % (name, ", ".join(names), ", ".join("%s=..." % n for n in names)))
                for n, v in zip(names, extra):
                    if n in kwargs:
                        raise TypeError("%s() got multiple values for argument %r" % (name, n))
                    kwargs[n] = v
                args = args[:n_positional]
            for old, new in renamed.items():
                if old in kwargs:
                    warn("%s(%s=...) is deprecated; use %s=..." % (name, old, new))
                    if new in kwargs:
                        raise TypeError("%s() got both %r and its old name %r"
                                        % (name, new, old))
                    kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)
        return wrapper
    return decorate


class renamed_field:
    """Class attribute: the old name of a record field (read and write, with a warning)."""

    def __init__(self, new):
        self.new = new
        self.old = None

    def __set_name__(self, owner, name):
        self.old = name
        self.owner = owner.__name__

    def __get__(self, obj, owner=None):
        if obj is None:
            return self
        warn("%s.%s is deprecated; use .%s" % (self.owner, self.old, self.new))
        return getattr(obj, self.new)

    def __set__(self, obj, value):
        warn("%s.%s is deprecated; use .%s" % (self.owner, self.old, self.new))
        setattr(obj, self.new, value)


def renamed_module_names(namespace, renames):
    """A module ``__getattr__`` resolving ``{old name: new name}`` of ``namespace`` with a
    warning: ``__getattr__ = renamed_module_names(globals(), {"CurveBuild": "CurveRecord"})``."""
    module = namespace.get("__name__", "?")

    def __getattr__(name):
        if name in renames:
            warn("%s.%s is deprecated; use %s" % (module, name, renames[name]))
            return namespace[renames[name]]
        raise AttributeError("module %r has no attribute %r" % (module, name))
    return __getattr__

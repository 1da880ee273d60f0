"""The skeleton of every parametric object: property tables as class data, one recompute
path, one factory path, no pickled state.

A feature is a :class:`FeatureProxy` subclass that declares

* ``PROPERTIES``: ``(type, name, group, tooltip)`` rows; ``OUTPUTS`` (read-only) and
  ``HIDDEN`` (not shown) name the result properties;
* ``DEFAULTS``: the value of a new object's property (``(value, min, max, step)`` for a
  constraint property); ``ENUMERATIONS``: the choices of each enumeration;
  ``PREFERENCES`` ``{setting: property}``: the user's defaults a new object takes instead
  (:mod:`nurbs_wb.features.preferences`);
* ``RENAMED_VALUES`` ``{property: {old: new}}`` and ``RENAMED_PROPERTIES`` ``{old: new}``
  (and ``REMOVED_PROPERTIES``, turned into new ones by ``migrate(obj)``):
  what :meth:`~FeatureProxy.onDocumentRestored` migrates in a document saved by an
  older version (a value that is neither a choice nor renamed is reset to the default,
  with a warning in the report view; a plain float that is now a length or an angle
  gets its unit type, :func:`retype_properties`);
* ``KEYWORDS``: console keyword -> property (``parameterisation="CL"``); a method
  ``option_<keyword>(obj, value)`` handles a keyword that sets more than one property;
* ``build(obj)`` (read the inputs, compute, no side effect; bad input raises a
  ``NurbsError``) and ``assign(obj, result)`` (write the shape and the outputs).

``execute`` is ``assign(build())``: a failed build assigns nothing, FreeCAD marks the object
invalid and keeps its last good shape.  A recompute rebuilds only what changed
(docs/design.md#recompute): when no input property changed and every linked object and
input file is the same as at the last build, the last result stands (nothing is built
twice, e.g. a new object recomputed again); a change of ``DISPLAY_PROPERTIES`` only (what
is shown, not the geometry) calls ``show(obj, result)``; outputs are written only when their
values change (:meth:`FeatureProxy.write_outputs`, vector lists in bulk).  A build stopped
by the user (:class:`~nurbs_wb.errors.Cancelled`, see :mod:`nurbs_wb.fc.jobs`) restores the
input properties changed since the last build and leaves the object as it was.  All data lives in properties, so ``dumps``/``loads``
save nothing (:class:`NoSavedState`, also used by the view providers); files store the
proxy's ``module.Class``, so a proxy class is never renamed or moved without an alias.

A factory ``make_x(source=None, *, doc=None, name="X", **options)`` is one call of
:meth:`FeatureProxy.create`: the object is set up, built and checked before it is handed
out, and on bad input it is removed again (the ``NurbsError`` propagates, the document is
as it was); a factory making several objects wraps them in :func:`all_or_nothing`.
``draft=True`` (for a command that hands the object to its task panel inside
an open transaction) keeps an object whose build fails because of its *method* (a
``MethodDomainError`` or ``SingularSystemError``: other options can fix it), invalid, so
that the user can change them there; Cancel aborts the transaction and removes it.  Bad
input (``InputError``, ``FileFormatError``) is refused as without a draft.
:func:`factory` keeps the positional forms of the first release working, with a
``DeprecationWarning``.
"""
import functools
import inspect
import os
from contextlib import contextmanager

import numpy as np

import FreeCAD

from nurbs_wb.errors import (Cancelled, InputError, MethodDomainError,  # noqa: F401
                             NurbsError, SingularSystemError, deprecated)
from nurbs_wb.fc.property_io import property_digest, write_vectors


# -- property tables ---------------------------------------------------------------------

def add_properties(obj, table, outputs=()):
    """Add the rows of ``table`` that ``obj`` lacks; make ``outputs`` read-only.

    Returns the names of the properties added.
    """
    added = []
    for ptype, name, group, tip in table:
        if name not in obj.PropertiesList:
            obj.addProperty(ptype, name, group, tip)
            added.append(name)
    for name in outputs:
        obj.setEditorMode(name, 1)
    return added


def set_enumeration(obj, name, choices, value):
    """Give the enumeration ``name`` its ``choices`` and select ``value``."""
    setattr(obj, name, list(choices))
    setattr(obj, name, value)


def restored_choice(obj, name, choices, default, renamed=None):
    """The value an enumeration keeps on restore: the stored one if it is still a choice,
    else its new name (``renamed``: ``{old: new}``), else ``default`` (with a warning)."""
    old = getattr(obj, name, None)
    if old in choices:
        return old
    new = (renamed or {}).get(old)
    if new in choices:
        return new
    if old not in (None, ""):
        FreeCAD.Console.PrintWarning(
            "%s: %s %r is no longer a choice, reset to %r\n"
            % (getattr(obj, "Label", "?"), name, old, default))
    return default


def setup_properties(obj, table, outputs, defaults, enumerations, restoring=False,
                     renamed_values=None):
    """:func:`add_properties`, then the defaults.

    A new object gets every default; a restored one (``restoring=True``) only those of the
    properties its file did not have, and each enumeration's choices are refreshed,
    keeping the stored value (or its new name in ``renamed_values``, see
    :func:`restored_choice`).
    """
    added = add_properties(obj, table, outputs)
    for name, choices in enumerations.items():
        value = defaults[name]
        if restoring and name not in added:
            value = restored_choice(obj, name, choices, value,
                                    (renamed_values or {}).get(name))
        set_enumeration(obj, name, choices, value)
    for name, value in defaults.items():
        if name not in enumerations and (not restoring or name in added):
            setattr(obj, name, value)
    return added


def rename_properties(obj, renamed):
    """Move the values of renamed properties (``{old: new}``) and remove the old ones."""
    for old, new in renamed.items():
        if old in obj.PropertiesList and new in obj.PropertiesList:
            try:
                setattr(obj, new, getattr(obj, old))
            except (ValueError, TypeError) as exc:
                FreeCAD.Console.PrintWarning("%s: %s not carried over to %s: %s\n"
                                             % (obj.Label, old, new, exc))
            obj.removeProperty(old)


#: property types a plain ``App::PropertyFloat`` of an older document becomes on restore (the
#: value is kept: FreeCAD's internal units are mm and degrees)
UNIT_TYPES = ("App::PropertyDistance", "App::PropertyLength", "App::PropertyAngle")


def retype_properties(obj, table):
    """Give a property saved as ``App::PropertyFloat`` the unit type the table now declares
    (:data:`UNIT_TYPES`), keeping its value, editor mode and expression.  Returns the names
    changed."""
    changed = []
    for ptype, name, group, tip in table:
        if ptype not in UNIT_TYPES or name not in obj.PropertiesList:
            continue
        if obj.getTypeIdOfProperty(name) != "App::PropertyFloat":
            continue
        value, mode = float(getattr(obj, name)), obj.getEditorMode(name)
        expression = dict(obj.ExpressionEngine).get(name)
        obj.removeProperty(name)
        obj.addProperty(ptype, name, group, tip)
        setattr(obj, name, value)
        obj.setEditorMode(name, mode)
        if expression:
            obj.setExpression(name, expression)
        changed.append(name)
    return changed


def set_option(obj, name, value, outputs=(), enumerations=None):
    """Set the input property ``name`` from a console option; bad values -> ``InputError``."""
    if name in outputs:
        raise InputError("%s is a result, it cannot be set" % name)
    choices = (enumerations or {}).get(name)
    if choices is not None and value not in choices:
        raise InputError("unknown %s %r; valid: %s" % (name, value, ", ".join(choices)))
    try:
        setattr(obj, name, value)
    except (ValueError, TypeError) as exc:
        raise InputError("bad value %s for %s: %s" % (value, name, exc))


# -- small shared helpers ------------------------------------------------------------------

def resolve_path(path, doc=None):
    """Absolute path of a data file (relative paths: to the document's folder) - the one
    rule, :func:`nurbs_wb.fc.data_files.resolve_data_path`."""
    from nurbs_wb.fc.data_files import resolve_data_path
    return resolve_data_path(path, doc)


def finite_or_minus_one(x):
    """``float(x)``, or -1 for NaN/infinity (the "not measured" value of float outputs)."""
    return float(x) if np.isfinite(x) else -1.0


def fallback_properties(group, results="Result"):
    """The ``Strict`` input (in ``group``) and the ``FallbackSegments`` output (in
    ``results``) of a curve object whose W parameterisation falls back to W0RP on the
    segments where it is undefined (docs/methods.md#decision-w-fallback)."""
    return (("App::PropertyBool", "Strict", group,
             "Refuse a W parameterisation where it is undefined; off (default): those "
             "segments use W0RP magnitudes, listed in FallbackSegments (docs/methods.md"
             "#decision-w-fallback)"),
            ("App::PropertyIntegerList", "FallbackSegments", results,
             "Segments (counted from 1: segment k joins points k and k+1) where the W "
             "parameterisation was undefined and W0RP magnitudes were used (empty: none)"))


def has_proxy_type(obj, type_name):
    """True if ``obj``'s proxy declares ``Type == type_name``."""
    return getattr(getattr(obj, "Proxy", None), "Type", None) == type_name


def target_document(doc=None):
    """``doc``, else the active document, else a new one."""
    return doc or FreeCAD.ActiveDocument or FreeCAD.newDocument()


def add_feature(doc, proxy_class, name, type_id="Part::FeaturePython"):
    """New object ``name`` with a ``proxy_class`` proxy in ``doc`` (default: the active
    document, or a new one)."""
    obj = target_document(doc).addObject(type_id, name)
    proxy_class(obj)
    return obj


@contextmanager
def removed_on_error(obj):
    """Remove ``obj`` from its document if the block raises (no half-made object is left)."""
    doc = obj.Document
    with all_or_nothing(doc, keep=[o.Name for o in doc.Objects if o.Name != obj.Name]):
        yield obj


@contextmanager
def all_or_nothing(doc=None, keep=None):
    """Remove every object the block added to ``doc`` (default: the active document) if
    the block raises, newest first: a factory that makes several objects leaves all of them
    or none.  ``keep``: names that existed before the block (default: the document's
    objects now)."""
    doc = target_document(doc)
    before = {o.Name for o in doc.Objects} if keep is None else set(keep)
    try:
        yield doc
    except Exception:
        for o in reversed(list(doc.Objects)):
            if o.Name not in before and doc.getObject(o.Name) is not None:
                doc.removeObject(o.Name)
        raise


# -- the proxy -------------------------------------------------------------------------------

class NoSavedState:
    """Proxies whose data all lives in properties: nothing to save in the file."""

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


class FeatureProxy(NoSavedState):
    """Base of the feature proxies (see the module docstring for the class data).

    ``VIEW_PROVIDER = ("module", "Class", args)`` names the view provider that
    :func:`attach_view_provider` attaches when the GUI is up; a document made headless
    (no view providers saved) gets it when it is opened in the GUI.
    """

    Type = None
    TYPE_ID = "Part::FeaturePython"
    VIEW_PROVIDER = None
    PROPERTIES = ()
    OUTPUTS = ()
    HIDDEN = ()
    DEFAULTS = {}
    ENUMERATIONS = {}
    RENAMED_VALUES = {}
    RENAMED_PROPERTIES = {}
    #: properties of an older version that :meth:`migrate` replaces and removes
    REMOVED_PROPERTIES = ()
    KEYWORDS = {}
    #: input properties that change only what is shown: see :meth:`show`
    DISPLAY_PROPERTIES = ()

    def __init__(self, obj):
        self.set_up(obj, restoring=False)
        obj.Proxy = self

    # -- properties ----------------------------------------------------------------------
    def set_up(self, obj, restoring):
        """Add the missing properties and set the defaults (on restore: migrate, keep the
        stored values)."""
        from nurbs_wb.features.preferences import new_object_defaults
        defaults = self.DEFAULTS if restoring else new_object_defaults(self)
        setup_properties(obj, self.PROPERTIES, self.OUTPUTS, defaults,
                         self.ENUMERATIONS, restoring, self.RENAMED_VALUES)
        if restoring:
            rename_properties(obj, self.RENAMED_PROPERTIES)
            retype_properties(obj, self.PROPERTIES)
            self.migrate(obj)
        for name in self.HIDDEN:
            obj.setEditorMode(name, 2)
        for name in self.OUTPUTS:        # results: writing them touches nothing
            mark_output(obj, name)

    def migrate(self, obj):
        """Turn the properties of an older version (``REMOVED_PROPERTIES``) into the new
        ones; called on restore after the new properties were added."""

    def onDocumentRestored(self, obj):
        self.set_up(obj, restoring=True)
        obj.Proxy = self
        attach_view_provider(obj)

    @classmethod
    def _link_properties(cls):
        return {name for ptype, name, _, _ in cls.PROPERTIES if ptype.startswith("App::PropertyLink")}

    # -- recompute -----------------------------------------------------------------------
    def build(self, obj):
        """Everything one recompute produces, from the properties (no side effect)."""
        raise NotImplementedError

    def assign(self, obj, result):
        """Write ``result`` (of :meth:`build`) into the shape and the outputs."""
        raise NotImplementedError

    def show(self, obj, result):
        """Update what ``DISPLAY_PROPERTIES`` change, from the last ``result`` (no build)."""

    def execute(self, obj):
        """FreeCAD's recompute: :meth:`rebuild`.  A ``NurbsError`` assigns nothing and
        leaves the object invalid with its message, reported as one line without a
        traceback (:mod:`nurbs_wb.features.user_errors`)."""
        try:
            self.rebuild(obj)
        except NurbsError as exc:
            from nurbs_wb.features.user_errors import raise_user_error
            raise_user_error(obj, exc)

    def rebuild(self, obj):
        """Rebuild if an input changed (see the module docstring); a build that raises
        assigns nothing; a cancelled one restores the inputs and keeps the last result."""
        state = self._state()
        fingerprint = input_fingerprint(obj)
        dirty = state["dirty"]
        if state["result"] is not None and same_inputs(fingerprint, state["fingerprint"]) \
                and dirty <= set(self.DISPLAY_PROPERTIES):
            if dirty:
                self.show(obj, state["result"])
            self._settle(state, state["result"], fingerprint)
            return
        try:
            result = self.build(obj)
        except Cancelled:
            if state["result"] is None or not same_inputs(fingerprint, state["fingerprint"]):
                raise                    # nothing to go back to: the error says why
            self.restore_inputs(obj)
            self._settle(state, state["result"], state["fingerprint"])
            return
        self.assign(obj, result)
        self._settle(state, result, fingerprint)
        self._report_new_warnings(obj, state)

    def _report_new_warnings(self, obj, state):
        """The ``Warnings`` a build added go to the Report view too, as one line each
        naming the object (FreeCAD's way: seen also where no task panel shows them, e.g. an
        imported file or a script); a rebuild with the same warnings says nothing again."""
        warnings = [str(w) for w in getattr(obj, "Warnings", None) or []]
        seen = state.get("reported", [])
        for w in warnings:
            if w not in seen:
                report_warning("%s: %s\n" % (obj.Label, w))
        state["reported"] = warnings

    # -- change tracking (not saved: a restored document builds once) ---------------------
    def _state(self):
        st = self.__dict__.get("_recompute_state")
        if st is None:
            st = self.__dict__["_recompute_state"] = dict(
                result=None, fingerprint=None, dirty=set(), before={}, written={},
                writing=False)
        return st

    def _settle(self, state, result, fingerprint):
        state.update(result=result, fingerprint=fingerprint)
        state["dirty"].clear()
        state["before"].clear()

    @classmethod
    def input_names(cls):
        """The input properties (the property table without the outputs)."""
        names = cls.__dict__.get("_input_names")
        if names is None:
            outputs = set(cls.OUTPUTS)
            names = frozenset(row[1] for row in cls.PROPERTIES if row[1] not in outputs)
            setattr(cls, "_input_names", names)
        return names

    def onBeforeChange(self, obj, prop):
        state = self._state()
        if not state["writing"] and prop not in state["before"] and prop in self.input_names():
            try:
                state["before"][prop] = getattr(obj, prop)
            except Exception:     # not readable yet (being added)
                pass

    def onChanged(self, obj, prop):
        """Track changed inputs and outputs; refuse a link that would make a circular
        dependency (A <- B <- A, A <- A): it is removed again, with a message in the report
        view."""
        if prop in self._link_properties() and "Restore" not in obj.State \
                and not getattr(obj.Document, "Restoring", False):
            refuse_circular_links(obj, prop)
        state = self._state()
        if state["writing"]:
            return
        if prop in self.OUTPUTS:
            state["written"].pop(prop, None)     # changed from outside (undo, a script)
        elif prop in self.input_names():
            state["dirty"].add(prop)

    def restore_inputs(self, obj):
        """Set the input properties changed since the last build back to their values."""
        state = self._state()
        before, state["before"] = dict(state["before"]), {}
        for prop, value in before.items():
            try:
                setattr(obj, prop, value)
            except Exception as exc:
                FreeCAD.Console.PrintWarning("%s: %s not restored: %s\n"
                                             % (obj.Label, prop, exc))
        state["dirty"].clear()

    def write_outputs(self, obj, values):
        """Set the outputs ``{name: value}`` whose value changed since this proxy last wrote
        them (vector lists given as ``(N, 3)`` arrays are written in bulk)."""
        state = self._state()
        state["writing"] = True
        try:
            for name, value in values.items():
                key = _comparable(value)
                old = state["written"].get(name, _UNSET)
                if old is not _UNSET and _equal(old, key):
                    continue
                if isinstance(value, np.ndarray) and value.ndim == 2:
                    write_vectors(obj, name, value)
                else:
                    setattr(obj, name, value)
                state["written"][name] = key
        finally:
            state["writing"] = False

    # -- console options -----------------------------------------------------------------
    @classmethod
    def keyword_names(cls):
        """The console keywords: ``KEYWORDS`` and the ``option_*`` handlers."""
        return list(cls.KEYWORDS) + sorted(n[len("option_"):] for n in dir(cls)
                                           if n.startswith("option_"))

    def apply_options(self, obj, options):
        """Set properties from console keywords (``KEYWORDS``, ``option_*``) or names."""
        for key, value in options.items():
            handler = getattr(self, "option_" + key, None)
            if handler is not None:
                handler(obj, value)
            elif key in self.KEYWORDS or key in obj.PropertiesList:
                set_option(obj, self.KEYWORDS.get(key, key), value, self.OUTPUTS,
                           self.ENUMERATIONS)
            else:
                raise InputError("unknown option %r; valid: %s, or a property name"
                                 % (key, ", ".join(self.keyword_names())))

    # -- the one factory path --------------------------------------------------------------
    @classmethod
    def create(cls, doc=None, name=None, inputs=None, options=None, label=None):
        """New object of this kind in ``doc``, built and valid.

        ``inputs(obj)`` sets the source properties, then ``options`` are applied (see
        :meth:`apply_options`) and the object is built from its (recomputed) inputs.  On any
        error the object is removed again and the error propagates (a failure that is not
        a ``NurbsError`` is reported as one); the document is left as it was.

        The option ``draft=True`` keeps an object whose build fails because of its method
        (``MethodDomainError``, ``SingularSystemError``): it is returned recomputed and
        invalid (``obj.isValid()`` False, the message in ``getStatusString()``), for a task
        panel to fix inside the caller's transaction.  Bad input data or options (any other
        error) still remove it.
        """
        options = dict(options or {})
        draft = bool(options.pop("draft", False))
        obj = add_feature(doc, cls, name or cls.__name__, cls.TYPE_ID)
        failed = False
        with removed_on_error(obj):
            try:
                if inputs is not None:
                    inputs(obj)
                obj.Proxy.apply_options(obj, options)
                recompute_inputs(obj)
                try:
                    obj.Proxy.rebuild(obj)   # Cancelled propagates: nothing to go back to
                except (MethodDomainError, SingularSystemError):
                    if not draft:
                        raise
                    failed = True
            except NurbsError:
                raise
            except Exception as exc:
                raise NurbsError("%s cannot be built: %s" % (obj.Name, exc)) from exc
        if failed:
            obj.touch()
            obj.recompute()         # marks it invalid with the build's message
        else:
            obj.purgeTouched()      # built from the current inputs just now
        if label:
            obj.Label = label
        if not FreeCAD.GuiUp:       # one action: the new object with its checks (the GUI
            from nurbs_wb.features import deferred      # runs them when idle)
            deferred.run_pending(obj=obj)
        attach_view_provider(obj)
        return obj


def report_error(text):
    """Show ``text`` in the report view (one place, so tests can capture it)."""
    FreeCAD.Console.PrintError(text)


def report_warning(text):
    """Show ``text`` in the report view as a warning (one place, so tests can capture it)."""
    FreeCAD.Console.PrintWarning(text)


def refuse_circular_links(obj, prop):
    """Remove from ``obj.prop`` the links to objects that depend on ``obj`` (a circular
    dependency FreeCAD cannot recompute); returns the labels refused."""
    from nurbs_wb.fc.links import without_circular_links
    value = getattr(obj, prop)
    kept, refused = without_circular_links(obj, value)
    if not refused:
        return []
    labels = [getattr(o, "Label", "?") for o in refused]
    setattr(obj, prop, kept)
    report_error(
        "%s: %s cannot link %s: %s on %s (a circular link); the link was removed - link an "
        "object that does not depend on %s\n"
        % (obj.Label, prop, ", ".join(labels), "it depends" if len(labels) == 1 else "they depend",
           obj.Label, obj.Label))
    return labels


def recompute_inputs(obj):
    """Recompute the objects ``obj`` links to that are out of date (a source made just
    before the feature has no shape yet)."""
    inputs = [o for o in obj.OutListRecursive if "Touched" in o.State]
    if inputs:
        obj.Document.recompute(inputs)


def mark_output(obj, name):
    """Give the property ``name`` FreeCAD's ``Output`` status (setting it does not touch the
    object: results written after a recompute leave it up to date)."""
    try:
        status = obj.getPropertyStatus(name)
        if "Output" not in status:
            obj.setPropertyStatus(name, "Output")
    except Exception:          # a FreeCAD without property status: the default behaviour
        pass


_UNSET = object()


def _comparable(value):
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, (list, tuple)):
        return list(value)
    return value


def _equal(a, b):
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        return (isinstance(a, np.ndarray) and isinstance(b, np.ndarray) and a.shape == b.shape
                and a.dtype == b.dtype and np.array_equal(a, b))
    try:
        return type(a) is type(b) and bool(a == b)
    except Exception:
        return False


def input_fingerprint(obj):
    """What a build reads besides the object's own properties: for every linked object its
    shape (identity), its points (Points objects: their data) and its global placement, and
    the time stamp and size of every input file.  Compared by :func:`same_inputs`."""
    prints = []
    for other in obj.OutList:
        shape = getattr(other, "Shape", None)
        points = None
        if other.isDerivedFrom("Points::Feature"):
            points = property_digest(other, "Points")
        try:
            placement = tuple(other.getGlobalPlacement().toMatrix().A)
        except Exception:
            placement = None
        prints.append((other.Name, shape, points, placement))
    for name in obj.PropertiesList:
        if obj.getTypeIdOfProperty(name) == "App::PropertyFile" and getattr(obj, name):
            path = resolve_path(getattr(obj, name), obj.Document)
            try:
                st = os.stat(path)
                prints.append((name, path, st.st_mtime_ns, st.st_size))
            except OSError:
                prints.append((name, path, None, None))
    return prints


def same_inputs(a, b):
    """True if two :func:`input_fingerprint` values describe the same inputs (shapes
    compared by identity: a recomputed source has a new shape)."""
    if a is None or b is None or len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if len(x) != len(y) or x[0] != y[0]:
            return False
        if len(x) == 4 and not isinstance(x[1], str):          # a linked object
            sx, sy = x[1], y[1]
            if (sx is None) != (sy is None) or (sx is not None and not sx.isSame(sy)):
                return False
            if x[2:] != y[2:]:
                return False
        elif x != y:
            return False
    return True


def teaching_view(icon):
    """``VIEW_PROVIDER`` of the fundamentals (teaching) objects: a plain Part view with the
    command's ``icon``."""
    return ("nurbs_wb.gui.vp_teaching", "TeachingViewProvider", (icon,))


def attach_view_provider(obj, *args):
    """Attach ``obj.Proxy.VIEW_PROVIDER`` if the GUI is up and the object has none yet.

    ``args`` (default: the ones in ``VIEW_PROVIDER``) go to the view provider's
    constructor after the view object.  Returns True if one was attached.
    """
    spec = getattr(getattr(obj, "Proxy", None), "VIEW_PROVIDER", None)
    vobj = getattr(obj, "ViewObject", None) if FreeCAD.GuiUp else None
    if spec is None or vobj is None or getattr(vobj, "Proxy", None) is not None:
        return False
    import importlib
    module, cls, default_args = spec
    vp = getattr(importlib.import_module(module), cls)(vobj, *(args or default_args))
    # attached late (document restored): select the view provider's own display mode
    default_mode = getattr(vobj.Proxy or vp, "getDefaultDisplayMode", None)
    if default_mode is not None and default_mode() in vobj.listDisplayModes():
        vobj.DisplayMode = default_mode()
    return True


# -- the one factory shape -----------------------------------------------------------------

def factory(legacy=(), renamed=None):
    """Decorator giving a ``make_*`` the shape ``make_x(source=None, *, doc=None, name=...,
    **options)`` while the calls of the first release keep working for one release.

    ``legacy``: the names of the old positional parameters in order (``"source"`` for the
    one that is the new ``source``); ``renamed``: ``{old keyword: new keyword}``.  Either
    form warns with a ``DeprecationWarning``.
    """
    def wrap(make):
        @functools.wraps(make)
        def make_x(*args, **kwargs):
            return make(**legacy_keywords(make.__name__, legacy, renamed or {}, args, kwargs))
        make_x.__signature__ = inspect.signature(make)
        return make_x
    return wrap


def legacy_keywords(function, legacy, renamed, args, kwargs):
    """The keywords of a call ``function(*args, **kwargs)`` in the first release's form
    (see :func:`factory`), with a ``DeprecationWarning`` for each old form used."""
    kwargs = dict(kwargs)
    names = list(legacy) or ["source"]
    if args and names[0] == "source":
        _set_once(function, kwargs, "source", args[0])
        args, names = args[1:], names[1:]
    if len(args) > len(names):
        raise TypeError("%s() takes at most %d positional arguments"
                        % (function, max(1, len(legacy))))
    if args:
        deprecated("%s(): pass %s as keywords" % (function, ", ".join(names[:len(args)])),
                   stacklevel=4)
    for key, value in zip(names, args):
        _set_once(function, kwargs, key, value)
    for old, new in renamed.items():
        if old in kwargs:
            deprecated("%s(): %s= is now %s=" % (function, old, new), stacklevel=4)
            _set_once(function, kwargs, new, kwargs.pop(old))
    return kwargs


def _set_once(function, kwargs, key, value):
    if key in kwargs:
        raise TypeError("%s() got multiple values for %r" % (function, key))
    kwargs[key] = value

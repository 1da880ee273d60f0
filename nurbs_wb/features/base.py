"""What the FeaturePython proxies share: property tables, enumerations, no pickled state.

* :func:`add_properties` adds a ``(type, name, group, tooltip)`` table to an object,
  skipping the properties it already has, so a document saved by an older version gains
  the new ones when it is restored; the outputs are made read-only.
* :func:`setup_properties` does that and sets the defaults (on restore: only of the
  properties the file lacked; enumerations keep a stored value that is still a choice).
* :class:`FeatureProxy` is the base of the proxies: all data lives in properties, so
  ``dumps``/``loads`` save nothing (:class:`NoSavedState`, also used by the view
  providers); ``execute`` raises a ``NurbsError`` on bad input and assigns nothing:
  FreeCAD marks the object invalid and keeps its last good shape.
* :func:`add_feature` creates the document object of a factory ``make_*``;
  :func:`removed_on_error` takes it out again if setting it up fails.
"""
import os
from contextlib import contextmanager

import numpy as np

import FreeCAD

from nurbs_wb.core import methods
from nurbs_wb.errors import InputError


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


def setup_properties(obj, table, outputs, defaults, enumerations, restoring=False):
    """:func:`add_properties`, then the defaults.

    A new object gets every default; a restored one (``restoring=True``) only those of the
    properties its file did not have, and each enumeration's choices are refreshed from the
    core, keeping the stored value if it is still a choice.
    """
    added = add_properties(obj, table, outputs)
    renamed = {old_id: new_id for (_, old_id), new_id in methods.renamed_ids().items()}
    for name, choices in enumerations.items():
        old = getattr(obj, name, None)
        old = renamed.get(old, old)               # a method identifier renamed since
        set_enumeration(obj, name, choices,
                        old if restoring and old in choices else defaults[name])
    for name, value in defaults.items():
        if name not in enumerations and (not restoring or name in added):
            setattr(obj, name, value)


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


def resolve_path(path, doc=None):
    """Absolute path of a data file (relative paths: to the document's folder)."""
    path = os.path.expanduser(str(path))
    if not os.path.isabs(path) and doc is not None and doc.FileName:
        path = os.path.join(os.path.dirname(doc.FileName), path)
    return path


def finite_or_minus_one(x):
    """``float(x)``, or -1 for NaN/infinity (the "not measured" value of float outputs)."""
    return float(x) if np.isfinite(x) else -1.0


def add_feature(doc, proxy_class, name, type_id="Part::FeaturePython"):
    """New object ``name`` with a ``proxy_class`` proxy in ``doc`` (default: the active
    document, or a new one)."""
    doc = doc or FreeCAD.ActiveDocument or FreeCAD.newDocument()
    obj = doc.addObject(type_id, name)
    proxy_class(obj)
    return obj


@contextmanager
def removed_on_error(obj):
    """Remove ``obj`` from its document if the block raises (no half-made object is left)."""
    try:
        yield obj
    except Exception:
        obj.Document.removeObject(obj.Name)
        raise


def has_proxy_type(obj, type_name):
    """True if ``obj``'s proxy declares ``Type == type_name``."""
    return getattr(getattr(obj, "Proxy", None), "Type", None) == type_name


class NoSavedState:
    """Proxies whose data all lives in properties: nothing to save in the file."""

    def dumps(self):
        return None

    def loads(self, state):
        return None

    __getstate__ = dumps
    __setstate__ = loads


class FeatureProxy(NoSavedState):
    """Base of the feature proxies (``obj.Proxy`` re-bound when a document is restored).

    ``VIEW_PROVIDER = ("module", "Class", args)`` names the view provider that
    :func:`attach_view_provider` attaches when the GUI is up; a document made headless
    (no view providers saved) gets it when it is opened in the GUI.
    """

    VIEW_PROVIDER = None

    def onDocumentRestored(self, obj):
        obj.Proxy = self
        attach_view_provider(obj)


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

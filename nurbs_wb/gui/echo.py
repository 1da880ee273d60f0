"""Every command runs its Python equivalent through ``FreeCADGui.doCommand``
(docs/design.md#conv-commands).

``doCommand`` writes the line to the Python console and to a macro being recorded, then
runs it in the console's namespace; a Python error in it comes back to the caller as that
error (FreeCAD reports nothing itself), so a ``NurbsError`` is reported by the command as
before.  A session therefore replays: the factory call that made each object
(``nurbs_obj = nurbs_wb.make_interpolated_curve(source=[...])``), the container it went
into, the properties a task panel changed (on OK) and the removal of an object a panel
cancelled.

:func:`code_literal` writes a value as Python source (document objects as
``App.ActiveDocument.getObject("Name")``), :func:`factory_call` a ``nurbs_wb.make_*`` call,
:func:`run_command` runs one line, :func:`run_factory` runs a factory and returns what it
made, :func:`remove_object` removes one, :func:`echo_changed_properties` writes a panel's
edits.
"""
import math

import FreeCAD

#: the console variable a factory's result is assigned to (also usable by the user)
RESULT = "nurbs_obj"


def code_literal(value):
    """Python source that evaluates to ``value`` in FreeCAD's console (``App`` is FreeCAD).

    Handles None, bool, int, float, str, vectors, placements, document objects (by name in
    the active document, else in their document), and lists/tuples/dicts of these;
    anything else raises ``TypeError``.
    """
    if value is None or isinstance(value, (bool, str)):
        return repr(value)
    if isinstance(value, int):
        return repr(int(value))
    if isinstance(value, float) or type(value).__name__ in ("float64", "float32"):
        x = float(value)
        return repr(x) if math.isfinite(x) else "float(%r)" % repr(x)
    if isinstance(value, FreeCAD.Vector):
        return "App.Vector(%s, %s, %s)" % tuple(code_literal(c) for c in value)
    if isinstance(value, FreeCAD.Placement):
        return "App.Placement(%s, App.Rotation(%s))" % (
            code_literal(value.Base), ", ".join(code_literal(q) for q in value.Rotation.Q))
    if isinstance(value, FreeCAD.DocumentObject):
        return object_code(value)
    if isinstance(value, tuple):
        items = [code_literal(v) for v in value]
        return "(%s,)" % items[0] if len(items) == 1 else "(%s)" % ", ".join(items)
    if isinstance(value, list):
        return "[%s]" % ", ".join(code_literal(v) for v in value)
    if isinstance(value, dict):
        return "{%s}" % ", ".join("%s: %s" % (code_literal(k), code_literal(v))
                                  for k, v in value.items())
    if hasattr(value, "tolist"):                    # numpy arrays and scalars
        return code_literal(value.tolist())
    raise TypeError("cannot write %r as Python source" % (value,))


def document_code(doc):
    """``App.ActiveDocument`` for the active document (a replay runs in another one), else
    ``App.getDocument("Name")``."""
    active = FreeCAD.ActiveDocument
    if active is not None and doc.Name == active.Name:
        return "App.ActiveDocument"
    return "App.getDocument(%r)" % doc.Name


def object_code(obj):
    """``App.ActiveDocument.getObject("Name")`` (see :func:`document_code`)."""
    return "%s.getObject(%r)" % (document_code(obj.Document), obj.Name)


def remove_object(obj):
    """Remove ``obj`` through the Python console (echoed)."""
    run_command("%s.removeObject(%r)" % (document_code(obj.Document), obj.Name))


def factory_call(function, source=None, **keywords):
    """``nurbs_wb.<function>(source=..., key=value, ...)``; None values are left out (the
    factory's default)."""
    args = [] if source is None else ["source=%s" % code_literal(source)]
    args += ["%s=%s" % (k, code_literal(v)) for k, v in keywords.items() if v is not None]
    return "nurbs_wb.%s(%s)" % (function, ", ".join(args))


def run_command(code):
    """Echo ``code`` to the Python console (and a macro being recorded) and run it there.
    Errors propagate unchanged."""
    import FreeCADGui
    FreeCADGui.doCommand(code)


def run_factory(function, source=None, **keywords):
    """Run ``nurbs_wb.<function>(...)`` through :func:`run_command` and return its result
    (an object, or a list of objects)."""
    import __main__
    import FreeCADGui
    FreeCADGui.addModule("nurbs_wb")        # "import nurbs_wb", once per session
    namespace = vars(__main__)
    namespace.pop(RESULT, None)
    run_command("%s = %s" % (RESULT, factory_call(function, source, **keywords)))
    return namespace.get(RESULT)


def input_values(obj):
    """``{property: value}`` of ``obj``'s editable inputs (what a panel may change)."""
    proxy = getattr(obj, "Proxy", None)
    outputs = set(getattr(proxy, "OUTPUTS", ()))
    names = [row[1] for row in getattr(proxy, "PROPERTIES", ())]
    values = {}
    for name in names:
        if name in outputs or name not in obj.PropertiesList:
            continue
        try:
            code_literal(_plain(getattr(obj, name)))
        except TypeError:
            continue                    # links and other values a panel does not edit
        values[name] = _plain(getattr(obj, name))
    return values


def _plain(value):
    """Quantities as their value in FreeCAD's internal units (mm, degrees)."""
    if type(value).__name__ == "Quantity":
        return float(value.Value)
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def echo_changed_properties(obj, before):
    """Echo ``obj.Prop = value`` for each input that differs from ``before`` (an
    :func:`input_values` snapshot) and a recompute; nothing if nothing changed."""
    after = input_values(obj)
    changed = [(k, v) for k, v in after.items() if before.get(k, v) != v or k not in before]
    if not changed:
        return []
    target = object_code(obj)
    lines = ["%s.%s = %s" % (target, k, code_literal(v)) for k, v in changed]
    for line in lines:
        run_command(line)
    run_command("App.ActiveDocument.recompute()")
    return lines

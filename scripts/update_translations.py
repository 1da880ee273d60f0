#!/usr/bin/env python3
"""Write translations/NurbsWB.ts, the translation template of every text the workbench
shows (docs/design.md#conv-translation).

    /usr/bin/python3 scripts/update_translations.py          (FreeCAD's libraries are found
                                                              as the tests find them)

The texts, by context:

* ``NurbsWB``: the literals of ``tr(...)``, ``translate(ctx, ...)`` and
  ``QT_TRANSLATE_NOOP(ctx, ...)`` calls anywhere in the package (their own context), the task
  panels' titles and control labels (``title``, ``COMBOS``, ``SPINS``, ``CHECKS``,
  ``OVERLAY``, ``CUSTOM_FIELDS``), the method labels of the registry (combo items and tooltips), the
  preferences page, the import options, and the commands' menu texts (message box titles);
* ``<command name>``: each command's menu text and tooltip (FreeCAD translates them there);
* ``App::Property``: the tooltip of every property of the features and view providers;
* ``Workbench``: the workbench's name and tooltip, its toolbar and menu titles.

``tests/freecad/test_translations.py`` fails when the file is not what this script writes.
The file has no line numbers, so it only changes when a text does.
"""
import ast
import importlib
import inspect
import os
import sys
from xml.sax.saxutils import escape

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TS_FILE = os.path.join(REPO, "translations", "NurbsWB.ts")
CONTEXT = "NurbsWB"
#: words passed to tr() as variables (the kinds of object the panels name)
EXTRA = ("curve", "surface", "shape", "object", "Change a method or Cancel.")


def _setup_path():
    if REPO not in sys.path:
        sys.path.insert(0, REPO)
    for lib in filter(None, [os.environ.get("FREECAD_LIB"), "/usr/lib/freecad-python3/lib",
                             "/usr/lib/freecad/lib"]):
        if os.path.isdir(lib) and lib not in sys.path:
            sys.path.append(lib)


def _string(node):
    """The value of a string literal or of a ``+`` of literals; None otherwise."""
    if isinstance(node, ast.Constant) and isinstance(node.value, str):
        return node.value
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        left, right = _string(node.left), _string(node.right)
        return left + right if left is not None and right is not None else None
    return None


def _context(node):
    if isinstance(node, ast.Name) and node.id == "CONTEXT":
        return CONTEXT
    return _string(node)


def source_texts(paths):
    """``{(context, text)}`` of the translate/tr/QT_TRANSLATE_NOOP calls in ``paths``, and
    of the ``addProperty`` tooltips (context ``App::Property``)."""
    found = set()
    for path in paths:
        with open(path, encoding="utf-8") as f:
            tree = ast.parse(f.read(), path)
        for node in ast.walk(tree):
            if not isinstance(node, ast.Call):
                continue
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", None)
            args = node.args
            if name == "tr" and args and _string(args[0]) is not None:
                found.add((CONTEXT, _string(args[0])))
            elif name in ("translate", "QT_TRANSLATE_NOOP") and len(args) >= 2:
                ctx, text = _context(args[0]), _string(args[1])
                if ctx is not None and text is not None:
                    found.add((ctx, text))
            elif name == "addProperty" and len(args) >= 4 and _string(args[3]):
                found.add(("App::Property", _string(args[3])))
    return found


def package_files():
    files = [os.path.join(REPO, "InitGui.py")]
    for root, _, names in os.walk(os.path.join(REPO, "nurbs_wb")):
        files += [os.path.join(root, n) for n in sorted(names) if n.endswith(".py")]
    return sorted(files)


def _modules(package):
    import pkgutil
    pkg = importlib.import_module(package)
    return [importlib.import_module("%s.%s" % (package, m.name))
            for m in pkgutil.iter_modules(pkg.__path__)]


def table_texts():
    """The texts held in tables: commands, panels, properties, methods, preferences."""
    from nurbs_wb.core import methods
    from nurbs_wb.features.base import FeatureProxy
    from nurbs_wb.features.preferences import SETTINGS
    from nurbs_wb.gui import import_options, preferences_page, workbench
    from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel
    found = {(CONTEXT, t) for t in EXTRA}
    found |= {(CONTEXT, m.label) for m in methods.METHODS}
    found |= {(CONTEXT, row[1]) for row in preferences_page.METHOD_SETTINGS}
    found |= {(CONTEXT, text) for _, text in import_options.CHOICES}
    found |= {(CONTEXT, desc.capitalize()) for _, _, desc in SETTINGS.values()}
    for module_name, title in workbench.COMMAND_MODULES:
        module = importlib.import_module(module_name)
        found.add(("Workbench", title))
        found.add(("Workbench", title.replace("NURBS ", "").capitalize()))
        for name, command in module.COMMANDS.items():
            found |= {(name, command.menu), (name, command.tip), (CONTEXT, command.menu)}
    found.add(("Workbench", workbench.MENU))
    with open(os.path.join(REPO, "InitGui.py"), encoding="utf-8") as f:
        tree = ast.parse(f.read())
    for node in ast.walk(tree):
        if isinstance(node, ast.Assign) and getattr(node.targets[0], "id", "") in (
                "MenuText", "ToolTip"):
            found.add(("Workbench", _string(node.value)))
    for module in _modules("nurbs_wb.gui") + _modules("nurbs_wb.features"):
        for _, cls in inspect.getmembers(module, inspect.isclass):
            if issubclass(cls, ObjectTaskPanel) and cls.__module__ == module.__name__:
                found |= {(CONTEXT, t) for t in (cls.title, cls.subject, cls.fix) if t}
                for row in tuple(cls.COMBOS) + tuple(cls.SPINS) + tuple(cls.CHECKS):
                    found.add((CONTEXT, row[1]))
                if cls.OVERLAY:
                    found.add((CONTEXT, cls.OVERLAY[0]))
                for texts in cls.COMBO_TEXTS.values():
                    found |= {(CONTEXT, t) for t in texts.values()}
                if cls.CUSTOM_FIELDS:
                    found |= {(CONTEXT, label) for label in cls.CUSTOM_FIELDS[3]}
            if issubclass(cls, FeatureProxy) and cls.__module__ == module.__name__:
                found |= {("App::Property", row[3]) for row in cls.PROPERTIES}
    return found


def collect():
    """Every ``(context, text)`` of the workbench (see the module docstring)."""
    _setup_path()
    return {(c, t) for c, t in source_texts(package_files()) | table_texts() if t}


def ts_text(messages):
    """The .ts file of ``messages`` (sorted, no locations)."""
    out = ['<?xml version="1.0" encoding="utf-8"?>', "<!DOCTYPE TS>",
           '<TS version="2.1">']
    for context in sorted({c for c, _ in messages}):
        out += ["<context>", "    <name>%s</name>" % escape(context)]
        for text in sorted(t for c, t in messages if c == context):
            out += ["    <message>",
                    "        <source>%s</source>" % escape(text, {'"': "&quot;"}),
                    '        <translation type="unfinished"></translation>',
                    "    </message>"]
        out.append("</context>")
    out.append("</TS>")
    return "\n".join(out) + "\n"


def read_ts(path=TS_FILE):
    """``{(context, source)}`` of a .ts file."""
    import xml.etree.ElementTree as ET
    root = ET.parse(path).getroot()
    return {(ctx.findtext("name"), msg.findtext("source") or "")
            for ctx in root.iter("context") for msg in ctx.iter("message")}


def main():
    messages = collect()
    os.makedirs(os.path.dirname(TS_FILE), exist_ok=True)
    with open(TS_FILE, "w", encoding="utf-8") as f:
        f.write(ts_text(messages))
    print("%s: %d texts in %d contexts" % (os.path.relpath(TS_FILE, REPO), len(messages),
                                          len({c for c, _ in messages})))


if __name__ == "__main__":
    main()

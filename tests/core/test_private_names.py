"""No module of the package uses another module's private names.

Two kinds of use are found by scanning the source (no import needed, so the FreeCAD and
Qt modules are scanned too):

* imports: ``from nurbs_wb.x import _name`` or ``import nurbs_wb.x as m`` then ``m._name``
  in any other module;
* attributes: ``obj._name`` on anything but ``self``/``cls``, where ``_name`` is not
  defined in the module itself (as a function, class, class attribute or ``self._name``
  assignment) - i.e. reaching into an object of another module.

Run as a script to list the uses: ``/usr/bin/python3 tests/core/test_private_names.py``.
"""
import ast
import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PACKAGE = os.path.join(ROOT, "nurbs_wb")


def _private(name):
    return name.startswith("_") and not (name.startswith("__") and name.endswith("__"))


def _module_name(path):
    rel = os.path.relpath(path, ROOT)[:-3].replace(os.sep, ".")
    return rel[:-9] if rel.endswith(".__init__") else rel


def _own_names(tree):
    """Names the module defines itself: functions, classes, class attributes, attributes
    assigned on ``self``/``cls``, module globals."""
    own = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            own.add(node.name)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store) and \
                isinstance(node.value, ast.Name) and node.value.id in ("self", "cls"):
            own.add(node.attr)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            own.add(node.id)
        elif isinstance(node, ast.arg):
            own.add(node.arg)
    return own


def private_uses(path):
    """``[(line, text)]`` of the cross-module private uses in one file."""
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read(), path)
    here = _module_name(path)
    own = _own_names(tree)
    modules = {}                                 # local alias -> package module
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module and \
                node.module.startswith("nurbs_wb") and node.module != here:
            for a in node.names:
                if _private(a.name):
                    out.append((node.lineno, "from %s import %s" % (node.module, a.name)))
                else:
                    modules[a.asname or a.name] = "%s.%s" % (node.module, a.name)
        elif isinstance(node, ast.Import):
            for a in node.names:
                if a.name.startswith("nurbs_wb") and a.name != here:
                    modules[a.asname or a.name] = a.name
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and \
                node.func.id in ("getattr", "hasattr", "setattr") and len(node.args) >= 2 \
                and isinstance(node.args[1], ast.Constant) and \
                isinstance(node.args[1].value, str) and _private(node.args[1].value) and \
                not (isinstance(node.args[0], ast.Name) and node.args[0].id in ("self", "cls")) \
                and node.args[1].value not in own:
            out.append((node.lineno, "%s(%s, %r)" % (node.func.id, ast.unparse(node.args[0]),
                                                     node.args[1].value)))
        if not isinstance(node, ast.Attribute) or not _private(node.attr):
            continue
        base = node.value
        if isinstance(base, ast.Name) and base.id in ("self", "cls"):
            continue
        if isinstance(base, ast.Call) and isinstance(base.func, ast.Name) and \
                base.func.id == "super":
            continue
        if isinstance(base, ast.Name) and base.id in modules:
            out.append((node.lineno, "%s.%s (module %s)" % (base.id, node.attr,
                                                             modules[base.id])))
        elif node.attr not in own:
            out.append((node.lineno, "%s.%s" % (ast.unparse(base), node.attr)))
    return sorted(set(out))


def all_private_uses():
    found = []
    for folder, _, files in os.walk(PACKAGE):
        for name in sorted(files):
            if name.endswith(".py"):
                path = os.path.join(folder, name)
                found += [(os.path.relpath(path, ROOT), line, text)
                          for line, text in private_uses(path)]
    return sorted(found)


def test_no_cross_module_private_names():
    uses = all_private_uses()
    assert not uses, "cross-module private names:\n" + "\n".join(
        "%s:%d: %s" % u for u in uses)


def test_the_scan_finds_each_kind(tmp_path):
    """The scanner itself: a private import, a module attribute, a probe and an object
    attribute."""
    pkg = tmp_path / "nurbs_wb"
    pkg.mkdir()
    src = pkg / "probe.py"
    src.write_text("from nurbs_wb.core.knots import _check_counts\n"
                   "import nurbs_wb.core.spacing as sp\n"
                   "def f(source):\n"
                   "    sp._Native(source)\n"
                   "    hasattr(source, '_d1')\n"
                   "    return source._pts_t\n")
    global ROOT
    old, ROOT = ROOT, str(tmp_path)
    try:
        texts = [t for _, t in private_uses(str(src))]
    finally:
        ROOT = old
    assert len(texts) == 4 and any("_check_counts" in t for t in texts) and \
        any("_Native" in t for t in texts) and any("_pts_t" in t for t in texts) and \
        any("'_d1'" in t for t in texts)


if __name__ == "__main__":
    uses = all_private_uses()
    for u in uses:
        print("%s:%d: %s" % u)
    print("%d cross-module private uses" % len(uses))
    sys.exit(0)

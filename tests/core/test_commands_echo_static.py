"""The GUI makes workbench objects only through the Python console: no GUI module imports
or calls a ``make_*`` factory itself (they run as ``nurbs_wb.make_*(...)`` lines through
``nurbs_wb.gui.echo``, so macro recording replays every command; docs/design.md)."""
import ast
import os

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def direct_factory_uses(path):
    """``[(line, name)]``: imports of ``make_*`` names and calls of ``make_*`` functions
    not defined in the module itself."""
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read())
    own = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
    found = []
    for n in ast.walk(tree):
        if isinstance(n, ast.ImportFrom):
            found += [(n.lineno, a.name) for a in n.names if a.name.startswith("make_")]
        elif isinstance(n, ast.Call):
            f = n.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(f, ast.Attribute) \
                else ""
            if name.startswith("make_") and name not in own:
                found.append((n.lineno, name))
    return found


def test_gui_modules_make_objects_only_through_the_console():
    gui = os.path.join(REPO, "nurbs_wb", "gui")
    bad = {f: direct_factory_uses(os.path.join(gui, f)) for f in sorted(os.listdir(gui))
           if f.endswith(".py")}
    assert {f: v for f, v in bad.items() if v} == {}


def test_a_direct_call_is_found(tmp_path):
    module = tmp_path / "cmd.py"
    module.write_text("from nurbs_wb.features.blend_curve import make_blend_curve\n"
                      "def make_pair(e):\n    return make_blend_curve(e)\n"
                      "def run(e):\n    return make_pair(e), nurbs_wb.make_circle()\n")
    assert sorted(direct_factory_uses(str(module))) == [
        (1, "make_blend_curve"), (3, "make_blend_curve"), (5, "make_circle")]

"""nurbs_wb.core, nurbs_wb.io and the pure studies never import FreeCAD, Part or Qt."""
import os
import pkgutil
import subprocess

import nurbs_wb

FORBIDDEN = ("FreeCAD", "FreeCADGui", "Part", "PySide", "PySide2")


def _modules(package):
    path = os.path.join(nurbs_wb.PACKAGE_DIR, package)
    return ["nurbs_wb.%s.%s" % (package, m.name) for m in pkgutil.iter_modules([path])]


def test_core_and_io_import_without_freecad(python_exe):
    mods = _modules("core") + _modules("io")
    code = ("import sys; sys.path.insert(0, %r)\n" % nurbs_wb.ROOT_DIR
            + "".join("import %s\n" % m for m in mods)
            + "bad = [m for m in %r if m in sys.modules]\n" % (FORBIDDEN,)
            + "assert not bad, bad\n")
    env = dict(os.environ)
    env.pop("PYTHONPATH", None)
    res = subprocess.run([python_exe, "-c", code], capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr[-2000:]

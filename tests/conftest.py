"""Shared pytest set-up: the repository root is importable; ``python_exe`` is a plain
Python interpreter for tests that start a fresh one."""
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:
    sys.path.insert(0, ROOT)


def plain_python():
    """The Python interpreter running these tests, as a program that runs ``-c`` code.

    Under ``freecadcmd -t nurbs_wb.test_suite`` ``sys.executable`` is FreeCAD itself
    (``freecadcmd -c`` loads FreeCAD first, and FreeCAD 1.0 does not run scripts given
    to it); the interpreter of the same version in the installation's ``bin`` is used
    instead.
    """
    exe = sys.executable or ""
    if not os.path.basename(exe).lower().startswith("freecad"):
        return exe
    version = "python%d.%d" % sys.version_info[:2]
    for prefix in (sys.base_exec_prefix, sys.exec_prefix, "/usr"):
        for name in (version, "python3"):
            candidate = os.path.join(prefix, "bin", name)
            if os.access(candidate, os.X_OK):
                return candidate
    raise RuntimeError("no Python interpreter found beside %s" % exe)


@pytest.fixture
def python_exe():
    """Path of a plain Python interpreter (see :func:`plain_python`)."""
    return plain_python()

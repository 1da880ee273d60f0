"""NURBS Interpolation Workbench for FreeCAD.

Import-light: importing ``nurbs_wb`` loads neither FreeCAD nor numpy.  The
console API (``make_interpolated_curve`` and friends) is resolved lazily, so
``import nurbs_wb`` works from plain Python as well as inside FreeCAD.

Packages (dependencies point one way, gui -> features -> fc -> core; docs/design.md):

* ``core`` -- the numerical core, pure numpy/scipy.
* ``io`` -- pure readers/writers of point files and .bpt patches.
* ``fc`` -- the FreeCAD bridge: Part geometry, inputs from documents, OCC checks.
* ``features`` -- the parametric objects and their ``make_*`` factories.
* ``gui`` -- commands, task panels, view providers, the workbench set-up.
* ``studies`` -- the thesis's studies and the HTML report.
* ``demos`` -- the parts of the demo document.

Modules:

* ``api`` -- the console API facade (lazy imports).
* ``demo`` -- the main job of ``./run.sh demo``: the demo document and the report.
* ``deprecation`` -- old spellings that keep working for one release (renamed options,
  record fields and names), with a ``DeprecationWarning``.
* ``errors`` -- the exception family ``NurbsError`` (docs/design.md#errors).
* ``gui_test_suite`` -- FreeCAD GUI test entry (``freecad -t nurbs_wb.gui_test_suite``).
* ``test_suite`` -- FreeCAD headless test entry (``freecadcmd -t nurbs_wb.test_suite``).
"""
import os

__version__ = "0.1.0"

PACKAGE_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT_DIR = os.path.dirname(PACKAGE_DIR)
RESOURCES_DIR = os.path.join(ROOT_DIR, "resources")
ICONS_DIR = os.path.join(RESOURCES_DIR, "icons")
DATA_DIR = os.path.join(RESOURCES_DIR, "data")
TEAPOT_BPT = os.path.join(DATA_DIR, "utah_teapot.bpt")

from nurbs_wb.errors import (  # noqa: E402,F401  (re-exported; pure Python, cheap)
    NurbsError, InputError, MethodDomainError, SingularSystemError, FileFormatError)


def icon_path(name):
    """Absolute path of the SVG icon ``name`` (with or without extension)."""
    if not name.endswith(".svg"):
        name += ".svg"
    return os.path.join(ICONS_DIR, name)


def __getattr__(name):
    """The console API (``nurbs_wb.make_interpolated_curve`` etc.), resolved lazily from
    :mod:`nurbs_wb.api` so that ``import nurbs_wb`` stays free of FreeCAD and numpy."""
    if name.startswith("__"):
        raise AttributeError(name)
    import importlib
    api = importlib.import_module("nurbs_wb.api")
    if name in api.__all__:
        return getattr(api, name)
    raise AttributeError("module 'nurbs_wb' has no attribute %r" % name)

"""FreeCAD GUI test entry (``freecad -t nurbs_wb.gui_test_suite`` under Xvfb).

Discovers the ``unittest`` modules in ``tests/gui`` (``$NURBS_WB_GUI_TESTS``: another file
pattern, e.g. ``test_echo.py``, to run some of them).
"""
import os

import nurbs_wb


def load_tests(loader, tests, pattern):
    start = os.path.join(nurbs_wb.ROOT_DIR, "tests", "gui")
    return loader.discover(start_dir=start, top_level_dir=start,
                           pattern=os.environ.get("NURBS_WB_GUI_TESTS") or "test_*.py")

"""FreeCAD GUI test entry (``freecad -t nurbs_wb.gui_test_suite`` under Xvfb).

Discovers the ``unittest`` modules in ``tests/gui``.
"""
import os

import nurbs_wb


def load_tests(loader, tests, pattern):
    start = os.path.join(nurbs_wb.ROOT_DIR, "tests", "gui")
    return loader.discover(start_dir=start, pattern="test_*.py", top_level_dir=start)

"""FreeCAD test-runner entry (``freecadcmd -t nurbs_wb.test_suite``).

Runs the core and headless-FreeCAD pytest levels inside FreeCAD's own
interpreter, so the suite can be started from FreeCAD's Test framework too.
"""
import os
import unittest

import nurbs_wb


class PytestLevels(unittest.TestCase):
    """The pytest levels tests/core and tests/freecad must pass."""

    def test_core_and_freecad_levels(self):
        import sys
        import pytest
        root = nurbs_wb.ROOT_DIR
        codes = {}
        for level in ("core", "freecad"):
            # each level's test modules import helpers ``from conftest``: one pytest run per
            # level, the previous level's ``conftest`` module forgotten in between
            sys.modules.pop("conftest", None)
            codes[level] = int(pytest.main(["-q", "-p", "no:cacheprovider",
                                            os.path.join(root, "tests", level)]))
        sys.modules.pop("conftest", None)
        self.assertEqual(codes, {"core": 0, "freecad": 0},
                         "pytest levels failed (exit codes %s)" % codes)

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
        import pytest
        root = nurbs_wb.ROOT_DIR
        rc = pytest.main(["-q", "-p", "no:cacheprovider",
                          os.path.join(root, "tests", "core"),
                          os.path.join(root, "tests", "freecad")])
        self.assertEqual(int(rc), 0, "pytest levels failed (exit code %s)" % int(rc))

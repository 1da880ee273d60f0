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
        codes = {}
        for level in ("core", "freecad"):
            # one pytest run per level, as ``./run.sh test`` runs them: the levels have test
            # modules of the same name and each its own ``conftest`` helpers
            _forget_test_modules(os.path.join(root, "tests"))
            codes[level] = int(pytest.main(["-q", "-p", "no:cacheprovider",
                                            os.path.join(root, "tests", level)]))
        _forget_test_modules(os.path.join(root, "tests"))
        self.assertEqual(codes, {"core": 0, "freecad": 0},
                         "pytest levels failed (exit codes %s)" % codes)


def _forget_test_modules(folder):
    """Remove the modules imported from ``folder`` (test modules, ``conftest``) from
    ``sys.modules``, so that the next pytest run imports its own."""
    import sys
    folder = os.path.abspath(folder) + os.sep
    for name, module in list(sys.modules.items()):
        path = getattr(module, "__file__", None) or ""
        if os.path.abspath(path).startswith(folder):
            del sys.modules[name]

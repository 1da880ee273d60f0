"""Core tests: pure numpy/scipy.  FreeCAD must never be imported by the core.

When the core level runs on its own (as ``./run.sh test-core`` does), every test
also checks that nothing imported FreeCAD; ``test_core_purity.py`` checks the
core modules in a fresh interpreter regardless.
"""
import sys

import pytest

_FREECAD_AT_START = "FreeCAD" in sys.modules


@pytest.fixture(autouse=True)
def _no_freecad():
    yield
    if not _FREECAD_AT_START and "FreeCAD" not in sys.modules:
        return
    if not _FREECAD_AT_START:
        pytest.fail("a core test (or the core) imported FreeCAD")

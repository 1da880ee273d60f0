"""Core tests: pure numpy/scipy.  FreeCAD must never be imported here."""
import sys

import pytest


@pytest.fixture(autouse=True)
def _no_freecad():
    yield
    assert "FreeCAD" not in sys.modules, "a core test (or the core) imported FreeCAD"

"""Headless FreeCAD tests (pytest under FreeCAD's Python).

Sets an isolated ``FREECAD_USER_HOME`` *before* FreeCAD is imported, so no
user's settings or Mod folder are touched, and puts FreeCAD's library folder on
``sys.path`` (Debian: /usr/lib/freecad-python3/lib, or $FREECAD_LIB).
"""
import os
import sys
import tempfile

import pytest

_HOME = os.environ.get("NURBS_WB_TEST_HOME") or tempfile.mkdtemp(prefix="nurbswb-fchome-")
os.environ["FREECAD_USER_HOME"] = _HOME
for _lib in filter(None, [os.environ.get("FREECAD_LIB"), "/usr/lib/freecad-python3/lib",
                          "/usr/lib/freecad/lib"]):
    if os.path.isdir(_lib) and _lib not in sys.path:
        sys.path.append(_lib)

FreeCAD = pytest.importorskip("FreeCAD")
import Part  # noqa: E402,F401


@pytest.fixture
def doc():
    """A fresh document, closed after the test."""
    d = FreeCAD.newDocument("NurbsWBTest")
    try:
        yield d
    finally:
        try:
            FreeCAD.closeDocument(d.Name)
        except Exception:  # already closed by the test (e.g. save/reopen)
            pass


@pytest.fixture
def reopen(tmp_path):
    """``reopen(doc) -> doc2``: save ``doc`` to a temp file, close it, open it again."""
    opened = []

    def _reopen(d):
        path = str(tmp_path / ("%s.FCStd" % d.Name))
        d.saveAs(path)
        name = d.Name
        FreeCAD.closeDocument(name)
        d2 = FreeCAD.openDocument(path)
        opened.append(d2.Name)
        return d2

    yield _reopen
    for name in opened:
        try:
            FreeCAD.closeDocument(name)
        except Exception:
            pass


def assert_valid(obj):
    """Fail with the object's state and status message unless it recomputed cleanly."""
    assert obj.isValid(), "%s invalid: State=%s %s" % (
        obj.Name, obj.State, getattr(obj, "getStatusString", lambda: "")())

"""Headless FreeCAD tests (pytest under FreeCAD's Python).

Sets an isolated ``FREECAD_USER_HOME`` *before* FreeCAD is imported, so no
user's settings or Mod folder are touched, and puts FreeCAD's library folder on
``sys.path`` (Debian: /usr/lib/freecad-python3/lib, or $FREECAD_LIB).
"""
import contextlib
import os
import sys
import tempfile

import pytest

_HOME = os.environ.get("NURBS_WB_TEST_HOME")
if not _HOME:
    # as ``run.sh`` does: the workbench installed in the user's Mod folder (FreeCAD 1.0: the
    # XDG one), so documents restore its proxies like a user's FreeCAD (FreeCAD refuses to
    # import a proxy module from outside its Mod folders while a document is restored)
    _HOME = tempfile.mkdtemp(prefix="nurbswb-fchome-")
    _REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    for _mod in ("Mod", os.path.join(".local", "share", "FreeCAD", "Mod")):
        os.makedirs(os.path.join(_HOME, _mod))
        os.symlink(_REPO, os.path.join(_HOME, _mod, "NurbsWB"))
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


@pytest.fixture
def reopen_recompute(reopen):
    """``reopen_recompute(doc, *objects) -> [restored objects]``: reopen ``doc``, recompute
    the restored copies of ``objects`` (touched) and check that they are valid."""
    def _again(d, *objects):
        names = [o.Name for o in objects]
        d2 = reopen(d)
        again = [d2.getObject(n) for n in names]
        for o in again:
            o.touch()
        d2.recompute()
        for o in again:
            assert_valid(o)
        return again
    return _again


def assert_valid(obj):
    """Fail with the object's state and status message unless it recomputed cleanly."""
    assert obj.isValid(), "%s invalid: State=%s %s" % (
        obj.Name, obj.State, getattr(obj, "getStatusString", lambda: "")())


def part_feature(doc, name, shape):
    """A ``Part::Feature`` holding ``shape``, recomputed."""
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = shape
    doc.recompute()
    return obj


@contextlib.contextmanager
def reopened(doc, path):
    """Save ``doc`` as ``path``, close it and open it again: yields the reopened document,
    closed afterwards (a new document takes the old name, for the ``doc`` fixture)."""
    doc.saveAs(str(path))
    name = doc.Name
    FreeCAD.closeDocument(name)
    doc2 = FreeCAD.openDocument(str(path))
    try:
        yield doc2
    finally:
        FreeCAD.closeDocument(doc2.Name)
        FreeCAD.newDocument(name)

"""Headless FreeCAD: a user error in a recompute (nurbs_wb.features.user_errors).

The object is left invalid with the plain message, FreeCAD's output shows
``Label: message`` without a traceback (checked in a separate ``freecadcmd``, whose
console prints what the Report view would show), the traceback limit is restored, and a
programming error keeps its traceback.
"""
import os
import shutil
import subprocess
import sys
import textwrap

import pytest

import FreeCAD

from conftest import assert_valid
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.features import user_errors
from nurbs_wb.features.interpolated_curve import make_interpolated_curve

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
GOOD = [(0, 0, 0), (1, 0, 0), (2, 1, 0), (3, 0, 0)]
DUPLICATE = [(1, 0, 0), (1, 0, 0), (1, 0, 0), (1, 0, 0)]       # all the same point


def _curve(doc, label="My curve"):
    obj = make_interpolated_curve(points=GOOD, doc=doc)
    obj.Label = label
    return obj


def test_a_user_error_leaves_the_object_invalid_with_the_plain_message(doc):
    obj = _curve(doc)
    had_limit = hasattr(sys, "tracebacklimit")
    obj.TypedPoints = [FreeCAD.Vector(*p) for p in DUPLICATE]
    doc.recompute()
    assert not obj.isValid()
    message = obj.getStatusString()
    assert "coincide" in message and "Traceback" not in message
    assert hasattr(sys, "tracebacklimit") == had_limit     # restored after the report
    obj.TypedPoints = [FreeCAD.Vector(*p) for p in GOOD]
    doc.recompute()
    assert_valid(obj)


def test_the_error_type_prints_as_the_label_and_restores_the_limit():
    cls = user_errors.user_error_type("Curve")
    assert issubclass(cls, NurbsError)
    saved = getattr(sys, "tracebacklimit", None)
    sys.tracebacklimit = 7
    try:
        err = cls("points 2 and 3 coincide")
        assert str(cls) == "Curve" and sys.tracebacklimit == 0
        assert str(err) == "points 2 and 3 coincide"
        del err
        assert sys.tracebacklimit == 7
    finally:
        if saved is None:
            del sys.tracebacklimit
        else:
            sys.tracebacklimit = saved


def test_raise_user_error_keeps_the_message_and_drops_the_context(doc):
    obj = doc.addObject("App::FeaturePython", "Thing")
    obj.Label = "Thing one"
    with pytest.raises(NurbsError) as info:
        try:
            raise InputError("too few points: 1; give at least 2")
        except InputError as exc:
            user_errors.raise_user_error(obj, exc)
    assert str(info.value) == "too few points: 1; give at least 2"
    assert info.value.__suppress_context__


SCRIPT = textwrap.dedent("""
    import sys
    sys.path.insert(0, %(root)r)
    import FreeCAD
    from nurbs_wb.features.interpolated_curve import make_interpolated_curve
    doc = FreeCAD.newDocument()
    obj = make_interpolated_curve(points=%(good)r, doc=doc)
    obj.Label = "My curve"
    obj.TypedPoints = [FreeCAD.Vector(*p) for p in %(bad)r]
    doc.recompute()
    obj.touch()
    doc.recompute()
    print("STATE", obj.isValid(), hasattr(sys, "tracebacklimit"))
    class Buggy:
        def execute(self, o):
            raise RuntimeError("a programming error")
    bug = doc.addObject("App::FeaturePython", "Bug")
    Buggy.__module__ = "__main__"
    bug.Proxy = Buggy()
    doc.recompute()
""")


@pytest.mark.skipif(shutil.which("freecadcmd") is None, reason="freecadcmd not installed")
def test_freecad_reports_one_line_without_a_traceback(tmp_path):
    script = tmp_path / "bad_input.py"
    script.write_text(SCRIPT % {"root": ROOT, "good": GOOD, "bad": DUPLICATE})
    env = dict(os.environ, FREECAD_USER_HOME=str(tmp_path))
    out = subprocess.run(["freecadcmd", "-c", "exec(open(%r).read())" % str(script)],
                         capture_output=True, text=True, env=env, timeout=120)
    text = out.stdout + out.stderr
    assert "STATE False False" in text, text
    lines = [ln.strip() for ln in text.splitlines() if "coincide" in ln]
    assert lines and all(ln.startswith("My curve: all 4 points") for ln in lines), text
    # the user error printed no traceback; the programming error kept its own
    before_bug = text.split("a programming error")[0]
    assert "Traceback" not in before_bug.split("STATE")[0], text
    assert "Traceback" in text and "RuntimeError" in text, text

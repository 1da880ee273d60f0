"""GUI part of ``bench_objects.py``: the curve task panel's preview, measured in FreeCAD's GUI.

Run by ``bench_objects.py`` as ``xvfb-run -a freecad benchmarks/gui_preview.py`` (point counts in
``NURBS_WB_PREVIEW_SIZES``, default ``1000,100000``); prints one line per size and quits.
For each size: the time of the edit itself (the keystroke path: set the property, ask for a
preview), the time until the preview has been recomputed and shown (the view updated), and
the number of recomputes a burst of ten edits costs.
"""
import os
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)


def settle(preview, app, timeout=120.0):
    end = time.monotonic() + timeout
    while (preview.wanted or preview.running) and time.monotonic() < end:
        app.processEvents()
    app.processEvents()


def measure(n):
    import numpy as np
    import FreeCAD
    import FreeCADGui
    from PySide import QtGui
    import nurbs_wb as nw
    from nurbs_wb.features import deferred
    from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
    app = QtGui.QApplication.instance()
    doc = FreeCAD.newDocument("preview%d" % n)
    t = np.linspace(0, 20 * np.pi, n)
    P = np.c_[np.cos(t) * (1 + 0.1 * t), np.sin(t) * (1 + 0.1 * t), 0.05 * t]
    obj = nw.make_interpolated_curve(points=[FreeCAD.Vector(*p) for p in P], doc=doc)
    deferred.run_pending(doc)
    FreeCADGui.updateGui()
    panel = CurveTaskPanel(obj)
    builds = {"n": 0}
    original = obj.Proxy.build

    def counted(o):
        builds["n"] += 1
        return original(o)
    obj.Proxy.build = counted
    edits, previews = [], []
    for i in range(4):
        value = ("CL", "W1")[i % 2]
        t0 = time.perf_counter()
        panel.set_property("Parameterisation", value)
        t1 = time.perf_counter()
        settle(panel.preview, app)
        FreeCADGui.updateGui()
        t2 = time.perf_counter()
        edits.append(t1 - t0)
        previews.append(t2 - t0)
        deferred.run_pending(doc)
    builds["n"] = 0
    for i in range(10):                      # a burst of edits, as fast as a user can type
        panel.set_property("Parameterisation", ("Cent", "CL")[i % 2])
        app.processEvents()
    settle(panel.preview, app)
    burst = builds["n"]
    panel.reject()
    FreeCAD.closeDocument(doc.Name)
    print("PREVIEW %d points: edit %.3f ms, preview shown after %.1f ms, a burst of 10 edits "
          "rebuilt %d time(s)" % (n, 1e3 * min(edits), 1e3 * min(previews), burst), flush=True)


def main():
    sizes = [int(s) for s in os.environ.get("NURBS_WB_PREVIEW_SIZES", "1000,100000").split(",")]
    try:
        for n in sizes:
            measure(n)
    except Exception as exc:         # report, never hang the benchmark
        print("PREVIEW failed: %s" % exc, flush=True)
    import FreeCADGui
    FreeCADGui.getMainWindow().close()
    os._exit(0)


main()

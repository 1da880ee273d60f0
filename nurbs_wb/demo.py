"""The main job: build the showcase document and the study reports from embedded data.

Run by ``./run.sh demo`` (headless FreeCAD).  Writes ``<out>/demo.FCStd`` and
``<out>/report/index.html``, reopens the document and checks that every object is
valid, and prints what it built and where.
"""
import argparse
import importlib
import os
import sys
import time

# Demo parts in the order they appear in the document.
DEMO_PARTS = (
    "nurbs_wb.demos.foundation",
    "nurbs_wb.demos.curves",
    "nurbs_wb.demos.joins",
    "nurbs_wb.demos.spacing",
    "nurbs_wb.demos.quality",
    "nurbs_wb.demos.surfaces",
    "nurbs_wb.demos.curve_surfaces",
    "nurbs_wb.demos.fill",
    "nurbs_wb.demos.teaching",
)


def _import_freecad():
    try:
        import FreeCAD  # noqa: F401
    except ImportError:
        lib = os.environ.get("FREECAD_LIB") or "/usr/lib/freecad-python3/lib"
        sys.path.append(lib)
    import FreeCAD
    return FreeCAD


def save_screenshots(doc_path, shots_dir):
    """Photograph the saved demo document with FreeCAD's GUI under Xvfb (if available)."""
    import shutil
    import subprocess
    if not (shutil.which("xvfb-run") and shutil.which("freecad")):
        print("[demo] screenshots skipped: xvfb-run or freecad not found")
        return False
    env = dict(os.environ, NURBS_WB_DEMO_DOC=doc_path, NURBS_WB_SHOTS_DIR=shots_dir,
               QTWEBENGINE_DISABLE_SANDBOX="1")
    t0 = time.time()
    res = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "freecad", "-t",
                          "nurbs_wb.gui.demo_views"], env=env, capture_output=True, text=True,
                         timeout=600)
    index = os.path.join(shots_dir, "screens.txt")
    ok = res.returncode == 0 and os.path.isfile(index)
    if ok:
        with open(index, encoding="utf-8") as fh:
            n = sum(1 for line in fh if line.strip())
        print("[demo] screenshots: %d views in %s (%.1f s)" % (n, shots_dir, time.time() - t0))
    else:
        tail = (res.stdout + res.stderr).strip().splitlines()[-8:]
        print("[demo] screenshots FAILED (rc %d):\n    %s" % (res.returncode, "\n    ".join(tail)))
    return ok


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--no-report", action="store_true", help="skip the study report")
    parser.add_argument("--no-screenshots", action="store_true",
                        help="skip the GUI step that photographs the demo document")
    args = parser.parse_args(argv)
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    FreeCAD = _import_freecad()
    print("[demo] FreeCAD %s, user folder %s" % (".".join(FreeCAD.Version()[:3]),
                                                  FreeCAD.getUserAppDataDir()))
    doc = FreeCAD.newDocument("NurbsDemo")
    failures = []
    for name in DEMO_PARTS:
        t0 = time.time()
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            print("[demo] %s: not available" % name)
            continue
        try:
            lines = module.build(doc, out)
        except Exception as exc:  # report and go on: one broken part must not hide the rest
            failures.append(name)
            print("[demo] %s FAILED: %s: %s" % (name, type(exc).__name__, exc))
            continue
        print("[demo] %s (%.1f s)" % (name.rsplit(".", 1)[-1], time.time() - t0))
        for line in lines:
            print("    " + line)
    doc.recompute()
    invalid = [o.Name for o in doc.Objects if not o.isValid()]
    path = os.path.join(out, "demo.FCStd")
    doc.saveAs(path)
    FreeCAD.closeDocument(doc.Name)
    doc2 = FreeCAD.openDocument(path)
    doc2.recompute()
    invalid_after = [o.Name for o in doc2.Objects if not o.isValid()]
    n_objects = len(doc2.Objects)
    FreeCAD.closeDocument(doc2.Name)
    print("[demo] wrote %s: %d objects, %d invalid before save, %d invalid after reopen"
          % (path, n_objects, len(invalid), len(invalid_after)))
    if invalid or invalid_after:
        print("[demo] invalid objects: %s" % sorted(set(invalid + invalid_after)))
        failures.append("invalid objects")
    if not args.no_report and not args.no_screenshots:
        save_screenshots(path, os.path.join(out, "report", "screens"))
    if not args.no_report:
        try:
            report = importlib.import_module("nurbs_wb.studies.report")
        except ModuleNotFoundError as exc:
            print("[demo] report generator not available: %s" % exc)
        else:
            t0 = time.time()
            sections = report.write_report(os.path.join(out, "report"))
            print("[demo] report: %s (%.1f s)" % (sections.path, time.time() - t0))
            for sec in sections:
                print("    %-32s %s" % (sec["module"].rsplit(".", 1)[-1],
                                        sec["status"] if sec["status"] != "ok" else sec["title"]))
            broken = [s["module"] for s in sections if s["status"] != "ok"]
            if broken:
                failures.append("report sections " + ", ".join(broken))
    if failures:
        print("[demo] FAILED parts: %s" % ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

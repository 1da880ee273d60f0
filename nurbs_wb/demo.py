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
    "nurbs_wb.demos.spacing",
    "nurbs_wb.demos.quality",
    "nurbs_wb.demos.surfaces",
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


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out", help="output folder (default: out)")
    parser.add_argument("--no-report", action="store_true", help="skip the study report")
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
    if not args.no_report:
        try:
            report = importlib.import_module("nurbs_wb.studies.report")
        except ModuleNotFoundError as exc:
            print("[demo] report generator not available: %s" % exc)
        else:
            t0 = time.time()
            index = report.write_report(os.path.join(out, "report"))
            print("[demo] report: %s (%.1f s)" % (index, time.time() - t0))
    if failures:
        print("[demo] FAILED parts: %s" % ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

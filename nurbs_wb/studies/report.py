"""Report generator: collects ``report_section(out_dir)`` of every study into one HTML page.

``write_report(out_dir)`` writes ``out_dir/index.html`` (plots next to it) and returns the
list of sections with their status; a study that fails to import or run is listed in the
page as "not available: <error>" instead of stopping the report.

Run ``/usr/bin/python3 -m nurbs_wb.studies.report --out out/report``.
"""
import argparse
import html
import importlib
import os
import sys
import time
import traceback

#: Study modules whose ``report_section(out_dir)`` goes into the report, in page order.
STUDY_MODULES = (
    "nurbs_wb.studies.chapter4",
    "nurbs_wb.studies.chapter5",
    "nurbs_wb.studies.chapter6",
    "nurbs_wb.studies.chapter7",
    "nurbs_wb.studies.fill_neighbours",
    "nurbs_wb.studies.closed_invariance",
    "nurbs_wb.studies.blend_comparison",
    "nurbs_wb.studies.section_surfaces",
    "nurbs_wb.studies.network_surfaces",
    "nurbs_wb.studies.course_demos",
    "nurbs_wb.studies.screenshots",
)

_PAGE = """<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>NURBS Interpolation Workbench: study report</title>
<style>body{{font-family:sans-serif;max-width:1300px;margin:auto}}
table{{border-collapse:collapse;font-size:12px}} td,th{{padding:2px 6px}}
.na{{color:#a00}}</style></head><body>
<h1>NURBS Interpolation Workbench: study report</h1>
<p>Generated {date}. Sections: {summary}.</p>
<ul>{toc}</ul>
{body}
</body></html>
"""


class ReportSections(list):
    """The section entries; ``.path`` (also ``os.fspath(result)`` and ``str(result)``) is
    the written page, so callers that expect ``write_report(...) -> path`` keep working."""

    path = None

    def __fspath__(self):
        return self.path

    def __str__(self):
        return str(self.path)


def _section(module_name, out_dir):
    """``{"module", "status", "title", "html", "error"}`` for one study module."""
    entry = {"module": module_name, "status": "ok", "title": module_name, "html": "",
             "error": None}
    try:
        import matplotlib
        matplotlib.use("Agg")
        mod = importlib.import_module(module_name)
        sec = mod.report_section(out_dir)
        entry["title"] = sec.get("title", module_name)
        entry["html"] = sec.get("html", "")
    except Exception as exc:  # a broken or missing study must not stop the report
        entry["status"] = "not available"
        entry["error"] = "%s: %s" % (type(exc).__name__, exc)
        entry["traceback"] = traceback.format_exc()
    return entry


def write_report(out_dir="out/report", modules=None):
    """Write ``out_dir/index.html``.

    Returns a :class:`ReportSections` list of ``{"module", "status" ("ok" or "not
    available"), "title", "html", "error"}``; its ``.path`` is the page's path.
    """
    out_dir = os.path.abspath(out_dir)
    os.makedirs(out_dir, exist_ok=True)
    sections = [_section(m, out_dir) for m in (modules or STUDY_MODULES)]
    toc, body = [], []
    for i, s in enumerate(sections):
        anchor = "sec%d" % i
        toc.append("<li><a href='#%s'>%s</a>%s</li>" % (
            anchor, html.escape(s["title"]),
            "" if s["status"] == "ok" else " <span class='na'>(not available)</span>"))
        body.append("<h2 id='%s'>%s</h2>" % (anchor, html.escape(s["title"])))
        if s["status"] == "ok":
            body.append(s["html"])
        else:
            body.append("<p class='na'>not available: %s</p>" % html.escape(s["error"]))
    ok = sum(s["status"] == "ok" for s in sections)
    page = _PAGE.format(date=time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
                        summary="%d of %d available" % (ok, len(sections)),
                        toc="".join(toc), body="\n".join(body))
    path = os.path.join(out_dir, "index.html")
    with open(path, "w", encoding="utf-8") as f:
        f.write(page)
    result = ReportSections(sections)
    result.path = path
    return result


def main(argv=None):
    ap = argparse.ArgumentParser(description="Write the HTML study report")
    ap.add_argument("--out", default="out/report", help="output folder")
    args = ap.parse_args(argv)
    sections = write_report(args.out)
    for s in sections:
        print("%-34s %s%s" % (s["module"], s["status"],
                              "" if s["status"] == "ok" else ": " + s["error"]))
    print("wrote", os.path.join(os.path.abspath(args.out), "index.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main())

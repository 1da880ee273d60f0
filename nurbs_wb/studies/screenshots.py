"""Report section: screenshots of the demo document (made by ``nurbs_wb.gui.demo_views``).

The demo saves them under ``<report>/screens`` with a ``screens.txt`` index of
``file<TAB>caption`` lines; without a GUI run the section says so.
"""
import html
import os


def report_section(out_dir):
    index = os.path.join(out_dir, "screens", "screens.txt")
    if not os.path.isfile(index):
        return {"title": "Screenshots of the demo document",
                "html": "<p>No screenshots: the demo's GUI step (FreeCAD under xvfb-run) "
                        "did not run.</p>"}
    parts = []
    with open(index, encoding="utf-8") as fh:
        for line in fh:
            if "\t" not in line:
                continue
            name, caption = line.rstrip("\n").split("\t", 1)
            parts.append("<figure style='display:inline-block;margin:6px'>"
                         "<img src='screens/%s' width='450'><figcaption>%s</figcaption></figure>"
                         % (html.escape(name), html.escape(caption)))
    return {"title": "Screenshots of the demo document", "html": "\n".join(parts)}

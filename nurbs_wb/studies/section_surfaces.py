"""Section surfaces side by side with FreeCAD's Loft and Surface Sections
(docs/methods.md#study-section-surfaces).

The same sections (Part edges) go to our skinning (:func:`nurbs_wb.core.skinning.skin_sections`
through :mod:`nurbs_wb.fc.curve_inputs`), to ``Part.makeLoft`` (ruled=False; closed across
where the case is) and, for single-edge sections, to ``Surface::Sections`` (the Surface
workbench's *Sections*, OCC ``GeomFill_NSections``).  Measured on every result with OCC:

* **section deviation**: the largest distance from 60 points per section edge
  (``Edge.discretize``) to their projection on the result's surface, relative to the size
  of the sections;
* **poles** of the result's B-spline surface (u x v);
* **time**: the median of 5 builds from the Part edges to the face, in ms.

Run ``/usr/bin/python3 -m nurbs_wb.studies.section_surfaces`` (needs FreeCAD).
"""
import sys

import numpy as np

from nurbs_wb.studies import surface_cases as cases
from nurbs_wb.studies.comparison import html_table, markdown_table, timed
from nurbs_wb.studies.freecad_env import ensure_freecad

REPEATS = 5


def _fc():
    ensure_freecad()
    import Part
    return Part


def case_edges():
    """``{case name: (list of Part edges, closed across)}``."""
    Part = _fc()
    from nurbs_wb.core.conics import arc_curve, circle_curve
    from nurbs_wb.fc.convert import curve_to_part

    def edges(curves):
        return [curve_to_part(c).toShape() for c in curves]
    rng = np.random.default_rng(7)
    hull = []
    for k in range(6):
        x = 2.0 * k
        n = 7 + k % 3
        t = np.linspace(0, 1, n)
        beam = 1.0 + 0.6 * np.sin(np.pi * k / 5)
        hull.append(cases.curve_through(np.stack([np.full(n, x) + 0.05 * rng.random(n),
                                           beam * np.sin(np.pi * t - np.pi / 2),
                                           -beam * 0.8 * np.cos(np.pi * t - np.pi / 2) ** 1.5
                                           + 0.1 * k], axis=1)))
    torus = [circle_curve((3 * np.cos(a), 3 * np.sin(a), 0.3 * np.sin(2 * a)),
                          1 + 0.2 * np.cos(3 * a), normal=(-np.sin(a), np.cos(a), 0))
             for a in np.linspace(0, 2 * np.pi, 9)[:-1]]
    return {
        "wing: 5 closed NACA 2412 profiles": (edges(cases.wing_sections(5)), False),
        "wing: 12 closed profiles": (edges(cases.wing_sections(12)), False),
        "hull-like: 6 open free-form sections": (edges(hull), False),
        "4 circles (rational)": (edges([circle_curve((0, 0, z), r) for z, r in
                                        ((0, 2), (1, 1.5), (2.5, 2.2), (3, 1))]), False),
        "arcs of 90..210 deg (rational, weights differ)":
            (edges([arc_curve((0, 0, z), 1 + 0.2 * z, 0, 90 + 40 * z) for z in range(4)]),
             False),
        "ring: 8 circles, closed across": (edges(torus), True),
    }


def ours(edges, closed, **options):
    """Our section surface from Part edges -> Part face."""
    from nurbs_wb.core.skinning import skin_sections
    from nurbs_wb.fc.curve_inputs import edge_curve
    from nurbs_wb.fc.surface_shapes import surface_face
    surface, record = skin_sections([edge_curve(e) for e in edges], closed=closed, **options)
    return surface_face(surface)[1]


def loft(edges, closed):
    Part = _fc()
    return Part.makeLoft([Part.Wire(e) for e in edges], False, False, closed).Faces[0]


def surface_sections(edges, closed):
    """``Surface::Sections`` on the same edges (a document object; None if unavailable)."""
    import FreeCAD
    try:
        import Surface  # noqa: F401  (registers the Surface workbench's document objects)
    except ImportError:
        return None
    doc = FreeCAD.newDocument("SectionsStudy")
    try:
        if "Surface::Sections" not in doc.supportedTypes():
            return None
        objs = []
        for k, e in enumerate(edges):
            o = doc.addObject("Part::Feature", "S%d" % k)
            o.Shape = e
            objs.append(o)
        sec = doc.addObject("Surface::Sections", "Sections")
        sec.NSections = [(o, "Edge1") for o in objs]
        doc.recompute()
        if not sec.isValid() or sec.Shape.isNull():
            raise RuntimeError("Surface Sections failed")
        return sec.Shape.Faces[0].copy()
    finally:
        FreeCAD.closeDocument(doc.Name)


def _measure(face, edges, size):
    from nurbs_wb.fc.curve_checks import curve_deviations
    s = face.Surface
    dev = curve_deviations(s, edges)
    poles = "%d x %d" % (s.NbUPoles, s.NbVPoles) if hasattr(s, "NbUPoles") else "-"
    return float(dev.max() / size), poles


def comparison_rows():
    """One row per (case, method): section deviation (relative), poles, time (ms)."""
    _fc()
    from nurbs_wb.fc.curve_checks import size_of
    rows = []
    for name, (edges, closed) in case_edges().items():
        size = size_of(edges)
        methods = [("ours W1 + FO", lambda: ours(edges, closed)),
                   ("ours CL, unconstrained",
                    lambda: ours(edges, closed, parameterisation="CL", constrained=False)),
                   ("Part Loft", lambda: loft(edges, closed))]
        if not closed:
            methods.append(("Surface Sections", lambda: surface_sections(edges, closed)))
        for label, build in methods:
            try:
                face, ms = timed(build, REPEATS)
                if face is None:
                    rows.append(dict(case=name, method=label, error="not available"))
                    continue
                dev, poles = _measure(face, edges, size)
                rows.append(dict(case=name, method=label, deviation=dev, poles=poles, ms=ms,
                                 error=""))
            except Exception as exc:
                rows.append(dict(case=name, method=label, error=str(exc)[:120]))
    return rows


HEADER = ("case", "method", "section deviation (rel.)", "poles", "time (ms)")


def _cells(r):
    if r["error"]:
        return [r["case"], r["method"], "failed: " + r["error"], "", ""]
    return [r["case"], r["method"], "%.2e" % r["deviation"], r["poles"], "%.2f" % r["ms"]]


def format_rows(rows):
    return markdown_table(HEADER, [_cells(r) for r in rows])


def report_section(out_dir):
    html = ("<p>Section surfaces (docs/methods.md#study-section-surfaces): the same section "
            "edges to our skinning, Part Loft and Surface Sections; deviation = OCC projection "
            "of 60 points per section.</p>" + html_table(HEADER, [_cells(r) for r in
                                                                 comparison_rows()]))
    return {"title": "Section surfaces vs Part Loft and Surface Sections", "html": html}


def main(argv=None):
    print("Section surfaces vs Part Loft and Surface Sections (same section edges)")
    print(format_rows(comparison_rows()))
    return 0


if __name__ == "__main__":
    sys.exit(main())

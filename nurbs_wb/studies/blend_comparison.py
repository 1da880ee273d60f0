"""Blend curves compared: ours, the Curves workbench's and FreeCAD's own (docs/methods.md#blend).

On the same pairs of edges (line, arc, B-spline; the blend leaves the first edge's last
vertex and enters the second's first vertex) and for G1, G2 and G3 at both ends, each tool
builds its blend:

* ours: :func:`nurbs_wb.core.blend.blend_curve` with the FO, Own and MinVariation speeds;
* the Curves workbench (a checkout given by ``--curves-wb`` or ``$CURVESWB``, else a
  ``CurvesWB`` folder next to the repository or in FreeCAD's Mod folders):
  ``blend_curve.BlendCurve`` with ``auto_scale()``, and with ``minimize_curvature()``;
* FreeCAD's Surface ``BlendCurve`` (FreeCAD 0.21 and later; reported absent before), with
  its default sizes.

Every result is judged the same way, on its Part edge: the continuity reached at both joins
(:func:`nurbs_wb.fc.joins.join_record`, tolerance 1e-9), the curvature variation
``int (dkappa/ds)^2 ds`` (:func:`nurbs_wb.core.quality.curvature_variation`), the arc length
and the construction time (median of 5 runs, milliseconds).  The Curves workbench is used
only here, as a comparison, never by the workbench itself.

Run ``/usr/bin/python3 -m nurbs_wb.studies.blend_comparison [--curves-wb PATH] [--json]``.
"""
import argparse
import glob
import json
import math
import os
import sys

REPEATS = 5
CONTINUITIES = ((1, 1), (2, 2), (3, 3))
OURS = ("FO", "Own", "MinVariation")


# -- the edges ----------------------------------------------------------------------------

def case_edges():
    """``{name: (first edge, second edge)}`` (Part edges)."""
    import FreeCAD
    import Part
    V = FreeCAD.Vector

    def spline(points):
        c = Part.BSplineCurve()
        c.interpolate([V(*p) for p in points])
        return c.toShape()

    def arc(centre, radius, a0, a1):
        """Arc of the circle about ``centre`` from angle ``a0`` to ``a1`` (either way)."""
        c = V(*centre)
        at = [c + V(radius * math.cos(a), radius * math.sin(a), 0) for a in
              (a0, 0.5 * (a0 + a1), a1)]
        return Part.Edge(Part.Arc(*at))
    line_a = Part.makeLine(V(-10, -4, 0), V(0, 0, 0))
    line_b = Part.makeLine(V(12, 6, 1), V(22, 4, 1))
    arc_a = arc((0, -8, 0), 8, math.pi / 2 + 0.9, math.pi / 2)   # ends at (0, 0, 0) along +x
    arc_b = arc((14, 12, 1), 6, -math.pi / 2, 0.3)               # starts at (14, 6, 1) along +x
    spline_a = spline([(-20, 5, 0), (-14, 1, 1), (-7, 2, 0), (0, 0, 0)])
    spline_b = spline([(12, 6, 2), (16, 9, 3), (21, 8, 5), (26, 12, 5)])
    return {"line-line": (line_a, line_b), "arc-arc": (arc_a, arc_b),
            "spline-spline": (spline_a, spline_b), "line-arc": (line_a, arc_b),
            "arc-spline": (arc_a, spline_b)}


# -- the tools ----------------------------------------------------------------------------

def ours(method):
    """Our blend with ``method`` speeds: ``f(e0, e1, k) -> Part curve``."""
    def build(e0, e1, k):
        from nurbs_wb.core.blend import blend_curve
        from nurbs_wb.features.blend_curve import blend_ends
        from nurbs_wb.fc.convert import curve_to_part
        start, end = blend_ends(e0, e1, "Last", "First")
        return curve_to_part(blend_curve(start, end, continuity=k, magnitudes=method)[0])
    return build


def curves_wb_folder(given=None):
    """The Curves workbench checkout to compare with, or None."""
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
    candidates = [given, os.environ.get("CURVESWB")]
    for pattern in ("CurvesWB", "*/CurvesWB", "*/*/CurvesWB"):
        candidates += sorted(glob.glob(os.path.join(os.path.dirname(repo), pattern)))
    candidates += [os.path.join(os.path.expanduser("~"), d, "Mod", "CurvesWB")
                   for d in (".FreeCAD", os.path.join(".local", "share", "FreeCAD"))]
    for c in candidates:
        if c and os.path.isfile(os.path.join(c, "freecad", "Curves", "blend_curve.py")):
            return os.path.abspath(c)
    return None


def curves_wb_module(folder):
    """``freecad.Curves.blend_curve`` of the checkout ``folder`` (no bytecode written)."""
    sys.dont_write_bytecode = True
    if folder not in sys.path:
        sys.path.insert(0, folder)
    from nurbs_wb.studies.freecad_env import ensure_freecad
    ensure_freecad()                     # (FreeCAD 1.0 sets up its own ``freecad`` package)
    import freecad
    path = os.path.join(folder, "freecad")
    if path not in list(freecad.__path__):
        freecad.__path__.append(path)
    from freecad.Curves import blend_curve
    return blend_curve


def curves_wb(module, minimise):
    """The Curves workbench's blend (``auto_scale``, optionally ``minimize_curvature``)."""
    def build(e0, e1, k):
        a = module.PointOnEdge(e0, e0.LastParameter, k[0])
        b = module.PointOnEdge(e1, e1.FirstParameter, k[1])
        bc = module.BlendCurve(a, b)
        bc.auto_scale()
        if minimise:
            bc.minimize_curvature()
        bc.perform()
        return bc.curve
    return build


def freecad_blend_available():
    """True when FreeCAD has its own Surface BlendCurve (0.21 and later)."""
    try:
        import Surface
    except ImportError:
        return False
    return hasattr(Surface, "BlendCurve") and hasattr(Surface, "BlendPoint")


def freecad_blend(e0, e1, k):
    """FreeCAD's Surface BlendCurve feature (``Surface::FeatureBlendCurve``, as the Surface
    workbench's command makes it) from the two edge ends, default sizes."""
    import FreeCAD
    doc = FreeCAD.newDocument("BlendComparison")
    try:
        a, b = doc.addObject("Part::Feature", "A"), doc.addObject("Part::Feature", "B")
        a.Shape, b.Shape = e0, e1
        bc = doc.addObject("Surface::FeatureBlendCurve", "Blend")
        bc.StartEdge, bc.EndEdge = (a, ["Edge1"]), (b, ["Edge1"])
        bc.StartParameter, bc.EndParameter = 1.0, 0.0      # normalised along each edge
        bc.StartContinuity, bc.EndContinuity = k
        doc.recompute()
        if not bc.isValid() or bc.Shape.isNull():
            raise RuntimeError(bc.getStatusString() or "no shape")
        return bc.Shape.Edges[0].Curve.copy()
    finally:
        FreeCAD.closeDocument(doc.Name)


def tools(curves_folder=None):
    """``([(name, build or None, note)])``: every tool of the comparison."""
    out = [("ours %s" % m, ours(m), "") for m in OURS]
    folder = curves_wb_folder(curves_folder)
    if folder is None:
        out += [("CurvesWB auto_scale", None, "no Curves workbench checkout found"),
                ("CurvesWB minimize_curvature", None, "no Curves workbench checkout found")]
    else:
        try:
            module = curves_wb_module(folder)
        except Exception as exc:          # an incompatible checkout: reported, not fatal
            module, note = None, "Curves workbench import failed: %s" % exc
        if module is not None:
            out += [("CurvesWB auto_scale", curves_wb(module, False), ""),
                    ("CurvesWB minimize_curvature", curves_wb(module, True), "")]
        else:
            out += [("CurvesWB auto_scale", None, note),
                    ("CurvesWB minimize_curvature", None, note)]
    import FreeCAD
    version = ".".join(FreeCAD.Version()[:3])
    if freecad_blend_available():
        out.append(("FreeCAD Surface BlendCurve", freecad_blend, "FreeCAD %s" % version))
    else:
        out.append(("FreeCAD Surface BlendCurve", None,
                    "absent in FreeCAD %s (added in 0.21)" % version))
    return out


# -- the measures -------------------------------------------------------------------------

def measure(curve, e0, e1, seconds):
    """``{continuity, start, end, variation, length, ms}`` of one blend curve."""
    from nurbs_wb.fc.convert import curve_from_part
    from nurbs_wb.fc.joins import join_record
    from nurbs_wb.core.quality import curvature_variation
    edge = curve.toShape()
    joins = [join_record(edge, False, e0, order=3), join_record(edge, True, e1, order=3)]
    order = [_order(j.continuity) for j in joins]
    return {"continuity": "G%d/G%d" % tuple(order) if min(order) >= 0 else "none",
            "start": joins[0].text(), "end": joins[1].text(),
            "variation": curvature_variation(curve_from_part(curve)),
            "length": edge.Length, "ms": 1e3 * seconds}


def _order(name):
    return int(name[1]) if name.startswith("G") else -1


def run_case(build, e0, e1, k, repeats=REPEATS):
    """Build ``repeats`` times, measure the last: the measures, or ``{"error": text}``."""
    from nurbs_wb.studies.comparison import timed
    try:
        curve, ms = timed(lambda: build(e0, e1, k), repeats)
        return measure(curve, e0, e1, ms / 1e3)
    except Exception as exc:             # a tool that fails on a case is a result too
        return {"error": "%s: %s" % (type(exc).__name__, exc)}


def table(curves_folder=None, continuities=CONTINUITIES, repeats=REPEATS):
    """``{"tools": {name: note}, "rows": [{case, asked, tool, ...measures}]}``."""
    edges = case_edges()
    found = tools(curves_folder)
    rows = []
    for case, (e0, e1) in edges.items():
        for k in continuities:
            for name, build, note in found:
                if build is None:
                    continue
                rows.append(dict(case=case, asked="G%d/G%d" % k, tool=name,
                                 **run_case(build, e0, e1, k, repeats)))
    return {"tools": {name: note for name, _b, note in found}, "rows": rows}


def format_table(result):
    """The comparison as text lines."""
    lines = ["tools: " + "; ".join("%s%s" % (n, " (%s)" % note if note else "")
                                   for n, note in result["tools"].items())]
    lines.append("%-14s %-6s %-28s %-10s %12s %10s %9s" % (
        "edges", "asked", "tool", "reached", "int(k')^2ds", "length", "ms"))
    for r in result["rows"]:
        if "error" in r:
            lines.append("%-14s %-6s %-28s %s" % (r["case"], r["asked"], r["tool"],
                                                  r["error"][:60]))
            continue
        lines.append("%-14s %-6s %-28s %-10s %12.5g %10.5g %9.2f" % (
            r["case"], r["asked"], r["tool"], r["continuity"], r["variation"], r["length"],
            r["ms"]))
    return lines


HEADER = ["edges", "asked", "tool", "reached", "int (dk/ds)^2 ds", "length", "ms"]


def report_section(out_dir):
    """The comparison table for the HTML report (3 runs per construction)."""
    from nurbs_wb.studies.comparison import html_table
    result = table(repeats=3)
    rows = [[r["case"], r["asked"], r["tool"]] + ([r["error"], "", "", ""] if "error" in r
                                                   else [r["continuity"], "%.5g" % r["variation"],
                                                         "%.5g" % r["length"], "%.2f" % r["ms"]])
            for r in result["rows"]]
    tools = "; ".join("%s%s" % (n, " (%s)" % note if note else "")
                      for n, note in result["tools"].items())
    html = ("<p>Blend curves between the same edge ends (docs/methods.md#blend), judged alike "
            "on their Part edges: continuity reached (1e-9), curvature variation, length, "
            "construction time. Tools: %s.</p>" % tools + html_table(HEADER, rows))
    return {"title": "Blend curves compared", "html": html}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--curves-wb", help="a Curves workbench checkout to compare with")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("--repeats", type=int, default=REPEATS)
    args = parser.parse_args(argv)
    from nurbs_wb.studies.freecad_env import ensure_freecad
    ensure_freecad()
    result = table(args.curves_wb, repeats=args.repeats)
    if args.json:
        print(json.dumps(result, indent=1))
    else:
        print("\n".join(format_table(result)))


if __name__ == "__main__":
    main()

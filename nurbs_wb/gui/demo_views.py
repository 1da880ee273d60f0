"""Screenshots of the demo document for the report (run by ``./run.sh demo`` under Xvfb).

FreeCAD's GUI only exits by itself when it runs a test module, so this job is
written as one: ``freecad -t nurbs_wb.gui.demo_views`` opens ``$NURBS_WB_DEMO_DOC``
and saves one PNG per view into ``$NURBS_WB_SHOTS_DIR`` (``screens.txt`` lists
them with their captions, for the report); then it saves the document again with its
results shown, so that it does not open with every object hidden.
"""
import os
import unittest

# (file name, caption, view, object names or group names; a group shows its members)
VIEWS = (
    ("curves.png", "Interpolated curves through a sketch and a CSV file, several methods",
     "top", ("SketchCurve", "FileCurve", "ClosedCurve")),
    ("joins.png", "The same closed curve from rotated and reversed points (three overlaid), "
     "a G2 join to an arc and a G3/G2 blend, with curvature combs", "top", ("JoinsDemo",)),
    ("spacing.png", "A Cornu spiral resampled by every spacing method (thesis Ch. 5)",
     "top", ("SpacingDemo",)),
    ("comb.png", "Curvature comb on a W1 + FO interpolant", "top", ("CurvatureComb",)),
    ("surfaces.png", "Surfaces with each twist method side by side (zero, Adini, Bessel, "
     "improved)", "iso", ("Surfaces_TwistMethods",)),
    ("surface_rows.png", "Surface through four sketches used as rows", "iso",
     ("Surface_FromSketches",)),
    ("section_surface.png", "Section surface through five wing profiles (a solid)", "iso",
     ("SectionSurfaceDemo",)),
    ("network_surface.png", "Network surface through a car-hood-like curve network", "iso",
     ("NetworkSurfaceDemo",)),
    ("fill.png", "N-sided G1 fills (N = 3, 5, 7)", "iso", ("NSidedFillDemo",)),
    ("fill_neighbours.png", "A multi-span fill of a 5-sided hole in a sphere, G1 to the "
     "sphere (great-circle sides kept to 1e-10)", (0.3, 0.5, -0.2), ("FillNeighbourDemo",)),
    ("fill_gaussian.png", "Gaussian curvature of that fill (the sphere: 0.01)",
     (0.3, 0.5, -0.2), ("FillGaussianMap",)),
    ("fill_zebra.png", "Zebra stripes on the fill and the sphere around it: continuous "
     "across the G1 boundary, kinked across it where curvature jumps",
     (0.3, 0.5, -0.2), ("FillZebra",)),
    ("twist_deviation.png", "Deviation from the true torus of the four twist methods' "
     "surfaces (zero, Adini, Bessel, improved, left to right; one colour range)", "top",
     ("Surfaces_TwistDeviation",)),
) + tuple(
    ("twist_deviation_%s.png" % m, "Deviation from the true torus: %s twists (the same "
     "colour range for the four methods)" % m, "top", ("TwistDeviation_%s" % m,))
    for m in ("zero", "adini", "bessel", "improved")) + (
    ("teapot.png", "The Utah teapot: 32 Bezier patches", "iso", ("Teapot",)),
    ("conics.png", "Conics from one quadratic rational segment (w = 0, 0.5, 1, 2)", "top",
     ("Conic_line", "Conic_ellipse", "Conic_parabola", "Conic_hyperbola")),
    ("circle.png", "The course report's exact NURBS circle", "top", ("ReportCircle",)),
    ("control_polygon.png", "Bezier and B-spline on the same control points", "top",
     ("PolygonBezier", "PolygonBSpline")),
)


def _matching(doc, keys):
    """Objects named (or name-prefixed) by ``keys``; groups bring their members."""
    found = []
    for obj in doc.Objects:
        if any(obj.Name == k or (obj.Name.startswith(k) and obj.Name[len(k):].isdigit())
               for k in keys) or obj.Name in keys:
            found.append(obj)
    out = []
    for obj in found:
        out.append(obj)
        out.extend(getattr(obj, "Group", []) or [])
        # a comb is drawn on its source: show the source too
        src = getattr(obj, "Source", None)
        if isinstance(src, tuple) and src:
            src = src[0]
        if hasattr(src, "ViewObject"):
            out.append(src)
    return out


def _is_input(obj):
    """True if another (non-group) object uses ``obj`` as its input."""
    return any(not u.isDerivedFrom("App::DocumentObjectGroup") for u in obj.InList)


def _show_only(doc, shown):
    """Make ``shown`` the only visible objects of ``doc``."""
    shown = {o.Name for o in shown}
    for o in doc.Objects:
        if o.ViewObject is not None:
            o.ViewObject.Visibility = o.Name in shown


def save_views(doc, view, shots):
    """One screenshot per entry of ``VIEWS`` found in ``doc``; returns the lines
    ``file<TAB>caption``."""
    from PySide import QtGui
    lines = []
    for name, caption, direction, keys in VIEWS:
        objs = _matching(doc, keys)
        if not objs:
            continue
        _show_only(doc, objs)
        QtGui.QApplication.processEvents()
        if isinstance(direction, tuple):
            view.setViewDirection(direction)
        else:
            view.viewTop() if direction == "top" else view.viewIsometric()
        view.fitAll()
        QtGui.QApplication.processEvents()
        view.saveImage(os.path.join(shots, name), 900, 600, "White")
        lines.append("%s\t%s" % (name, caption))
    return lines


class DemoViews(unittest.TestCase):

    def test_save_demo_views(self):
        import FreeCAD
        import FreeCADGui
        path = os.environ.get("NURBS_WB_DEMO_DOC")
        shots = os.environ.get("NURBS_WB_SHOTS_DIR")
        if not path or not shots:
            self.skipTest("NURBS_WB_DEMO_DOC / NURBS_WB_SHOTS_DIR not set")
        os.makedirs(shots, exist_ok=True)
        FreeCADGui.activateWorkbench("NurbsWorkbench")
        doc = FreeCAD.openDocument(path)
        gdoc = FreeCADGui.getDocument(doc.Name)
        view = gdoc.ActiveView
        try:
            lines = save_views(doc, view, shots)
            # a document saved headless has no view data (everything opens hidden): save it
            # once more with the results shown and their inputs hidden, as FreeCAD does
            for o in doc.Objects:
                if o.ViewObject is not None:
                    o.ViewObject.Visibility = not _is_input(o)
            view.viewIsometric()
            view.fitAll()
            doc.save()
        finally:
            FreeCAD.closeDocument(doc.Name)
        with open(os.path.join(shots, "screens.txt"), "w", encoding="utf-8") as fh:
            fh.write("\n".join(lines) + "\n")
        self.assertTrue(lines, "no demo object found to show")


if __name__ == "__main__":
    unittest.main()

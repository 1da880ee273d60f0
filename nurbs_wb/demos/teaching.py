"""Teaching demo: the Utah teapot (one call), the report's conics, its exact circle, a
control-polygon curve with the de Casteljau construction and a least-squares curve.

``build(doc, out_dir)`` creates the objects in ``doc``, checks that each recomputed, and --
only when the GUI is up -- saves screenshots into ``out_dir``.  Returns printable lines.
"""
import os

import numpy as np

#: (file name, object names to show) of the screenshots taken when the GUI is up
SHOTS = (("teaching_teapot.png", ("Teapot",)),
         ("teaching_conics.png", ("Conic_line", "Conic_ellipse", "Conic_parabola",
                                  "Conic_hyperbola")),
         ("teaching_circle.png", ("ReportCircle",)))


def _check(obj):
    if not obj.isValid():
        raise RuntimeError("%s did not recompute: %s" % (obj.Label, obj.State))
    return obj


def build(doc, out_dir):
    import FreeCAD
    from nurbs_wb.core import conics
    from nurbs_wb.features.approximated_curve import make_approximated_curve
    from nurbs_wb.features.bezier_patches import make_teapot
    from nurbs_wb.features.control_polygon_curve import make_control_polygon_curve
    from nurbs_wb.features.nurbs_curve import make_report_circle, make_report_conics

    lines = []
    group = doc.addObject("App::DocumentObjectGroup", "Fundamentals")
    teapot = _check(make_teapot(doc=doc))
    group.addObject(teapot)
    bb = teapot.Shape.BoundBox
    lines.append("Utah teapot: %d Bezier faces in %d shells, area %.6f, box (%g %g %g)-(%g %g %g)"
                 % (len(teapot.Shape.Faces), teapot.NumberOfShells, teapot.Shape.Area,
                    bb.XMin, bb.YMin, bb.ZMin, bb.XMax, bb.YMax, bb.ZMax))
    lines.append("  %d shared patch edges: max C0 gap %.3g, max G1 angle %.3g deg; "
                 "%d collapsed edges" % (teapot.SharedEdges, teapot.MaxC0Gap,
                                         teapot.MaxG1AngleDeg, teapot.CollapsedEdges))
    colours = {"line": (0.3, 0.3, 0.3), "ellipse": (0.9, 0.3, 0.1), "parabola": (0.1, 0.6, 0.2),
               "hyperbola": (0.1, 0.3, 0.9)}
    for k in make_report_conics(doc=doc):
        _check(k)
        group.addObject(k)
        if FreeCAD.GuiUp and k.ViewObject is not None:
            k.ViewObject.LineColor = colours.get(k.ConicType, (0, 0, 0))
            k.ViewObject.LineWidth = 3.0
        lines.append("Conic w=%-4g -> %s" % (k.Weight, k.ConicType))
    circle = _check(make_report_circle(doc=doc))
    group.addObject(circle)
    if FreeCAD.GuiUp and circle.ViewObject is not None:
        circle.ViewObject.LineColor = (0.1, 0.3, 0.9)
        circle.ViewObject.LineWidth = 3.0
    pts = np.array([[v.x, v.y, v.z] for v in circle.Shape.Edges[0].discretize(400)])
    err = np.max(np.abs(np.linalg.norm(pts - conics.REPORT_CIRCLE_CENTRE, axis=1) - 1.0))
    lines.append("Report circle (7 poles, degree 2): length %.12f (2 pi = %.12f), max radius "
                 "error %.2e" % (circle.Shape.Length, 2 * np.pi, err))
    poly = [(3, 4, 0), (5, 3, 0), (7, 2, 0), (4, -5, 0), (-3, 3, 0), (1, 1, 0)]
    for kind in ("Bezier", "BSpline"):
        c = _check(make_control_polygon_curve(poly, curve_type=kind, degree=3,
                                              show_de_casteljau=True, t=0.5, doc=doc,
                                              name="Polygon" + kind))
        group.addObject(c)
        lines.append("Control-polygon curve %-7s: %s" % (kind, c.Note))
    s = np.linspace(0, 2 * np.pi, 40)
    data = np.column_stack([np.cos(s) * (2 + 0.3 * np.sin(4 * s)), np.sin(s) * 2, 0 * s])
    a = _check(make_approximated_curve(data, n_poles=12, degree=3, parameterisation="CL",
                                       doc=doc))
    group.addObject(a)
    lines.append("Least-squares curve: " + a.Summary)
    doc.recompute()
    if FreeCAD.GuiUp:
        lines.extend(_screenshots(doc, out_dir))
    return lines


def _screenshots(doc, out_dir):
    """Isolate each subject, fit the view, save a PNG; restore visibility afterwards."""
    import FreeCADGui
    os.makedirs(out_dir, exist_ok=True)
    out = []
    gdoc = FreeCADGui.getDocument(doc.Name)
    if gdoc is None:
        return ["screenshots skipped: no GUI document"]
    visible = {o.Name: gdoc.getObject(o.Name).Visibility for o in doc.Objects
               if gdoc.getObject(o.Name) is not None}
    try:
        view = gdoc.activeView()
        for fname, names in SHOTS:
            for o in doc.Objects:
                vo = gdoc.getObject(o.Name)
                if vo is not None and hasattr(vo, "Visibility"):
                    vo.Visibility = o.Name in names
            if fname == "teaching_teapot.png":
                view.viewIsometric()
            else:
                view.viewTop()
            view.fitAll()
            FreeCADGui.updateGui()
            path = os.path.join(out_dir, fname)
            view.saveImage(path, 800, 600, "White")
            out.append("screenshot %s" % path)
    except Exception as exc:  # a screenshot failing must not lose the demo objects
        out.append("screenshots failed: %s" % exc)
    finally:
        for name, vis in visible.items():
            vo = gdoc.getObject(name)
            if vo is not None:
                vo.Visibility = vis
    return out

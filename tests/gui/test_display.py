"""GUI: what the objects show -- a surface's control net drawn on top of the surface and
switched on and off, teaching constructions that are display-only (the Shape is the curve
alone), *Show data parameters* for every curve object counted from 1, and *Analyse curve*
on any edge (lines, arcs, conics) with a message for anything else.  Screenshots in
out/screenshots/display_*.png."""
import math
import os

import numpy as np

import FreeCAD
import FreeCADGui
import Part

import guihelpers
from nurbs_wb.gui import command_base

V = FreeCAD.Vector
NET_RGB = (0.85, 0.3, 0.1)        # the control net's colour (vp_base.PolesAndPointsViewProvider)


def bulge_grid(n=6):
    """A dome: its poles lie above the surface, so seen from below the surface is in front
    of the whole net."""
    xs = np.linspace(-10, 10, n)
    return np.array([[(x, y, 6.0 - 0.05 * (x * x + y * y)) for y in xs] for x in xs])


def net_pixels(path, rgb=NET_RGB, tol=0.12):
    """Number of pixels of the net's colour in a PNG screenshot."""
    from PySide import QtGui
    img = QtGui.QImage(path)
    want = [int(255 * c) for c in rgb]
    count = 0
    for y in range(0, img.height(), 2):
        for x in range(0, img.width(), 2):
            c = QtGui.QColor(img.pixel(x, y))
            if all(abs(v - w) <= 255 * tol for v, w in zip((c.red(), c.green(), c.blue()),
                                                            want)):
                count += 1
    return count


class DisplayGui(guihelpers.GuiTestCase):

    document_name = "DisplayGui"

    def _shot(self, name, direction):
        view = FreeCADGui.ActiveDocument.ActiveView
        getattr(view, direction)()
        view.fitAll()
        guihelpers.process_events()
        path = os.path.join(guihelpers.out_dir("screenshots"), name)
        view.saveImage(path, 400, 300, "White")
        return path

    def test_surface_control_net_is_drawn_on_top_and_switches(self):
        from nurbs_wb.features.interpolated_surface import make_interpolated_surface
        obj = make_interpolated_surface(grid=bulge_grid(), doc=self.doc, constrained=False)
        self.doc.recompute()
        vobj = obj.ViewObject
        vobj.ShowDataPoints = False
        vobj.ShowControlNet = False
        off = net_pixels(self._shot("display_net_off.png", "viewBottom"))
        vobj.ShowControlNet = True
        below = net_pixels(self._shot("display_net_from_below.png", "viewBottom"))
        above = net_pixels(self._shot("display_net_from_above.png", "viewTop"))
        self.assertLess(off, 20)                        # switched off: nothing of it
        self.assertGreater(above, 200)
        # from below the dome hides every interior line of a depth-tested net (about 2/3 of
        # it); drawn on top, the net looks the same from both sides
        self.assertGreater(below, 0.8 * above, (below, above))
        vobj.ShowControlNet = False
        self.assertEqual(vobj.Proxy.poles_switch.whichChild.getValue(), -1)

    def test_section_and_network_nets_are_drawn_on_top_and_switch(self):
        from pivy import coin
        from nurbs_wb.features.network_surface import make_network_surface
        from nurbs_wb.features.section_surface import make_section_surface
        from test_curve_surface_commands import CurveSurfaceGui, circle_sketch
        sections = [circle_sketch(self.doc, "C%d" % k, z, r)
                    for k, (z, r) in enumerate(((0, 2.0), (1.5, 2.4), (3.0, 2.1)))]
        self.doc.recompute()
        u, v = CurveSurfaceGui._network(self)
        for obj in (make_section_surface(sections, doc=self.doc),
                    make_network_surface(u, v_curves=v, doc=self.doc)):
            self.doc.recompute()
            self.assertTrue(obj.isValid(), obj.getStatusString())
            vobj, vp = obj.ViewObject, obj.ViewObject.Proxy
            on_top = [vobj.RootNode.getChild(i) for i in range(vobj.RootNode.getNumChildren())
                      if isinstance(vobj.RootNode.getChild(i), coin.SoAnnotation)]
            self.assertTrue(any(a.findChild(vp.poles_switch) >= 0 for a in on_top), obj.Label)
            self.assertGreater(vp.poles_coords.point.getNum(), 8)
            vobj.ShowControlNet = True
            self.assertNotEqual(vp.poles_switch.whichChild.getValue(), -1)
            vobj.ShowControlNet = False
            self.assertEqual(vp.poles_switch.whichChild.getValue(), -1)

    def test_teaching_construction_is_display_only(self):
        FreeCADGui.runCommand("NurbsWB_ControlPolygonCurve")       # de Casteljau shown
        guihelpers.process_events()
        obj = [o for o in self.doc.Objects if o.Name.startswith("ControlPolygonCurve")][-1]
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(obj.ShowDeCasteljau)
        self.assertEqual(len(obj.Shape.Edges), 1)                  # the curve alone
        self.assertIsInstance(obj.Shape.Edges[0].Curve, Part.BezierCurve)
        vp = obj.ViewObject.Proxy
        n = len(obj.ConstructionPoints)
        self.assertGreater(n, 6)
        self.assertEqual(vp.construction_coords.point.getNum(), n)
        self.assertEqual(vp.point_coords.point.getNum(), 1)        # C(t)
        self.assertEqual(vp.construction_switch.whichChild.getValue(), 0)
        self._shot("display_de_casteljau.png", "viewTop")
        obj.ShowDeCasteljau, obj.ShowPolygon = False, True
        self.doc.recompute()
        self.assertEqual(len(obj.Shape.Edges), 1)
        self.assertEqual(vp.construction_coords.point.getNum(), len(obj.Points))
        self.assertEqual(vp.point_coords.point.getNum(), 0)
        obj.ShowPolygon = False
        self.doc.recompute()
        self.assertEqual(vp.construction_coords.point.getNum(), 0)
        obj.ViewObject.Visibility = False
        self.assertEqual(vp.construction_switch.whichChild.getValue(), -1)

    def test_show_data_parameters_for_every_curve_object(self):
        import nurbs_wb
        from nurbs_wb.gui.curve_commands import COMMANDS
        pts = [V(10 * math.cos(a), 10 * math.sin(a), 0) for a in np.linspace(0, 2.5, 9)]
        objs = [nurbs_wb.make_interpolated_curve(points=pts, doc=self.doc),
                nurbs_wb.make_approximated_curve(pts, doc=self.doc, n_poles=5),
                nurbs_wb.make_circle(doc=self.doc),
                nurbs_wb.make_control_polygon_curve(pts[:5], doc=self.doc)]
        arc = self.doc.addObject("Part::Feature", "Arc")
        arc.Shape = Part.Edge(Part.Circle(V(0, 0, 0), V(0, 0, 1), 10), 0.0, 2.5)
        objs.append(arc)
        objs.append(nurbs_wb.make_resampled_curve((arc, "Edge1"), doc=self.doc, count=7))
        self.doc.recompute()
        show = COMMANDS["NurbsWB_ShowParameters"]
        for obj in objs:
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(obj)
            self.assertTrue(show.IsActive())
            (dlg,) = show.Activated()
            table = dlg.table
            rows = table.rowCount()
            self.assertGreaterEqual(rows, 2, obj.Label)
            self.assertEqual([table.verticalHeaderItem(i).text() for i in range(rows)],
                             [str(i + 1) for i in range(rows)])       # counted from 1
            self.assertEqual(table.horizontalHeaderItem(0).text(), "s_k")
            s = [float(table.item(i, 0).text()) for i in range(rows)]
            self.assertEqual(s[0], 0.0, obj.Label)
            self.assertAlmostEqual(s[-1], 1.0, places=12, msg=obj.Label)
            self.assertTrue(all(b > a for a, b in zip(s, s[1:])), obj.Label)
            if "DataParameters" in obj.PropertiesList:
                self.assertEqual(rows, len(obj.DataParameters), obj.Label)
                p = obj.DataPoints[1] if "DataPoints" in obj.PropertiesList else obj.Points[1]
                self.assertAlmostEqual(float(table.item(1, 1).text()), p.x, places=6)
            dlg.close()
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        FreeCADGui.Selection.clearSelection()
        FreeCADGui.Selection.addSelection(box)
        before = len(command_base.OPEN_DIALOGS)
        self.assertEqual(show.Activated(), [])
        guihelpers.process_events()
        self.assertIn("12 edges", command_base.OPEN_DIALOGS[before].text())

    def test_analyse_curve_on_any_edge_and_a_message_otherwise(self):
        from nurbs_wb.gui.analysis_panel import AnalysisPanel
        edges = {"Line": Part.LineSegment(V(0, 0, 0), V(10, 3, 0)).toShape(),
                 "Arc": Part.Edge(Part.Circle(V(0, 0, 0), V(0, 0, 1), 8.0), 0.2, 2.4),
                 "Ellipse": Part.Edge(Part.Ellipse(V(0, 0, 0), 20, 10), 0.0, 2.5)}
        for name, edge in edges.items():
            obj = self.doc.addObject("Part::Feature", name)
            obj.Shape = edge
            self.doc.recompute()
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(obj, "Edge1")
            FreeCADGui.runCommand("NurbsWB_AnalyseCurve")
            guihelpers.process_events()
            self.assertTrue(FreeCADGui.Control.activeDialog(), name)
            panel = AnalysisPanel.last_instance
            self.assertIsNotNone(panel.result, panel.text.toPlainText())
            self.assertNotIn("Cannot analyse", panel.text.toPlainText())
            kappa = np.abs(panel.result.curvature.kappa_curve)
            if name == "Arc":                              # exact: 1/r everywhere
                self.assertTrue(np.allclose(kappa, 1 / 8.0, rtol=1e-9), kappa.max())
            if name == "Line":
                self.assertLess(kappa.max(), 1e-12)
            if name == "Ellipse":                          # exact: a/b^2 at t = 0, b/a^2 least
                self.assertAlmostEqual(kappa.max(), 20.0 / 10.0 ** 2, places=9)
                self.assertGreaterEqual(kappa.min(), 10.0 / 20.0 ** 2 * (1 - 1e-9))
                self.assertLess(kappa.min(), 10.0 / 20.0 ** 2 * 1.01)
            guihelpers.save_panel_screenshot(panel.form, "display_analyse_%s.png" % name.lower())
            panel.reject()
            guihelpers.process_events()
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        for pick, expect in (((box, "Face1"), "cannot be used here"), ((box,), "12 edges")):
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(*pick)
            before = len(command_base.OPEN_DIALOGS)
            FreeCADGui.runCommand("NurbsWB_AnalyseCurve")
            guihelpers.process_events()
            self.assertFalse(FreeCADGui.Control.activeDialog(), pick)
            self.assertGreater(len(command_base.OPEN_DIALOGS), before, pick)
            self.assertIn(expect, command_base.OPEN_DIALOGS[-1].text())

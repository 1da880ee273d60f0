"""GUI: every task panel as a new user meets it -- it fits the Combo View's default width
(264 px: fields and OK/Cancel visible, no overflow, everything below reachable by scrolling;
screenshots in out/screenshots/panel_*.png, the whole scrolled content in panel_*_full.png),
every choice it offers can be completed there, options that do not apply are disabled, the
default methods never strand a valid selection (the W0RP fallback, docs/methods.md
#decision-w-fallback; Strict refuses with the panel open) and Cancel leaves nothing behind."""
import math
import os
import tempfile

import FreeCAD
import FreeCADGui
import Part

import guihelpers
from test_curve_commands import point_sketch
from test_fit_commands import wiggly_edge
from test_fill_commands import boundary
from test_surface_commands import row_sketch

V = FreeCAD.Vector
WIDTH = 264
#: gentle planar data: every curve method (W2a included) is in its domain
GENTLE = [(40 * math.cos(math.radians(a)), 30 * math.sin(math.radians(a)))
          for a in (0.0, 12.0, 22.0, 35.0, 44.0, 58.0, 70.0)]
HAIRPIN = ((0, 0), (10, 0), (5, 1))


#: every task panel of the workbench -> the test that opens it at 264 px (a new panel fails
#: test_every_task_panel_is_checked until it is added here with its test)
CHECKED_PANELS = {
    "CurveTaskPanel": "test_curve_panel_fits_and_every_choice_completes",
    "SurfaceTaskPanel": "test_surface_panel_fits_and_every_choice_completes",
    "SectionSurfaceTaskPanel": "test_section_and_network_panels_fit_and_every_choice_completes",
    "NetworkSurfaceTaskPanel": "test_section_and_network_panels_fit_and_every_choice_completes",
    "FillTaskPanel": "test_fill_with_neighbour_faces_fits_and_every_scheme_completes",
    "AnalysisTaskPanel": "test_face_analysis_panel_fits_and_every_choice_completes",
    "ResampleTaskPanel": "test_resample_panel_fits_and_every_choice_completes",
    "BlendTaskPanel": "test_blend_panel_fits_and_every_choice_completes",
    "AnalysisPanel": "test_analysis_panel_fits_and_every_reference_completes",
    "FitTaskPanel": "test_fit_and_fair_panels_fit_and_every_choice_completes",
    "FairTaskPanel": "test_fit_and_fair_panels_fit_and_every_choice_completes",
}
#: panels that landed without a 264 px test yet (named so that any other new panel fails)
NOT_CHECKED_YET = set()


def commands(module):
    import importlib
    return importlib.import_module("nurbs_wb.gui." + module).COMMANDS


class TaskPanelsGui(guihelpers.GuiTestCase):

    document_name = "TaskPanels"

    # -- opening each panel as the toolbar does ----------------------------------------
    def run_command(self, module, name, select=(), options=None, ask_file=None):
        """Select ``select`` (objects or (object, sub)), run the command; returns its panel
        (None if it opened none)."""
        FreeCADGui.Selection.clearSelection()
        for item in select:
            if isinstance(item, tuple):
                FreeCADGui.Selection.addSelection(*item)
            else:
                FreeCADGui.Selection.addSelection(item)
        cmd = commands(module)[name]
        saved = dict(cmd.__dict__)
        if options is not None:
            cmd.options = options
        if ask_file is not None:
            cmd.ask_file = ask_file
        try:
            self.assertTrue(cmd.IsActive(), name)
            FreeCADGui.runCommand(name)
            guihelpers.process_events()
        finally:
            for key in ("options", "ask_file"):
                if key in saved:
                    setattr(cmd, key, saved[key])
                elif key in cmd.__dict__:
                    delattr(cmd, key)
        panel = getattr(cmd, "last_panel", None)
        if panel is None and FreeCADGui.Control.activeDialog():
            from nurbs_wb.gui.analysis_panel import AnalysisPanel
            panel = AnalysisPanel.last_instance
        return panel

    def curve_panel(self, pts=GENTLE, **kw):
        sk = point_sketch(self.doc, pts, "Points")
        return self.run_command("curve_commands", "NurbsWB_InterpolateCurve", [sk], **kw)

    def surface_panel(self, **kw):
        rows = [row_sketch(self.doc, z, "Row%d" % i) for i, z in enumerate((0.0, 1.0, 2.0, 3.5))]
        self.doc.recompute()
        return self.run_command("surface_commands", "NurbsWB_InterpolateSurface", rows, **kw)

    def grid_file_panel(self):
        path = os.path.join(tempfile.mkdtemp(), "grid.csv")
        with open(path, "w") as f:
            for r in range(4):
                for c in range(5):
                    f.write("%g,%g,%g\n" % (c, r, 0.1 * (c - 2) ** 2 + 0.05 * r * c))
                f.write("\n")
        return self.run_command("surface_commands", "NurbsWB_InterpolateSurface",
                                ask_file=lambda: path)

    def section_panel(self):
        """Gently varying circles: every method across them is in its domain."""
        from test_curve_surface_commands import circle_sketch
        sections = [circle_sketch(self.doc, "C%d" % k, z, r, 5.0 * k)
                    for k, (z, r) in enumerate(((0, 2.0), (1.5, 2.1), (3.0, 2.3), (4.5, 2.6)))]
        self.doc.recompute()
        return self.run_command("surface_commands", "NurbsWB_SectionSurface", sections)

    def network_panel(self):
        from test_curve_surface_commands import CurveSurfaceGui
        u, v = CurveSurfaceGui._network(self)
        return self.run_command("surface_commands", "NurbsWB_NetworkSurface", u + v)

    def fill_panel(self):
        src = boundary(self.doc)
        return self.run_command("fill_commands", "NurbsWB_NSidedFill",
                                [(src, "Edge%d" % (i + 1)) for i in range(5)])

    def face_analysis_panel(self):
        from test_analysis_commands import AnalysisGui
        around, fill = AnalysisGui._fill(self)
        around.ViewObject.Visibility = False
        faces = [(fill, "Face%d" % (i + 1)) for i in range(len(fill.Shape.Faces))]
        return self.run_command("analysis_commands", "NurbsWB_FaceAnalysis", faces)

    def fill_faces_panel(self):
        """A hole in a torus, its edges and the face around it selected."""
        from nurbs_wb.studies.fill_neighbours import hole, neighbour_object
        obj, names, fname, _ = neighbour_object(self.doc, hole("torus outer", 3), "Around")
        return self.run_command("fill_commands", "NurbsWB_NSidedFill",
                                [(obj, n) for n in names] + [(obj, fname)])

    def blend_panel(self):
        from test_blend_commands import two_edges
        arc, spline = two_edges(self.doc)
        return self.run_command("blend_commands", "NurbsWB_BlendCurve",
                                [(arc, "Edge1"), (spline, "Edge1")])

    def resample_panel(self):
        ellipse = self.doc.addObject("Part::Feature", "Ellipse")
        ellipse.Shape = Part.Edge(Part.Ellipse(V(0, 0, 0), 20, 10), 0.0, 2.5)
        self.doc.recompute()
        return self.run_command("spacing_commands", "NurbsWB_ResampleCurve",
                                [(ellipse, "Edge1")])

    def analysis_panel(self):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        curve = make_interpolated_curve(point_sketch(self.doc, GENTLE, "Data"), doc=self.doc)
        self.doc.recompute()
        return self.run_command("quality_commands", "NurbsWB_AnalyseCurve", [(curve, "Edge1")])

    # -- checks ---------------------------------------------------------------------------
    def assert_fits(self, panel, screenshot):
        self.assertIsNotNone(panel)
        self.assertTrue(FreeCADGui.Control.activeDialog())
        dock = guihelpers.panel_dock(panel.form)
        self.assertIsNotNone(dock, "the panel is not in a dock")
        self.assertEqual(guihelpers.set_dock_width(dock, WIDTH), WIDTH)
        self.assertEqual(guihelpers.fit_problems(panel.form), [], screenshot)
        buttons = guihelpers.dialog_buttons(panel.form)
        names = {b.text().replace("&", "") for b in buttons}
        expect = {"Close"} if "Close" in names else {"OK", "Cancel"}
        self.assertTrue(expect <= names, names)
        from PySide import QtCore
        for b in buttons:
            x = b.mapTo(dock, QtCore.QPoint(0, 0)).x()
            self.assertTrue(0 <= x and x + b.width() <= dock.width(), (b.text(), x, b.width()))
        path = guihelpers.save_panel_screenshot(panel.form, screenshot)
        self.assertGreater(os.path.getsize(path), 1000)
        full = guihelpers.save_panel_content_screenshot(panel.form, screenshot)
        self.assertGreater(os.path.getsize(full), 1000)

    def assert_closes_clean(self, panel):
        """Cancel: the panel closes and its new object is gone, nothing else changed."""
        name, names = panel.obj.Name, self.names()
        self.assertTrue(panel.reject())
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertIsNone(self.doc.getObject(name))
        self.assertEqual(self.names(), [n for n in names if n != name])

    def names(self):
        return sorted(o.Name for o in self.doc.Objects)

    def sweep_choices(self, panel, combos=None, checks=()):
        """Every item of every combo box (and each check box ticked), one at a time: the
        object builds; returns the number of choices tried."""
        obj, tried = panel.obj, 0
        for prop, box in (combos or panel.combos).items():
            start = box.currentIndex()
            for i in range(box.count()):
                if not box.isEnabled():
                    break
                box.setCurrentIndex(i)
                guihelpers.process_events()
                self.assertEqual(str(getattr(obj, prop)), box.itemData(i))
                self.assertTrue(obj.isValid(), "%s = %s: %s" % (prop, box.itemData(i),
                                                               obj.getStatusString()))
                self.assertNotIn("ERROR", panel.info.toPlainText(), (prop, box.itemText(i)))
                tried += 1
            box.setCurrentIndex(start)
        for prop in checks:
            box = panel.checks[prop]
            if not box.isEnabled():
                continue
            box.setChecked(not box.isChecked())
            guihelpers.process_events()
            self.assertTrue(obj.isValid(), "%s: %s" % (prop, obj.getStatusString()))
            box.setChecked(not box.isChecked())
            tried += 1
        return tried

    # -- 264 px ---------------------------------------------------------------------------
    def test_curve_panel_fits_and_every_choice_completes(self):
        panel = self.curve_panel()
        self.assert_fits(panel, "panel_curve.png")
        tried = self.sweep_choices(panel, checks=("Constrained", "Closed", "Strict"))
        self.assertGreaterEqual(tried, 20)
        # Custom parameters: the table appears, filled with the parameters in use; editing it
        # rebuilds the curve on the typed values
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("Custom"))
        guihelpers.process_events()
        self.assertTrue(panel.parameters_box.isVisible())
        table = panel.parameters_table
        self.assertEqual(table.rowCount(), len(GENTLE))
        self.assertEqual(table.verticalHeaderItem(0).text(), "1")          # counted from 1
        self.assert_fits(panel, "panel_curve_custom_parameters.png")
        table.item(3, 0).setText("0.45")
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assertAlmostEqual(panel.obj.DataParameters[3], 0.45, places=12)
        table.item(3, 0).setText("x")                 # not a number: named, not applied
        guihelpers.process_events()
        self.assertIn("row 4", panel.info.toPlainText())
        self.assertAlmostEqual(panel.obj.DataParameters[3], 0.45, places=12)
        self.assertEqual(table.item(3, 0).text(), "x")     # kept for the user to correct
        table.item(3, 0).setText("0.5")
        guihelpers.process_events()
        self.assertNotIn("row 4", panel.info.toPlainText())
        # Custom magnitudes: the two fields, filled with the magnitudes in use
        mags = panel.combos["Magnitudes"]
        mags.setCurrentIndex(mags.findText("Custom"))
        guihelpers.process_events()
        self.assertTrue(all(s.isEnabled() for s in panel.magnitude_spins))
        panel.magnitude_spins[0].setValue(70.0)
        panel.magnitude_spins[0].editingFinished.emit()
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assertAlmostEqual(panel.obj.EndMagnitudes[0], 70.0, places=9)
        # the end conditions with every row shown: typed curvature, then an edge being picked
        for source, row in (("Typed", "curvature"), ("Edge", "edge")):
            for end in panel.ends.ends:
                end.condition.setCurrentIndex(end.condition.findData("Curvature"))
                end.source.setCurrentIndex(end.source.findData(source))
            guihelpers.process_events()
            self.assertTrue(all(end.rows[row][1].isVisible() for end in panel.ends.ends), row)
            self.assert_fits(panel, "panel_curve_ends_%s.png" % source.lower())
        for end in panel.ends.ends:
            end.pick.setChecked(False)
            end.source.setCurrentIndex(end.source.findData("Estimated"))
            end.condition.setCurrentIndex(end.condition.findData("Tangent"))
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        # Closed: the end options no longer apply
        panel.checks["Closed"].setChecked(True)
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        for prop in ("Constrained", "Magnitudes", "Knots"):
            self.assertFalse(panel.controls[prop].isEnabled(), prop)
        self.assertFalse(any(s.isEnabled() for s in panel.magnitude_spins))
        self.assertEqual(len(panel.obj.CustomParameters), len(GENTLE) + 1)
        self.assert_fits(panel, "panel_curve_closed.png")
        self.assert_closes_clean(panel)

    def test_editing_an_existing_curve_fits_and_cancel_restores(self):
        from nurbs_wb.features.interpolated_curve import make_interpolated_curve
        from nurbs_wb.gui.curve_taskpanel import CurveTaskPanel
        obj = make_interpolated_curve(point_sketch(self.doc, GENTLE, "Data"), doc=self.doc)
        self.doc.recompute()
        FreeCADGui.ActiveDocument.setEdit(obj.Name, 0)       # as a double click does
        guihelpers.process_events()
        panel = CurveTaskPanel.last_instance
        self.assertIs(panel.obj, obj)
        self.assert_fits(panel, "panel_curve_edit.png")
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("Custom"))
        guihelpers.process_events()
        self.assertEqual(obj.Parameterisation, "Custom")
        self.assertTrue(panel.reject())
        guihelpers.process_events()
        self.assertEqual(obj.Parameterisation, "W1")                # restored
        self.assertEqual(list(obj.CustomParameters), [])
        self.assertFalse(FreeCADGui.Control.activeDialog())

    def test_surface_panel_fits_and_every_choice_completes(self):
        panel = self.surface_panel()
        self.assert_fits(panel, "panel_surface.png")
        self.assertTrue(panel.controls["RowMode"].isEnabled())
        tried = self.sweep_choices(panel, checks=("Constrained", "LambdaLimit", "Transpose",
                                                  "Strict"))
        self.assertGreaterEqual(tried, 20)
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("Custom"))
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assertTrue(panel.parameters_box.isVisible())
        self.assertEqual([t.rowCount() for t in panel.parameter_tables.values()], [4, 5])
        panel.parameter_tables["CustomParametersV"].item(2, 0).setText("0.6")
        guihelpers.process_events()
        self.assertAlmostEqual(panel.obj.ParametersV[2], 0.6, places=12)
        self.assert_fits(panel, "panel_surface_custom_parameters.png")
        panel.checks["Constrained"].setChecked(False)
        guihelpers.process_events()
        for prop in ("Magnitudes", "Twist", "LambdaLimit"):
            self.assertFalse(panel.controls[prop].isEnabled(), prop)
        self.assert_closes_clean(panel)

    def test_surface_from_a_grid_file_disables_the_row_options(self):
        panel = self.grid_file_panel()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        for prop in ("RowMode", "PointsPerRow"):
            self.assertFalse(panel.controls[prop].isEnabled(), prop)
        self.assert_fits(panel, "panel_surface_grid_file.png")
        self.assert_closes_clean(panel)

    def test_section_and_network_panels_fit_and_every_choice_completes(self):
        for make, name, checks in ((self.section_panel, "section",
                                    ("Constrained", "Ruled", "Strict")),
                                   (self.network_panel, "network", ("Strict",))):
            panel = make()
            self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
            # Strict concerns the W methods only (the network's default is the curves' own)
            self.assertEqual(panel.checks["Strict"].isEnabled(),
                             panel.obj.Parameterisation == "W1")
            self.assert_fits(panel, "panel_%s_surface.png" % name)
            self.assertGreaterEqual(self.sweep_choices(panel, checks=checks), 4)
            self.assert_closes_clean(panel)

    def test_section_panel_disables_what_a_closed_or_ruled_surface_ignores(self):
        panel = self.section_panel()
        ends = ("Constrained", "Magnitudes", "Knots")
        self.assertTrue(all(panel.controls[p].isEnabled() for p in ends + ("Degree",)))
        for tick, off in (("Ruled", ends + ("Degree",)), ("Closed", ends)):
            panel.checks[tick].setChecked(True)
            guihelpers.process_events()
            self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
            for prop in off:
                self.assertFalse(panel.controls[prop].isEnabled(), (tick, prop))
            panel.checks[tick].setChecked(False)
            guihelpers.process_events()
        panel.checks["Constrained"].setChecked(False)
        guihelpers.process_events()
        self.assertFalse(panel.controls["Magnitudes"].isEnabled())
        box = panel.combos["Parameterisation"]
        box.setCurrentIndex(box.findText("CL"))
        guihelpers.process_events()
        self.assertFalse(panel.checks["Strict"].isEnabled())      # not a W method
        self.assert_closes_clean(panel)

    def hairpin_section_panel(self):
        """Sections placed at a hairpin across them: W1 is undefined between them."""
        sections = []
        for k, (dx, dz) in enumerate(((0, 0), (10, 0), (5, 1), (8, 3))):
            bs = Part.BSplineCurve()
            bs.interpolate([V(dx, y, z + dz) for y, z in ((-2, 0), (0, 1.5), (2, 0.3), (3, 1))])
            sections.append(self.doc.addObject("Part::Feature", "Hairpin%d" % k))
            sections[-1].Shape = bs.toShape()
        self.doc.recompute()
        return self.run_command("surface_commands", "NurbsWB_SectionSurface", sections)

    def test_fill_panel_fits(self):
        panel = self.fill_panel()
        self.assertFalse(any(b.isEnabled() for b in panel.centre))   # no custom centre yet
        self.assertFalse(panel.no_faces.isEnabled())                 # no faces to drop
        panel.custom_centre.setChecked(True)
        guihelpers.process_events()
        self.assertTrue(all(b.isEnabled() for b in panel.centre))
        self.assert_fits(panel, "panel_fill.png")
        self.assert_closes_clean(panel)

    def test_fill_with_neighbour_faces_fits_and_every_scheme_completes(self):
        panel = self.fill_faces_panel()
        obj, scheme = panel.obj, panel.scheme
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(obj.Scheme, "Multi-span")
        def enabled(text):
            return scheme.model().item(scheme.findText(text)).isEnabled()
        names = [scheme.itemText(i) for i in range(scheme.count())]
        self.assertFalse(enabled("Bicubic"))                    # faces need Multi-span
        self.assertTrue(enabled("Multi-span"))
        self.assertTrue(panel.no_faces.isEnabled())
        self.assertIn("neighbour faces: Around.Face", panel.info.toPlainText())
        self.assert_fits(panel, "panel_fill_faces.png")
        panel.no_faces.click()
        guihelpers.process_events()
        self.assertEqual(list(obj.Faces), [])
        self.assertTrue(all(enabled(n) for n in names))
        self.assertFalse(panel.no_faces.isEnabled())
        for i in range(scheme.count()):                        # without faces: every scheme
            scheme.setCurrentIndex(i)
            guihelpers.process_events()
            self.assertEqual(obj.Scheme, scheme.itemText(i))
            self.assertIsNone(panel.error, scheme.itemText(i))
            self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assert_closes_clean(panel)

    def test_blend_panel_fits_and_every_choice_completes(self):
        panel = self.blend_panel()
        obj = panel.obj
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertEqual(panel.spins["Degree"].text(), "lowest")
        self.assertFalse(any(s.isEnabled() for s in panel.custom_spins))   # not Custom
        self.assert_fits(panel, "panel_blend.png")
        self.assertGreaterEqual(self.sweep_choices(panel), 12)
        # Custom end speeds: the two fields, filled with the speeds in use, then typed
        box = panel.combos["Magnitudes"]
        box.setCurrentIndex(box.findText("Custom"))
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertTrue(all(s.isEnabled() for s in panel.custom_spins))
        used = list(obj.EndSpeeds)
        self.assertEqual(len(used), 2)
        self.assertAlmostEqual(panel.custom_spins[1].value(), used[1], places=5)
        panel.custom_spins[0].setValue(2.0 * used[0])
        panel.custom_spins[0].editingFinished.emit()
        guihelpers.process_events()
        self.assertTrue(obj.isValid(), obj.getStatusString())
        self.assertAlmostEqual(obj.EndSpeeds[0], 2.0 * used[0], places=5)
        self.assert_fits(panel, "panel_blend_custom.png")
        # Cancel removes the blend and its comb, nothing else
        names = self.names()
        made = [obj.Name] + [o.Name for o in obj.InList]
        self.assertEqual(len(made), 2)                          # the blend and its comb
        self.assertTrue(panel.reject())
        guihelpers.process_events()
        self.assertFalse(FreeCADGui.Control.activeDialog())
        self.assertEqual(self.names(), [n for n in names if n not in made])
        self.assertTrue(all(self.doc.getObject(n) is None for n in made))

    def test_face_analysis_panel_fits_and_every_choice_completes(self):
        from nurbs_wb.gui.analysis_taskpanel import AnalysisTaskPanel
        self.face_analysis_panel()
        panel = AnalysisTaskPanel.last_instance
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assert_fits(panel, "panel_face_analysis.png")
        self.assertFalse(panel.controls["Stripes"].isEnabled())     # a curvature map: no stripes
        combos = {p: b for p, b in panel.combos.items() if p != "Mode"}
        mode = panel.combos["Mode"]                  # Deviation needs a reference: below
        for i in range(mode.count()):
            if mode.itemText(i) != "Deviation":
                mode.setCurrentIndex(i)
                guihelpers.process_events()
                self.assertTrue(panel.obj.isValid(), mode.itemText(i))
        mode.setCurrentIndex(mode.findText("Zebra"))
        guihelpers.process_events()
        self.assertTrue(panel.controls["Stripes"].isEnabled())
        self.assertFalse(panel.controls["ColourScheme"].isEnabled())
        mode.setCurrentIndex(mode.findText("Gaussian curvature"))
        self.assertGreaterEqual(self.sweep_choices(panel, combos, ("AutoRange",)), 2)
        self.assert_closes_clean(panel)

    def test_resample_panel_fits_and_every_choice_completes(self):
        panel = self.resample_panel()
        self.assert_fits(panel, "panel_resample.png")
        tried = self.sweep_choices(panel)
        self.assertGreaterEqual(tried, 10)
        strict, box = panel.checks["Strict"], panel.combos["Parameterisation"]
        self.assertEqual(panel.obj.Parameterisation, "W1")
        self.assertTrue(strict.isEnabled())             # a W method: Strict applies
        box.setCurrentIndex(box.findText("CL"))
        guihelpers.process_events()
        self.assertFalse(strict.isEnabled())            # a point-only method cannot fail
        self.assert_closes_clean(panel)

    def test_analysis_panel_fits_and_every_reference_completes(self):
        panel = self.analysis_panel()
        self.assertIsNotNone(panel)
        self.assert_fits(panel, "panel_analysis.png")
        plot = panel.plot
        self.assertLessEqual(plot.width(), guihelpers.panel_dock(panel.form).width())
        self.assertFalse(plot.pixmap().isNull())
        self.assertLessEqual(abs(plot.pixmap().width() - plot.width()), 2)   # scaled to it
        from PySide import QtCore
        from nurbs_wb.gui.analysis_panel import OCC_TIP
        box = panel.combo
        # the list shows whole items; the shown item is not cut off; tooltips keep the text
        self.assertGreaterEqual(box.view().minimumWidth(), box.view().sizeHintForColumn(0))
        self.assertEqual(box.itemData(0, QtCore.Qt.ToolTipRole), OCC_TIP)
        for i in range(box.count()):
            box.setCurrentIndex(i)
            guihelpers.process_events()
            self.assertNotIn("Cannot analyse", panel.text.toPlainText(), box.itemText(i))
            self.assertFalse(guihelpers.combo_text_clipped(box), box.itemText(i))
            if i:
                self.assertEqual(box.itemData(i, QtCore.Qt.ToolTipRole), box.itemText(i))
            self.assertEqual(box.toolTip(), box.itemData(i, QtCore.Qt.ToolTipRole))
        self.assertTrue(panel.reject())

    def test_fit_and_fair_panels_fit_and_every_choice_completes(self):
        sketch = point_sketch(self.doc, GENTLE, "FitData")
        panel = self.run_command("fit_commands", "NurbsWB_FitCurve", [sketch])
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assert_fits(panel, "panel_fit.png")
        # G1/G2 ends start from the curve's own end vectors, shown in typed fields
        self.assertGreaterEqual(self.sweep_choices(panel), 12)
        box = panel.combos["EndCondition"]
        box.setCurrentIndex(box.findData("G2"))
        guihelpers.process_events()
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assert_fits(panel, "panel_fit_g2_end.png")
        self.assert_closes_clean(panel)
        wiggly = wiggly_edge(self.doc)
        panel = self.run_command("fit_commands", "NurbsWB_FairCurve", [(wiggly, "Edge1")])
        self.assertTrue(panel.obj.isValid(), panel.obj.getStatusString())
        self.assert_fits(panel, "panel_fair.png")
        self.assertGreaterEqual(self.sweep_choices(panel), 4)
        self.assert_closes_clean(panel)

    def test_every_task_panel_is_checked(self):
        import importlib
        import pkgutil
        import nurbs_wb.gui
        from nurbs_wb.gui.analysis_panel import AnalysisPanel
        from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel
        for info in pkgutil.iter_modules(nurbs_wb.gui.__path__):
            importlib.import_module("nurbs_wb.gui." + info.name)

        def subclasses(cls):
            for sub in cls.__subclasses__():
                yield sub
                yield from subclasses(sub)
        panels = {c.__name__ for c in subclasses(ObjectTaskPanel)
                  if not c.__name__.startswith("_")} | {AnalysisPanel.__name__}
        self.assertGreaterEqual(len(panels), 9)
        self.assertEqual(panels - NOT_CHECKED_YET, set(CHECKED_PANELS))
        for test in CHECKED_PANELS.values():
            self.assertTrue(callable(getattr(self, test, None)), test)

    # -- defaults that never strand ---------------------------------------------------------
    def test_hairpin_and_box_build_with_the_fallback(self):
        for make in (lambda: self.curve_panel(HAIRPIN),
                     lambda: self.box_panel("curve_commands", "NurbsWB_InterpolateCurve"),
                     lambda: self.box_panel("surface_commands", "NurbsWB_InterpolateSurface"),
                     self.hairpin_section_panel):
            panel = make()
            self.assertIsNotNone(panel)
            obj = panel.obj
            self.assertTrue(obj.isValid(), obj.getStatusString())
            self.assertEqual(obj.Parameterisation, "W1")
            self.assertTrue(len(obj.FallbackSegments) > 0)
            self.assertIn("W0RP", panel.info.toPlainText())
            self.assertTrue(panel.accept())
            guihelpers.process_events()
            self.assertIn(obj, self.doc.Objects)

    def box_panel(self, module, name):
        box = self.doc.addObject("Part::Box", "Box")
        self.doc.recompute()
        return self.run_command(module, name, [box])

    def test_strict_refuses_with_the_panel_open(self):
        for make, fix in ((lambda: self.curve_panel(HAIRPIN, options={"strict": True}), "CL"),
                          (lambda: self.box_panel("surface_commands",
                                                  "NurbsWB_InterpolateSurface"), None)):
            with guihelpers.expected_errors():
                panel = make()
                if fix is None:                  # tick Strict in the panel itself
                    panel.checks["Strict"].setChecked(True)
                    guihelpers.process_events()
            self.assertIsNotNone(panel, "no panel: the user could not change the method")
            obj = panel.obj
            self.assertFalse(obj.isValid())
            self.assertIn("W1", obj.getStatusString())
            self.assertIn("ERROR", panel.info.toPlainText())
            refused = []
            panel.warn_invalid = refused.append              # (a modal box otherwise)
            with guihelpers.expected_errors():
                self.assertFalse(panel.accept())
            self.assertTrue(refused and "W1" in refused[0])
            self.assertTrue(FreeCADGui.Control.activeDialog())
            self.assert_fits(panel, "panel_strict_%s.png" % ("curve" if fix else "surface"))
            box = panel.combos["Parameterisation"]
            box.setCurrentIndex(box.findText("CL"))
            guihelpers.process_events()
            self.assertTrue(obj.isValid(), obj.getStatusString())
            if fix is None:                                  # Cancel: nothing left behind
                self.assert_closes_clean(panel)
                continue
            self.assertTrue(panel.accept())
            guihelpers.process_events()
            self.assertIn(obj, self.doc.Objects)
            self.assertTrue(obj.Strict)

    # -- Cancel ---------------------------------------------------------------------------------
    def test_cancel_leaves_nothing_behind(self):
        makers = (self.curve_panel, self.surface_panel, self.fill_panel, self.resample_panel,
                  lambda: self.curve_panel(HAIRPIN), self.grid_file_panel, self.section_panel,
                  self.network_panel)
        for make in makers:
            panel = make()
            self.assertIsNotNone(panel)
            self.assert_closes_clean(panel)
        with guihelpers.expected_errors():           # a draft the defaults cannot build
            panel = self.curve_panel(HAIRPIN, options={"strict": True})
        self.assertFalse(panel.obj.isValid())
        with guihelpers.expected_errors():
            self.assert_closes_clean(panel)

"""GUI: the lines the commands write through ``FreeCADGui.doCommand`` (nurbs_wb.gui.echo)
replay a session: captured while commands and panels run (FreeCAD 0.20 has no scriptable
macro recorder), then run in a fresh document, they make the same objects - same kinds,
inputs, containers and shapes - and nothing of a cancelled panel.  New objects go into the
active Part; with a PartDesign Body active they go beside it, with a message."""
import os

import FreeCAD
import FreeCADGui
import Part

import guihelpers

V = FreeCAD.Vector
POINTS = ((0, 0), (12, 9), (25, 13), (38, 9), (50, 0), (62, -9), (75, -13))


class Recorder:
    """Wraps ``FreeCADGui.doCommand``/``addModule`` and keeps the lines they are given."""

    def __enter__(self):
        self.lines = []
        self.saved = FreeCADGui.doCommand, FreeCADGui.addModule
        do, add = self.saved

        def do_command(code):
            self.lines.append(code)
            return do(code)

        def add_module(name):
            self.lines.append("import %s" % name)
            return add(name)

        FreeCADGui.doCommand, FreeCADGui.addModule = do_command, add_module
        return self

    def __exit__(self, *exc):
        FreeCADGui.doCommand, FreeCADGui.addModule = self.saved
        return False


def inputs(doc):
    """The document's fixed inputs (made by the test, not by commands): a point sketch in
    a Part, and two lines to blend."""
    import Sketcher  # noqa: F401
    part = doc.addObject("App::Part", "Part")
    sk = doc.addObject("Sketcher::SketchObject", "PointSketch")
    for x, y in POINTS:
        sk.addGeometry(Part.Point(V(x, y, 0)))
    for name, a, b in (("Left", V(-20, 30, 0), V(0, 30, 0)), ("Right", V(15, 40, 0),
                                                             V(35, 40, 0))):
        doc.addObject("Part::Feature", name).Shape = Part.makeLine(a, b)
    doc.recompute()
    return part, sk


def workbench_objects(doc):
    from nurbs_wb.features.base import FeatureProxy
    return [o for o in doc.Objects if isinstance(getattr(o, "Proxy", None), FeatureProxy)]


def description(obj):
    """What must agree between the session and its replay."""
    from nurbs_wb.gui.echo import code_literal, input_values
    values = {k: code_literal(v) for k, v in input_values(obj).items()}
    shape = getattr(obj, "Shape", None)
    poles = []
    for edge in (shape.Edges if shape is not None else []):
        curve = edge.Curve
        if hasattr(curve, "getPoles"):
            poles.append([tuple(round(c, 9) for c in p) for p in curve.getPoles()])
    parent = obj.getParentGeoFeatureGroup()
    return (type(obj.Proxy).__name__, values, poles,
            parent.Name if parent else None)


class EchoReplayGui(guihelpers.GuiTestCase):

    document_name = "EchoSession"

    def choose_and_accept(self, module, command, combo, text):
        """Run ``command`` on the selection, choose ``text`` in the panel's ``combo``, OK:
        returns the new object."""
        FreeCADGui.runCommand(command)
        guihelpers.process_events()
        panel = module.COMMANDS[command].last_panel
        box = panel.combos[combo]
        box.setCurrentIndex(box.findText(text))
        guihelpers.process_events()
        self.assertTrue(panel.accept())
        return panel.obj

    def test_a_session_replays_in_a_fresh_document(self):
        from nurbs_wb.gui import blend_commands, curve_commands
        part, sk = inputs(self.doc)
        FreeCADGui.ActiveDocument.ActiveView.setActiveObject("part", part)
        with Recorder() as rec:
            # interpolated curve, a method changed in its panel, OK
            FreeCADGui.Selection.addSelection(sk)
            curve = self.choose_and_accept(curve_commands, "NurbsWB_InterpolateCurve",
                                           "Parameterisation", "CL")
            # a second one, cancelled
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(sk)
            FreeCADGui.runCommand("NurbsWB_InterpolateCurve")
            guihelpers.process_events()
            cancelled = curve_commands.COMMANDS["NurbsWB_InterpolateCurve"].last_panel
            cancelled_name = cancelled.obj.Name
            cancelled.reject()
            guihelpers.process_events()
            # factory commands without a panel, and a comb on the first curve
            FreeCADGui.Selection.clearSelection()
            for name in ("NurbsWB_Circle", "NurbsWB_ControlPolygonCurve", "NurbsWB_GCSCurve"):
                FreeCADGui.runCommand(name)
                guihelpers.process_events()
            FreeCADGui.Selection.addSelection(curve)
            FreeCADGui.runCommand("NurbsWB_ToggleCurvatureComb")
            guihelpers.process_events()
            # a blend (and its comb) between two picked edges, G3 at the end, OK
            FreeCADGui.Selection.clearSelection()
            FreeCADGui.Selection.addSelection(self.doc.getObject("Left"), "Edge1")
            FreeCADGui.Selection.addSelection(self.doc.getObject("Right"), "Edge1")
            self.choose_and_accept(blend_commands, "NurbsWB_BlendCurve", "EndContinuity", "G3")
        self.assertIsNone(self.doc.getObject(cancelled_name))
        session = {o.Name: description(o) for o in workbench_objects(self.doc)}
        self.assertEqual(len(session), 7, sorted(session))
        self.assertTrue(all(d[3] == "Part" for d in session.values()), session)
        self.assertTrue(any(ln.startswith("nurbs_obj = nurbs_wb.make_interpolated_curve(")
                            for ln in rec.lines), rec.lines)
        self.assertTrue(any(".Parameterisation = 'CL'" in ln for ln in rec.lines), rec.lines)
        self.assertTrue(any(".EndContinuity = 'G3'" in ln for ln in rec.lines), rec.lines)

        with open(os.path.join(guihelpers.out_dir("logs"), "echo_session.py"), "w") as f:
            f.write("\n".join(rec.lines) + "\n")     # what the session wrote, for reading
        FreeCAD.closeDocument(self.doc.Name)
        self.doc = FreeCAD.newDocument("EchoReplay")
        part, sk = inputs(self.doc)
        import __main__
        namespace = {"App": FreeCAD, "Gui": FreeCADGui, "FreeCAD": FreeCAD,
                     "FreeCADGui": FreeCADGui, "__name__": "__main__"}
        self.assertIs(FreeCAD.ActiveDocument, self.doc)
        exec("\n".join(rec.lines), namespace)
        self.doc.recompute()
        replay = {o.Name: description(o) for o in workbench_objects(self.doc)}
        self.assertEqual(sorted(replay), sorted(session))
        for name in session:
            self.assertEqual(replay[name], session[name], name)
            self.assertTrue(self.doc.getObject(name).isValid(), name)
        self.assertIsNotNone(__main__)

    def test_with_a_body_active_the_object_goes_beside_it_with_a_message(self):
        import PartDesign  # noqa: F401
        part, sk = inputs(self.doc)
        body = self.doc.addObject("PartDesign::Body", "Body")
        part.addObject(body)
        self.doc.recompute()
        view = FreeCADGui.ActiveDocument.ActiveView
        view.setActiveObject("part", part)
        view.setActiveObject("pdbody", body)
        FreeCADGui.runCommand("NurbsWB_Circle")
        guihelpers.process_events()
        circle = workbench_objects(self.doc)[-1]
        self.assertEqual(circle.getParentGeoFeatureGroup().Name, "Part")
        self.assertNotIn(circle, body.Group)
        report = guihelpers.report_view_text()
        self.assertIn("a PartDesign Body holds only PartDesign features", report)

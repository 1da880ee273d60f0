"""Commands for fitting and fairing: *Fit curve* (a B-spline within a tolerance of the
selected points or a points file) and *Fair curve* (the selected B-spline edge made
fairer within a tolerance), each opening its task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.gui.command_base import (Command, ask_open_file, create_in_transaction,
                                      edit_new_object, report_error, selection_links)
from nurbs_wb.gui.curve_commands import FILE_FILTER, chosen_points_source


def ask_points_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    return ask_open_file("Points file to fit", FILE_FILTER)


def default_tolerance(links, path):
    """A starting tolerance: 1/1000 of the data's bounding-box diagonal."""
    import numpy as np
    from nurbs_wb.errors import NurbsError
    try:
        if links:
            from nurbs_wb.fc.points import points_from_links
            Q = points_from_links(links)
        else:
            from nurbs_wb.io.points_file import read_points
            Q = read_points(path)
        diag = float(np.linalg.norm(np.ptp(np.asarray(Q, float), axis=0)))
    except NurbsError:
        return 0.01
    return diag * 1e-3 if diag > 0 else 0.01


class FitCurveCommand(Command):
    """Fitted curve from the selected sketch / vertices / Points object / wire, or from a
    points file when nothing is selected."""

    name = "NurbsWB_FitCurve"
    menu = "Fit curve"
    tip = ("B-spline within a tolerance of the selected points (sketch, vertices, Points "
           "object, wire, or a CSV/TXT/XYZ file if nothing is selected): few poles, or the "
           "fairest curve within the tolerance; OCC's approximate side by side")
    ask_file = staticmethod(ask_points_file)   # replaceable in tests
    last_panel = None

    def Activated(self):
        from nurbs_wb.features.fitted_curve import make_fitted_curve
        from nurbs_wb.gui.fit_taskpanel import FitTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        chosen = chosen_points_source(self.ask_file, self.menu)
        if chosen is None:
            return None
        links, path = chosen
        tol = default_tolerance(links, path)
        obj = create_in_transaction(doc, self.menu, lambda: make_fitted_curve(
            source=links, file=path, doc=doc, tolerance=tol))
        if obj is not None:
            self.last_panel = edit_new_object(doc, obj, FitTaskPanel)
        return obj


class FairCurveCommand(Command):
    """Faired curve of the selected B-spline edge."""

    name = "NurbsWB_FairCurve"
    menu = "Fair curve"
    tip = ("Make the selected B-spline edge fairer: the least curvature variation within a "
           "tolerance of the original, its ends kept G0, G1 or G2")
    needs_selection = True
    last_panel = None

    def Activated(self):
        from nurbs_wb.errors import NurbsError
        from nurbs_wb.features.faired_curve import make_faired_curve
        from nurbs_wb.gui.fit_taskpanel import FairTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        try:
            links = selection_links(("Edge",))
            if len(links) != 1:
                raise NurbsError("select one B-spline edge (or an object with one edge)")
            obj, subs = links[0]
            source = (obj, subs[0] if subs else "")
            tol = 1e-3 * max(1e-9, obj.Shape.BoundBox.DiagonalLength)
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        made = create_in_transaction(doc, self.menu, lambda: make_faired_curve(
            source=source, doc=doc, tolerance=tol))
        if made is not None:
            self.last_panel = edit_new_object(doc, made, FairTaskPanel)
        return made


COMMANDS = {
    "NurbsWB_FitCurve": FitCurveCommand(),
    "NurbsWB_FairCurve": FairCurveCommand(),
}
TOOLBAR = ["NurbsWB_FitCurve", "NurbsWB_FairCurve"]

"""Commands for fitting and fairing: *Fit curve* (a B-spline within a tolerance of the
selected points or a points file) and *Fair curve* (the selected B-spline edge made
fairer within a tolerance), each opening its task panel.

``COMMANDS``/``TOOLBAR`` are registered by :mod:`nurbs_wb.gui.workbench`.
"""
import FreeCAD

from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.gui.command_base import (Command, ask_open_file, create_and_edit,
                                      create_by_factory, report_error, selection_links)
from nurbs_wb.gui.curve_commands import FILE_FILTER, create_from_points
from nurbs_wb.gui.translation import tr


def ask_points_file():
    """Path chosen in a file dialog, or '' if cancelled."""
    return ask_open_file("Points file to fit", FILE_FILTER)


#: the degree a fit starts with (lower when there are too few points for it)
DEFAULT_DEGREE = 3


def default_fit_options(links, path):
    """Options a new fit starts with: a tolerance of 1/1000 of the data's bounding-box
    diagonal and degree 3, or the highest degree the points allow (``M`` points fit degree
    ``M - 1`` at most; the panel's range starts at 2), so that a few points still give a
    curve whose options the panel can change."""
    import numpy as np
    from nurbs_wb.errors import NurbsError
    try:
        if links:
            from nurbs_wb.fc.points import points_from_links
            Q = points_from_links(links)
        else:
            from nurbs_wb.io.points_file import read_points
            Q = read_points(path)
    except NurbsError:
        return dict(tolerance=0.01)    # the factory reports the problem
    Q = np.asarray(Q, float)
    diag = box_diagonal(Q) if len(Q) else 0.0
    options = dict(tolerance=diag * 1e-3 if diag > 0 else 0.01)
    if 3 <= len(Q) <= DEFAULT_DEGREE:
        options["degree"] = len(Q) - 1
    return options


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
        from nurbs_wb.gui.fit_taskpanel import FitTaskPanel
        return create_from_points(self, "make_fitted_curve", FitTaskPanel,
                                  default_fit_options)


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
        from nurbs_wb.gui.fit_taskpanel import FairTaskPanel
        doc = FreeCAD.ActiveDocument
        self.last_panel = None
        try:
            links = selection_links(("Edge",))
            if len(links) != 1:
                raise NurbsError("select one B-spline edge (or an object with one edge)")
            obj, subs = links[0]
            source = (obj, subs[0] if subs else "")
            shape = getattr(obj, "Shape", None)
            if shape is None or shape.isNull() or not shape.Edges:
                raise NurbsError(tr("%s has no edge: select one B-spline edge (or an object "
                                    "with one edge)") % obj.Label)
            tol = 1e-3 * max(1e-9, shape.BoundBox.DiagonalLength)
        except NurbsError as exc:
            report_error(str(exc), self.menu)
            return None
        made, self.last_panel = create_and_edit(doc, self.menu, lambda: create_by_factory(
            "make_faired_curve", source, tolerance=tol, draft=True), FairTaskPanel)
        return made


COMMANDS = {
    "NurbsWB_FitCurve": FitCurveCommand(),
    "NurbsWB_FairCurve": FairCurveCommand(),
}
TOOLBAR = ["NurbsWB_FitCurve", "NurbsWB_FairCurve"]

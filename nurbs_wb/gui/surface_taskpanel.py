"""Task panel of the interpolated surface: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the grid size, parameters, the corner twists used (next to Adini's), λ, the
OCC cross-check and the warnings, or the error of an invalid build.  OK / Cancel is
ONE undo step: the panel runs inside a document transaction opened by the command
(new object: Cancel removes it) or by ``setEdit`` (existing object: Cancel restores
every property).
"""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, crosscheck_text, summary_with_status
from nurbs_wb.gui.translation import tr

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "Cross-derivative magnitudes"),
          ("Twist", "Twist vectors"), ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"),
          ("RowMode", "Rows from sketches/wires"))
CHECKS = (("Constrained", "Constrained (cross-boundary derivatives + twists)"),
          ("LambdaLimit", "Improved twist: limit of λ"), ("Transpose", "Swap u and v"))


def active_panel():
    """The :class:`SurfaceTaskPanel` currently shown, or None."""
    import FreeCADGui
    if FreeCADGui.Control.activeDialog():
        return SurfaceTaskPanel.last_instance
    return None


SPINS = (("DegreeU", "Degree u", 1, 25), ("DegreeV", "Degree v", 1, 25),
         ("PointsPerRow", "Points per row (0 = auto)", 0, 10000))


def _vec(v):
    return "(%.6g, %.6g, %.6g)" % (v.x, v.y, v.z)


def summary_text(obj):
    """Plain-text report of the last build (or the error of an invalid one)."""
    lines = [tr("Grid: %d rows x %d columns") % (obj.Rows, obj.Columns),
             tr("Parameters u: %s") % ", ".join("%.4g" % s for s in obj.ParametersU),
             tr("Parameters v: %s") % ", ".join("%.4g" % s for s in obj.ParametersV)]
    if len(obj.Twists):
        lines.append(tr("Twists (%s):") % obj.Twist)
        adini = list(obj.AdiniTwists)
        for k, (lab, t) in enumerate(zip(obj.TwistCorners, obj.Twists)):
            extra = "   adini %s" % _vec(adini[k]) if k < len(adini) and obj.Twist != "adini" \
                else ""
            lines.append("  %s %s%s" % (lab, _vec(t), extra))
        if obj.Lambda >= 0:
            lines.append(tr("  lambda = %.7g") % obj.Lambda)
    else:
        lines.append(tr("Twists: none (unconstrained)"))
    lines.append(tr("OCC cross-check: %s") % crosscheck_text(obj, "surface"))
    return summary_with_status(obj, lines, "surface")


class SurfaceTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedSurface` objects."""

    title, subject = "Interpolated surface", "surface"
    COMBOS, SPINS, CHECKS = COMBOS, SPINS, CHECKS
    OVERLAY = ("Show control net and data points", ("ShowControlNet", "ShowDataPoints"))
    INFO_HEIGHT = 180

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()
        self.net = self.overlay
        from nurbs_wb.gui.edit_section import add_edit_section
        from nurbs_wb.gui.surface_edit import SurfaceEditSession
        self.edit_section = add_edit_section(self, SurfaceEditSession)

    def summary(self):
        return summary_text(self.obj)

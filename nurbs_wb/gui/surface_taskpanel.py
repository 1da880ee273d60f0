"""Task panel of the interpolated surface: pick the methods with a live preview.

Every change sets the property and recomputes the object (live preview); the panel
shows the grid size, parameters, the corner twists used (next to Adini's), λ, the
OCC cross-check and the warnings, or the error of an invalid build.  OK / Cancel is
ONE undo step: the panel runs inside a document transaction opened by the command
(new object: Cancel removes it) or by ``setEdit`` (existing object: Cancel restores
every property).

Every choice can be completed here (Custom parameters: a table of the row and one of the
column parameters, filled with the values in use); options that do not apply are disabled
(``APPLIES``): the row options without rows from sketches/wires (a CSV grid, a Points
object or a typed grid), the magnitudes and twists of an unconstrained surface, λ's limit
unless the twist is the improved one, Strict unless the parameterisation is a W method.
"""
from nurbs_wb.gui.taskpanel_base import (ObjectTaskPanel, crosscheck_text, strict_applies,
                                         summary_with_status)
from nurbs_wb.gui.taskpanel_base import parameterisation_of as _param
from nurbs_wb.gui.translation import tr

#: (property, label) of the combo boxes, in display order
COMBOS = (("Parameterisation", "Parameterisation"), ("Magnitudes", "Cross-derivative magnitudes"),
          ("Twist", "Twist vectors"), ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"),
          ("RowMode", "Rows from sketches/wires"))
CHECKS = (("Constrained", "Constrained"),
          ("LambdaLimit", "Limit λ (improved twist)"), ("Transpose", "Swap u and v"),
          ("Strict", "Strict (no fallback)"))


def _rows_linked(obj):
    """True when the grid comes from linked sketches/wires/edges (the row options apply)."""
    from nurbs_wb.fc.surface_sources import is_points_object
    links = [o for o, _ in (obj.Source or []) if o is not None]
    return bool(links) and not (len(links) == 1 and is_points_object(links[0]))



#: when each option applies (the others' controls are disabled)
APPLIES = {
    "RowMode": _rows_linked,
    "PointsPerRow": lambda obj: _rows_linked(obj) and obj.RowMode == "Resample",
    "Magnitudes": lambda obj: bool(obj.Constrained),
    "Twist": lambda obj: bool(obj.Constrained),
    "LambdaLimit": lambda obj: bool(obj.Constrained) and obj.Twist == "improved",
    "TangentMethod": lambda obj: _param(obj).needs_tangents or bool(obj.Constrained),
    "Strict": strict_applies,
}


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
    fallback = list(getattr(obj, "FallbackSegments", []))
    if fallback:
        lines.append(tr("W0RP used on %d segments (%s is undefined there): %s") % (
            len(fallback), obj.Parameterisation,
            "; ".join(fallback[:6]) + ("; ..." if len(fallback) > 6 else "")))
    lines.append(tr("OCC cross-check: %s") % crosscheck_text(obj, "surface"))
    return summary_with_status(obj, lines, "surface")


class SurfaceTaskPanel(ObjectTaskPanel):
    """``self.form`` + accept/reject for :class:`InterpolatedSurface` objects."""

    title, subject = "Interpolated surface", "surface"
    COMBOS, SPINS, CHECKS, APPLIES = COMBOS, SPINS, CHECKS, APPLIES
    OVERLAY = ("Show net and points", ("ShowControlNet", "ShowDataPoints"))
    INFO_HEIGHT = 180
    CUSTOM_TABLES = (("CustomParametersU", "ParametersU", "u, one per row"),
                     ("CustomParametersV", "ParametersV", "v, one per column"))

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()
        self.net = self.overlay
        from nurbs_wb.gui.edit_section import add_edit_section
        from nurbs_wb.gui.surface_edit import SurfaceEditSession
        self.edit_section = add_edit_section(self, SurfaceEditSession)

    def set_property(self, prop, value):
        """Swapping u and v swaps the custom parameters too."""
        obj = self.obj
        if prop == "Transpose" and bool(value) != bool(obj.Transpose) and (
                len(obj.CustomParametersU) or len(obj.CustomParametersV)):
            obj.CustomParametersU, obj.CustomParametersV = (list(obj.CustomParametersV),
                                                            list(obj.CustomParametersU))
        super().set_property(prop, value)

    def summary(self):
        return summary_text(self.obj)

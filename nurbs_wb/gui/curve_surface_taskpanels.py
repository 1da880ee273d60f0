"""Task panels of the section and network surfaces: the methods with a live preview and a
report of the OCC checks (sections' / curves' distance to the surface, normal angles to
the neighbouring faces, gaps, reparameterised curves, the segments that took the W0RP
fallback), or the error of an invalid build.  Options that do not apply are disabled
(``APPLIES``: a closed or ruled section surface has no end derivatives across)."""
from nurbs_wb.gui.taskpanel_base import ObjectTaskPanel, strict_applies, summary_with_status
from nurbs_wb.gui.taskpanel_base import parameterisation_of as _param
from nurbs_wb.gui.translation import tr


def _numbers(values, fmt="%.4g"):
    return ", ".join(fmt % x for x in values)


def section_summary(obj):
    """Plain-text report of a section surface's last build."""
    lines = [tr("Sections: %d   poles %d x %d (degree across %d)")
             % (len(obj.Parameters) - (1 if obj.Closed else 0), obj.PolesU, obj.PolesV,
                obj.DegreeUsed),
             tr("Parameters: %s") % _numbers(obj.Parameters),
             tr("Sections to surface (OCC): max %.3g (relative %.3g)")
             % (obj.SectionDeviation, obj.SectionRelative)]
    for label, angle in (("start", obj.StartAngle), ("end", obj.EndAngle)):
        if angle >= 0:
            lines.append(tr("Normal angle to the %s face: max %.3g deg") % (label, angle))
    if len(obj.ReversedSections):
        lines.append(tr("Turned round: sections %s") % _numbers(obj.ReversedSections, "%d"))
    if len(obj.ReseamedSections):
        lines.append(tr("Seam moved: sections %s") % _numbers(obj.ReseamedSections, "%d"))
    fallback = list(getattr(obj, "FallbackSegments", []))
    if fallback:
        lines.append(tr("W0RP used between %s (%s is undefined there)")
                     % (", ".join(fallback), obj.Parameterisation))
    return summary_with_status(obj, lines, "surface")


def network_summary(obj):
    """Plain-text report of a network surface's last build."""
    lines = [tr("Curves: %d u x %d v   poles %d x %d")
             % (len(obj.ParametersV), len(obj.ParametersU), obj.PolesU, obj.PolesV),
             tr("Crossings along u: %s") % _numbers(obj.ParametersU),
             tr("Crossings along v: %s") % _numbers(obj.ParametersV),
             tr("Largest gap between crossing curves: %.3g") % obj.MaxGap,
             tr("Curves to surface (OCC): max %.3g (relative %.3g)")
             % (obj.CurveDeviation, obj.CurveRelative),
             tr("Curves moved to the common parameters: %d (%s)")
             % (obj.Reparameterised, obj.Reparameterisation)]
    fallback = list(getattr(obj, "FallbackSegments", []))
    if fallback:
        lines.append("W0RP used between the crossings with %s (%s is undefined there)"
                     % ("; ".join(fallback), obj.Parameterisation))
    return summary_with_status(obj, lines, "surface")



def _section_ends_apply(obj):
    """End derivatives across: constrained, neither closed nor ruled."""
    return bool(obj.Constrained) and not obj.Closed and not obj.Ruled


#: when each option of the section surface applies (a closed or ruled surface has no end
#: derivatives across; the knots of a closed one are periodic, of a ruled one linear;
#: Strict concerns the W methods only)
SECTION_APPLIES = {
    "Constrained": lambda obj: not obj.Closed and not obj.Ruled,
    "Magnitudes": _section_ends_apply,
    "Knots": lambda obj: not obj.Closed and not obj.Ruled,
    "Degree": lambda obj: not obj.Ruled,
    "TangentMethod": lambda obj: _param(obj).needs_tangents or _section_ends_apply(obj),
    "Strict": strict_applies,
}


class _CurveSurfacePanel(ObjectTaskPanel):
    """The controls from the class data, the report from ``report(obj)``."""

    OVERLAY = ("Show control net", ("ShowControlNet",))
    INFO_HEIGHT = 160
    report = None

    def __init__(self, obj, new=False, via_edit=False):
        super().__init__(obj, new, via_edit)
        self.build_form()

    def summary(self):
        return self.report(self.obj)


class SectionSurfaceTaskPanel(_CurveSurfacePanel):
    """Panel of :class:`~nurbs_wb.features.section_surface.SectionSurface` objects."""

    title, subject = "Section surface", "section surface"
    COMBOS = (("Parameterisation", "Parameterisation across"), ("Magnitudes", "Magnitudes"),
              ("Knots", "Knots"), ("TangentMethod", "Tangent estimate"),
              ("Seam", "Closed sections' seams"))
    SPINS = (("Degree", "Degree across", 1, 25),)
    CHECKS = (("Constrained", "Constrained across"),
              ("Closed", "Closed (last to first)"), ("Ruled", "Ruled"),
              ("Solid", "Solid"), ("Strict", "Strict (no fallback)"))
    APPLIES = SECTION_APPLIES
    CUSTOM_TABLES = (("CustomParameters", "Parameters",
                      "u, one per section (closed: one more)"),)
    report = staticmethod(section_summary)


class NetworkSurfaceTaskPanel(_CurveSurfacePanel):
    """Panel of :class:`~nurbs_wb.features.network_surface.NetworkSurface` objects."""

    title, subject = "Network surface", "network surface"
    COMBOS = (("Parameterisation", "Crossing parameters"),
              ("Reparameterisation", "Moving curves to them"), ("Knots", "Knots"))
    CUSTOM_TABLES = (("CustomParametersU", "ParametersU", "u of the v-curves, sorted"),
                     ("CustomParametersV", "ParametersV", "v of the u-curves, sorted"))
    SPINS = (("Degree", "Degree across the curves", 1, 25),)
    CHECKS = (("Strict", "Strict (no fallback)"),)
    APPLIES = {"Strict": lambda obj: obj.Parameterisation not in ("curves", "Custom")
               and _param(obj).family == "segment"}
    report = staticmethod(network_summary)

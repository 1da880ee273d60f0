"""Console API facade: the functions a FreeCAD console user or a macro calls.

Everything is imported lazily, so ``import nurbs_wb.api`` is cheap and works in
plain Python (``read_points`` and ``interpolate_curve`` need no FreeCAD).

>>> import FreeCAD, nurbs_wb.api as nw
>>> pts = [FreeCAD.Vector(0, 0, 0), FreeCAD.Vector(10, 5, 0), FreeCAD.Vector(20, 0, 0),
...        FreeCAD.Vector(30, -4, 0)]
>>> bs = nw.bspline_curve_from_points(pts, parameterisation="W1", magnitudes="FO")
>>> obj = nw.make_interpolated_curve(points=pts, parameterisation="CL", magnitudes="TCL")
>>> obj.CrossCheckPoleDifference < 1e-12       # same system as OCC's interpolator
True
"""

_FUNCTIONS = {
    "make_interpolated_curve": "nurbs_wb.features.interpolated_curve",
    "bspline_curve_from_points": "nurbs_wb.fc.curves",
    "occ_crosscheck": "nurbs_wb.fc.curves",
    "read_points": "nurbs_wb.io.points_file",
    "write_points": "nurbs_wb.io.points_file",
    "points_from_object": "nurbs_wb.fc.points",
    "interpolate_curve": "nurbs_wb.core.interpolate",
    # The other areas' entry points, resolved on first use (see ``__getattr__``).
    "interpolate_surface": "nurbs_wb.core.surface_interpolate",
    "make_interpolated_surface": "nurbs_wb.features.interpolated_surface",
    "space_points": "nurbs_wb.core.spacing",
    "make_gcs_curve": "nurbs_wb.features.gcs_curve",
    "make_resampled_curve": "nurbs_wb.features.resampled_curve",
    "fill_nsided": "nurbs_wb.core.nsided",
    "make_nsided_fill": "nurbs_wb.features.nsided_fill",
    "fill_nsided_bspline": "nurbs_wb.core.nsided_bspline",
    "make_face_analysis": "nurbs_wb.features.face_analysis",
    "skin_sections": "nurbs_wb.core.skinning",
    "make_section_surface": "nurbs_wb.features.section_surface",
    "network_surface": "nurbs_wb.core.network",
    "make_network_surface": "nurbs_wb.features.network_surface",
    "make_curvature_comb": "nurbs_wb.features.curvature_comb",
    "make_blend_curve": "nurbs_wb.features.blend_curve",
    "blend_curve": "nurbs_wb.core.blend",
    "approximate_curve": "nurbs_wb.core.approximate",
    "make_approximated_curve": "nurbs_wb.features.approximated_curve",
    "fit_curve": "nurbs_wb.core.fit_tolerance",
    "smooth_curve": "nurbs_wb.core.fair_smoothing",
    "fair_interpolate": "nurbs_wb.core.fair_interpolation",
    "fair_curve": "nurbs_wb.core.fair_curve",
    "make_fitted_curve": "nurbs_wb.features.fitted_curve",
    "make_faired_curve": "nurbs_wb.features.faired_curve",
    "make_control_polygon_curve": "nurbs_wb.features.control_polygon_curve",
    "make_nurbs_curve": "nurbs_wb.features.nurbs_curve",
    "make_conic": "nurbs_wb.features.nurbs_curve",
    "make_circle": "nurbs_wb.features.nurbs_curve",
    "import_bpt": "nurbs_wb.fc.bpt_import",
    "make_teapot": "nurbs_wb.features.bezier_patches",
    "write_report": "nurbs_wb.studies.report",
}

__all__ = sorted(_FUNCTIONS)


def __getattr__(name):
    """Lazy access to the entry points without a wrapper below (PEP 562)."""
    if name in _FUNCTIONS:
        return _load(name)
    raise AttributeError("module 'nurbs_wb.api' has no attribute %r" % name)


def _load(name):
    import importlib
    return getattr(importlib.import_module(_FUNCTIONS[name]), name)


def make_interpolated_curve(*args, **kwargs):
    """Parametric interpolated curve object: ``make_interpolated_curve(source=None, *,
    doc=None, name="InterpolatedCurve", points=None, file=None, **options)`` (see
    :func:`nurbs_wb.features.interpolated_curve.make_interpolated_curve`)."""
    return _load("make_interpolated_curve")(*args, **kwargs)


def bspline_curve_from_points(vectors, **method):
    """``Part.BSplineCurve`` through ``vectors`` (keywords of ``interpolate_curve``)."""
    return _load("bspline_curve_from_points")(vectors, **method)


def occ_crosscheck(points, curve, build, **kw):
    """Compare a curve with OCC's interpolant (see :func:`nurbs_wb.fc.curves.occ_crosscheck`)."""
    return _load("occ_crosscheck")(points, curve, build, **kw)


def read_points(source=None, *args, **options):
    """(N, 3) array from a CSV/TXT/XYZ file - a path or a file object, or its content as
    ``text=`` - (see :mod:`nurbs_wb.io.points_file`; options ``columns``, ``text``)."""
    return _load("read_points")(source, *args, **options)


def write_points(path, points, sep=",", header=True):
    """Write points as a CSV/TXT file."""
    return _load("write_points")(path, points, sep=sep, header=header)


def points_from_object(obj, subelements=None, include_construction=False):
    """Data points of a sketch, shape, Points object or Draft wire (global coordinates)."""
    return _load("points_from_object")(obj, subelements, include_construction)


def interpolate_curve(points, **method):
    """Core interpolation ``-> (BSplineCurve, CurveRecord)`` (no FreeCAD needed)."""
    return _load("interpolate_curve")(points, **method)

"""Interpolated surface: a parametric ``Part::FeaturePython`` (thesis §2.1.3-2.1.4, §2.7, Ch.6).

Grid source (the first non-empty one is used; see :mod:`nurbs_wb.fc.surface_sources`):

* ``Source`` (``App::PropertyLinkSubList``): sketches, wires or edges used as grid
  rows (``RowMode`` Resample at ``PointsPerRow`` points, or Vertices), or a single
  (structured) Points object (``GridColumns`` points per row if not structured);
* ``GridFile`` (``App::PropertyFile``): a CSV grid file (blank-line separated rows or
  row/col index columns); a relative path is taken relative to the document;
* ``TypedGrid`` (``App::PropertyVectorList``, row-major) with ``GridColumns``.

Options are the core's identifiers (:func:`nurbs_wb.core.surface_interpolate.interpolate_surface`).
Outputs (read-only): parameters, knots, the corner twists used (and Adini's), λ, the
cross-check deviation against ``Part.BSplineSurface.interpolate`` on the same grid,
warnings.  Bad input raises a ``NurbsError`` in ``execute``: FreeCAD marks the object
invalid and keeps its last good shape; no output is touched.
"""

import numpy as np


from nurbs_wb.core import methods
from nurbs_wb.core.surface_interpolate import interpolate_surface
from nurbs_wb.core.twist import CORNER_LABELS
from nurbs_wb.errors import InputError, NurbsError, deprecated
from nurbs_wb.features import crosscheck
from nurbs_wb.features.base import FeatureProxy, factory, finite_or_minus_one, has_proxy_type
from nurbs_wb.features.data_file import (DATA_FILE_HIDDEN, DATA_FILE_OUTPUTS, DataFileMixin,
                                         data_file_properties, file_property_value,
                                         read_object_file)
from nurbs_wb.fc.convert import surface_to_part, to_vectors
from nurbs_wb.fc.crosscheck import crosscheck_summary
from nurbs_wb.fc.jobs import run_job
from nurbs_wb.fc.links import link_sub_list
from nurbs_wb.fc.property_io import read_vectors
from nurbs_wb.fc.surface_crosscheck import surface_crosscheck
from nurbs_wb.fc.surface_sources import (ROW_MODES, grid_from_points_object, grid_from_rows,
                                         is_points_object)
from nurbs_wb.io.grid_file import read_grid

TYPE = "NurbsWB::InterpolatedSurface"
#: magnitudes usable for surfaces (Custom needs explicit cross derivatives: console API only)
SURFACE_MAGNITUDES = methods.ids("mag", "surface")

PROPERTIES = (
    ("App::PropertyLinkSubList", "Source", "Source",
     "Grid rows: sketches, wires or edges (one per row, in order), or one Points object "
     "(structured, or with GridColumns)"),
    ("App::PropertyFile", "GridFile", "Source",
     "CSV grid file (rows separated by blank lines, or row,col,x,y,z columns); used when "
     "Source is empty; relative to the document"),
    ("App::PropertyVectorList", "TypedGrid", "Source",
     "Grid points typed in, row by row (GridColumns points per row); used last"),
    ("App::PropertyEnumeration", "RowMode", "Source",
     "Rows from sketches/wires: Resample = PointsPerRow points equally spaced by arc "
     "length; Vertices = the row's vertices (same count in every row)"),
    ("App::PropertyInteger", "PointsPerRow", "Source",
     "Points per row for RowMode Resample (0 = the largest vertex count, at least 4)"),
    ("App::PropertyInteger", "GridColumns", "Source",
     "Points per row of an unstructured Points object or of TypedGrid"),
    ("App::PropertyBool", "Transpose", "Source",
     "Swap grid rows and columns (u and v)"),
    ("App::PropertyEnumeration", "Parameterisation", "Interpolation",
     "Per-row and per-column parameterisation, averaged; W methods "
     "use tangents estimated from the grid; Custom = CustomParametersU/V: "
     + methods.choices_words("param", "surface")),
    ("App::PropertyEnumeration", "Magnitudes", "Interpolation",
     "Cross-boundary derivative magnitudes: the curve method applied to each row and "
     "column: " + methods.choices_words("mag", "surface")),
    ("App::PropertyEnumeration", "Knots", "Interpolation",
     "Knot vectors: " + methods.choices_words("knots", "surface")),
    ("App::PropertyEnumeration", "Twist", "Interpolation",
     "Corner twist vectors: " + methods.choices_words("twist", "surface")),
    ("App::PropertyBool", "Constrained", "Interpolation",
     "Constrained (cross-boundary derivatives and corner twists); off = "
     "unconstrained, any degree"),
    ("App::PropertyIntegerConstraint", "DegreeU", "Interpolation",
     "Degree across the rows (u, the row index)"),
    ("App::PropertyIntegerConstraint", "DegreeV", "Interpolation",
     "Degree along a row (v)"),
    ("App::PropertyEnumeration", "TangentMethod", "Interpolation",
     "Tangent estimate for the W methods and the cross-boundary directions: "
     + methods.choices_words("tangent", "surface")),
    ("App::PropertyVectorList", "GivenTwists", "Interpolation",
     "Corner twists for Twist = given, in the order u0v0, u1v0, u0v1, u1v1 (set to the "
     "current twists when Twist becomes given; dragged in the 3D edit mode)"),
    ("App::PropertyBool", "LambdaLimit", "Interpolation",
     "Improved twist: use the limit of λ for many spans instead of the value for this span count"),
    ("App::PropertyBool", "Strict", "Interpolation",
     "Refuse a W parameterisation that is undefined on some row or column segment; off "
     "(default): those segments use W0RP magnitudes, listed in FallbackSegments "
     "(docs/methods.md#decision-w-fallback)"),
    ("App::PropertyFloatList", "CustomParametersU", "Interpolation",
     "Row parameters for Parameterisation = Custom (one per row, increasing)"),
    ("App::PropertyFloatList", "CustomParametersV", "Interpolation",
     "Column parameters for Parameterisation = Custom (one per column, increasing)"),
    ("App::PropertyInteger", "Rows", "Results",
     "Number of grid rows (u)"),
    ("App::PropertyInteger", "Columns", "Results",
     "Number of grid columns (v)"),
    ("App::PropertyVectorList", "GridPoints", "Results",
     "The grid used, row by row"),
    ("App::PropertyFloatList", "ParametersU", "Results",
     "Row parameters s_k on [0, 1]"),
    ("App::PropertyFloatList", "ParametersV", "Results",
     "Column parameters t_l on [0, 1]"),
    ("App::PropertyFloatList", "KnotsU", "Results",
     "Flat knot vector in u"),
    ("App::PropertyFloatList", "KnotsV", "Results",
     "Flat knot vector in v"),
    ("App::PropertyVectorList", "Twists", "Results",
     "Corner twists S_uv used, in the order of TwistCorners (empty if unconstrained)"),
    ("App::PropertyStringList", "TwistCorners", "Results",
     "Corner labels of Twists: u0v0, u1v0, u0v1, u1v1 (u1 = last row, v1 = last column)"),
    ("App::PropertyVectorList", "AdiniTwists", "Results",
     "Adini twists, for comparison"),
    ("App::PropertyFloat", "Lambda", "Results",
     "λ used by the improved twist (-1 if none)"),
    ("App::PropertyDistance", "CrossCheckDeviation", "Results",
     "Max distance from this surface to Part.BSplineSurface.interpolate on the same grid"),
    ("App::PropertyFloat", "CrossCheckRelative", "Results",
     "CrossCheckDeviation divided by the grid's bounding-box diagonal"),
    ("App::PropertyString", "CrossCheckNote", "Results",
     "How the cross-check was made"),
    ("App::PropertyBool", "CrossCheckMeasured", "Results",
     "False when OpenCASCADE could not interpolate the data (the deviations are then -1)"),
    ("App::PropertyString", "CrossCheckSummary", "Results",
     "What the cross-check means: agreement with OpenCASCADE on the same system, or the "
     "distance to its own (different) interpolant"),
    ("App::PropertyStringList", "Warnings", "Results",
     "Warnings of the last build"),
    ("App::PropertyStringList", "FallbackSegments", "Results",
     "Row/column segments (counted from 1) where the parameterisation was undefined and W0RP "
     "magnitudes were used (empty: none; Strict refuses instead)"),
) + crosscheck.PROPERTIES
OUTPUTS = ("Rows", "Columns", "GridPoints", "ParametersU", "ParametersV", "KnotsU", "KnotsV",
           "Twists", "TwistCorners", "AdiniTwists", "Lambda", "CrossCheckDeviation",
           "CrossCheckRelative", "CrossCheckNote", "CrossCheckMeasured", "CrossCheckSummary",
           "Warnings", "FallbackSegments") + crosscheck.OUTPUTS
DEFAULTS = dict(Parameterisation="W1", Magnitudes="FO", Knots="natural", Twist="improved",
                Constrained=True, TangentMethod="circle", RowMode="Resample", PointsPerRow=0,
                GridColumns=0, Transpose=False, LambdaLimit=False, DegreeU=(3, 1, 25, 1),
                DegreeV=(3, 1, 25, 1), Lambda=-1.0, Strict=False, **crosscheck.DEFAULTS)
#: the method enumerations: property -> kind of :mod:`nurbs_wb.core.methods`
METHOD_PROPERTIES = {"Parameterisation": "param", "Magnitudes": "mag", "Knots": "knots",
                     "Twist": "twist", "TangentMethod": "tangent"}
ENUMERATIONS = dict({prop: methods.ids(kind, "surface")
                     for prop, kind in METHOD_PROPERTIES.items()}, RowMode=ROW_MODES,
                    **crosscheck.ENUMERATIONS)


KEYWORDS = {"parameterisation": "Parameterisation", "magnitudes": "Magnitudes",
            "knots": "Knots", "twist": "Twist", "constrained": "Constrained",
            "tangent_method": "TangentMethod", "lambda_limit": "LambdaLimit",
            "row_mode": "RowMode", "points_per_row": "PointsPerRow",
            "grid_columns": "GridColumns", "transpose": "Transpose", "strict": "Strict",
            "crosscheck": "CrossCheck"}


# -- the pure build ----------------------------------------------------------------------
class SurfaceResult:
    """Everything one recompute produces (assigned in one go by ``_assign``); ``check`` is
    the OCC cross-check once measured (:mod:`nurbs_wb.features.crosscheck`)."""

    def __init__(self, grid, part_surface, surface, build, check, warnings):
        self.grid, self.part_surface, self.surface = grid, part_surface, surface
        self.build, self.check, self.warnings = build, check, warnings
        self.check_state = ""


def source_grid(obj):
    """``(grid (R, C, 3), warnings)`` of the object's source (links, file, typed grid)."""
    links = [(o, s) for o, s in (obj.Source or []) if o is not None]
    warnings = []
    if links:
        if len(links) == 1 and is_points_object(links[0][0]):
            grid = grid_from_points_object(links[0][0], int(obj.GridColumns))
        else:
            grid, warnings = grid_from_rows(links, str(obj.RowMode), int(obj.PointsPerRow))
    elif obj.GridFile:
        grid = read_object_file(obj, read_grid)
    elif len(obj.TypedGrid):
        cols = int(obj.GridColumns)
        pts = read_vectors(obj, "TypedGrid")
        if cols <= 1 or len(pts) % cols:
            raise InputError("TypedGrid has %d points: set GridColumns to the number of points "
                             "per row (a divisor, at least 2)" % len(pts))
        grid = pts.reshape(-1, cols, 3)
    else:
        raise InputError("the surface has no grid: link sketches/wires (one per row) or a "
                         "Points object (Source), or set GridFile, or type TypedGrid")
    if obj.Transpose:
        grid = grid.transpose(1, 0, 2)
    return np.ascontiguousarray(grid), warnings


def method_keywords(obj):
    """The ``interpolate_surface`` keywords described by the object's properties."""
    kw = dict(parameterisation=str(obj.Parameterisation), magnitudes=str(obj.Magnitudes),
              twist=str(obj.Twist), constrained=bool(obj.Constrained),
              degree=(int(obj.DegreeU), int(obj.DegreeV)), knots=str(obj.Knots),
              tangent_method=str(obj.TangentMethod), lambda_limit=bool(obj.LambdaLimit),
              strict=bool(obj.Strict))
    if kw["parameterisation"] == "Custom":
        if not (len(obj.CustomParametersU) and len(obj.CustomParametersV)):
            raise InputError("Parameterisation is Custom: give CustomParametersU (one per row) "
                             "and CustomParametersV (one per column)")
        kw["params"] = (list(obj.CustomParametersU), list(obj.CustomParametersV))
    if kw["twist"] == "given" and kw["constrained"]:
        kw["twists"] = given_twists(obj)
    return kw


def given_twists(obj):
    """(4, 3) ``GivenTwists`` of a surface whose Twist is given; else InputError."""
    twists = list(getattr(obj, "GivenTwists", []))
    if len(twists) != 4:
        raise InputError("Twist is given but GivenTwists has %d vectors: give the four corner "
                         "twists (%s), or choose a method that computes them"
                         % (len(twists), ", ".join(CORNER_LABELS)))
    return np.array([[v.x, v.y, v.z] for v in twists], dtype=float)


def build_surface(obj):
    """Read the grid and interpolate -> :class:`SurfaceResult` (no side effect; the
    cross-check is measured as ``CrossCheck`` says, see :func:`measure_crosscheck`)."""
    grid, warnings = source_grid(obj)
    keywords = method_keywords(obj)
    surface, build = run_job(lambda progress: interpolate_surface(grid, progress=progress,
                                                                  **keywords),
                             "Interpolating %s (%d x %d)" % (obj.Label, grid.shape[0],
                                                             grid.shape[1]), threadsafe=True)
    part = surface_to_part(surface)
    return SurfaceResult(grid, part, surface, build, None, warnings + list(build.warnings))


def measure_crosscheck(result):
    """The OCC cross-check of a :class:`SurfaceResult`."""
    return surface_crosscheck(result.grid, result.surface, result.build)


def crosscheck_outputs(c):
    """The cross-check outputs of a check record (with its meaning in words)."""
    return dict(CrossCheckDeviation=finite_or_minus_one(c.max_deviation),
                CrossCheckRelative=finite_or_minus_one(c.relative_deviation),
                CrossCheckNote=str(c.note),
                CrossCheckMeasured=bool(np.isfinite(c.max_deviation)),
                CrossCheckSummary=crosscheck_summary(c.mode, c.max_deviation,
                                                     c.relative_deviation, None, c.note,
                                                     "surface"))


def blank_crosscheck():
    """The cross-check outputs while the check is not computed (-1: not measured)."""
    return dict(CrossCheckDeviation=-1.0, CrossCheckRelative=-1.0,
                CrossCheckNote="not computed", CrossCheckMeasured=False,
                CrossCheckSummary=crosscheck_summary("off", -1.0, -1.0))


def _assign(proxy, obj, r):
    """Write a :class:`SurfaceResult`: the shape, the outputs that changed, the check."""
    b = r.build
    obj.Shape = r.part_surface.toShape()
    proxy.write_outputs(obj, dict(
        Rows=int(r.grid.shape[0]), Columns=int(r.grid.shape[1]),
        GridPoints=np.asarray(r.grid, dtype=float).reshape(-1, 3),
        ParametersU=np.asarray(b.parameters_u, dtype=float).tolist(),
        ParametersV=np.asarray(b.parameters_v, dtype=float).tolist(),
        KnotsU=np.asarray(b.knots_u, dtype=float).tolist(),
        KnotsV=np.asarray(b.knots_v, dtype=float).tolist(),
        Twists=[] if b.twists is None else to_vectors(b.twists),
        TwistCorners=[] if b.twists is None else list(CORNER_LABELS),
        AdiniTwists=[] if b.adini_twists is None else to_vectors(b.adini_twists),
        Lambda=-1.0 if b.lam is None else float(b.lam),
        Warnings=[str(w) for w in r.warnings],
        FallbackSegments=["%s %d, segment %d" % (label, curve + 1, k + 1)
                          for label, curve, k in b.fallback_segments]))
    proxy.deliver_crosscheck(obj, r)


# -- the proxy ---------------------------------------------------------------------------

class InterpolatedSurface(DataFileMixin, crosscheck.CrossChecked, FeatureProxy):
    """Proxy of the interpolated surface (never rename: files store this class path)."""

    Type = TYPE
    VIEW_PROVIDER = ("nurbs_wb.gui.vp_interpolated_surface", "ViewProviderInterpolatedSurface", ())
    PROPERTIES = PROPERTIES + data_file_properties("Source")
    OUTPUTS = OUTPUTS + DATA_FILE_OUTPUTS
    HIDDEN = DATA_FILE_HIDDEN
    DEFAULTS, ENUMERATIONS = DEFAULTS, ENUMERATIONS
    KEYWORDS = dict(KEYWORDS, embed_points="EmbedPoints")
    DATA_FILE, EMBED, LINKS = "GridFile", True, "Source"
    PREFERENCES = {"Parameterisation": "Parameterisation", "Magnitudes": "Magnitudes",
                   "Knots": "Knots", "Twist": "Twist", "CrossCheck": "CrossCheck"}
    DISPLAY_PROPERTIES = ("CrossCheck",)

    build = staticmethod(build_surface)
    measure_crosscheck = staticmethod(measure_crosscheck)
    crosscheck_outputs = staticmethod(crosscheck_outputs)
    blank_crosscheck = staticmethod(blank_crosscheck)

    def assign(self, obj, result):
        _assign(self, obj, result)

    def onChanged(self, obj, prop):
        """Twist becoming given starts from the twists in use, so the surface stays."""
        super().onChanged(obj, prop)
        if (prop == "Twist" and obj.Twist == "given" and "Restore" not in obj.State
                and "GivenTwists" in obj.PropertiesList and len(obj.GivenTwists) != 4
                and len(getattr(obj, "Twists", [])) == 4):
            obj.GivenTwists = list(obj.Twists)

    # -- console options that set more than one property ------------------------------
    def option_degree(self, obj, value):
        """``degree=p`` or ``degree=(p, q)``."""
        p, q = (value, value) if np.ndim(value) == 0 else value
        obj.DegreeU, obj.DegreeV = int(p), int(q)

    def option_parameters(self, obj, value):
        """``parameters=(s, t)``: the Custom parameters of the rows and the columns."""
        obj.CustomParametersU = [float(x) for x in value[0]]
        obj.CustomParametersV = [float(x) for x in value[1]]
        obj.Parameterisation = "Custom"

    def option_twists(self, obj, value):
        """``twists=`` (4, 3) corner twists: Twist becomes given."""
        t = np.asarray(value, dtype=float)
        if t.shape != (4, 3) or not np.all(np.isfinite(t)):
            raise InputError("twists must be a finite (4, 3) array in corner order %s"
                             % ", ".join(CORNER_LABELS))
        obj.GivenTwists = to_vectors(t)
        obj.Twist = "given"

    def option_params(self, obj, value):
        deprecated("the surface option params= is now parameters=")
        self.option_parameters(obj, value)


# -- factory -----------------------------------------------------------------------------

@factory(legacy=("source", "file", "grid", "doc", "name"))
def make_interpolated_surface(source=None, *, doc=None, name="InterpolatedSurface", file=None,
                              grid=None, **options):
    """Create an interpolated surface object; returns it, built and valid.

    ``source``: sketches/wires/edges (one per row) or a Points object (see
    :mod:`nurbs_wb.fc.surface_sources`); ``file``: a CSV grid file; ``grid``: an
    ``(R, C, 3)`` array (stored in ``TypedGrid``).  ``options``: core keywords of
    :func:`~nurbs_wb.core.surface_interpolate.interpolate_surface` (``parameterisation``,
    ``magnitudes``, ``twist``, ``constrained``, ``degree``, ``knots``,
    ``tangent_method``, ``lambda_limit``, ``parameters``, ``twists``: the corner twists of
    the given method) or source options (``row_mode``,
    ``points_per_row``, ``grid_columns``, ``transpose``), ``strict`` or property names.
    On bad input a ``NurbsError`` is raised and no object is left in the document.  A W
    parameterisation undefined on some segments uses the W0RP fallback there
    (``FallbackSegments``) unless ``strict=True``.
    """
    def inputs(obj):
        obj.Source = link_sub_list(source)
        if file is not None:
            obj.GridFile = file_property_value(file, obj.Document)
        if grid is not None:
            g = np.asarray(grid, dtype=float)
            if g.ndim != 3 or g.shape[2] != 3:
                raise InputError("grid must be an (R, C, 3) array, got shape %r" % (g.shape,))
            obj.TypedGrid = to_vectors(g.reshape(-1, 3))
            obj.GridColumns = int(g.shape[1])
    return InterpolatedSurface.create(doc, name, inputs, options)


links_value = link_sub_list       # the first release's name


def is_interpolated_surface(obj):
    """True for an object made by :func:`make_interpolated_surface`."""
    return has_proxy_type(obj, TYPE)


__all__ = ["InterpolatedSurface", "make_interpolated_surface", "build_surface", "source_grid",
           "is_interpolated_surface", "NurbsError"]

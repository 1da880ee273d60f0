"""Bézier patches from a Newell .bpt file as a parametric object, with a continuity report.

The shape is :func:`nurbs_wb.fc.bpt_import.patches_shape`: one native ``Part.BezierSurface``
face per patch, sewn along shared edges (a shell, or a compound of shells for models made
of separate surfaces such as the teapot).  The continuity report measures every shared
patch edge (:func:`nurbs_wb.core.continuity.assembly_continuity`): positional gap (C0),
angle between the unit normals (G1) and the jump of the normal curvature (G2), and counts
the collapsed edges (lid apex, bottom).
"""
import os

import FreeCAD
import numpy as np

from nurbs_wb.errors import InputError
from nurbs_wb.features.base import FeatureProxy, factory, teaching_view
from nurbs_wb.features.data_file import (DATA_FILE_HIDDEN, DATA_FILE_OUTPUTS, DataFileMixin,
                                         data_file_properties, file_property_value)
from nurbs_wb.fc.bpt_import import patches_shape
from nurbs_wb.io.bpt import read_bpt

OUTPUTS = ("NumberOfPatches", "NumberOfShells", "SharedEdges", "CollapsedEdges", "MaxC0Gap",
           "MaxG1AngleDeg", "MaxCurvatureMismatch", "ContinuityReport")

#: the Utah teapot shipped with the project
TEAPOT_BPT = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))), "shared", "data", "utah_teapot.bpt")


def teapot_path():
    """Path of the Utah teapot .bpt: ``resources/data/utah_teapot.bpt`` if present, else the
    shared data folder."""
    import nurbs_wb
    own = os.path.join(nurbs_wb.RESOURCES_DIR, "data", "utah_teapot.bpt")
    return own if os.path.isfile(own) else TEAPOT_BPT


def continuity_report(nets, samples=17, tol=1e-9):
    """``(summary dict, text lines)`` of the continuity along all shared patch edges."""
    from nurbs_wb.core.continuity import assembly_continuity, degenerate_edges
    pairs = assembly_continuity(nets, tol=tol, samples=samples)
    collapsed = degenerate_edges(nets, tol)
    gaps = [m["c0_gap"] for *_, m in pairs]
    angles = [m["g1_angle_deg"] for *_, m in pairs if np.isfinite(m["g1_angle_deg"])]
    curv = [m["curvature_mismatch"] for *_, m in pairs if np.isfinite(m["curvature_mismatch"])]
    summary = {"shared_edges": len(pairs), "collapsed_edges": len(collapsed),
               "max_c0_gap": max(gaps) if gaps else 0.0,
               "max_g1_angle_deg": max(angles) if angles else 0.0,
               "max_curvature_mismatch": max(curv) if curv else 0.0}
    lines = ["%d patches, %d shared edges, %d collapsed edges"
             % (len(nets), len(pairs), len(collapsed)),
             "max C0 gap %.3g, max G1 normal angle %.3g deg, max normal-curvature jump %.3g"
             % (summary["max_c0_gap"], summary["max_g1_angle_deg"],
                summary["max_curvature_mismatch"])]
    for i, ei, j, ej, rev, m in pairs:
        lines.append("patch %d %s - patch %d %s%s: gap %.2g, angle %.3g deg, curvature jump "
                     "%.3g" % (i + 1, ei, j + 1, ej, " (reversed)" if rev else "",
                               m["c0_gap"], m["g1_angle_deg"], m["curvature_mismatch"]))
    return summary, lines


PROPERTIES = (
    ("App::PropertyFile", "FileName", "Patches",
     "Newell .bpt file"),
    ("App::PropertyBool", "Sew", "Patches",
     "Sew the faces along shared edges into shells"),
    ("App::PropertyBool", "CheckContinuity", "Patches",
     "Measure C0/G1 along the shared patch edges"),
    ("App::PropertyInteger", "NumberOfPatches", "Result",
     "Faces"),
    ("App::PropertyInteger", "NumberOfShells", "Result",
     "Connected sewn parts"),
    ("App::PropertyInteger", "SharedEdges", "Result",
     "Patch edges shared by two patches"),
    ("App::PropertyInteger", "CollapsedEdges", "Result",
     "Patch edges collapsed to a point"),
    ("App::PropertyDistance", "MaxC0Gap", "Result",
     "Largest positional gap along shared edges"),
    ("App::PropertyAngle", "MaxG1AngleDeg", "Result",
     "Largest angle between the normals across shared edges (deg)"),
    ("App::PropertyFloat", "MaxCurvatureMismatch", "Result",
     "Largest jump of the normal curvature across shared edges (G2 check)"),
    ("App::PropertyStringList", "ContinuityReport", "Result",
     "One line per shared edge"),
)


class BezierPatches(DataFileMixin, FeatureProxy):
    """Proxy: the patches of a .bpt file (re-read on recompute; not embedded: the saved
    shape is what a document keeps when its file may not be read)."""

    VIEW_PROVIDER = teaching_view("NurbsWB_ImportBPT")
    PROPERTIES = PROPERTIES + data_file_properties("Patches", embed=False)
    OUTPUTS = OUTPUTS + DATA_FILE_OUTPUTS
    HIDDEN = ("DataFileStamp",)
    DATA_FILE = "FileName"
    DEFAULTS = dict(Sew=True, CheckContinuity=True)
    KEYWORDS = {"sew": "Sew", "check_continuity": "CheckContinuity"}

    def build(self, obj):
        if not obj.FileName:
            raise InputError("no .bpt file: set FileName")
        nets = self.read_data_file(obj, read_bpt)
        shape = patches_shape(nets, sew=obj.Sew)
        if obj.CheckContinuity:
            summary, lines = continuity_report(nets)
        else:
            summary, lines = {"shared_edges": 0, "collapsed_edges": 0, "max_c0_gap": 0.0,
                              "max_g1_angle_deg": 0.0, "max_curvature_mismatch": 0.0}, \
                ["continuity not checked"]
        return nets, shape, summary, lines

    def assign(self, obj, result):
        nets, shape, summary, lines = result
        obj.Shape = shape
        obj.NumberOfPatches = len(nets)
        obj.NumberOfShells = len(shape.Shells)
        obj.SharedEdges = summary["shared_edges"]
        obj.CollapsedEdges = summary["collapsed_edges"]
        obj.MaxC0Gap = float(summary["max_c0_gap"])
        obj.MaxG1AngleDeg = float(summary["max_g1_angle_deg"])
        obj.MaxCurvatureMismatch = float(summary["max_curvature_mismatch"])
        obj.ContinuityReport = lines


@factory(legacy=("source", "doc", "name", "sew", "check_continuity"))
def make_bezier_patches(source=None, *, doc=None, name="BezierPatches", sew=True,
                        check_continuity=True, **options):
    """Parametric Bézier-patch object reading the .bpt file ``source`` (a path)."""
    if source is None:
        raise InputError("no .bpt file: give its path")
    path = os.fspath(source)

    def inputs(obj):
        obj.FileName = file_property_value(path, obj.Document)
    options.update(sew=bool(sew), check_continuity=bool(check_continuity))
    label = os.path.splitext(os.path.basename(path))[0] or name
    return BezierPatches.create(doc, name, inputs, options, label=label)


@factory(legacy=("doc",))
def make_teapot(source=None, *, doc=None, name="Teapot", **options):
    """The Utah teapot (32 bicubic patches) with its continuity report."""
    obj = make_bezier_patches(teapot_path(), doc=doc, name=name, **options)
    obj.Label = "Utah teapot"
    if FreeCAD.GuiUp:
        obj.ViewObject.IconName = "NurbsWB_Teapot"
    return obj

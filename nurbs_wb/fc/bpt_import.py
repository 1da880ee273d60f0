"""Import of Newell-format Bézier patch files (.bpt) as native ``Part.BezierSurface`` faces.

FreeCAD importer module: ``open(filename)`` and ``insert(filename, docname)`` (registered by
the workbench's ``Init.py`` with ``FreeCAD.addImportType("Bezier patches (*.bpt)",
"nurbs_wb.fc.bpt_import")``), plus :func:`import_bpt` for scripts.

One face per patch; the faces are sewn along shared patch edges (OCC
``BRepBuilderAPI_Sewing`` through ``Shape.sewShape``).  A connected set of patches gives
one ``Part.Shell``; a model made of several separate surfaces -- the Utah teapot is four:
body (rim, body and bottom, 16 patches), handle, spout and lid -- gives a compound of one
shell per connected part, with every face kept.
"""
import os

import FreeCAD
import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import bezier_surface_to_part
from nurbs_wb.io.bpt import read_bpt

#: sewing tolerance (model units): patch corners of the classic files agree exactly
SEW_TOLERANCE = 1e-7


def bezier_faces(nets):
    """One ``Part.Face`` of a ``Part.BezierSurface`` per control net."""
    faces = []
    for k, net in enumerate(nets):
        face = bezier_surface_to_part(net).toShape()
        if face.isNull():
            raise InputError("patch %d gives no face (degenerate control net?)" % (k + 1))
        faces.append(face)
    if not faces:
        raise InputError("no patches to import")
    return faces


def patches_shape(nets, sew=True, tolerance=SEW_TOLERANCE):
    """Sewn shape of the patches: a ``Shell`` if connected, else a compound of shells."""
    return sewn_shape(bezier_faces(nets), sew, tolerance)


def sewn_shape(faces, sew=True, tolerance=SEW_TOLERANCE):
    """Faces sewn into a ``Shell`` if connected, else a compound of shells."""
    if not sew:
        return Part.Compound(faces)
    sewn = Part.Compound(faces)
    sewn.sewShape(tolerance)
    shells = sewn.Shells
    loose = [f for f in sewn.Faces if not any(f.isSame(g) for s in shells for g in s.Faces)]
    parts = list(shells) + [Part.Shell([f]) for f in loose]
    return parts[0] if len(parts) == 1 else Part.Compound(parts)


def bpt_shape(source=None, *, sew=True, text=None):
    """The shape of a .bpt file (a path or a file object) or of its ``text``: see
    :func:`patches_shape`."""
    return patches_shape(read_bpt(source, text=text), sew=sew)


def import_bpt(path, doc=None, name=None):
    """Add a plain ``Part::Feature`` holding the patches of ``path`` to ``doc``; return it.

    For a parametric object (re-reads the file, continuity report) use
    ``nurbs_wb.features.bezier_patches.make_bezier_patches``.
    """
    doc = doc or FreeCAD.ActiveDocument or FreeCAD.newDocument()
    shape = bpt_shape(os.fspath(path))
    label = name or os.path.splitext(os.path.basename(os.fspath(path)))[0] or "BezierPatches"
    obj = doc.addObject("Part::Feature", "BezierPatches")
    obj.Label = label
    obj.Shape = shape
    doc.recompute()
    return obj


def open(filename):  # noqa: A001  (FreeCAD importer API)
    """FreeCAD importer: a new document holding the patches of ``filename``."""
    docname = os.path.splitext(os.path.basename(filename))[0] or "BezierPatches"
    doc = FreeCAD.newDocument(docname)
    import_bpt(filename, doc)
    return doc


def insert(filename, docname):
    """FreeCAD importer: add the patches of ``filename`` to the document ``docname``."""
    try:
        doc = FreeCAD.getDocument(docname)
    except NameError:
        doc = FreeCAD.newDocument(docname)
    return import_bpt(filename, doc)

"""Part shapes of section and network surfaces: the face, and a solid when asked.

A solid needs a closed boundary: a surface closed across its sections whose sections are
closed (a ring) is sewn to a closed shell on its own; an open-ended one through closed
sections gets planar caps on its first and last section (docs/methods.md#surface-sections).
"""
import Part

from nurbs_wb.errors import InputError
from nurbs_wb.fc.convert import curve_to_part, surface_to_part

#: sewing tolerance relative to the shape's size
SEW_TOLERANCE = 1e-7


def surface_face(surface):
    """``(Part.BSplineSurface, Part.Face)`` of a core surface."""
    ps = surface_to_part(surface)
    return ps, ps.toShape()


def _cap(curve, which):
    try:
        return Part.Face(Part.Wire(curve_to_part(curve).toShape()))
    except Part.OCCError:
        raise InputError("a solid needs a planar %s section to close it; untick Solid or "
                         "use a planar section" % which)


def solid_shape(face, record):
    """A solid bounded by ``face`` (and caps on the end sections if it is open-ended)."""
    if not record.closed_sections:
        raise InputError("a solid needs closed sections; untick Solid or use closed "
                         "sketches/wires")
    faces = [face]
    if not record.closed:
        faces += [_cap(record.sections[0], "first"), _cap(record.sections[-1], "last")]
    shell = Part.Shell(faces)
    if not shell.isClosed():
        size = face.BoundBox.DiagonalLength
        sewn = Part.Shape(shell)
        sewn.sewShape(SEW_TOLERANCE * size)
        shells = sewn.Shells
        if len(shells) != 1 or not shells[0].isClosed():
            raise InputError("the surface and its caps do not close a volume; untick Solid")
        shell = shells[0]
    solid = Part.Solid(shell)
    if solid.Volume < 0:
        solid.reverse()
    return solid

"""Per-point properties read and written in bulk (vector lists, Points objects).

Setting or reading an ``App::PropertyVectorList`` of 10^5 points goes through 10^5 Python
``FreeCAD.Vector`` objects (tens of milliseconds, several times OCC's interpolation of those
points).  FreeCAD serialises such a property itself (``dumpPropertyContent`` /
``restorePropertyContent``: a zip holding a small XML and the binary data, a 32-bit count
and the coordinates), so :func:`read_vectors` and :func:`write_vectors` move the
coordinates as one numpy buffer through that format.  The format is checked: a data size
that does not match the count, or a first bulk write that does not read back equal (another
FreeCAD version), switches to the plain property access for the rest of the session.

:func:`points_object_array` reads a ``Points::Feature``'s points (single precision in its
kernel, the kernel's placement applied) the same way.
"""
import io
import re
import zipfile

import numpy as np

from nurbs_wb.fc.convert import to_array, to_vectors

_XML = "Persistence.xml"
_STATE = {"bulk": True, "checked": False}     # bulk access usable; first write verified


def _entries(blob):
    """``(xml text, {file name: bytes})`` of a dumped property."""
    with zipfile.ZipFile(io.BytesIO(bytes(blob))) as z:
        files = {n: z.read(n) for n in z.namelist()}
    return files.pop(_XML, b"").decode("utf-8", "replace"), files


def property_digest(obj, name):
    """A hash of the content of ``obj.<name>`` as FreeCAD serialises it (the zip's entries,
    not the zip itself: its entries carry the time of the dump), to tell whether the property
    changed without reading it point by point."""
    xml, files = _entries(obj.dumpPropertyContent(name, Compression=0))
    return hash((xml, tuple(sorted(files.items()))))


def _counted(data, itemsize):
    """``(count, coordinates (count, 3))`` of ``uint32 count + coordinates``, or None."""
    if len(data) < 4:
        return None
    n = int(np.frombuffer(data[:4], "<u4")[0])
    if len(data) != 4 + 3 * itemsize * n:
        return None
    return np.frombuffer(data[4:], "<f%d" % itemsize).reshape(n, 3)


def read_vectors(obj, name):
    """``(N, 3)`` array of the vector list ``obj.<name>``."""
    if _STATE["bulk"]:
        try:
            xml, files = _entries(obj.dumpPropertyContent(name, Compression=0))
            m = re.search(r'file="([^"]*)"', xml)
            if m and m.group(1) in files:
                pts = _counted(files[m.group(1)], 8)
                if pts is not None:
                    return pts.astype(float)
        except Exception:        # not available in this FreeCAD: the plain way
            pass
    return to_array(getattr(obj, name)).reshape(-1, 3)


def write_vectors(obj, name, points):
    """Set the vector list ``obj.<name>`` to ``points`` (``(N, 3)``)."""
    P = np.ascontiguousarray(np.asarray(points, dtype="<f8").reshape(-1, 3))
    if _STATE["bulk"] and len(P):
        try:
            blob = io.BytesIO()
            with zipfile.ZipFile(blob, "w", zipfile.ZIP_STORED) as z:
                z.writestr(_XML, '<?xml version="1.0" encoding="utf-8" ?>\n<Content>\n'
                                 '<VectorList file="data"/>\n</Content>\n')
                z.writestr("data", np.uint32(len(P)).tobytes() + P.tobytes())
            obj.restorePropertyContent(name, bytearray(blob.getvalue()))
            if _STATE["checked"]:
                return
            _STATE["checked"] = True
            if np.array_equal(to_array(getattr(obj, name)).reshape(-1, 3), P):
                return
        except Exception:
            pass
        _STATE["bulk"] = False       # this FreeCAD reads the data otherwise
    setattr(obj, name, to_vectors(P))


def points_object_array(obj):
    """``(N, 3)`` points of a ``Points::Feature`` (``obj.Points.Points``: the kernel's single
    precision points with its placement applied)."""
    if _STATE["bulk"]:
        try:
            xml, files = _entries(obj.dumpPropertyContent("Points", Compression=0))
            m = re.search(r'file="([^"]*)"', xml)
            if m and m.group(1) in files:
                pts = _counted(files[m.group(1)], 4)
                if pts is not None:
                    m4 = obj.Points.Placement.toMatrix()     # full precision (the XML has 6 digits)
                    M = np.array(m4.A, dtype=float).reshape(4, 4)
                    local = pts.astype(float)
                    return local if np.array_equal(M, np.eye(4)) else _transformed(local, M)
        except Exception:
            pass
    return to_array(obj.Points.Points).reshape(-1, 3)


def _transformed(P, M):
    """``M * p`` for every row of ``P`` in the order of ``Base::Matrix4D`` (row by row)."""
    x, y, z = P[:, 0], P[:, 1], P[:, 2]
    return np.column_stack([M[r, 0] * x + M[r, 1] * y + M[r, 2] * z + M[r, 3]
                            for r in range(3)])

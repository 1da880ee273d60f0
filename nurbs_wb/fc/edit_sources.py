"""Where the points the 3D edit mode moves come from, and how a move is written back
(docs/methods.md#editing-write-back).

Curve data points (:func:`curve_edit_source`):

* **typed points** (``TypedPoints``, the object's own list): edited in place;
* **sketch vertices** (``Source`` links sketches, whole or through their ``VertexN`` /
  ``EdgeN``): every data point is one or more vertices of the sketch geometry (geometry
  id and point position: 1 start, 2 end, 1 for a point), found by position.  A move goes
  through the sketch's solver (``SketchObject.movePoint``), so a constrained point moves
  only as far as its constraints allow; :func:`move_sketch_point` returns where it went;
* anything else (a points file, a Points object, vertices or edges of other shapes, a
  Draft wire): the curve switches to embedded points first (:func:`embed_curve_points`:
  the data points become its ``TypedPoints``, ``Source`` and ``PointsFile`` are cleared;
  the curve is unchanged).

Tangents (:func:`set_point_tangent`, :func:`clear_point_tangent`) live in the curve object
(its point constraints and end conditions), whatever the points' source.

Surface grid points (:func:`surface_edit_source`): a typed grid (``TypedGrid``) is edited
in place (``Transpose`` taken into account); any other grid is embedded first
(:func:`embed_surface_grid`).  Nothing here recomputes: the caller does, inside its undo
transaction.
"""
from dataclasses import dataclass, field

import numpy as np

import FreeCAD
import Part

from nurbs_wb.core.scale import box_diagonal
from nurbs_wb.fc.convert import to_array, to_vectors
from nurbs_wb.fc.links import link_entries
from nurbs_wb.fc.points import COINCIDENT, apply_placement, sketch_flags

#: how a source is edited
KINDS = ("typed", "sketch", "embed")


@dataclass
class EditSource:
    """How the points of one object are edited.

    ``kind``: ``typed`` (in place), ``sketch`` (through the solver, ``refs[k]`` the sketch
    vertices ``[(sketch, geo id, pos)]`` of data point ``k``) or ``embed`` (the points
    are copied into the object first; ``reason`` says where they come from now).
    """
    kind: str
    refs: list = field(default_factory=list)
    reason: str = ""

    def sketch_of(self, index):
        """The sketch of data point ``index`` (sketch sources), else None."""
        if self.kind != "sketch" or not self.refs[index]:
            return None
        return self.refs[index][0][0]


# -- curves -------------------------------------------------------------------------------

def sketch_vertices(sketch):
    """``(refs [(geo id, pos)], global points (K, 3))`` of every vertex of the sketch's
    geometry that can be a data point (internal-alignment geometry skipped)."""
    refs, local = [], []
    for geo_id, (geo, (_, internal)) in enumerate(zip(sketch.Geometry, sketch_flags(sketch))):
        if internal:
            continue
        if isinstance(geo, Part.Point):
            refs.append((geo_id, 1))
            local.append([geo.X, geo.Y, geo.Z])
        elif hasattr(geo, "StartPoint"):
            for pos, v in ((1, geo.StartPoint), (2, geo.EndPoint)):
                refs.append((geo_id, pos))
                local.append([v.x, v.y, v.z])
    pts = np.array(local, dtype=float).reshape(-1, 3)
    return refs, apply_placement(sketch.getGlobalPlacement(), pts)


def _sketches(obj):
    """The linked objects of ``obj.Source`` if they are all sketches, else None."""
    objects = [o for o, _ in link_entries(obj.Source)]
    if objects and all(o.isDerivedFrom("Sketcher::SketchObject") for o in objects):
        return list({o.Name: o for o in objects}.values())
    return None


def _tolerance(points):
    diag = box_diagonal(points) if len(points) else 0.0
    return max(COINCIDENT, 1e-9 * diag)


def _sketch_refs(sketches, points):
    """Per data point the sketch vertices at its position (an empty list: none)."""
    tol = _tolerance(points)
    found = [[] for _ in points]
    for sketch in sketches:
        refs, xyz = sketch_vertices(sketch)
        if not len(xyz):
            continue
        d = np.linalg.norm(points[:, None, :] - xyz[None, :, :], axis=2)
        for k, j in zip(*np.nonzero(d <= tol)):
            found[k].append((sketch,) + refs[j])
    return found


def _source_description(obj):
    if len(obj.Source):
        names = ", ".join(o.Label for o, _ in link_entries(obj.Source))
        return "the points come from %s, which the edit mode cannot move" % names
    return ("the points come from the file %s, which the edit mode cannot change"
            % obj.PointsFile)


def curve_edit_source(obj, points=None):
    """:class:`EditSource` of an interpolated curve's data points ``points`` (N, 3) as its
    source gives them now (default: ``DataPoints``, those of the last good build)."""
    points = to_array(obj.DataPoints) if points is None else np.asarray(points, dtype=float)
    if not len(obj.Source) and not obj.PointsFile:
        return EditSource("typed")
    sketches = _sketches(obj)
    if sketches is not None:
        refs = _sketch_refs(sketches, points)
        if all(refs):
            return EditSource("sketch", refs)
    return EditSource("embed", reason=_source_description(obj))


def embed_curve_points(obj, points=None):
    """Copy the curve's data points (``points``, default ``DataPoints``) into
    ``TypedPoints`` and clear ``Source`` and ``PointsFile``: the curve no longer follows
    its source (the shape does not change)."""
    obj.TypedPoints = (list(obj.DataPoints) if points is None
                       else to_vectors(np.asarray(points, dtype=float).reshape(-1, 3)))
    obj.Source = []
    obj.PointsFile = ""


def sketch_normal(sketch):
    """Unit normal of a sketch's plane (global)."""
    n = sketch.getGlobalPlacement().Rotation.multVec(FreeCAD.Vector(0, 0, 1))
    return np.array([n.x, n.y, n.z])


def read_point(refs):
    """Global position of the sketch vertex ``refs[0]`` (``(sketch, geo id, pos)``)."""
    sketch, geo, pos = refs[0]
    v = sketch.getPoint(geo, pos)
    return apply_placement(sketch.getGlobalPlacement(), [[v.x, v.y, v.z]])[0]


def read_sketch_points(source):
    """(N, 3) global data points of a sketch :class:`EditSource` as the sketches hold
    them now (after solver moves, before any recompute)."""
    return np.array([read_point(r) for r in source.refs]).reshape(-1, 3)


def move_sketch_point(refs, position):
    """Move the sketch vertices ``refs`` of one data point towards the global
    ``position`` through the sketch's solver; returns the global position reached.

    The target is taken into the sketch's plane; each vertex not already there is moved
    (coincident vertices without a coincidence constraint move too).  A move the solver
    refuses leaves the vertex where it was."""
    sketch = refs[0][0]
    inverse = sketch.getGlobalPlacement().inverse()
    local = inverse.multVec(FreeCAD.Vector(*[float(x) for x in position]))
    local.z = 0.0
    tol = COINCIDENT
    for sk, geo, pos in refs:
        if (sk.getPoint(geo, pos) - local).Length <= tol:
            continue
        try:
            sk.movePoint(geo, pos, local, 0)
        except ValueError:
            pass            # the solver could not move it: it stays
    return read_point(refs)


def set_typed_points(obj, points):
    """Write ``points`` (N, 3) into the curve's ``TypedPoints``."""
    obj.TypedPoints = to_vectors(np.asarray(points, dtype=float).reshape(-1, 3))


def _is_end(obj, index, n_points):
    return not obj.Closed and index in (0, n_points - 1)


def set_point_tangent(obj, index, n_points, tangent, magnitude):
    """Make the tangent at data point ``index`` given: ``C'(s_k) = magnitude * tangent``
    (a dragged tangent handle; docs/methods.md#constraints).

    A point inside (every point of a closed curve) is added to or replaced in
    ``TangentPoints``/``PointTangents``/``PointMagnitudes``; an open curve's end gets
    ``<End>From = Typed`` with ``<End>Tangent`` (a free end becomes a tangent end) and the
    end magnitudes become Custom, the other end keeping its current value
    (``EndMagnitudes``; an unconstrained curve becomes constrained with its other end free).
    """
    t = FreeCAD.Vector(*[float(x) for x in tangent])
    tau = float(magnitude)
    if _is_end(obj, index, n_points):
        i = 0 if index == 0 else 1
        end, other = ("Start", "End") if i == 0 else ("End", "Start")
        if not obj.Constrained:
            obj.Constrained = True
            setattr(obj, end + "Condition", "Tangent")
            setattr(obj, other + "Condition", "Free")
        elif getattr(obj, end + "Condition") == "Free":
            setattr(obj, end + "Condition", "Tangent")
        setattr(obj, end + "From", "Typed")
        setattr(obj, end + "Tangent", t)
        taus = [float(x) for x in obj.EndMagnitudes] if len(obj.EndMagnitudes) == 2 \
            else [0.0, 0.0]
        taus[i] = tau
        if not taus[1 - i] > 0:
            taus[1 - i] = tau           # a free end's value is not used (Custom needs two)
        obj.CustomEndMagnitudes = taus
        obj.Magnitudes = "Custom"
        return
    numbers = [int(k) for k in obj.TangentPoints]
    tangents = list(obj.PointTangents)
    mags = [float(m) for m in obj.PointMagnitudes] or [0.0] * len(numbers)
    if index + 1 in numbers:
        j = numbers.index(index + 1)
        tangents[j], mags[j] = t, tau
    else:
        numbers.append(index + 1)
        tangents.append(t)
        mags.append(tau)
    obj.TangentPoints, obj.PointTangents, obj.PointMagnitudes = numbers, tangents, mags


def clear_point_tangent(obj, index, n_points):
    """The tangent at data point ``index`` is estimated again (an end: ``<End>From =
    Estimated``; its magnitude stays as the Magnitudes method gives it)."""
    if _is_end(obj, index, n_points):
        setattr(obj, ("Start" if index == 0 else "End") + "From", "Estimated")
        return
    numbers = [int(k) for k in obj.TangentPoints]
    if index + 1 not in numbers:
        return
    j = numbers.index(index + 1)
    mags = list(obj.PointMagnitudes)
    obj.TangentPoints = numbers[:j] + numbers[j + 1:]
    obj.PointTangents = list(obj.PointTangents)[:j] + list(obj.PointTangents)[j + 1:]
    if mags:
        obj.PointMagnitudes = mags[:j] + mags[j + 1:]
    curved = [int(k) for k in obj.CurvaturePoints]
    if index + 1 in curved:
        c = curved.index(index + 1)
        obj.CurvaturePoints = curved[:c] + curved[c + 1:]
        obj.PointCurvatures = list(obj.PointCurvatures)[:c] + list(obj.PointCurvatures)[c + 1:]


def given_tangents(obj, n_points):
    """Indices (0-based) of the data points whose tangent is given (typed ends, typed point
    tangents)."""
    out = {int(k) - 1 for k in obj.TangentPoints if 1 <= int(k) <= n_points}
    if not obj.Closed and obj.Constrained:
        for end, k in (("Start", 0), ("End", n_points - 1)):
            if getattr(obj, end + "Condition") != "Free" and getattr(obj, end + "From") != \
                    "Estimated":
                out.add(k)
    return sorted(out)


# -- surfaces -----------------------------------------------------------------------------

def surface_edit_source(obj):
    """:class:`EditSource` of an interpolated surface's grid (``typed`` or ``embed``)."""
    if not len(obj.Source) and not obj.GridFile:
        return EditSource("typed")
    if len(obj.Source):
        names = ", ".join(o.Label for o, _ in link_entries(obj.Source))
        reason = "the grid comes from %s, which the edit mode cannot move" % names
    else:
        reason = ("the grid comes from the file %s, which the edit mode cannot change"
                  % obj.GridFile)
    return EditSource("embed", reason=reason)


def embed_surface_grid(obj):
    """Copy the grid used (``GridPoints``, after ``Transpose``) into ``TypedGrid`` and clear
    ``Source``, ``GridFile`` and ``Transpose``: the surface does not change."""
    obj.TypedGrid = list(obj.GridPoints)
    obj.GridColumns = int(obj.Columns)
    obj.Transpose = False
    obj.Source = []
    obj.GridFile = ""


def set_typed_grid(obj, grid):
    """Write the grid used ``grid`` (R, C, 3) into ``TypedGrid`` (transposed back when the
    object transposes its typed grid)."""
    g = np.asarray(grid, dtype=float)
    typed = g.transpose(1, 0, 2) if obj.Transpose else g
    obj.TypedGrid = to_vectors(typed.reshape(-1, 3))
    obj.GridColumns = int(typed.shape[1])

"""Point grids ``(R, C, 3)`` for surface interpolation, from files and document objects.

Grid index convention (as in :mod:`nurbs_wb.core.surface_interpolate`): ``grid[k, l]``,
``k`` = row (u direction), ``l`` = column (v direction).

**CSV grid files** are read and written by :mod:`nurbs_wb.io.grid_file`.

**Rows from document objects** (:func:`grid_from_rows`): each linked sketch, wire,
edge (or sub-element list) is one grid row, either ``Resample`` (its edges joined
into one wire and sampled at ``count`` points equally spaced by arc length) or
``Vertices`` (its vertices, read by :func:`nurbs_wb.fc.points.points_from_object`;
every row must have the same count).  A single linked object with several picked
edges (or, not a sketch, with several wires) gives one row per edge (wire).  Rows
drawn in the opposite direction to the first are reversed (recorded in the warnings).

**Structured Points object** (:func:`grid_from_points_object`): a
``Points::Structured`` (``Height`` rows of ``Width`` points, row-major), or any
Points object with the number of columns given.
"""
import numpy as np

from nurbs_wb.errors import InputError
from nurbs_wb.fc.property_io import points_object_array

ROW_MODES = ("Resample", "Vertices")


# -- document objects -------------------------------------------------------------------
def _row_shape(obj, subs):
    """Global shape of one linked row (the object or its listed sub-elements)."""
    import Part
    if subs:
        shapes = [Part.getShape(obj, s, needSubElement=True) for s in subs]
        edges = [e for sh in shapes for e in sh.Edges]
    else:
        edges = Part.getShape(obj).Edges
    if not edges:
        raise InputError("%s has no edges to resample: link sketches, wires or edges, or use "
                         "RowMode Vertices" % obj.Label)
    return edges


def _has_edges(obj, subs):
    import Part
    if subs:
        return any(Part.getShape(obj, x, needSubElement=True).Edges for x in subs)
    return bool(Part.getShape(obj).Edges)


def _resample_row(obj, subs, count):
    import Part
    edges = _row_shape(obj, subs)
    groups = Part.sortEdges(edges) if hasattr(Part, "sortEdges") else [Part.__sortEdges__(edges)]
    if len(groups) != 1:
        raise InputError("the edges of %s do not form one connected chain (%d pieces): one "
                         "row needs one wire" % (obj.Label, len(groups)))
    wire = Part.Wire(groups[0])
    pts = wire.discretize(Number=int(count))
    return np.array([[p.x, p.y, p.z] for p in pts], dtype=float)


def _expand_single(items):
    """One linked object holding several rows: its listed edges, else its wires, one per row."""
    if len(items) != 1:
        return items
    obj, subs = items[0]
    if len(subs) >= 2 and all(x.startswith("Edge") for x in subs):
        return [(obj, [x]) for x in subs]
    if not subs and not obj.isDerivedFrom("Sketcher::SketchObject"):
        shape = getattr(obj, "Shape", None)
        wires = shape.Wires if shape is not None and not shape.isNull() else []
        if len(wires) >= 2:
            return [(obj, ["Wire%d" % (i + 1)]) for i in range(len(wires))]
    return items


def grid_from_rows(links, mode="Resample", count=0):
    """``(grid, warnings)`` with one grid row per linked object (module docstring).

    ``links``: ``[(obj, [subs]), ...]``; ``count``: points per row for ``Resample``
    (0 = the largest vertex count of the rows, at least 4).
    """
    from nurbs_wb.fc.links import link_entries
    if mode not in ROW_MODES:
        raise InputError("unknown row mode %r; valid: %s" % (mode, ", ".join(ROW_MODES)))
    items = _expand_single(link_entries(links))
    if len(items) < 2:
        raise InputError("a grid needs at least 2 rows: link 2 or more sketches, wires or "
                         "edges (one per row), got %d" % len(items))
    warnings = []
    rows = _vertex_rows(items) if mode == "Vertices" else \
        _resampled_rows(items, int(count), warnings)
    return _oriented(np.array(rows, dtype=float), items, warnings), warnings


def _vertex_rows(items):
    """The vertices of each row (RowMode Vertices): all rows must have the same count."""
    from nurbs_wb.fc.points import points_from_object
    rows = [points_from_object(o, s) for o, s in items]
    counts = [len(r) for r in rows]
    if len(set(counts)) != 1:
        bad = next(i for i, n in enumerate(counts) if n != counts[0])
        raise InputError("ragged grid: row 0 (%s) has %d vertices but row %d (%s) has %d; "
                         "use RowMode Resample or give every row the same count"
                         % (items[0][0].Label, counts[0], bad, items[bad][0].Label,
                            counts[bad]))
    return rows


def _resampled_rows(items, n, warnings):
    """``n`` points per row (RowMode Resample; ``n <= 0``: see :func:`grid_from_rows`);
    rows without edges (e.g. sketches of points) are taken point by point."""
    from nurbs_wb.fc.points import points_from_object
    fixed = {i: points_from_object(o, s) for i, (o, s) in enumerate(items)
             if not _has_edges(o, s)}
    if n <= 0:
        n = (len(next(iter(fixed.values()))) if fixed else
             max(4, max(len(points_from_object(o, s)) for o, s in items)))
    if n < 2:
        raise InputError("PointsPerRow must be at least 2 (got %d)" % n)
    for i, pts in fixed.items():
        if len(pts) != n:
            raise InputError("ragged grid: %s has no edges, so its %d points are used as "
                             "they are, but the rows need %d points each; give every "
                             "point row the same count" % (items[i][0].Label, len(pts), n))
    if fixed:
        warnings.append("%d row(s) without edges are used point by point (%s)"
                        % (len(fixed), ", ".join(items[i][0].Label for i in fixed)))
    return [fixed[i] if i in fixed else _resample_row(o, s, n)
            for i, (o, s) in enumerate(items)]


def _oriented(grid, items, warnings):
    """``grid`` with each row running the way of the row before it (reversed ones named)."""
    for k in range(1, len(grid)):
        same = np.linalg.norm(grid[k] - grid[k - 1], axis=1).sum()
        flipped = np.linalg.norm(grid[k][::-1] - grid[k - 1], axis=1).sum()
        if flipped < same:
            grid[k] = grid[k][::-1]
            warnings.append("row %d (%s) runs the other way; it was reversed"
                            % (k, items[k][0].Label))
    return grid


def grid_from_points_object(obj, columns=0):
    """Grid of a Points object: ``Points::Structured`` (Width × Height) or ``columns`` given."""
    pts = points_object_array(obj)
    if not len(pts):
        raise InputError("Points object %s is empty" % obj.Label)
    width = int(columns) if columns else int(getattr(obj, "Width", 0) or 0)
    if width <= 0:
        raise InputError("%s is not a structured Points object: set GridColumns to the number "
                         "of points per row" % obj.Label)
    if len(pts) % width:
        raise InputError("%s has %d points, not a multiple of %d points per row"
                         % (obj.Label, len(pts), width))
    return pts.reshape(-1, width, 3)


def is_points_object(obj):
    return obj is not None and obj.isDerivedFrom("Points::Feature")


def __getattr__(name):
    """``read_grid``/``write_grid`` moved to :mod:`nurbs_wb.io.grid_file` (deprecated here)."""
    if name in ("read_grid", "write_grid"):
        from nurbs_wb.deprecation import warn
        from nurbs_wb.io import grid_file
        warn("nurbs_wb.fc.surface_sources.%s is deprecated; use nurbs_wb.io.grid_file.%s"
             % (name, name))
        return getattr(grid_file, name)
    raise AttributeError("module 'nurbs_wb.fc.surface_sources' has no attribute %r" % name)

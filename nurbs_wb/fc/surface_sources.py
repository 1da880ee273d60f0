"""Point grids ``(R, C, 3)`` for surface interpolation, from files and document objects.

Grid index convention (as in :mod:`nurbs_wb.core.surface_interpolate`): ``grid[k, l]``,
``k`` = row (u direction), ``l`` = column (v direction).

**CSV grid file** (:func:`read_grid`), one point per line, separators comma,
semicolon, tab or spaces; ``#`` / ``//`` comments.  Two layouts:

1. *Rows separated by blank lines*: each block of consecutive lines ``x, y, z``
   (or ``x, y``: z = 0) is one grid row; every row has the same number of points.
   An optional header line ``x,y,z`` is allowed.
2. *Index columns*: a header naming a row column (``row``, ``i`` or ``k``) and a
   column column (``col``, ``column``, ``j`` or ``l``) plus ``x, y, z`` in any order,
   e.g. ``row,col,x,y,z``; or, without a header, exactly five numbers per line
   ``row col x y z`` with integer ``row``/``col``.  Indices may start at 0 or 1 (the
   smallest is the first); every (row, col) pair must appear exactly once; blank
   lines are then ignored.

Malformed files raise :class:`~nurbs_wb.errors.FileFormatError` with the line number.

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
import os
import re

import numpy as np

from nurbs_wb.errors import FileFormatError, InputError

ROW_MODES = ("Resample", "Vertices")
_ROW_NAMES = ("row", "i", "k")
_COL_NAMES = ("col", "column", "j", "l")
_SPLIT = re.compile(r"[,;\s]+")


# -- CSV grid files ---------------------------------------------------------------------
def _load(path_or_text):
    if isinstance(path_or_text, os.PathLike) or (isinstance(path_or_text, str)
                                                 and "\n" not in path_or_text):
        path = os.fspath(path_or_text)
        try:
            with open(path, "r", encoding="utf-8-sig") as fh:
                return fh.read(), path
        except OSError as exc:
            raise FileFormatError("cannot read the grid file: %s" % exc.strerror, path=path)
    return str(path_or_text), None


def _strip(line):
    for mark in ("#", "//"):
        pos = line.find(mark)
        if pos >= 0:
            line = line[:pos]
    return line.strip()


def _floats(fields):
    try:
        return [float(f) for f in fields]
    except ValueError:
        return None


def read_grid(path_or_text):
    """``(R, C, 3)`` grid from a CSV grid file (path) or its text (module docstring)."""
    text, path = _load(path_or_text)
    blocks, current, header = [], [], None
    for number, raw in enumerate(text.splitlines(), 1):
        line = _strip(raw)
        if not line:
            if current:
                blocks.append(current)
                current = []
            continue
        fields = [f for f in _SPLIT.split(line) if f]
        vals = _floats(fields)
        if vals is None:
            if header is None and not blocks and not current:
                header = [f.lower() for f in fields]
                continue
            raise FileFormatError("not a row of numbers: %r" % raw.strip(), line=number,
                                  path=path)
        current.append((number, vals))
    if current:
        blocks.append(current)
    rows = [r for b in blocks for r in b]
    if not rows:
        raise FileFormatError("no grid points found; write one 'x, y, z' per line with a "
                              "blank line between grid rows", path=path)
    index_cols = _index_columns(header, rows, path)
    if index_cols is not None:
        return _grid_from_indices(rows, index_cols, path)
    xyz = _xyz_columns(header, path)
    grid_rows = []
    for block in blocks:
        pts = []
        for number, vals in block:
            if xyz is None and len(vals) not in (2, 3):
                raise FileFormatError("expected 'x, y' or 'x, y, z' (or 'row, col, x, y, z'), "
                                      "got %d numbers" % len(vals), line=number, path=path)
            sel = vals[:3] if xyz is None else [vals[c] if c < len(vals) else None
                                                for c in xyz]
            if any(v is None for v in sel):
                raise FileFormatError("too few columns for the header", line=number, path=path)
            pts.append(list(sel) + [0.0] * (3 - len(sel)))
        grid_rows.append((block[0][0], pts))
    if len(grid_rows) < 2:
        raise FileFormatError("the file holds a single grid row: separate the rows by blank "
                              "lines, or give 'row, col, x, y, z' columns", path=path)
    n = len(grid_rows[0][1])
    for first_line, pts in grid_rows:
        if len(pts) != n:
            raise FileFormatError("ragged grid: this row has %d points, the first row has %d"
                                  % (len(pts), n), line=first_line, path=path)
    return np.array([pts for _, pts in grid_rows], dtype=float)


def _xyz_columns(header, path):
    if header is None:
        return None
    try:
        cols = [header.index(c) for c in ("x", "y")]
    except ValueError:
        raise FileFormatError("the header %r names no x, y columns" % ",".join(header),
                              line=1, path=path)
    if "z" in header:
        cols.append(header.index("z"))
    return cols


def _index_columns(header, rows, path):
    if header is not None:
        r = next((header.index(n) for n in _ROW_NAMES if n in header), None)
        c = next((header.index(n) for n in _COL_NAMES if n in header), None)
        if r is None or c is None:
            return None
        return r, c, _xyz_columns(header, path)
    if all(len(v) == 5 for _, v in rows) and all(
            float(v[0]).is_integer() and float(v[1]).is_integer() for _, v in rows):
        return 0, 1, [2, 3, 4]
    return None


def _grid_from_indices(rows, cols, path):
    r, c, xyz = cols
    need = max([r, c] + xyz)
    for number, v in rows:
        if len(v) <= need:
            raise FileFormatError("too few columns (need %d)" % (need + 1), line=number,
                                  path=path)
    ri = np.array([v[r] for _, v in rows])
    ci = np.array([v[c] for _, v in rows])
    if not (np.all(ri == np.round(ri)) and np.all(ci == np.round(ci))):
        bad = next(n for n, v in rows if v[r] != round(v[r]) or v[c] != round(v[c]))
        raise FileFormatError("row/col indices must be integers", line=bad, path=path)
    ri, ci = ri.astype(int) - int(ri.min()), ci.astype(int) - int(ci.min())
    R, C = ri.max() + 1, ci.max() + 1
    grid = np.full((R, C, 3), np.nan)
    seen = {}
    for (number, v), k, l in zip(rows, ri, ci):
        if (k, l) in seen:
            raise FileFormatError("grid point (row %d, col %d) given twice (first on line %d)"
                                  % (k, l, seen[(k, l)]), line=number, path=path)
        seen[(k, l)] = number
        pt = [v[x] for x in xyz]
        grid[k, l] = pt + [0.0] * (3 - len(pt))
    if len(seen) != R * C:
        k, l = np.argwhere(np.isnan(grid[..., 0]))[0]
        raise FileFormatError("incomplete grid: %d x %d needs %d points, %d given (missing "
                              "row %d, col %d)" % (R, C, R * C, len(seen), k, l), path=path)
    return grid


def write_grid(path, grid, decimals=12):
    """Write a grid in the blank-line layout with an ``x,y,z`` header (round-trip exact)."""
    g = np.asarray(grid, dtype=float)
    lines = ["x,y,z"]
    fmt = "%%.%dg" % (decimals + 5)
    for k, row in enumerate(g):
        if k:
            lines.append("")
        lines.extend(",".join(fmt % x for x in p) for p in row)
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")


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
    pts = np.array([[p.x, p.y, p.z] for p in obj.Points.Points], dtype=float)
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

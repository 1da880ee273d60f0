"""Point grids ``(R, C, 3)`` in CSV files (pure Python + numpy).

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
"""
import os
import re

import numpy as np

from nurbs_wb.errors import FileFormatError
from nurbs_wb.io.text_source import load_text

_ROW_NAMES = ("row", "i", "k")
_COL_NAMES = ("col", "column", "j", "l")
_SPLIT = re.compile(r"[,;\s]+")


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


def read_grid(source=None, *, text=None):
    """``(R, C, 3)`` grid from a CSV grid file (a path or a file object) or its ``text``
    (module docstring; reading: :func:`~nurbs_wb.io.text_source.load_text`)."""
    text, path = load_text(source, text=text, what="CSV grid file", reader="read_grid")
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
    with open(os.fspath(path), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    return os.fspath(path)

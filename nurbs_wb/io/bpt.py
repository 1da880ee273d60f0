"""Newell-format Bézier patch files (``.bpt``, the Utah teapot's format).

Layout (docs/methods.md#bpt-format)::

    <patch count>
    i1,i2,...,i16          one line per patch: one-based vertex indices, row-major 4x4
    ...
    <vertex count>
    x,y,z                  one line per vertex
    ...

Separators may be commas and/or blanks; blank lines and ``#`` comments are ignored.
Patch ``k`` becomes the net ``net[r, c] = vertex[idx[4 r + c] - 1]`` of shape ``(4, 4, 3)``
(first index = ``u``).  Every problem raises :class:`FileFormatError` with the line number.
Pure Python + numpy.
"""
import os
import re

import numpy as np

from nurbs_wb.errors import FileFormatError
from nurbs_wb.io.text_source import load_text

_SPLIT = re.compile(r"[,\s]+")


def _lines(source, text, reader):
    """``(path, [(line_number, tokens)])`` for non-blank, non-comment lines (the file is read
    by :func:`~nurbs_wb.io.text_source.load_text`)."""
    text, path = load_text(source, text=text, what=".bpt file", reader=reader)
    out = []
    for number, line in enumerate(text.splitlines(), start=1):
        line = line.split("#", 1)[0].strip()
        if line:
            out.append((number, [t for t in _SPLIT.split(line) if t]))
    return path, out


def _count(entry, what, path):
    number, tokens = entry
    if len(tokens) != 1:
        raise FileFormatError("expected the %s (one integer), found %d values"
                              % (what, len(tokens)), line=number, path=path)
    try:
        value = int(tokens[0])
    except ValueError:
        raise FileFormatError("the %s %r is not an integer" % (what, tokens[0]),
                              line=number, path=path)
    if value < 1:
        raise FileFormatError("the %s must be positive (got %d)" % (what, value),
                              line=number, path=path)
    return value


def read_bpt_indexed(source=None, *, text=None):
    """``(vertices (V, 3), indices (P, 4, 4) zero-based)`` from a .bpt file (a path or a
    file object) or its ``text``."""
    path, lines = _lines(source, text, "read_bpt_indexed")
    if not lines:
        raise FileFormatError("the file is empty; a .bpt file starts with the patch count",
                              line=1, path=path)
    n_patches = _count(lines[0], "patch count", path)
    pos = 1
    indices = np.zeros((n_patches, 16), dtype=int)
    idx_lines = np.zeros(n_patches, dtype=int)
    for k in range(n_patches):
        if pos >= len(lines):
            raise FileFormatError("the file ends after %d of %d patch lines" % (k, n_patches),
                                  line=lines[-1][0], path=path)
        number, tokens = lines[pos]
        if len(tokens) != 16:
            raise FileFormatError("patch %d needs 16 vertex indices, found %d (is the patch "
                                  "count %d right?)" % (k + 1, len(tokens), n_patches),
                                  line=number, path=path)
        try:
            indices[k] = [int(t) for t in tokens]
        except ValueError:
            bad = next(t for t in tokens if not _is_int(t))
            raise FileFormatError("patch %d: vertex index %r is not an integer" % (k + 1, bad),
                                  line=number, path=path)
        idx_lines[k] = number
        pos += 1
    if pos >= len(lines):
        raise FileFormatError("the vertex count is missing after the %d patch lines"
                              % n_patches, line=lines[-1][0], path=path)
    n_vertices = _count(lines[pos], "vertex count", path)
    pos += 1
    vertices = np.zeros((n_vertices, 3))
    for k in range(n_vertices):
        if pos >= len(lines):
            raise FileFormatError("the file ends after %d of %d vertices" % (k, n_vertices),
                                  line=lines[-1][0], path=path)
        number, tokens = lines[pos]
        if len(tokens) != 3:
            raise FileFormatError("vertex %d needs 3 coordinates x,y,z, found %d"
                                  % (k + 1, len(tokens)), line=number, path=path)
        try:
            vertices[k] = [float(t) for t in tokens]
        except ValueError:
            bad = next(t for t in tokens if not _is_float(t))
            raise FileFormatError("vertex %d: coordinate %r is not a number" % (k + 1, bad),
                                  line=number, path=path)
        if not np.all(np.isfinite(vertices[k])):
            raise FileFormatError("vertex %d has a NaN or infinite coordinate" % (k + 1),
                                  line=number, path=path)
        pos += 1
    if pos < len(lines):
        raise FileFormatError("unexpected data after the %d vertices (is the vertex count "
                              "right?)" % n_vertices, line=lines[pos][0], path=path)
    bad = (indices < 1) | (indices > n_vertices)
    if np.any(bad):
        k, j = np.argwhere(bad)[0]
        raise FileFormatError("patch %d: vertex index %d is outside 1..%d"
                              % (k + 1, indices[k, j], n_vertices),
                              line=int(idx_lines[k]), path=path)
    return vertices, (indices - 1).reshape(n_patches, 4, 4)


def _is_int(t):
    try:
        int(t)
        return True
    except ValueError:
        return False


def _is_float(t):
    try:
        float(t)
        return True
    except ValueError:
        return False


def read_bpt(source=None, *, text=None):
    """List of ``(4, 4, 3)`` control nets from a .bpt file (a path or a file object) or its
    ``text``."""
    vertices, indices = read_bpt_indexed(source, text=text)
    return [vertices[idx] for idx in indices]


def bpt_text(nets, decimals=12):
    """Newell-format text for bicubic nets; equal vertices (to ``decimals``) are shared."""
    nets = np.asarray(nets, dtype=float)
    if nets.ndim != 4 or nets.shape[1:] != (4, 4, 3):
        raise FileFormatError("the .bpt format holds bicubic patches: need nets of shape "
                              "(4, 4, 3), got %r" % (nets.shape[1:],))
    if not np.all(np.isfinite(nets)):
        raise FileFormatError("a control net contains NaN or inf")
    pts = nets.reshape(-1, 3)
    keys = np.round(pts, decimals) + 0.0  # +0.0 folds -0.0 into 0.0
    _, first, inverse = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    # number the vertices in order of first appearance (like the classic files)
    order = np.argsort(first)
    rank = np.empty_like(order)
    rank[order] = np.arange(len(order))
    idx = rank[inverse.ravel()].reshape(-1, 16) + 1
    verts = pts[first[order]]
    lines = [str(len(nets))]
    lines += [",".join(str(int(i)) for i in row) for row in idx]
    lines.append(str(len(verts)))
    lines += [",".join(repr(float(x)) for x in v) for v in verts]
    return "\n".join(lines) + "\n"


def write_bpt(path, nets, decimals=12):
    """Write bicubic nets to ``path`` in Newell format (shared vertices); returns ``path``."""
    text = bpt_text(nets, decimals)
    with open(os.fspath(path), "w", encoding="utf-8") as fh:
        fh.write(text)
    return path

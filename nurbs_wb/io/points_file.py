"""Point lists from CSV / TXT / XYZ files (pure Python + numpy).

Accepted layout, one point per row:

* separators: comma, semicolon, tab or spaces -- detected from the data rows
  (semicolon files may use a decimal comma, ``1,5;2,25;0``);
* 2-D rows ``x y`` (z = 0) or 3-D rows ``x y z``; every row of a file has the
  same count;
* an optional header line (``x,y,z``, ``X;Y;Z``, ``id x y z`` ...): when it names
  columns ``x``, ``y`` (and ``z``) those columns are used, so extra columns
  (ids, normals, intensities) are fine;
* comment lines starting with ``#`` or ``//``, trailing ``# ...`` comments and
  blank lines are skipped.

Malformed rows raise :class:`nurbs_wb.errors.FileFormatError` naming every bad
line number (``err.line`` is the first, ``err.lines`` all of them).
"""
import os
import re

import numpy as np

from nurbs_wb.deprecation import renamed_options
from nurbs_wb.errors import FileFormatError
from nurbs_wb.io.text_source import load_text

_COMMENT_PREFIXES = ("#", "//")
_MAX_LISTED = 8


@renamed_options(old_positional=("columns",))
def read_points(source=None, *, columns=None, text=None):
    """(N, 3) float array of the points in a file (a path or a file object) or in ``text``.

    ``columns``: optional 2 or 3 zero-based column indices to read instead of the first
    2/3 (or the header's x, y, z).  Paths, file objects, encodings: :func:`load_text`.
    """
    text, path = load_text(source, text=text, what="CSV/TXT/XYZ file",
                           looks_like_text=_old_text, reader="read_points")
    rows = _data_rows(text)
    if not rows:
        raise FileFormatError("no points found (only blank or comment lines); "
                              "write one point per line as 'x, y, z'", path=path)
    sep, decimal_comma = _detect_separator([r[1] for r in rows])
    header_cols = None
    first_fields = _split(rows[0][1], sep)
    if not _all_numbers(first_fields, decimal_comma):
        header_cols = _columns_from_header(first_fields, rows[0][0], path)
        rows = rows[1:]
        if not rows:
            raise FileFormatError("the file has a header but no point rows", path=path)
    cols = _choose_columns(columns, header_cols)
    return _parse_rows(rows, sep, decimal_comma, cols, path)


def write_points(path, points, sep=",", header=True):
    """Write an (N, 2|3) array as text with a ``x,y,z`` header (round-trip exact)."""
    pts = np.asarray(points, dtype=float)
    if pts.ndim != 2 or pts.shape[1] not in (2, 3):
        raise FileFormatError("points must be an (N, 2) or (N, 3) array, got shape %s"
                              % (pts.shape,), path=path)
    names = ["x", "y", "z"][:pts.shape[1]]
    lines = [sep.join(names)] if header else []
    lines += [sep.join(repr(float(v)) for v in row) for row in pts]
    with open(os.fspath(path), "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")
    return os.fspath(path)


# -- helpers -------------------------------------------------------------------

def _old_text(source):
    """How earlier releases told the content from a path: a line break, or one line that
    looks like data."""
    return "\n" in source or "\r" in source or _looks_like_data(source)


def _looks_like_data(line):
    return bool(re.fullmatch(r"[\s0-9eE+\-.,;]+", line)) and any(c.isdigit() for c in line)


def _strip_comment(line):
    s = line.strip()
    if not s or s.startswith(_COMMENT_PREFIXES):
        return ""
    for mark in _COMMENT_PREFIXES:
        k = s.find(mark)
        if k > 0:
            s = s[:k].rstrip()
    return s


def _data_rows(text):
    """[(line number, stripped content)] of the non-blank, non-comment lines."""
    rows = []
    for number, line in enumerate(text.splitlines(), start=1):
        s = _strip_comment(line)
        if s:
            rows.append((number, s))
    return rows


def _detect_separator(lines):
    """(separator or None for whitespace, decimal_comma) from the content lines."""
    sample = lines[:50]
    if any(";" in s for s in sample):
        body = sample[1:] if len(sample) > 1 else sample
        decimal_comma = any("," in s for s in body) and not any("." in s for s in body)
        return ";", decimal_comma
    if any("," in s for s in sample):
        return ",", False
    if any("\t" in s for s in sample):
        return "\t", False
    return None, False


def _split(line, sep):
    if sep is None:
        return line.split()
    pattern = r"\t+" if sep == "\t" else re.escape(sep)  # runs of tabs count as one
    fields = [f.strip() for f in re.split(pattern, line)]
    while fields and fields[-1] == "":  # tolerate a trailing separator
        fields.pop()
    return fields


def _to_float(field, decimal_comma):
    if decimal_comma:
        field = field.replace(",", ".")
    return float(field)


def _all_numbers(fields, decimal_comma):
    try:
        for f in fields:
            _to_float(f, decimal_comma)
    except ValueError:
        return False
    return bool(fields)


def _columns_from_header(fields, line, path):
    """Column indices of x, y (z) named in a header, or None if it names none."""
    names = [f.strip().strip('"\'').lower() for f in fields]
    if "x" in names and "y" in names:
        cols = [names.index("x"), names.index("y")]
        if "z" in names:
            cols.append(names.index("z"))
        return cols
    if any(_looks_numeric_start(n) for n in names):
        raise FileFormatError("first row is neither numbers nor a header: %r"
                              % ", ".join(fields), line=line, path=path)
    return None


def _looks_numeric_start(name):
    return bool(re.match(r"[+\-]?\d", name))


def _choose_columns(columns, header_cols):
    if columns is not None:
        cols = [int(c) for c in columns]
        if len(cols) not in (2, 3) or min(cols) < 0:
            raise FileFormatError("columns must be 2 or 3 non-negative column indices, got %s"
                                  % (cols,))
        return cols
    return header_cols


def _parse_rows(rows, sep, decimal_comma, cols, path):
    values, bad, width = [], [], None
    for number, line in rows:
        fields = _split(line, sep)
        try:
            nums = [_to_float(f, decimal_comma) for f in fields]
        except ValueError:
            bad.append((number, "not a number in %r" % line))
            continue
        if cols is not None:
            if len(nums) <= max(cols):
                bad.append((number, "expected at least %d columns, got %d" % (max(cols) + 1,
                                                                            len(nums))))
                continue
            nums = [nums[c] for c in cols]
        elif len(nums) not in (2, 3):
            bad.append((number, "expected 2 or 3 numbers (x y [z]), got %d in %r; add a header "
                                "naming the x, y, z columns" % (len(nums), line)))
            continue
        if width is None:
            width = len(nums)
        elif len(nums) != width:
            bad.append((number, "%d numbers where earlier rows have %d" % (len(nums), width)))
            continue
        if not all(np.isfinite(nums)):
            bad.append((number, "NaN or infinite coordinate in %r" % line))
            continue
        values.append(nums)
    if bad:
        _raise_bad_rows(bad, path)
    pts = np.array(values, dtype=float)
    if pts.shape[1] == 2:
        pts = np.hstack([pts, np.zeros((len(pts), 1))])
    return pts


def _raise_bad_rows(bad, path):
    numbers = [n for n, _ in bad]
    listed = "; ".join("line %d: %s" % item for item in bad[:_MAX_LISTED])
    more = "" if len(bad) <= _MAX_LISTED else " (and %d more)" % (len(bad) - _MAX_LISTED)
    where = ", ".join(str(n) for n in numbers[:20]) + (" ..." if len(numbers) > 20 else "")
    msg = ("%d malformed row%s at line%s %s: %s%s; fix or comment out (#) these lines"
           % (len(bad), "" if len(bad) == 1 else "s", "" if len(bad) == 1 else "s",
              where, listed, more))
    err = FileFormatError(msg, path=path)
    err.line = numbers[0]
    err.lines = numbers
    raise err

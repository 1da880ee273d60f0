"""Fuzzing the readers: point, grid and .bpt files as text and as bytes in several
encodings (oracle: a finite array of the right shape, or a ``FileFormatError``; only
ASCII numbers are numbers)."""
import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from conftest import record
from strategies import fuzz_settings

from nurbs_wb.errors import FileFormatError
from nurbs_wb.io.bpt import read_bpt
from nurbs_wb.io.grid_file import read_grid
from nurbs_wb.io.points_file import read_points
from nurbs_wb.io.text_source import parse_float

GOOD_NUMBERS = st.one_of(st.floats(allow_nan=False, allow_infinity=False).map(repr),
                         st.floats(-1e3, 1e3).map(repr), st.integers(-10 ** 6, 10 ** 6).map(str))
NUMBERS = st.one_of(
    GOOD_NUMBERS, GOOD_NUMBERS, GOOD_NUMBERS, GOOD_NUMBERS, GOOD_NUMBERS, GOOD_NUMBERS,
    st.sampled_from(["1_0", "١٢", "１２", "nan", "inf", "-0", "1e400", "1e-400", ".5", "5.",
                     "+3", "1,5", "0x10", "", " ", "1e", "--1", "1.2.3", "20000", "1e30"]))
SEPARATORS = st.sampled_from([",", ";", "\t", " ", ", "])


@st.composite
def tabular_text(draw, columns=st.integers(1, 6), rows=st.integers(0, 12)):
    sep = draw(SEPARATORS)
    lines = []
    if draw(st.booleans()):
        lines.append(sep.join(draw(st.sampled_from([["x", "y", "z"], ["row", "col", "x", "y",
                                                                      "z"], ["id", "x", "y"]]))))
    width = draw(columns)
    for _ in range(draw(rows)):
        if draw(st.integers(0, 9)) == 0:
            lines.append(draw(st.sampled_from(["", "# comment", "// c", "garbage"])))
            continue
        tokens = GOOD_NUMBERS if draw(st.integers(0, 3)) else NUMBERS
        lines.append(sep.join(draw(tokens) for _ in range(width)))
    return "\n".join(lines) + draw(st.sampled_from(["", "\n", "\r\n"]))


ENCODINGS = st.sampled_from(["utf-8", "utf-8-sig", "utf-16", "utf-16-le", "utf-16-be",
                             "utf-32", "latin-1"])


def _read(name, reader, text, encoding):
    data = text.encode(encoding, errors="replace") if encoding else text
    try:
        out = record(name, lambda: (reader(text=data), None))
    except Exception as exc:   # anything else is a finding
        raise AssertionError("%s raised %s: %s" % (name, type(exc).__name__, exc))
    return None if out is None else out[0]


@fuzz_settings(300)
@given(text=tabular_text(), encoding=st.none() | ENCODINGS)
def test_read_points(text, encoding):
    pts = _read("read_points", read_points, text, encoding)
    if pts is not None:
        assert pts.ndim == 2 and pts.shape[1] == 3 and len(pts) >= 1
        assert np.all(np.isfinite(pts))


@fuzz_settings(300)
@given(text=tabular_text(columns=st.integers(2, 5)), encoding=st.none() | ENCODINGS)
def test_read_grid(text, encoding):
    g = _read("read_grid", read_grid, text, encoding)
    if g is not None:
        assert g.ndim == 3 and g.shape[2] == 3 and np.all(np.isfinite(g))


@st.composite
def grid_text(draw):
    """``(text, grid)``: a grid written in one of the two layouts (blank-line rows or
    row/col index columns, shuffled), with a damage now and then (``grid`` then None): a
    line dropped, a token replaced, an index far out."""
    R, C = draw(st.integers(2, 5)), draw(st.integers(2, 5))     # a grid has 2 x 2 at least
    values = draw(st.lists(st.floats(-1e6, 1e6), min_size=R * C * 3, max_size=R * C * 3))
    grid = np.array(values, dtype=float).reshape(R, C, 3)
    sep = draw(st.sampled_from([",", ";", "\t", " "]))
    base = draw(st.integers(0, 1))
    if draw(st.booleans()):
        blocks = [[sep.join(repr(float(x)) for x in grid[k, l]) for l in range(C)]
                  for k in range(R)]
        lines = (["x%sy%sz" % (sep, sep)] if draw(st.booleans()) else []) + \
            sum(([""] * (k > 0) + b for k, b in enumerate(blocks)), [])
    else:
        rows = [sep.join([str(k + base), str(l + base)] + [repr(float(x)) for x in grid[k, l]])
                for k in range(R) for l in range(C)]
        order = draw(st.permutations(range(len(rows))))
        lines = ["row%scol%sx%sy%sz" % ((sep,) * 4)] + [rows[i] for i in order]
    damage = draw(st.integers(0, 5))
    if damage == 1 and len(lines) > 1:
        del lines[draw(st.integers(1, len(lines) - 1))]
        grid = None
    elif damage == 2:
        k = draw(st.integers(0, len(lines) - 1))
        lines[k] = lines[k] + sep + draw(st.sampled_from(["1_0", "nan", "x", "1e400"]))
        grid = None
    elif damage == 3:
        lines.append(sep.join(draw(st.sampled_from(["20000", "1e300", "-5", "7"]))
                              for _ in range(2)) + sep + "1%s2%s3" % (sep, sep))
        grid = None
    return "\n".join(lines) + "\n", grid


@fuzz_settings(300)
@given(case=grid_text(), encoding=st.none() | ENCODINGS)
def test_read_grid_round_trip(case, encoding):
    """A grid as written reads back as itself; a damaged one reads as a grid or is refused
    with a ``FileFormatError``."""
    text, grid = case
    g = _read("read_grid(written)", read_grid, text, encoding)
    if g is not None:
        assert g.ndim == 3 and g.shape[2] == 3 and np.all(np.isfinite(g))
    if grid is not None and _within_limits(grid):
        assert g is not None, "a well-formed grid was refused"
        assert g.shape == grid.shape and np.array_equal(g, grid)
    elif grid is not None:
        assert g is None, "a grid below the documented smallest extent was read"


@fuzz_settings(300)
@given(values=st.lists(st.floats(-1e6, 1e6), min_size=3, max_size=60).map(
    lambda v: np.array(v[:len(v) // 3 * 3], dtype=float).reshape(-1, 3)),
       sep=st.sampled_from([",", ";", "\t", " "]), header=st.booleans(),
       encoding=st.none() | ENCODINGS)
def test_read_points_round_trip(values, sep, header, encoding):
    """Points as written read back as themselves."""
    lines = (["x%sy%sz" % (sep, sep)] if header else []) + \
        [sep.join(repr(float(x)) for x in p) for p in values]
    pts = _read("read_points(written)", read_points, "\n".join(lines) + "\n", encoding)
    if not _within_limits(values):
        assert pts is None, "points below the documented smallest extent were read"
        return
    assert pts is not None, "well-formed points were refused"
    assert np.array_equal(pts, values)


def _within_limits(values):
    """False for data whose extent is below the documented smallest one (refused by the
    readers, docs/methods.md#decision-resource-limits)."""
    from nurbs_wb.core.limits import MIN_EXTENT
    flat = np.asarray(values, dtype=float).reshape(-1, 3)
    extent = float(np.max(flat.max(axis=0) - flat.min(axis=0))) if len(flat) > 1 else 0.0
    return not 0.0 < extent < MIN_EXTENT


@st.composite
def bpt_text(draw):
    n = draw(st.integers(0, 3))
    nv = draw(st.integers(1, 20))
    lines = [draw(st.sampled_from([str(n), str(n), "10000000000", "-1", "2^63", "x"]))]
    for _ in range(n):
        idx = [draw(st.sampled_from([str(draw(st.integers(1, nv))), "0", "1e30",
                                     str(10 ** 30), "a"])) if draw(st.integers(0, 20)) == 0
               else str(draw(st.integers(1, nv))) for _ in range(16)]
        lines.append(",".join(idx))
    lines.append(draw(st.sampled_from([str(nv), str(nv), str(10 ** 12), "0"])))
    for _ in range(nv):
        lines.append(",".join(draw(NUMBERS) if draw(st.integers(0, 30)) == 0 else
                              repr(draw(st.floats(-10, 10))) for _ in range(3)))
    return "\n".join(lines) + "\n"


@fuzz_settings(300)
@given(text=bpt_text() | tabular_text(), encoding=st.none() | ENCODINGS)
def test_read_bpt(text, encoding):
    nets = _read("read_bpt", read_bpt, text, encoding)
    if nets is not None:
        assert all(n.shape == (4, 4, 3) and np.all(np.isfinite(n)) for n in nets)


@fuzz_settings(500)
@given(token=st.text(max_size=12) | NUMBERS)
def test_parse_float_accepts_only_ascii_numbers(token):
    try:
        value = parse_float(token)
    except ValueError:
        record("parse_float", lambda: (_ for _ in ()).throw(FileFormatError("refused")))
        assert not (token.strip() and all(c in "0123456789+-.eE" for c in token)
                    and _python_finite(token)), "refused a valid ASCII number %r" % token
        return
    record("parse_float", lambda: (value, None))
    assert all(c in "0123456789+-.eE" for c in token) and np.isfinite(value)


def _python_finite(token):
    try:
        return np.isfinite(float(token))
    except ValueError:
        return False

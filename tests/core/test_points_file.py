"""nurbs_wb.io.points_file: separators, headers, comments, 2-D rows, malformed rows."""
import numpy as np
import pytest

from nurbs_wb.errors import FileFormatError, NurbsError
from nurbs_wb.io.points_file import read_points, write_points

EXPECTED = np.array([[0.0, 0.0, 0.0], [1.5, 2.0, -0.25], [3.0, 1.0, 1e-3]])


@pytest.mark.parametrize("text", [
    "0,0,0\n1.5,2,-0.25\n3,1,0.001\n",
    "0;0;0\n1.5;2;-0.25\n3;1;0.001\n",
    "0\t0\t0\n1.5\t2\t-0.25\n3\t1\t0.001\n",
    "0 0 0\n1.5   2 -0.25\n  3 1 1e-3  \n",
    "x,y,z\n0,0,0\n1.5,2,-0.25\n3,1,0.001\n",
    "X; Y; Z\n0;0;0\n1.5;2;-0.25\n3;1;0.001\n",
    "# points\n// exported by hand\n\n0, 0, 0\n1.5, 2, -0.25  # second\n\n3, 1, 0.001\n",
    "0,0,0,\n1.5,2,-0.25,\n3,1,0.001,\n",          # trailing separator
    "0\t\t0\t0\n1.5\t2\t\t-0.25\n3\t1\t0.001\n",  # runs of tabs
    "0;0;0\n1,5;2;-0,25\n3;1;0,001\n",          # decimal comma with ';'
    "\ufeffx,y,z\r\n0,0,0\r\n1.5,2,-0.25\r\n3,1,0.001\r\n",  # BOM, CRLF
])
def test_separators_headers_comments(text):
    np.testing.assert_allclose(read_points(text=text), EXPECTED)


def test_two_d_rows_get_zero_z():
    pts = read_points(text="0 0\n1 2\n3 4\n")
    assert pts.shape == (3, 3)
    np.testing.assert_array_equal(pts[:, 2], 0.0)


def test_header_selects_named_columns():
    pts = read_points(text="id,z,x,y,intensity\n1,9,0,0,5\n2,8,1,2,5\n3,7,3,4,5\n")
    np.testing.assert_allclose(pts, [[0, 0, 9], [1, 2, 8], [3, 4, 7]])


def test_explicit_columns():
    pts = read_points(text="1 0 0 0 7\n2 1 2 3 7\n", columns=(1, 2, 3))
    np.testing.assert_allclose(pts, [[0, 0, 0], [1, 2, 3]])


def test_file_paths_and_round_trip(tmp_path):
    pts = np.random.default_rng(1).normal(size=(20, 3))
    for sep, name in ((",", "a.csv"), (";", "a.txt"), ("\t", "a.tsv"), (" ", "a.xyz")):
        path = write_points(tmp_path / name, pts, sep=sep)
        np.testing.assert_array_equal(read_points(path), pts)
        np.testing.assert_array_equal(read_points(tmp_path / name), pts)  # PathLike
    write_points(tmp_path / "b.csv", pts[:, :2], header=False)
    np.testing.assert_array_equal(read_points(str(tmp_path / "b.csv"))[:, :2], pts[:, :2])


def test_malformed_rows_name_every_line(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("x,y,z\n0,0,0\n1,2,abc\n# comment\n3,4,5\n1,2\n6,7,8\n")
    with pytest.raises(FileFormatError) as info:
        read_points(str(path))
    err = info.value
    assert isinstance(err, NurbsError)
    assert err.line == 3 and err.lines == [3, 6]
    msg = str(err)
    assert "line 3" in msg and "line 6" in msg and str(path) in msg
    assert "abc" in msg


@pytest.mark.parametrize("text, fragment, line", [
    ("0,0,0\n1,1,nan\n2,2,2\n", "NaN or infinite", 2),
    ("0,0,0\n1,1,inf\n", "NaN or infinite", 2),
    ("0 0 0 0\n1 1 1 1\n", "expected 2 or 3 numbers", 1),
    ("0,0,0\n1,1\n", "2 numbers where earlier rows have 3", 2),
    ("1,2,q\n3,4,5\n", "neither numbers nor a header", 1),
    ("id,x,y,z\n1,0,0\n", "expected at least 4 columns", 2),
])
def test_bad_rows(text, fragment, line):
    with pytest.raises(FileFormatError) as info:
        read_points(text=text)
    assert fragment in str(info.value)
    assert info.value.line == line


@pytest.mark.parametrize("source, fragment", [
    ("# nothing\n\n", "no points found"),
    ("x,y,z\n", "header but no point rows"),
    ("/no/such/file.csv", "file not found"),
    (42, "expected a file path"),
])
def test_empty_missing_wrong_type(source, fragment):
    with pytest.raises(FileFormatError) as info:
        if isinstance(source, str) and "\n" in source:
            read_points(text=source)
        else:
            read_points(source)
    assert fragment in str(info.value)


def test_single_line_text_is_data():
    np.testing.assert_allclose(read_points(text="1,2,3"), [[1, 2, 3]])

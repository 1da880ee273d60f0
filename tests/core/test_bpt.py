"""Newell .bpt reader/writer: the teapot, round trip, bad files refused with line numbers."""
import numpy as np

import nurbs_wb
import pytest

from nurbs_wb.errors import FileFormatError
from nurbs_wb.io.bpt import bpt_text, read_bpt, read_bpt_indexed, write_bpt

TEAPOT = nurbs_wb.TEAPOT_BPT
GOOD = """2
1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16
4,3,2,1,8,7,6,5,12,11,10,9,16,15,14,13
16
""" + "\n".join("%d,%d,0.5" % (i % 4, i // 4) for i in range(16)) + "\n"


def test_teapot_reads_32_patches_306_vertices():
    nets = read_bpt(TEAPOT)
    assert len(nets) == 32 and all(n.shape == (4, 4, 3) for n in nets)
    verts, idx = read_bpt_indexed(TEAPOT)
    assert verts.shape == (306, 3) and idx.shape == (32, 4, 4)
    np.testing.assert_array_equal(nets[0][0, 0], [1.4, 0.0, 2.4])  # first vertex, z-up
    allp = np.concatenate([n.reshape(-1, 3) for n in nets])
    np.testing.assert_allclose(allp.min(0), [-3.0, -2.0, 0.0])
    np.testing.assert_allclose(allp.max(0), [3.525, 2.0, 3.15])


def test_row_major_layout_and_text_input():
    nets = read_bpt(text=GOOD)
    np.testing.assert_array_equal(nets[0][1, 2], [2, 1, 0.5])  # index 7 -> vertex 7 (0-based 6)
    np.testing.assert_array_equal(nets[1][0, 0], nets[0][0, 3])


def test_round_trip(tmp_path):
    nets = read_bpt(TEAPOT)
    path = write_bpt(tmp_path / "t.bpt", nets)
    back = read_bpt(path)
    np.testing.assert_array_equal(np.array(back), np.array(nets))
    assert read_bpt(str(path))[5].shape == (4, 4, 3)


@pytest.mark.parametrize("text, line, words", [
    ("", 1, "empty"),
    ("x\n", 1, "not an integer"),
    ("2\n" + ",".join(["1"] * 16) + "\n1\n0,0,0\n", 3, "16 vertex indices"),
    ("1\n" + ",".join(["1"] * 15) + "\n1\n0,0,0\n", 2, "16 vertex indices"),
    ("1\n" + ",".join(["1"] * 15 + ["a"]) + "\n1\n0,0,0\n", 2, "'a' is not an integer"),
    ("1\n" + ",".join(["1"] * 15 + ["3"]) + "\n2\n0,0,0\n1,1,1\n", 2, "outside 1..2"),
    ("1\n" + ",".join(["0"] * 16) + "\n1\n0,0,0\n", 2, "outside"),
    ("1\n" + ",".join(["1"] * 16) + "\n2\n0,0,0\n1,b,1\n", 5, "'b' is not a number"),
    ("1\n" + ",".join(["1"] * 16) + "\n2\n0,0,0\n", 4, "ends after 1 of 2 vertices"),
    ("1\n" + ",".join(["1"] * 16) + "\n1\n0,0\n", 4, "3 coordinates"),
    ("1\n" + ",".join(["1"] * 16) + "\n1\n0,0,0\n9,9,9\n", 5, "after the 1 vertices"),
    ("1\n" + ",".join(["1"] * 16) + "\n1\n0,nan,0\n", 4, "NaN"),
])
def test_bad_files_refused_with_line_numbers(text, line, words):
    with pytest.raises(FileFormatError) as info:
        read_bpt(text=text + "\n" if text else "\n")
    assert info.value.line == line
    assert words in str(info.value)
    assert ("line %d" % line) in str(info.value)


def test_bad_file_names_path(tmp_path):
    p = tmp_path / "bad.bpt"
    p.write_text("1\n1,2\n")
    with pytest.raises(FileFormatError) as info:
        read_bpt(p)
    assert info.value.path == str(p) and info.value.line == 2
    with pytest.raises(FileFormatError):
        read_bpt(str(tmp_path / "missing.bpt"))


def test_writer_refuses_non_bicubic():
    with pytest.raises(FileFormatError):
        bpt_text([np.zeros((3, 4, 3))])
    assert bpt_text(read_bpt(text=GOOD)).splitlines()[0] == "2"

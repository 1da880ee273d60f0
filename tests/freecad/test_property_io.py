"""Headless FreeCAD: vector lists written and read in bulk (fc/property_io.py) equal the
plain property access, undo and survive save/reopen, and fall back to it for empty lists."""
import numpy as np

from nurbs_wb.fc import property_io
from nurbs_wb.fc.convert import to_array


def _holder(doc):
    o = doc.addObject("App::FeaturePython", "Holder")
    o.addProperty("App::PropertyVectorList", "Vectors")
    return o


def test_bulk_vector_lists_read_back_as_written(doc):
    o = _holder(doc)
    rng = np.random.default_rng(0)
    P = rng.normal(size=(5_000, 3)) * 10.0 ** rng.integers(-200, 200, (5_000, 1))
    property_io.write_vectors(o, "Vectors", P)
    assert property_io._STATE["bulk"]
    assert np.array_equal(to_array(o.Vectors), P)           # bit for bit, through FreeCAD
    assert np.array_equal(property_io.read_vectors(o, "Vectors"), P)
    property_io.write_vectors(o, "Vectors", np.zeros((0, 3)))
    assert o.Vectors == []


def test_bulk_vector_lists_undo_and_survive_save_and_reopen(doc, reopen):
    o = _holder(doc)
    doc.UndoMode = 1
    doc.openTransaction("first")
    property_io.write_vectors(o, "Vectors", [(1.0, 2.0, 3.0)])
    doc.commitTransaction()
    doc.openTransaction("second")
    property_io.write_vectors(o, "Vectors", np.arange(21.0).reshape(7, 3))
    doc.commitTransaction()
    doc.undo()
    assert to_array(o.Vectors).tolist() == [[1.0, 2.0, 3.0]]
    doc.redo()
    d2 = reopen(doc)
    assert np.array_equal(to_array(d2.getObject("Holder").Vectors),
                          np.arange(21.0).reshape(7, 3))

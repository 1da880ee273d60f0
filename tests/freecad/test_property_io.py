"""Headless FreeCAD: list properties written and read in bulk (fc/property_io.py) equal the
plain property access, survive save/reopen and undo, and fall back to it for empty lists."""
import numpy as np

from nurbs_wb.fc import property_io
from nurbs_wb.fc.convert import to_array


def _holder(doc):
    o = doc.addObject("App::FeaturePython", "Holder")
    o.addProperty("App::PropertyFloatList", "Floats")
    o.addProperty("App::PropertyVectorList", "Vectors")
    return o


def test_bulk_float_and_vector_lists_read_back_as_written(doc):
    o = _holder(doc)
    rng = np.random.default_rng(0)
    x = rng.normal(size=10_001) * 10.0 ** rng.integers(-300, 300, 10_001)
    P = rng.normal(size=(5_000, 3)) * 1e7
    property_io.write_floats(o, "Floats", x)
    property_io.write_vectors(o, "Vectors", P)
    assert property_io._STATE["bulk"]
    assert o.Floats == x.tolist()                      # bit for bit, through FreeCAD's own list
    assert np.array_equal(to_array(o.Vectors), P)
    assert np.array_equal(property_io.read_vectors(o, "Vectors"), P)
    property_io.write_floats(o, "Floats", [])
    property_io.write_vectors(o, "Vectors", np.zeros((0, 3)))
    assert o.Floats == [] and o.Vectors == []


def test_bulk_lists_undo_and_survive_save_and_reopen(doc, reopen):
    o = _holder(doc)
    doc.UndoMode = 1
    doc.openTransaction("first")
    property_io.write_floats(o, "Floats", [1.0, 2.0])
    doc.commitTransaction()
    doc.openTransaction("second")
    property_io.write_floats(o, "Floats", np.linspace(0, 1, 7))
    doc.commitTransaction()
    doc.undo()
    assert o.Floats == [1.0, 2.0]
    doc.redo()
    d2 = reopen(doc)
    assert d2.getObject("Holder").Floats == np.linspace(0, 1, 7).tolist()

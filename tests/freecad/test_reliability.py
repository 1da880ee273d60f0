"""No half-made objects, no circular links, data files only where the user put them.

* every ``make_*`` factory's bad input raises a ``NurbsError`` and leaves ``len(doc.Objects)``
  unchanged (the one mechanism: ``FeatureProxy.create``);
* a link that would make a circular dependency (A <- B <- A, A <- A) is removed with a
  message;
* a reopened document reads a saved data file only inside its own folder tree (a sentinel
  file outside is never read: its numbers never reach the object), reports the re-link
  message, reads it after confirmation; an unchanged file is not re-read on reopen;
  relative paths are stored on save so the document and its file can move together;
  EmbedPoints keeps the points in the document.
"""
import importlib
import inspect
import os
import pkgutil
import shutil
from contextlib import contextmanager

import numpy as np
import pytest

import FreeCAD
import Part

import nurbs_wb.features
from nurbs_wb.errors import InputError, NurbsError
from nurbs_wb.fc import data_files
from nurbs_wb.features import base
from nurbs_wb.features import control_polygon_curve as cp_module
from nurbs_wb.features.approximated_curve import make_approximated_curve
from nurbs_wb.features.bezier_patches import make_bezier_patches, make_teapot, teapot_path
from nurbs_wb.features.blend_curve import make_blend_curve
from nurbs_wb.features.control_polygon_curve import (make_control_polygon_curve,
                                                     make_subdivided_curves)
from nurbs_wb.features.curvature_comb import make_curvature_comb
from nurbs_wb.features.data_file import needs_confirmation
from nurbs_wb.features.face_analysis import make_face_analysis
from nurbs_wb.features.faired_curve import make_faired_curve
from nurbs_wb.features.fitted_curve import make_fitted_curve
from nurbs_wb.features.gcs_curve import make_gcs_curve
from nurbs_wb.features.interpolated_curve import make_interpolated_curve
from nurbs_wb.features.interpolated_surface import make_interpolated_surface
from nurbs_wb.features.network_surface import make_network_surface
from nurbs_wb.features.nsided_fill import make_nsided_fill
from nurbs_wb.features.nurbs_curve import (make_circle, make_conic, make_nurbs_curve,
                                           make_report_circle, make_report_conics)
from nurbs_wb.features.resampled_curve import make_resampled_curve
from nurbs_wb.features.section_surface import make_section_surface

PTS = [(0, 0, 0), (1, 1, 0), (2, 0, 0), (3, 1, 0)]


BAD_INPUTS = {
    "approximated_curve": lambda d, box: make_approximated_curve([(0, 0, 0), (1, 0, 0)],
                                                                 n_poles=9, doc=d),
    "approximated_curve/file": lambda d, box: make_approximated_curve("/nonexistent/p.csv",
                                                                      doc=d),
    "nurbs_curve": lambda d, box: make_nurbs_curve(PTS, weights=[1, -1, 1, 1], doc=d),
    "conic": lambda d, box: make_conic(weight=-2.0, doc=d),
    "circle": lambda d, box: make_circle(radius=0.0, doc=d),
    "control_polygon_curve": lambda d, box: make_control_polygon_curve([(0, 0, 0)], doc=d),
    "resampled_curve": lambda d, box: make_resampled_curve((box, "Edge1"), spacing="none",
                                                           doc=d),
    "nsided_fill": lambda d, box: make_nsided_fill([(box, "Edge1")], doc=d),
    "bezier_patches": lambda d, box: make_bezier_patches("/nonexistent/x.bpt", doc=d),
    "curvature_comb": lambda d, box: make_curvature_comb((box, "Vertex1"), doc=d),
    "interpolated_curve": lambda d, box: make_interpolated_curve(points=[(0, 0, 0)], doc=d),
    "interpolated_surface": lambda d, box: make_interpolated_surface(
        grid=np.zeros((2, 2, 3)), doc=d),
    "gcs_curve": lambda d, box: make_gcs_curve(S=10.0, k0=1e6, k1=-1e6, doc=d),
    "blend_curve": lambda d, box: make_blend_curve([(box, "Vertex1"), (box, "Edge1")], doc=d),
    "blend_curve/degree": lambda d, box: make_blend_curve([(box, "Edge1"), (box, "Edge3")],
                                                          degree=1, doc=d),
    "network_surface": lambda d, box: make_network_surface([(box, "Edge1")],
                                                           v_curves=[(box, "Edge2")], doc=d),
    "section_surface": lambda d, box: make_section_surface([(box, "Edge1")], doc=d),
    "face_analysis": lambda d, box: make_face_analysis([(box, "Edge1")], doc=d),
    "fitted_curve": lambda d, box: make_fitted_curve(points=PTS, tolerance=0.0, doc=d),
    "fitted_curve/file": lambda d, box: make_fitted_curve(file="/nonexistent/p.csv", doc=d),
    "faired_curve": lambda d, box: make_faired_curve((box, "Edge1"), tolerance=-1.0, doc=d),
    "report_circle": lambda d, box: make_report_circle(doc=d, no_such_option=1),
    "report_conics": lambda d, box: make_report_conics(doc=d, no_such_option=1),
    "subdivided_curves": lambda d, box: make_subdivided_curves(box),
    "teapot": lambda d, box: make_teapot(doc=d, no_such_option=1),
}


def _factories():
    """Every ``make_*`` factory of the features package."""
    names = set()
    for info in pkgutil.iter_modules(nurbs_wb.features.__path__):
        module = importlib.import_module("nurbs_wb.features." + info.name)
        names |= {n for n, f in vars(module).items() if n.startswith("make_")
                  and inspect.isfunction(f) and f.__module__ == module.__name__}
    return names


def test_every_factory_has_a_bad_input_case():
    cases = {"make_" + kind.split("/")[0] for kind in BAD_INPUTS}
    assert _factories() - cases == set()


@pytest.mark.parametrize("kind", sorted(BAD_INPUTS))
def test_bad_input_leaves_the_document_as_it_was(doc, kind):
    box = doc.addObject("Part::Box", "Box")
    doc.recompute()
    before = [o.Name for o in doc.Objects]
    with pytest.raises(NurbsError):
        BAD_INPUTS[kind](doc, box)
    assert [o.Name for o in doc.Objects] == before, kind


def test_a_factory_of_several_objects_leaves_all_or_none(doc, monkeypatch):
    source = make_control_polygon_curve(PTS, doc=doc)
    before = [o.Name for o in doc.Objects]
    made = []
    original = cp_module.make_control_polygon_curve

    def second_fails(*args, **kw):                          # the right half is refused
        if made:
            raise InputError("refused")
        made.append(original(*args, **kw))
        return made[-1]
    monkeypatch.setattr(cp_module, "make_control_polygon_curve", second_fails)
    with pytest.raises(InputError):
        make_subdivided_curves(source, t=2.0)               # t outside [0, 1]
    with pytest.raises(InputError):
        make_subdivided_curves(source, t=0.5)
    assert made and [o.Name for o in doc.Objects] == before


def test_circular_links_are_refused(doc, monkeypatch):
    said = []
    monkeypatch.setattr(base, "report_error", said.append)
    a = make_interpolated_curve(points=PTS, doc=doc, parameterisation="CL")
    b = make_approximated_curve([(a, ["Vertex1", "Vertex2"])], n_poles=2, degree=1, doc=doc)
    a.Source = [(b, ["Vertex1", "Vertex2"])]                 # A <- B <- A
    assert not len(a.Source)
    assert said and "circular" in said[-1] and b.Label in said[-1]
    a.Source = [(a, ["Vertex1"])]                            # A <- A
    assert not len(a.Source) and len(said) == 2
    doc.recompute()
    assert a.isValid() and b.isValid()
    assert "Touched" not in a.State and "Touched" not in b.State


# -- data files -------------------------------------------------------------------------------

def _write(path, pts):
    with open(path, "w") as fh:
        fh.write("x,y,z\n" + "\n".join("%r,%r,%r" % tuple(p) for p in pts) + "\n")


SENTINEL = [(0, 0, 0), (1, 7.77, 0), (2, 0, 0), (3, 7.77, 0), (4, 0, 0)]


def _curve_doc(tmp_path, data_path, embed=False):
    d = FreeCAD.newDocument("Files")
    d.saveAs(str(tmp_path / "proj" / "doc.FCStd"))
    c = make_interpolated_curve(file=data_path, doc=d, parameterisation="CL",
                                embed_points=embed)
    d.save()
    name = d.FileName
    FreeCAD.closeDocument(d.Name)
    return name


@contextmanager
def _opened(path):
    """The document at ``path`` (closed afterwards) and its curve."""
    d = FreeCAD.openDocument(str(path))
    try:
        yield d, d.getObject("InterpolatedCurve")
    finally:
        FreeCAD.closeDocument(d.Name)


def _ys(obj):
    return sorted({round(v.y, 6) for v in obj.DataPoints})


@pytest.fixture
def project(tmp_path):
    (tmp_path / "proj").mkdir()
    (tmp_path / "secret").mkdir()
    yield tmp_path
    for p in (tmp_path / "secret" / "private.csv",):
        data_files.forget(str(p))


def test_outside_path_is_not_read_after_opening(project, monkeypatch):
    secret = str(project / "secret" / "private.csv")
    _write(secret, PTS)
    name = _curve_doc(project, secret)
    data_files.forget(secret)                 # another user: nothing confirmed
    _write(secret, SENTINEL)                  # what the document must not pick up
    with _opened(name) as (d, c):
        assert c.PointsFile == os.path.join("..", "secret", "private.csv")  # stored relative
        assert needs_confirmation(c)
        assert not c.Proxy.mustExecute(c)
        d.recompute()
        assert 7.77 not in _ys(c)
        c.touch()
        d.recompute()
        assert not c.isValid() and "Re-link" in c.getStatusString()
        assert 7.77 not in _ys(c) and "7.77" not in c.getStatusString()
        d.save()                              # the saved document never carries the secret
        c.Proxy.relink(c)                     # the user confirms: now it is read
        assert c.isValid() and 7.77 in _ys(c)


def test_headless_caller_may_allow_outside_files(project):
    secret = str(project / "secret" / "private.csv")
    _write(secret, PTS)
    name = _curve_doc(project, secret)
    _write(secret, SENTINEL)
    with data_files.allow_outside_files([secret]):
        with _opened(name) as (d, c):
            assert not needs_confirmation(c) and c.Proxy.mustExecute(c)
            d.recompute()
            assert c.isValid() and 7.77 in _ys(c)


def test_unchanged_file_is_not_reread_and_moves_with_the_document(project):
    inside = str(project / "proj" / "pts.csv")
    _write(inside, PTS)
    name = _curve_doc(project, inside)
    moved = project / "moved"
    shutil.copytree(str(project / "proj"), str(moved))
    with _opened(str(moved / "doc.FCStd")) as (d, c):
        assert c.PointsFile == "pts.csv"
        assert not c.Proxy.mustExecute(c)              # same stamp: no recompute
        assert "Touched" not in c.State
        _write(str(moved / "pts.csv"), SENTINEL)       # edited: followed (inside the folder)
        assert c.Proxy.mustExecute(c)
        c.touch()
        d.recompute()
        assert c.isValid() and 7.77 in _ys(c)
    assert os.path.exists(name)


def test_embedded_points_reopen_without_the_file(project):
    inside = str(project / "proj" / "pts.csv")
    _write(inside, PTS)
    name = _curve_doc(project, inside, embed=True)
    os.remove(inside)
    with _opened(name) as (d, c):
        assert len(c.EmbeddedPoints) == len(PTS)
        c.touch()
        d.recompute()
        assert c.isValid() and c.DataFileStatus == "embedded in the document"
        assert len(c.DataPoints) == len(PTS)


def test_every_file_property_resolves_against_the_document(project, monkeypatch):
    """Bézier patches and the approximated curve no longer resolve against the working
    directory: a relative name is the document's folder's file."""
    shutil.copy(teapot_path(), str(project / "proj" / "t.bpt"))
    _write(str(project / "proj" / "pts.csv"), SENTINEL)
    monkeypatch.chdir(str(project / "secret"))
    d = FreeCAD.newDocument("Rel")
    try:
        d.saveAs(str(project / "proj" / "rel.FCStd"))
        b = make_bezier_patches("t.bpt", doc=d)
        a = make_approximated_curve("pts.csv", doc=d, n_poles=4)
        assert b.NumberOfPatches == 32 and a.NumberOfDataPoints == len(SENTINEL)
    finally:
        FreeCAD.closeDocument(d.Name)


def test_workbench_data_is_stored_installation_independent(doc):
    b = make_bezier_patches(teapot_path(), doc=doc)
    assert b.FileName == data_files.DATA_PREFIX + "utah_teapot.bpt"
    assert data_files.migrated_value("/elsewhere/nurbs/resources/data/utah_teapot.bpt") \
        == b.FileName


def test_ill_conditioned_curve_object_is_invalid_not_valid_with_huge_deviation(doc):
    irregular = [(0, 0, 0), (1, 1, 0), (2, 0, 0), (3, 1, 0), (4, 0, 0), (4.001, .001, 0),
                 (4.002, 0, 0), (4.003, .001, 0), (4.004, 0, 0), (4.005, .001, 0)]
    with pytest.raises(NurbsError, match="ill-conditioned"):
        make_interpolated_curve(points=irregular, doc=doc, degree=5, knots="uniform",
                                constrained=False, parameterisation="CL")
    assert not doc.Objects
    c = make_interpolated_curve(points=irregular, doc=doc, degree=5, constrained=False,
                                parameterisation="CL")
    c.Knots = "uniform"
    doc.recompute()
    assert not c.isValid() and "ill-conditioned" in c.getStatusString()

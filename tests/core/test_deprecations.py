"""The old spellings of the previous release still work for one release, with a warning.

Each case calls the old form inside ``pytest.warns(DeprecationWarning)`` and compares the
result with the current form: saved macros keep running and give the same geometry.
"""
import numpy as np
import pytest

from nurbs_wb.core import (approximate, bspline, bspline_surface, conics, curve_source,
                           interpolate, nsided, parameterisation, point_count, quality,
                           spacing, surface_interpolate, twist)
from nurbs_wb.core.curve_source import CircleArc
from nurbs_wb.core.gcs import GCS, gcs_bspline, source_bspline
from nurbs_wb.core.tangents import estimate_tangents, estimate_tangents_with_warnings

Q = np.c_[np.cos(np.linspace(0, 3, 9)), np.sin(np.linspace(0, 3, 9)), np.linspace(0, 1, 9)]
GRID = np.stack([Q[:6] + [0, 0, 0.3 * k] for k in range(5)])
SPIRAL = GCS(24.0, -0.58, 0.16, -0.65)


def old(call, *args, **kwargs):
    with pytest.warns(DeprecationWarning, match="nurbs_wb: "):
        return call(*args, **kwargs)


def same(a, b):
    np.testing.assert_array_equal(np.asarray(a, float), np.asarray(b, float))


def test_interpolate_curve_old_positional_options_and_record_fields():
    c_old, r_old = old(interpolate.interpolate_curve, Q, 3, "CL", "TCL", "averaged")
    c_new, r_new = interpolate.interpolate_curve(Q, parameterisation="CL", magnitudes="TCL",
                                                 knots="averaged")
    same(c_old.poles, c_new.poles)
    same(old(getattr, r_new, "params"), r_new.parameters)
    assert old(getattr, interpolate, "CurveBuild") is interpolate.CurveRecord
    same(old(interpolate.interpolate_with_parameters, Q, r_new.parameters, 3).poles,
         interpolate.interpolate_with_parameters(Q, r_new.parameters, degree=3).poles)
    s = r_new.parameters
    same(old(interpolate.curve_system, s, 3, "natural")[1],
         interpolate.curve_system(s, degree=3, knots="natural")[1])
    T, rec = interpolate.unit_tangents(Q, tangent_method="bessel")
    same(old(interpolate.unit_tangents, Q, None, "bessel")[0], T)
    assert rec.source == "estimated:bessel"
    assert old(getattr, interpolate, "basis_rows") is not None


def test_surface_old_keywords_and_record_fields():
    _, rec = surface_interpolate.interpolate_surface(GRID, parameterisation="CL")
    s_old, _ = old(surface_interpolate.interpolate_surface, GRID, "CL",
                   params=(rec.parameters_u, rec.parameters_v))
    s_new, _ = surface_interpolate.interpolate_surface(
        GRID, parameterisation="CL", parameters=(rec.parameters_u, rec.parameters_v))
    same(s_old.poles, s_new.poles)
    same(old(getattr, rec, "params_u"), rec.parameters_u)
    same(old(getattr, rec, "params_v"), rec.parameters_v)
    assert old(getattr, surface_interpolate, "SurfaceBuild") is surface_interpolate.SurfaceRecord
    s, t, _ = old(surface_interpolate.reconcile_parameters, GRID, "CL")
    same(s, rec.parameters_u)
    P = np.swapaxes(GRID, 0, 1)
    D, end = surface_interpolate.stack_end_derivatives(P, s, 3, "natural")
    D_old, w_old, basis = old(surface_interpolate.stack_end_derivatives, P, s, 3, "natural",
                              return_basis=True)
    same(D_old, D)
    assert w_old == end.warnings and basis is not None and end.basis is not None


def test_approximate_curve_old_names_and_knot_rule():
    c_new, r_new = approximate.approximate_curve(Q, 6, degree=3, parameterisation="CL",
                                                 knots="averaged-ls")
    c_old, r_old = old(approximate.approximate_curve, Q, 6, 3, "CL", knot_method="averaging")
    same(c_old.poles, c_new.poles)
    c2, _ = old(approximate.approximate_curve, Q, 6, method="CL", params=None)
    same(c2.poles, approximate.approximate_curve(Q, 6, parameterisation="CL")[0].poles)
    assert old(getattr, r_new, "method") == "CL"
    same(old(getattr, r_new, "params"), r_new.parameters)
    assert old(getattr, approximate, "ApproxRecord") is approximate.ApproximationRecord


def test_spacing_old_positional_method_and_result_attributes():
    pts, rec = spacing.space_points(SPIRAL, 8, spacing="cpd")
    res = old(spacing.space_points, SPIRAL, 8, "cpd")
    same(old(getattr, res, "lengths"), rec.lengths)
    assert old(getattr, res, "method") == "cpd" == rec.spacing
    same(res[0], pts)
    assert old(getattr, spacing, "SpacingResult") is spacing.SpacingRecord
    assert old(spacing.condition_of, SPIRAL, rec.lengths, "cpd") == \
        spacing.condition_of(SPIRAL, rec.lengths, spacing="cpd")


def test_point_count_old_shapes():
    curve, rec = point_count.resample(SPIRAL, 9, spacing="distance")
    res = old(point_count.resample, SPIRAL, 9, "distance")
    same(old(getattr, res, "curve").poles, curve.poles)
    same(old(getattr, rec, "build").parameters, rec.curve_record.parameters)
    same(old(getattr, rec, "spacing").lengths, rec.spacing_record.lengths)
    g = GCS(3.141, 1.0, 1.0, 1.0)
    a = old(point_count.count_for_tolerance, g, 1e-3)
    b = point_count.count_for_tolerance(g, positional_tol=1e-3)
    assert a.n == b.n and a.met == b.met
    for name in ("WindingCount", "Resampled", "ToleranceCount"):
        assert old(getattr, point_count, name).__name__.endswith("Record")


def test_tangents_parameterisation_and_magnitudes_old_shapes():
    T, w = estimate_tangents_with_warnings(Q, tangent_method="bessel")
    T_old, w_old = old(estimate_tangents, Q, "bessel", return_warnings=True)
    same(T_old, T)
    assert w_old == w
    same(old(estimate_tangents, Q, "bessel"), estimate_tangents(Q, tangent_method="bessel"))
    r = parameterisation.parameterise(Q, parameterisation="Custom",
                                      parameters=np.arange(9.0))
    r_old = old(parameterisation.parameterise, Q, "Custom", custom=np.arange(9.0))
    same(old(getattr, r_old, "params"), r.parameters)
    assert old(getattr, parameterisation, "ParamResult") is parameterisation.ParameterRecord
    from nurbs_wb.core.magnitudes import end_magnitudes
    s = parameterisation.parameterise(Q, parameterisation="CL").parameters
    assert old(end_magnitudes, "TCL", Q, s) == end_magnitudes("TCL", Q, parameters=s)


def test_kernel_and_io_entry_points_of_the_old_layout():
    from nurbs_wb.core.basis import basis_derivatives, basis_matrix, collocation_rows
    U = bspline.clamped_knots(3, [0.3, 0.6])
    u = np.linspace(0, 1, 7)
    span = bspline.find_span(3, U, u)
    same(old(bspline.ders_basis_funs, span, u, 3, U, 2), basis_derivatives(3, U, u, 2)[1])
    same(old(bspline_surface.basis_matrix, 3, U, 6, u, 1), basis_matrix(3, U, u, 1))
    import nurbs_wb.core.banded as banded
    assert old(getattr, banded, "collocation_rows") is collocation_rows
    from nurbs_wb.io.bpt import read_bpt
    from nurbs_wb.io.points_file import read_points
    text = "0,0,0\n1,2,3\n"
    same(old(read_points, text), read_points(text=text))
    same(old(read_points, "1,2,3"), [[1, 2, 3]])
    bpt = "1\n" + ",".join(["1"] * 16) + "\n1\n0,0,0\n"
    same(old(read_bpt, bpt), read_bpt(text=bpt))


def test_renamed_centre_gcs_fit_twist_doc_and_quality_keywords():
    a = old(conics.arc_curve, center=(1, 2, 3), radius=2.0)
    same(a.poles, conics.arc_curve(centre=(1, 2, 3), radius=2.0).poles)
    same(old(getattr, conics, "REPORT_CIRCLE_CENTER"), conics.REPORT_CIRCLE_CENTRE)
    arc = old(CircleArc, center=(1, 0), radius=2.0, start_angle=0.0, sweep=1.0)
    same(old(getattr, arc, "center"), arc.centre)
    curve, fit = source_bspline(SPIRAL, tolerance=1e-5)
    c_old, dev, n = old(gcs_bspline, SPIRAL, 1e-5)
    same(c_old.poles, curve.poles)
    assert (dev, n) == (fit.deviation, fit.n_points)
    assert old(twist.twist_method_doc, "adini").startswith("Adini")
    _, rec = interpolate.interpolate_curve(Q)
    src = curve_source.SplineSource(curve)
    lengths = np.linspace(0, src.length, 9)
    a = old(quality.positional_error, curve, src, params=rec.parameters, data_lengths=lengths)
    b = quality.positional_error(curve, src, rec.parameters, lengths)
    assert a.max == b.max
    assert old(getattr, quality, "ErrorResult") is quality.PositionalErrorRecord
    from nurbs_wb.studies.chapter7 import regular_sides
    nets, _ = old(nsided.fill_nsided, regular_sides(3), None, None, 17)
    same(nets, nsided.fill_nsided(regular_sides(3), samples=17)[0])


def test_misuse_of_the_old_shapes_still_fails_cleanly():
    with pytest.raises(TypeError, match="multiple values"):
        with pytest.warns(DeprecationWarning):
            interpolate.interpolate_curve(Q, 3, degree=3)
    with pytest.raises(TypeError, match="both"):
        with pytest.warns(DeprecationWarning):
            approximate.approximate_curve(Q, 6, method="CL", parameterisation="CL")
    with pytest.raises(TypeError, match="positional arguments"):
        spacing.space_points(SPIRAL, 8, "cpd", "extra")

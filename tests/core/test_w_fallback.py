"""The per-segment fallback of the W methods (docs/methods.md#decision-w-fallback): strict builds
refuse, the others replace the undefined segments' magnitudes by W0RP's and say which."""
import numpy as np
import pytest

from nurbs_wb.core.bspline import BSplineCurve  # noqa: F401 (the curve type evaluated)
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.parameterisation import (
    FALLBACK_METHOD, parameterise, segment_cosines_reference, segment_magnitudes,
    segment_magnitudes_with_fallback)
from nurbs_wb.core.records import FallbackWarning
from nurbs_wb.core.surface_interpolate import interpolate_surface
from nurbs_wb.core.tangents import estimate_tangents
from nurbs_wb.errors import MethodDomainError

HAIRPIN = np.array([(0, 0, 0), (10, 0, 0), (5, 1, 0)], dtype=float)
#: a curve with one hairpin in the middle of well-behaved data
LONG = np.array([(0, 0, 0), (4, 2, 0), (8, 3, 0), (12, 3, 0), (6, 3.5, 0), (10, 6, 0),
                 (14, 8, 0), (18, 9, 0)], dtype=float)


def angles_grid(n=37):
    """(c, x, y, z) of segments with theta, phi in [0, 180] deg and tangent planes turned by
    rho in {0, 90, 180} deg about the chord (convex, non-planar, inflecting)."""
    rows = []
    for th in np.linspace(0, np.pi, n):
        for ph in np.linspace(0, np.pi, n):
            for rho in (0.0, np.pi / 2, np.pi):
                t0 = np.array([np.cos(th), np.sin(th), 0.0])
                t1 = np.array([np.cos(ph), -np.sin(ph) * np.cos(rho), -np.sin(ph) * np.sin(rho)])
                rows.append((1.0, t0[0], t1[0], float(t0 @ t1)))
    return [np.array(v) for v in zip(*rows)]


def test_the_fallback_method_is_positive_for_any_tangents():
    """The claim of the decision: capped W0RP has a_k, b_k > 0 whatever theta, phi, rho."""
    assert FALLBACK_METHOD == "W0RP"
    a, b = segment_magnitudes(FALLBACK_METHOD, *angles_grid())
    assert np.all(np.isfinite(a)) and np.all(np.isfinite(b))
    # bounded away from 0: the least value is 0.4 c (theta* = 60 deg, phi* = 0)
    assert np.isclose(min(a.min(), b.min()), 0.4)


@pytest.mark.parametrize("method", ["W1", "W2a"])
def test_only_the_undefined_segments_change(method):
    c, x, y, z = angles_grid(19)
    a, b, fallback = segment_magnitudes_with_fallback(method, c, x, y, z)
    assert fallback.any() and not fallback.all()
    ok = ~fallback
    ra, rb = segment_magnitudes(method, c[ok], x[ok], y[ok], z[ok])   # strict: no error
    assert np.array_equal(a[ok], ra) and np.array_equal(b[ok], rb)
    fa, fb = segment_magnitudes(FALLBACK_METHOD, c[fallback], x[fallback], y[fallback],
                                z[fallback])
    assert np.array_equal(a[fallback], fa) and np.array_equal(b[fallback], fb)
    # each fallback segment is one the strict method refuses
    for k in np.flatnonzero(fallback)[::7]:
        with pytest.raises(MethodDomainError):
            segment_magnitudes(method, c[k], x[k], y[k], z[k])


def test_strict_parameterisation_refuses_and_the_default_fallback_is_recorded():
    T = estimate_tangents(LONG)
    with pytest.raises(MethodDomainError, match="W1 fails on segment"):
        parameterise(LONG, parameterisation="W1", tangents=T)
    res = parameterise(LONG, parameterisation="W1", tangents=T, strict=False)
    segs = res.fallback_segments()
    D = np.diff(LONG, axis=0)
    _, _, y, _ = segment_cosines_reference(LONG, T)
    assert segs == [int(k) for k in np.flatnonzero(y <= 0)]     # W1's domain: phi < 90 deg
    assert 0 < len(segs) < len(D)
    assert np.all(np.diff(res.parameters) > 0) and res.parameters[-1] == 1.0
    (w,) = res.warnings
    assert isinstance(w, FallbackWarning) and w.segments == tuple(segs) and w.curve is None
    first = segs[0] + 1
    assert "segment %d" % first in w.message or "segments" in w.message
    assert "points %d-%d" % (first, first + 1) in w.message       # counted from 1
    assert "W0RP" in w.message and "W1" in w.message


def test_a_stack_names_each_curve():
    G = np.array([LONG, LONG * [1, 1.5, 1], LONG + [0, 0, 1]])   # curve 1: no hairpin
    T = estimate_tangents(G)
    res = parameterise(G, parameterisation="W1", tangents=T, strict=False, label="column")
    curves = sorted({c for c, _ in res.fallback_segments()})
    assert curves == [0, 2]
    assert [(w.where, w.curve, w.label) for w in res.warnings] == [
        ("column 0", 0, "column"), ("column 2", 2, "column")]
    for i in (0, 2):                          # each curve as if alone
        alone = parameterise(G[i], parameterisation="W1", tangents=T[i], strict=False)
        assert np.allclose(alone.parameters, res.parameters[i], rtol=0, atol=1e-15)


def test_interpolated_curve_through_the_hairpin():
    with pytest.raises(MethodDomainError):
        interpolate_curve(HAIRPIN)
    curve, rec = interpolate_curve(HAIRPIN, strict=False)
    assert rec.fallback_segments == [0]
    assert rec.parameterisation == "W1"
    assert np.allclose(curve.evaluate(rec.parameters), HAIRPIN, atol=1e-12)
    assert any(isinstance(w, FallbackWarning) for w in rec.warnings)
    # a curve W1 handles has no fallback, strict or not: the same curve
    pts = LONG[:4]
    c1, r1 = interpolate_curve(pts)
    c2, r2 = interpolate_curve(pts, strict=False)
    assert r2.fallback_segments == [] and np.array_equal(c1.poles, c2.poles)


@pytest.mark.parametrize("closed", [False, True])
def test_fallback_with_own_magnitudes_and_closed_curves(closed):
    curve, rec = interpolate_curve(LONG, strict=False, closed=closed, magnitudes="Own")
    assert rec.fallback_segments
    n = len(LONG)
    assert np.allclose(curve.evaluate(rec.parameters[:n]), LONG, atol=1e-9)


def test_surface_fallback_lists_rows_and_segments():
    grid = np.array([[(x, y, z) for x, y, _ in HAIRPIN] for z in (0, 1, 2, 3)], dtype=float)
    with pytest.raises(MethodDomainError, match="row 1"):
        interpolate_surface(grid)
    surface, rec = interpolate_surface(grid, strict=False)
    assert rec.fallback_segments == [("row", i, 0) for i in range(4)]
    pts = surface.evaluate(*np.meshgrid(rec.parameters_u, rec.parameters_v, indexing="ij"))
    assert np.allclose(pts, grid, atol=1e-9)
    _, own = interpolate_surface(grid, strict=False, magnitudes="Own")
    assert own.fallback_segments == rec.fallback_segments


def test_fallback_in_the_conditioned_interpolant():
    """End conditions (a curvature end) build through the general constrained interpolant:
    the fallback applies there too."""
    with pytest.raises(MethodDomainError):
        interpolate_curve(LONG, end_condition="curvature")
    curve, rec = interpolate_curve(LONG, end_condition="curvature", strict=False)
    assert rec.fallback_segments and rec.constraints is not None
    assert np.allclose(curve.evaluate(rec.parameters), LONG, atol=1e-9)


def _hairpin_sections():
    """Four sections placed at a hairpin across them (each pole column turns back)."""
    base = np.array([[0, -2, 0], [0, 0, 1.5], [0, 2, 0.3], [0, 3, 1.0]], dtype=float)
    return [interpolate_curve(base + np.array(t, dtype=float))[0]
            for t in ((0, 0, 0), (10, 0, 0), (5, 0, 1), (8, 0, 3))]


@pytest.mark.parametrize("options", [{}, {"magnitudes": "Own"}, {"closed": True}])
def test_section_surface_fallback_names_the_segments_across(options):
    from nurbs_wb.core.skinning import section_deviation, skin_sections
    sections = _hairpin_sections()
    with pytest.raises(MethodDomainError, match="W1"):
        skin_sections(sections, **options)
    surface, rec = skin_sections(sections, strict=False, **options)
    assert rec.fallback_segments == [0, 1]
    fell = [w for w in rec.warnings if isinstance(w, FallbackWarning)]
    assert len(fell) == 1 and "between sections 1-2, 2-3" in str(fell[0])
    size = np.ptp(np.vstack([c.poles for c in rec.sections]), axis=0).max()
    assert section_deviation(surface, rec).max() / size < 1e-9      # through every section
    assert np.all(np.diff(rec.parameters) > 0)


def test_section_surface_without_undefined_segments_is_unchanged_by_strict():
    from nurbs_wb.core.skinning import skin_sections
    sections = _hairpin_sections()[:2] + [
        interpolate_curve(np.array([[20, -2, 2], [20, 0, 3.5], [20, 2, 2.3], [20, 3, 3.0]]))[0]]
    a, ra = skin_sections(sections)
    b, rb = skin_sections(sections, strict=False)
    assert rb.fallback_segments == [] and ra.fallback_segments == []
    assert np.array_equal(a.poles, b.poles) and np.array_equal(ra.parameters, rb.parameters)


def test_network_fallback_names_the_curves_between_the_crossings():
    """u-curves that turn 200 deg between two v-curves: W1 has no positive magnitude there."""
    from nurbs_wb.core.network import network_deviation, network_surface

    def arc(z):
        a = np.linspace(0.0, np.radians(250.0), 26)
        return interpolate_curve(np.c_[5 * np.cos(a), 5 * np.sin(a), np.full_like(a, z)],
                                 parameterisation="CL")[0]
    zs = (0.0, 1.0, 2.0)
    u = [arc(z) for z in zs]
    v = [interpolate_curve([(5 * np.cos(a), 5 * np.sin(a), z) for z in zs],
                           parameterisation="CL", degree=2)[0]
         for a in np.radians([0.0, 200.0, 250.0])]
    with pytest.raises(MethodDomainError, match="W1"):
        network_surface(u, v, parameterisation="W1")
    surface, rec = network_surface(u, v, parameterisation="W1", strict=False,
                                   names=(["U1", "U2", "U3"], ["V1", "V2", "V3"]))
    assert rec.fallback_segments == [("u", 0)]
    fell = [w for w in rec.warnings if isinstance(w, FallbackWarning)]
    assert len(fell) == 1 and "between the curves V1 and V2" in str(fell[0])
    assert max(d.max() for d in network_deviation(surface, rec)) < 1e-9
    _, cl = network_surface(u, v, parameterisation="CL", strict=False)
    assert cl.fallback_segments == []


def test_counted_ranges_name_many_numbers_at_once():
    from nurbs_wb.core.records import counted_ranges
    assert counted_ranges([3, 1, 2, 6, 9, 8, 2]) == "1-3, 6, 8-9"
    assert counted_ranges([4]) == "4"
    assert counted_ranges([]) == ""


def test_fo_failing_on_many_curves_of_a_stack_is_one_warning():
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core.surface_interpolate import stack_end_derivatives
    hairpin = np.array([(0, 0, 0), (10, 0, 0), (5, 0, 1), (8, 0, 3)], dtype=float)
    single = interpolate_curve(hairpin, parameterisation="W1", strict=False)[1]
    assert any("FO gave non-positive" in w for w in single.warnings)   # FO fails here
    P = np.stack([hairpin + (0, y, 0) for y in range(5)])
    D, rec = stack_end_derivatives(P, single.parameters, 3, "natural")
    fo = [w for w in rec.warnings if "FO gave non-positive" in w]
    assert len(fo) == 1 and fo[0].where == "curves 1-5" and "5 of 5 curves" in fo[0], fo
    # the TCL magnitudes taken instead: as the single curve's
    np.testing.assert_allclose(np.linalg.norm(D[:, 0], axis=1),
                               np.linalg.norm(D[0, 0]), rtol=1e-12)

"""Section surfaces: sections on the surface, reproduction, closed/ruled/rational, seams,
given start/end tangents, refusals, cancel."""
import numpy as np
import pytest

from nurbs_wb.core import compatibility as cp
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.conics import arc_curve, circle_curve
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core.progress import Progress
from nurbs_wb.core.skinning import aligned_sections, section_deviation, skin_sections
from nurbs_wb.errors import Cancelled, InputError
from nurbs_wb.studies.surface_cases import wing_sections


def _free_sections(n=5, seed=0):
    rng = np.random.default_rng(seed)
    return [interpolate_curve([[x, 2.0 * k + 0.3 * np.sin(x), np.sin(x + k) + 0.1 * rng.random()]
                               for x in np.linspace(0, 6, 6 + k)])[0] for k in range(n)]


def _rel(surface, record):
    size = np.ptp(np.vstack([c.poles for c in record.sections]), axis=0).max()
    return section_deviation(surface, record).max() / size


@pytest.mark.parametrize("options", [
    {}, {"constrained": False}, {"ruled": True}, {"parameterisation": "CL", "magnitudes": "TCL"},
    {"parameterisation": "CA", "magnitudes": "TAL", "knots": "averaged"},
    {"parameterisation": "W1", "magnitudes": "Own"}, {"degree": 5}, {"degree": 2}])
def test_free_form_sections_lie_on_the_surface(options):
    secs = _free_sections()
    S, rec = skin_sections(secs, **options)
    assert _rel(S, rec) < 1e-12
    # the sections in the record are the input's shapes
    for a, b in zip(secs, rec.sections):
        t = np.linspace(0, 1, 101)
        np.testing.assert_allclose(b.evaluate(t), a.evaluate(a.domain[0] + t * np.ptp(a.domain)),
                                   atol=1e-12)


def test_rebuilding_a_bicubic_surface_from_its_sections_reproduces_it():
    rng = np.random.default_rng(3)
    s = np.array([0.0, 0.15, 0.4, 0.55, 0.8, 1.0])
    ku = make_knots(s, 3, "natural", constrained=False)
    kv = np.array([0, 0, 0, 0, 0.3, 0.6, 1, 1, 1, 1.0])
    x, y = np.meshgrid(np.linspace(0, 5, 6), np.linspace(0, 4, 6), indexing="ij")
    P = np.stack([x, y, rng.random((6, 6))], axis=2)
    S0 = BSplineSurface(3, 3, ku, kv, P)
    sections = [S0.iso_curve("u", u) for u in s]
    S, rec = skin_sections(sections, constrained=False, parameters=s)
    np.testing.assert_array_equal(S.knots_u, ku)
    np.testing.assert_allclose(S.poles, P, atol=1e-12)


def test_closed_across_the_sections_is_periodic():
    rings = [circle_curve((3 * np.cos(a), 3 * np.sin(a), 0.2 * np.sin(2 * a)), 1 + 0.2 * np.cos(a),
                          normal=(-np.sin(a), np.cos(a), 0)) for a in np.linspace(0, 2 * np.pi, 8)[:-1]]
    S, rec = skin_sections(rings, closed=True)
    assert rec.closed and len(rec.parameters) == 8 and _rel(S, rec) < 1e-12
    v = np.linspace(0, 1, 23)
    a, b = S.domain[0]
    for k in range(3):      # C2 across the seam u = 0 ~ 1
        np.testing.assert_allclose(S.partial(np.full(23, a), v, k, 0),
                                   S.partial(np.full(23, b), v, k, 0), atol=1e-9)


def test_ruled_surface_is_straight_between_sections():
    secs = _free_sections(3)
    S, rec = skin_sections(secs, ruled=True)
    assert rec.degree == 1
    s = rec.parameters
    v = np.linspace(0, 1, 31)
    mid = S.evaluate(np.full(31, 0.5 * (s[0] + s[1])), v)
    c0, c1 = rec.sections[:2]
    np.testing.assert_allclose(mid, 0.5 * (c0.evaluate(v) + c1.evaluate(v)), atol=1e-12)


def test_rational_sections_keep_their_circles():
    rings = [circle_curve((0, 0, z), r) for z, r in ((0, 2), (1, 1.5), (2.5, 2.2), (3, 1))]
    S, rec = skin_sections(rings)
    assert rec.rational and S.weights is not None and _rel(S, rec) < 1e-12
    for k, (z, r) in enumerate(((0, 2), (1, 1.5), (2.5, 2.2), (3, 1))):
        pts = S.evaluate(np.full(50, rec.parameters[k]), np.linspace(0, 1, 50))
        assert np.abs(np.linalg.norm(pts[:, :2], axis=1) - r).max() < 1e-12


def test_arcs_of_different_angles_use_homogeneous_interpolation():
    arcs = [arc_curve((0, 0, z), 1 + 0.2 * z, 0, 90 + 40 * z) for z in range(4)]
    S, rec = skin_sections(arcs)
    assert rec.magnitudes is None and "weights differ" in rec.warnings[0]
    assert _rel(S, rec) < 1e-12


def test_closed_sections_are_lined_up():
    base = wing_sections(3)
    # the second section starts elsewhere and runs the other way round
    c = cp.seam_rotated(base[1], 0.37).reversed()
    secs, seams, flips = aligned_sections([base[0], c, base[2]])
    assert flips == [False, True, False]
    np.testing.assert_allclose(secs[1].evaluate(secs[1].domain[0]), base[1].evaluate(0.0),
                               atol=1e-12)
    S, rec = skin_sections([base[0], c, base[2]])
    assert _rel(S, rec) < 1e-12 and rec.reversed_sections == [False, True, False]
    _, _, none = aligned_sections([base[0], c, base[2]], seam="none")
    assert none == [False] * 3


def test_given_start_tangents_are_met_at_the_section_sites():
    secs = _free_sections(4)
    normal = np.array([0.0, 0.3, 1.0]) / np.linalg.norm([0.0, 0.3, 1.0])

    def start(points, tangents):                 # tangent plane with this normal
        return np.cross(tangents, normal)        # either sign: turned into the surface
    S, rec = skin_sections(secs, start_tangents=start, magnitudes="TCL")
    assert rec.cross_derivatives == "start" and _rel(S, rec) < 1e-12
    g = cp.greville(S.degree_v, S.knots_v)
    Su = S.partial(np.zeros(len(g)), g, 1, 0)
    cosines = (Su @ normal) / np.linalg.norm(Su, axis=1)
    assert np.abs(cosines).max() < 1e-12
    assert np.all(Su[:, 1] > 0)                  # into the surface (the sections go +y)
    S2, _ = skin_sections(secs, end_tangents=start, magnitudes="TCL")
    Su = S2.partial(np.ones(len(g)), g, 1, 0)
    assert np.abs((Su @ normal) / np.linalg.norm(Su, axis=1)).max() < 1e-12
    assert np.all(Su[:, 1] > 0)                  # still in the direction of travel


def test_bad_input_is_refused():
    secs = _free_sections(3)
    with pytest.raises(InputError, match="at least 2 sections"):
        skin_sections(secs[:1])
    with pytest.raises(InputError, match="at least 3 sections"):
        skin_sections(secs[:2], closed=True)
    with pytest.raises(InputError, match="B-spline curves"):
        skin_sections([secs[0], "edge"])
    with pytest.raises(InputError, match="coincide"):
        skin_sections([secs[0], secs[0]])
    with pytest.raises(InputError, match="unknown"):
        skin_sections(secs, parameterisation="XX")
    with pytest.raises(InputError, match="constrained"):
        skin_sections(secs, ruled=True, start_tangents=lambda p, t: t)


def test_cancel_stops_the_build():
    with pytest.raises(Cancelled):
        skin_sections(_free_sections(3), progress=Progress(cancelled=lambda: True))


def test_wing_sections_with_a_sharp_trailing_edge():
    secs = wing_sections(5)
    S, rec = skin_sections(secs)
    assert _rel(S, rec) < 1e-12 and rec.seam_parameters == [None] * 5


def _near_sections(gap=1e-5):
    """Five straight sections; the second lies ``gap`` beside the first, the others are
    about 1 apart along z (skinning across z)."""
    from nurbs_wb.core.bspline import BSplineCurve
    zx = [(0, 0), (0, gap), (1, 0.3), (2, 0), (3, 0)]
    return [BSplineCurve(1, [0, 0, 1, 1], np.array([[x, 0, z], [x, 1, z]], float))
            for z, x in zx]


def _spread(surface, record):
    from nurbs_wb.core.pole_spread import pole_spread
    return pole_spread(surface.poles, np.array([c.poles for c in record.sections]))


def test_nearly_coincident_sections_that_spread_are_reported():
    """Sections 1 and 2 10^-5 apart beside chords of about 1, W1, averaged knots, TCL
    magnitudes: the poles spread about 1.5e3 times the sections' poles, and the warning
    names the pair and the fixes; each fix brings the spread back to about 1."""
    from nurbs_wb.core.pole_spread import POLE_SPREAD_LIMIT
    secs = _near_sections()
    opts = dict(parameterisation="W1", knots="averaged", magnitudes="TCL")
    surface, rec = skin_sections(secs, **opts)
    assert _spread(surface, rec) > 10 * POLE_SPREAD_LIMIT
    spread = [str(w) for w in rec.warnings if "poles spread" in str(w)]
    assert len(spread) == 1
    for words in ("sections 1 and 2 are very close compared with their neighbours",
                  "remove one of them", "without end derivatives (Constrained off)",
                  "use natural knots", "use the ES parameterisation"):
        assert words in spread[0]
    for fixed in (skin_sections(secs[:1] + secs[2:], **opts),
                  skin_sections(secs, **dict(opts, constrained=False)),
                  skin_sections(secs, **dict(opts, knots="natural")),
                  skin_sections(secs, **dict(opts, parameterisation="ES"))):
        assert _spread(*fixed) < 2
        assert not any("poles spread" in str(w) for w in fixed[1].warnings)


def test_ordinary_sections_do_not_warn_of_spread():
    """Free-form, closed (rational rings), ruled and the near pair with natural knots:
    below 2."""
    rings = [circle_curve((3 * np.cos(a), 3 * np.sin(a), 0.2 * np.sin(2 * a)),
                          1 + 0.2 * np.cos(a), normal=(-np.sin(a), np.cos(a), 0))
             for a in np.linspace(0, 2 * np.pi, 8)[:-1]]
    cases = [skin_sections(_free_sections()), skin_sections(rings, closed=True),
             skin_sections(_free_sections(), ruled=True),
             skin_sections(_near_sections(), parameterisation="W1")]
    for surface, rec in cases:
        assert _spread(surface, rec) < 2
        assert not any("poles spread" in str(w) for w in rec.warnings)

"""Regression tests of the reliability findings: every reproduction gives a NurbsError or a
correct result (docs/methods.md#decision-checked-solves, #decision-resource-limits)."""
import os
import subprocess
import sys
import textwrap

import numpy as np
import pytest

from nurbs_wb.core.approximate import approximate_curve, polyfit
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.surface_interpolate import interpolate_surface
from nurbs_wb.errors import (FileFormatError, InputError, NurbsError, SingularSystemError)
from nurbs_wb.io.bpt import read_bpt
from nurbs_wb.io.grid_file import read_grid
from nurbs_wb.io.points_file import read_points

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
IRREGULAR = [(0, 0), (1, 1), (2, 0), (3, 1), (4, 0), (4.001, .001), (4.002, 0), (4.003, .001),
             (4.004, 0), (4.005, .001)]


def _miss(curve, rec, P):
    Q = np.asarray(P, float)
    Q = np.hstack([Q, np.zeros((len(Q), 3 - Q.shape[1]))])
    d = np.linalg.norm(Q.max(0) - Q.min(0))
    return np.abs(curve.evaluate(rec.parameters) - Q).max() / d


def test_ill_conditioned_uniform_knots_refused_not_wrong():
    with pytest.raises(SingularSystemError, match="uniform knots on irregularly spaced"):
        interpolate_curve(IRREGULAR, degree=5, knots="uniform", constrained=False,
                          parameterisation="CL")


def test_no_builder_misses_its_points_unwarned():
    rng = np.random.default_rng(7)
    misses = []
    for trial in range(300):
        n = int(rng.integers(5, 12))
        x = np.cumsum(rng.choice([1.0, 1e-3, 1e-2], size=n))
        P = np.c_[x, rng.uniform(-1, 1, n) * rng.choice([1.0, 1e-3], size=n), np.zeros(n)]
        for knots in ("uniform", "averaged", "natural"):
            try:
                c, r = interpolate_curve(P, degree=int(rng.choice([3, 5])), knots=knots,
                                         constrained=bool(rng.integers(2)),
                                         parameterisation="CL")
            except NurbsError:
                continue
            if _miss(c, r, P) > 1e-8:
                misses.append((trial, knots, _miss(c, r, P)))
    assert not misses


def test_ill_conditioned_but_correct_is_warned():
    P = [(0.01, 0.609), (0.02, 0.7515), (0.03, 0.668), (0.031, 0.413), (1.031, 0.2092),
         (1.041, -0.8841), (2.041, 0.7614), (3.041, -0.0529), (4.041, 0.3731)]
    c, r = interpolate_curve(P, degree=3, knots="uniform", constrained=False,
                             parameterisation="CL")
    assert _miss(c, r, P) <= 1e-8
    assert any("ill-conditioned" in w for w in r.warnings)


def test_surface_degree_5_3_uniform_refused():
    xs = [0, 1, 2, 3, 4, 4.001, 4.002, 4.003, 4.004, 4.005]
    G = np.array([[[x, j, (k % 2) * (0.001 if x > 4 else 1)] for j in range(6)]
                  for k, x in enumerate(xs)], float)
    with pytest.raises(SingularSystemError, match="surface"):
        interpolate_surface(G, degree=(5, 3), knots="uniform", constrained=False,
                            parameterisation="CL")


def test_extreme_end_magnitudes_pass_through_or_refuse():
    x = np.linspace(0, 1, 8)
    P = np.c_[x, x ** 2, 0 * x]
    for m in (1e6, 1e10, 1e12, 1e14):
        try:
            c, r = interpolate_curve(P, magnitudes="Custom", end_magnitudes=(m, m))
        except SingularSystemError as exc:
            assert "magnitudes" in str(exc)
            continue
        assert _miss(c, r, P) <= 1e-8


def test_extreme_twists_pass_through_or_refuse():
    G = np.array([[[i, j, (i * j) % 3] for j in range(5)] for i in range(5)], float)
    for t in (1e3, 1e10):
        try:
            s, r = interpolate_surface(G, twists=np.ones((4, 3)) * t)
        except SingularSystemError:
            continue
        u, v = np.meshgrid(r.parameters_u, r.parameters_v, indexing="ij")
        assert np.abs(s.evaluate(u, v) - G).max() <= 1e-8 * 4 * 1.5


def test_end_conditions_checked_against_the_points_size():
    """A Hermite system whose derivative values dwarf the points (magnitude 1e94 x the data
    size) is checked against the points' size: refused, not a curve missing by half."""
    from nurbs_wb.core.constraints import EndCondition
    P = np.array([[0, 0, 0], [1e-95, 0, 0], [2e-95, 0, 0]])
    with pytest.raises(SingularSystemError, match="magnitudes"):
        interpolate_curve(P, degree=2, parameterisation="CL", knots="natural",
                          start_condition=EndCondition(0),
                          end_condition=EndCondition(1, magnitude=0.1))


@pytest.mark.parametrize("scale", [1e-80, 1.0, 1e77])
def test_min_variation_blend_is_scale_free(scale):
    from nurbs_wb.core.blend import BlendEnd, blend_curve
    a = BlendEnd(np.zeros(3), np.array([0.0, 1, 0]), np.array([0.1, 0, 0]) / scale)
    b = BlendEnd(np.array([0.0, 6.9, 0]) * scale, np.array([1.0, 0, 0]))
    c, r = blend_curve(a, b, continuity=(2, 1), magnitudes="MinVariation")
    assert np.all(np.isfinite(c.poles))
    assert r.tau0 / scale == pytest.approx(4.0965, rel=1e-4)
    assert r.tau1 / scale == pytest.approx(12.8179, rel=1e-4)


def test_blend_with_a_nearly_zero_speed_falls_back_with_a_warning():
    """FO gives 1.9e-45 x the chord at a start tangent nearly normal to the chord: the G2
    blend would have a cusp whose curvature is round-off; Own is used, with a warning."""
    from nurbs_wb.core.blend import BlendEnd, blend_curve
    a = BlendEnd(np.array([-1.0, 1.40129846e-45, 0]), np.array([0, -0.89442719, 0.4472136]),
                 np.zeros(3))
    b = BlendEnd(np.zeros(3), np.array([1.0, 0, 0]))
    c, r = blend_curve(a, b, continuity=(2, 1), magnitudes="FO")
    assert r.tau0 > 0.1 and any("nearly zero" in w and "Own" in w for w in r.warnings)
    d1, d2 = c.derivative(np.array([0.0]), 1)[0], c.derivative(np.array([0.0]), 2)[0]
    assert np.abs(d2 - (d1 @ d2) / (d1 @ d1) * d1).max() < 1e-9     # K = 0 kept


def test_angle_spacing_on_a_far_off_straight_line():
    """A straight curve at 1e6 from the origin: its curvature is round-off whose sign flips
    are no inflections (the root search raised ValueError)."""
    from nurbs_wb.core.curve_source import SplineSource
    from nurbs_wb.core.spacing import space_points
    P = np.array([[-1e6, -1e6, -1e6], [-999999.0, -1e6, -1e6], [-999998.0, -1e6, -1e6],
                  [-999997.0, -1e6, -1e6]])
    src = SplineSource(interpolate_curve(P, parameterisation="CL")[0])
    pts, _ = space_points(src, 2, spacing="angle")
    assert np.allclose(pts, P[[0, -1]], rtol=0, atol=1e-9)


def test_pinned_ends_need_a_matching_domain():
    x = np.linspace(0, 1, 8)
    P = np.c_[x, x ** 2, 0 * x]
    with pytest.raises(InputError, match="interpolate_ends"):
        approximate_curve(P, 5, parameters=np.linspace(0.2, 0.8, 8),
                          knots=[0, 0, 0, 0, 0.5, 1, 1, 1, 1])
    c, r = approximate_curve(P, 5, parameters=np.linspace(0.2, 0.8, 8),
                             knots=[0, 0, 0, 0, 0.5, 1, 1, 1, 1], interpolate_ends=False)
    assert np.isfinite(r.max_residual)


def test_polyfit_on_nearly_equal_abscissae_refused():
    with pytest.raises(SingularSystemError, match="numerically singular"):
        polyfit([1e-200, 2e-200, 3e-200, 1], [0, 1, 2, 3], 3)


def test_ill_conditioned_polyfit_is_warned():
    """Clustered x (0, ~1, ~1 and 7171): the cubic through the four points misses by ~1e-2
    from round-off - said by a warning; a well-spread fit has none."""
    f = polyfit([0.0, 7171.0, 0.9990234375, 1.0], [0, 0, 0, 1], 3)
    assert f.max_residual > 1e-6 and any("ill-conditioned" in w for w in f.warnings)
    assert not polyfit([0, 1, 2, 3, 4], [0, 1, 4, 9, 16], 2).warnings


@pytest.mark.parametrize("scale", [1e166, 1e200, 1e300, 1e-200])
def test_overflow_scale_refused_as_too_large_or_small(scale):
    x = np.linspace(0, 1, 8)
    P = np.c_[x, x ** 2, 0 * x] * scale
    G = np.array([[[i, j, (i * j) % 3] for j in range(5)] for i in range(5)], float) * scale
    for call in (lambda: interpolate_curve(P), lambda: approximate_curve(P, 5),
                 lambda: interpolate_surface(G)):
        with pytest.raises(InputError, match="coordinates too (large|small)"):
            call()


def test_grid_file_encodings_and_numbers():
    text = "x,y,z\n0,0,0\n1,0,0\n\n0,1,0\n1,1,1\n"
    for enc in ("utf-8", "utf-8-sig", "utf-16", "utf-16-le", "utf-16-be", "utf-32"):
        assert read_grid(text=text.encode(enc)).shape == (2, 2, 3)
        assert read_points(text=text.replace("\n\n", "\n").encode(enc)).shape == (4, 3)
    assert read_grid(text="x,y,z\n0,0,0\n1,0,\xe9\n\n0,1,0\n1,1,1\n".encode("latin-1")
                     .replace(b"\xe9", b"1")).shape == (2, 2, 3)
    with pytest.raises(FileFormatError):
        read_grid(text=b"x,y,z\n0,0,0\n1,0,\xe9\n\n0,1,0\n1,1,1\n")
    for token in ("1_0", "\u0661\u0662", "\uff11\uff12"):
        with pytest.raises(FileFormatError, match="not a number"):
            read_points(text="0,0,0\n%s,1,0\n" % token)


def test_messages_quote_only_the_offending_token():
    secret = "root:x:0:0:root:/root:/bin/bash\n" * 8
    for reader in (read_points, read_grid, read_bpt):
        for text in (secret, "x,y,z\n1,2,3\n" + secret):
            with pytest.raises(FileFormatError) as err:
                reader(text=text)
            assert "/bin/bash" not in str(err.value) and "root:/root" not in str(err.value)


# -- memory: blow-up inputs refused in a fresh subprocess under an address-space limit --------

MEMORY_CASES = {
    "grid_indices": "from nurbs_wb.io.grid_file import read_grid\n"
                    "read_grid(text='row,col,x,y,z\\n0,0,1,2,3\\n20000,20000,4,5,6')",
    "grid_indices_1e300": "from nurbs_wb.io.grid_file import read_grid\n"
                          "read_grid(text='row,col,x,y,z\\n0,0,1,2,3\\n1e300,1e300,4,5,6')",
    "bpt_count": "from nurbs_wb.io.bpt import read_bpt\nread_bpt(text='1000000000000\\n1\\n')",
    "bpt_count_2_63": "from nurbs_wb.io.bpt import read_bpt\n"
                      "read_bpt(text='%d\\n1\\n' % 2 ** 63)",
    "bpt_index": "from nurbs_wb.io.bpt import read_bpt\n"
                 "read_bpt(text='1\\n' + ','.join(['1'] * 15 + ['1' + '0' * 30]) + '\\n1\\n0,0,0\\n')",
    "bpt_vertices": "from nurbs_wb.io.bpt import read_bpt\n"
                    "read_bpt(text='1\\n' + ','.join(['1'] * 16) + '\\n10000000\\n0,0,0\\n')",
    "gcs_kappa_1e6": "from nurbs_wb.core.gcs import GCS, source_bspline\n"
                     "source_bspline(GCS(10.0, 0.0, 1e6, -1e6))",
    "gcs_kappa_1e4": "from nurbs_wb.core.gcs import GCS, source_bspline\n"
                     "source_bspline(GCS(10.0, 0.0, 1e4, -1e4))",
}

LIMIT_MB = 200


@pytest.mark.parametrize("case", sorted(MEMORY_CASES))
def test_blow_up_refused_under_200_mb(case):
    code = textwrap.dedent("""
        import resource, sys
        sys.path.insert(0, %r)
        import numpy, scipy.linalg, scipy.optimize      # the libraries' own mappings first

        def status(key):                                 # kB; this process's own (ru_maxrss
            with open("/proc/self/status") as fh:        # survives exec on Linux)
                return next(int(l.split()[1]) for l in fh if l.startswith(key + ":"))
        limit = status("VmSize") * 1024 + %d * 2 ** 20   # 200 MB more address space at most
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
        from nurbs_wb.errors import NurbsError
        try:
        %s
        except NurbsError as exc:
            print("REFUSED %%s %%.1f" %% (type(exc).__name__, status("VmHWM") / 1024))
        else:
            print("ACCEPTED")
    """) % (ROOT, LIMIT_MB, textwrap.indent(MEMORY_CASES[case], "    "))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    words = out.stdout.split()
    assert words[0] == "REFUSED", out.stdout
    assert float(words[2]) < LIMIT_MB, "peak %s MB" % words[2]

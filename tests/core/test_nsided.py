"""N-sided G1 fill (thesis §7.3–7.6, Appendix D; docs/methods.md#fill-nsided)."""
import numpy as np
import pytest

from nurbs_wb.core.bezier import bezier_eval
from nurbs_wb.core.nsided import (alphas_betas, check_corner_angles, consistent_splits,
                                  cyclic_determinant, fill_nsided, fit_cubic_bezier,
                                  g1_nsided, g2_diagnostic, initial_patches,
                                  internal_continuity, kahmann_residuals,
                                  order_boundary_loop, solve_cyclic)
from nurbs_wb.errors import InputError, MethodDomainError

TOL_DEG = 1e-5


def lift(p):
    """The test lift z = 0.3x² − 0.2y² + 0.15xy + 0.1x (docs/methods.md#study-chapter7)."""
    x, y = p[..., 0], p[..., 1]
    return np.stack([x, y, 0.3 * x ** 2 - 0.2 * y ** 2 + 0.15 * x * y + 0.1 * x], -1)


def polygon_sides(N, bulge=0.15, jitter=0.0, seed=0):
    """N cubic sides of a (lifted, optionally jittered) N-gon, in loop order."""
    rng = np.random.default_rng(seed)
    ang = 2 * np.pi * np.arange(N) / N + jitter * rng.uniform(-1, 1, N)
    C = np.stack([np.cos(ang), np.sin(ang), np.zeros(N)], -1)
    sides = []
    for k in range(N):
        a, b = C[k], C[(k + 1) % N]
        out = (a + b) / np.linalg.norm(a + b)
        s = np.array([a, a + (b - a) / 3 + 0.5 * bulge * out, a + 2 * (b - a) / 3 + 0.5 * bulge * out, b])
        sides.append(lift(s))
    return np.array(sides)


def perturbed_assembly(N, seed=1):
    """Initial patches with non-planar first legs and random interior points, (7.11) kept."""
    rng = np.random.default_rng(seed)
    nets = initial_patches(polygon_sides(N, jitter=0.2, seed=seed)).nets.copy()
    for k in range(N):
        nets[k, 1, 0, 2] += 0.08 * rng.uniform(-1, 1)          # leg out of the plane
        nets[k, 1:3, 1:3] += 0.05 * rng.normal(size=(2, 2, 3))  # interior (P11 P12 P21 P22)
        nets[k, 2, 0] += 0.03 * rng.normal(size=3)              # spoke shape
    for k in range(N):                                          # re-share spokes (7.11)
        nets[(k - 1) % N, 0, :] = nets[k, :, 0]
    return nets


def _shared_exactly(nets):
    """(7.11) bitwise: P^k_{i,0} == P^(k-1)_{0,i} for every spoke."""
    return all(np.array_equal(nets[k][:, 0], nets[k - 1][0, :]) for k in range(len(nets)))


def _corners(nets):
    return nets[:, [0, 3, 0, 3], [0, 0, 3, 3]]


@pytest.mark.parametrize("N", [3, 5, 7])
def test_g1_on_non_planar_initial_patches(N):
    nets0 = perturbed_assembly(N)
    before = max(m["g1_angle_deg"] for m in internal_continuity(nets0))
    assert before > 1.0
    nets, info = g1_nsided(nets0)
    meas = internal_continuity(nets)
    assert max(m["g1_angle_deg"] for m in meas) < TOL_DEG
    assert _shared_exactly(nets)                                      # C0 exact
    assert max(m["c0_gap"] for m in meas) < 1e-15
    assert np.array_equal(_corners(nets), _corners(nets0))           # corners fixed
    assert abs(np.prod(info["alphas"]) - 1) < 1e-12
    assert info["det"] == pytest.approx(2.0, abs=1e-12)
    assert max(kahmann_residuals(nets, info["alphas"], info["betas"])) < 1e-12
    # only P01/P10 (shared), P11, P21, P31 moved; rows j >= 2 untouched
    assert np.array_equal(nets[:, :, 2:], nets0[:, :, 2:])
    assert np.array_equal(nets[:, 2:, 0], nets0[:, 2:, 0])


@pytest.mark.parametrize("N", [3, 5, 7])
def test_fill_preserves_the_outer_boundary(N):
    sides = polygon_sides(N, jitter=0.25, seed=N)
    nets, rec = fill_nsided(sides)
    assert rec.max_angle_deg < TOL_DEG
    assert max(m["g1_angle_deg"] for m in rec.internal_before) > 0.5
    assert _shared_exactly(nets) and rec.max_gap < 1e-15
    assert rec.max_boundary_deviation < 1e-14
    # the outer edges reproduce each side exactly (sampled)
    for k in range(N):
        s = np.linspace(0, 1, 21)
        sk = rec.split[k]
        left = bezier_eval(nets[(k - 1) % N][:, 3][::-1], s)
        right = bezier_eval(nets[k][3, :], s)
        assert np.allclose(left, bezier_eval(sides[k], sk * s), atol=1e-14)
        assert np.allclose(right, bezier_eval(sides[k], sk + (1 - sk) * s), atol=1e-14)
    assert np.allclose(nets[:, 3, 3], sides[:, -1])       # outer corners = side ends
    assert np.allclose(1 / (1 + rec.alphas), rec.split)   # sigma* = 1/(1+alpha)


@pytest.mark.parametrize("N", [3, 4, 5, 6, 7, 9])
def test_product_of_alphas_is_one_for_every_n(N):
    rng = np.random.default_rng(N)
    for _ in range(20):
        th = np.sort(rng.uniform(0, 2 * np.pi, N))
        gaps = np.diff(np.concatenate([th, [th[0] + 2 * np.pi]]))
        if gaps.max() >= np.pi * 0.999:
            continue
        E = rng.uniform(0.2, 2.0, N)[:, None] * np.stack([np.cos(th), np.sin(th), 0 * th], -1)
        a, b = alphas_betas(E, np.array([0, 0, 1.0]))
        assert np.all(a > 0)
        assert abs(np.prod(a) - 1) < 1e-12
        if N == 3:
            assert np.all(b < 0) and abs(np.prod(b) + 1) < 1e-12   # Appendix D


def test_regular_three_and_five():
    for N, beta in ((3, -1.0), (5, 2 * np.cos(np.radians(72)))):
        th = 2 * np.pi * np.arange(N) / N
        E = np.stack([np.cos(th), np.sin(th), 0 * th], -1)
        a, b = alphas_betas(E, np.array([0, 0, 1.0]))
        assert np.allclose(a, 1.0, atol=1e-14) and np.allclose(b, beta, atol=1e-14)
    assert 2 * np.cos(np.radians(72)) == pytest.approx(0.618034, abs=1e-6)


def test_cyclic_solve_matches_the_matrix():
    rng = np.random.default_rng(3)
    for N in (3, 5, 7):
        a = rng.uniform(0.5, 2, N)
        a[-1] = 1 / np.prod(a[:-1])
        rhs = rng.normal(size=(N, 3))
        x, det, free = solve_cyclic(a, rhs)
        M = np.eye(N)
        for k in range(N):
            M[k, (k - 1) % N] += a[k]
        assert not free and det == pytest.approx(np.linalg.det(M)) == pytest.approx(2.0)
        assert np.allclose(M @ x, rhs, atol=1e-12)
    assert cyclic_determinant(np.ones(4)) == 0.0


@pytest.mark.parametrize("N", [4, 6])
def test_even_n_raises_with_an_explanation(N):
    sides = polygon_sides(N, jitter=0.3, seed=11)
    centre = np.array([0.1, 0.05, 0.0]) if N == 4 else None   # N=4: off the diagonals' crossing
    with pytest.raises(MethodDomainError) as err:
        fill_nsided(sides, centre=centre)
    msg = str(err.value)
    assert "even N" in msg and "det" in msg and "C1 special case" in msg


def test_even_n_four_c1_special_case_is_solved():
    nets, rec = fill_nsided(polygon_sides(4))      # default centre: diagonals cross
    assert rec.c1_special_case
    assert np.allclose(rec.alphas, 1.0, atol=1e-9) and np.allclose(rec.betas, 0.0, atol=1e-9)
    assert np.allclose(rec.gammas, 0.0)
    assert rec.max_angle_deg < TOL_DEG and _shared_exactly(nets) and rec.max_gap < 1e-15
    assert rec.max_boundary_deviation < 1e-14
    assert any("C1 special case" in w for w in rec.warnings)
    # a non-planar perturbation of the same assembly (legs along the plane normal only)
    nets0 = nets.copy()
    rng = np.random.default_rng(2)
    nets0[:, 1:3, 1:3] += 0.05 * rng.normal(size=(4, 2, 2, 3))
    nets1, info = g1_nsided(nets0, normal=rec.normal)
    assert info["c1_special_case"] and info["free_p11"]
    assert max(m["g1_angle_deg"] for m in internal_continuity(nets1)) < TOL_DEG


def test_spoke_angle_outside_range_raises():
    th = np.radians([0.0, 100.0, 300.0])          # a 200° patch
    E = np.stack([np.cos(th), np.sin(th), 0 * th], -1)
    with pytest.raises(MethodDomainError, match=r"\(0°, 180°\)"):
        check_corner_angles(E, np.array([0, 0, 1.0]))
    sides = polygon_sides(5)
    with pytest.raises(MethodDomainError, match="corner angle"):
        fill_nsided(sides, centre=sides[0, 0] * 1.05)   # centre outside the hole


def test_any_order_and_orientation_and_bad_loops():
    sides = polygon_sides(5, jitter=0.2, seed=4)
    perm = [3, 0, 4, 2, 1]
    shuffled = [sides[i][::-1] if i % 2 else sides[i] for i in perm]
    order, flipped = order_boundary_loop(shuffled)
    assert sorted(order) == list(range(5))
    nets, rec = fill_nsided(shuffled)
    assert rec.max_angle_deg < TOL_DEG and rec.max_boundary_deviation < 1e-14
    bad = [s.copy() for s in sides]
    bad[2][-1] += 0.01
    with pytest.raises(InputError, match="closed loop"):
        fill_nsided(bad)
    with pytest.raises(InputError, match="at least 3"):
        fill_nsided(sides[:2])
    branch = list(sides) + [np.array([sides[0][0], [0, 0, 0], [0, 0.1, 0], [0, 0.2, 0.]])]
    with pytest.raises(InputError):
        fill_nsided(branch)


def test_split_and_centre_overrides():
    sides = polygon_sides(3, jitter=0.1, seed=5)
    split = [0.4, 0.6, 0.5]                       # prod((1-s)/s) = 1: honoured exactly
    nets, rec = fill_nsided(sides, split=split)
    assert np.allclose(rec.split, split) and not rec.warnings
    assert np.allclose(rec.alphas, [(1 - s) / s for s in split])
    assert rec.max_boundary_deviation < 1e-14 and rec.max_angle_deg < TOL_DEG
    nets, rec = fill_nsided(sides, split=[0.3, 0.5, 0.5])
    assert rec.warnings and "nearest consistent" in rec.warnings[0]
    assert abs(np.prod((1 - rec.split) / rec.split) - 1) < 1e-12
    assert rec.max_boundary_deviation < 1e-14 and rec.max_angle_deg < TOL_DEG
    c = np.array([0.05, -0.02, 0.2])
    nets, rec = fill_nsided(sides, centre=c)
    assert np.array_equal(nets[:, 0, 0], np.tile(c, (3, 1)))
    assert rec.max_angle_deg < TOL_DEG
    with pytest.raises(InputError):
        fill_nsided(sides, split=[0.5, 1.2, 0.5])
    assert np.allclose(consistent_splits([0.5, 0.5, 0.5]), 0.5)


def test_sampled_boundaries_are_fitted():
    sides = polygon_sides(5, seed=6)
    t = np.linspace(0, 1, 40)
    sampled = [bezier_eval(s, t) for s in sides]
    nets, rec = fill_nsided(sampled)
    assert max(rec.fit_deviation) < 1e-7
    assert rec.max_angle_deg < TOL_DEG
    ctrl, dev = fit_cubic_bezier(bezier_eval(sides[0], t ** 1.5))   # uneven sampling
    assert dev < 1e-7 and np.allclose(ctrl, sides[0], atol=1e-5)


@pytest.mark.parametrize("N", [3, 5])
def test_g2_has_no_general_solution(N):
    nets, _ = g1_nsided(perturbed_assembly(N, seed=N))
    d = g2_diagnostic(nets)
    assert abs(d["det"]) < 1e-10 and d["rank"] < d["size"]
    assert not d["consistent"] and "no G2 solution" in d["message"]


@pytest.mark.parametrize("N", [3, 5])
def test_g2_planar_assembly_is_consistent_with_free_eta_sigma(N):
    sides = polygon_sides(N, jitter=0.2, seed=N)
    sides[..., 2] = 0.0
    nets, _ = fill_nsided(sides)
    d = g2_diagnostic(nets)
    assert d["rank"] < d["size"] and abs(d["det"]) < 1e-10
    assert d["consistent_free_eta_sigma"]


def test_even_n_four_with_collinear_spokes_and_unequal_legs_is_solved():
    """beta = 0 with alpha != 1 (simple G1 across opposite spokes): consistent, solved."""
    nets, rec = fill_nsided(polygon_sides(4), split=[0.4, 0.5, 0.6, 0.5])
    assert np.allclose(rec.alphas, [1.5, 1.0, 2 / 3, 1.0]) and np.allclose(rec.betas, 0, atol=1e-12)
    assert not rec.c1_special_case and abs(rec.det) < 1e-12
    assert rec.max_angle_deg < TOL_DEG and rec.max_boundary_deviation < 1e-14

"""Multi-span N-sided fills that meet their neighbours G1 (docs/methods.md#fill-multispan,
docs/methods.md#fill-neighbours): holes with 3, 5 and 7 sides in a free-form B-spline surface
(polynomial sides: exact), a sphere and a torus (approximated sides: reported tolerance)."""
import numpy as np
import pytest

from nurbs_wb.core.nsided_bspline import fill_nsided_bspline
from nurbs_wb.core.progress import Progress
from nurbs_wb.errors import Cancelled, InputError, MethodDomainError
from nurbs_wb.studies.chapter7 import regular_sides
from nurbs_wb.studies.fill_neighbours import SURFACES, hole

SAMPLES = 41          # per edge (>= 20)
GOAL_DEG = 1e-6


def _angle_deg(a, b):
    """Angle between lines (atan2 of cross and dot, not acos)."""
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1),
                                 np.abs(np.einsum("ij,ij->i", a, b))))


def _normal(patch, u, v):
    D = patch.derivatives(u, v, 1)
    return np.cross(D[:, 1, 0], D[:, 0, 1]), D[:, 0, 0]


def _measure(h, patches, rec):
    """Independent angles: fill normals at edge points vs the analytic neighbour normals
    (evaluated at the side parameter of the closest side sample) and across the spokes."""
    N = len(patches)
    t = np.linspace(0, 1, SAMPLES)
    one, zero = np.ones_like(t), np.zeros_like(t)
    internal = max(float(np.max(_angle_deg(_normal(patches[k], t, zero)[0],
                                           _normal(patches[(k - 1) % N], zero, t)[0])))
                   for k in range(N))
    dense = np.linspace(0, 1, 1001)
    outer, gap = 0.0, 0.0
    for k in range(N):
        for n, pts in (_normal(patches[k], one, t), _normal(patches[k], t, one)):
            best = 0.0
            for side, planes in zip(h.sides, h.planes):
                P = side.jets(dense, 0)[:, 0]
                d = np.linalg.norm(P[None] - pts[:, None], axis=-1)
                i = np.argmin(d, axis=1)
                if np.max(d[np.arange(len(t)), i]) < 1e-3 * rec.size:
                    s = dense[i]
                    best = 1.0
                    # refine the side parameter by Newton on |C(s) - p|^2
                    for _ in range(3):
                        J = side.jets(s, 2)
                        r = J[:, 0] - pts
                        s = np.clip(s - np.einsum("ij,ij->i", r, J[:, 1])
                                    / (np.einsum("ij,ij->i", J[:, 1], J[:, 1])
                                       + np.einsum("ij,ij->i", r, J[:, 2])), 0, 1)
                    gap = max(gap, float(np.max(np.linalg.norm(side.jets(s, 0)[:, 0] - pts,
                                                               axis=-1))))
                    outer = max(outer, float(np.max(_angle_deg(n, planes.normals(s)))))
            assert best, "an outer edge of the fill lies on no side"
    return internal, outer, gap


@pytest.mark.parametrize("surface", SURFACES)
@pytest.mark.parametrize("N", (3, 5, 7))
def test_fill_is_g1_to_its_neighbours_and_inside(surface, N):
    h = hole(surface, N)
    patches, rec = fill_nsided_bspline(h.sides, neighbours=h.planes, samples=SAMPLES)
    internal, outer, gap = _measure(h, patches, rec)
    assert internal < GOAL_DEG and rec.max_angle_deg < GOAL_DEG
    assert outer < GOAL_DEG and rec.max_neighbour_angle_deg < GOAL_DEG
    if surface == "freeform":           # polynomial sides: kept exactly
        assert all(a is None for a in rec.side_approximation)
        assert gap < 1e-9 * rec.size and rec.max_boundary_deviation < 1e-12 * rec.size
    else:                               # approximated within the reported tolerance
        tol = max(a["deviation"] for a in rec.side_approximation)
        assert all(a["converged"] for a in rec.side_approximation)
        assert tol <= 1e-10 * rec.size and gap <= 1e-9 * rec.size
        assert rec.max_boundary_deviation <= 2 * tol + 1e-12 * rec.size
    assert not rec.warnings


def test_fill_follows_the_sphere():
    h = hole("sphere", 5)
    patches, _ = fill_nsided_bspline(h.sides, neighbours=h.planes)
    g = np.linspace(0, 1, 21)
    pts = np.concatenate([p.evaluate_grid(g, g).reshape(-1, 3) for p in patches])
    # the cap is 1.8 high: the neighbour-aware centre keeps the fill close to the sphere
    assert np.max(np.abs(np.linalg.norm(pts, axis=1) - 10.0)) < 0.2


def test_without_neighbours_cubic_sides_stay_exact_and_g1():
    sides = regular_sides(5)
    patches, rec = fill_nsided_bspline(sides)
    assert rec.degree == 3 and rec.max_boundary_deviation < 1e-13
    assert rec.max_angle_deg < GOAL_DEG and rec.max_neighbour_angle_deg is None


def test_mixed_free_and_neighbour_sides():
    h = hole("sphere", 3)
    planes = [h.planes[0], None, None]
    patches, rec = fill_nsided_bspline(h.sides, neighbours=planes)
    assert rec.neighbour_angle_deg[1] is None and rec.max_angle_deg < GOAL_DEG
    # G1 holds along side 0 except near the corners where free sides meet it
    assert rec.neighbour_angle_deg[0] < 1.0


def test_even_n_solved_when_consistent_and_refused_otherwise():
    h = hole("torus outer", 4)
    sides, planes = h.sides, h.planes
    # N = 4 with the default centre (diagonals' crossing) is the C1 special case
    patches, rec = fill_nsided_bspline(sides, neighbours=planes)
    assert rec.c1_special_case and rec.max_angle_deg < GOAL_DEG
    assert any("even N" in w for w in rec.warnings)
    h6 = hole("freeform", 6)
    with pytest.raises(MethodDomainError, match="even N|N = 6"):
        fill_nsided_bspline(h6.sides, neighbours=h6.planes)


def test_bad_input_is_refused_with_a_message():
    h = hole("sphere", 3)
    with pytest.raises(InputError, match="one neighbour"):
        fill_nsided_bspline(h.sides, neighbours=h.planes[:2])
    with pytest.raises(InputError, match="at least 20 samples"):
        fill_nsided_bspline(h.sides, samples=5)
    with pytest.raises(InputError, match="closed loop"):
        fill_nsided_bspline(regular_sides(3)[:2])
    open_loop = regular_sides(3).copy()
    open_loop[1, -1] += 0.5
    with pytest.raises(InputError, match="loop"):
        fill_nsided_bspline(open_loop)
    with pytest.raises(InputError, match="degree"):
        fill_nsided_bspline(hole("freeform", 3).sides, degree=4)


def test_progress_is_reported_and_cancel_stops():
    h = hole("sphere", 3)
    seen = []
    fill_nsided_bspline(h.sides, neighbours=h.planes,
                        progress=Progress(report=lambda f, t: seen.append(f), interval=0))
    assert seen and seen[-1] == 1.0 and seen == sorted(seen)
    with pytest.raises(Cancelled):
        fill_nsided_bspline(h.sides, neighbours=h.planes,
                            progress=Progress(cancelled=lambda: True))

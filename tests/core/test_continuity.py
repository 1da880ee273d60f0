"""Continuity builders and measurements between Bézier patches (docs/methods.md#continuity)."""
import os

import numpy as np

import nurbs_wb
import pytest

from nurbs_wb.core.bezier import (EDGES, bezier_surface_derivatives, bezier_surface_elevate,
                                  bezier_surface_split)
from nurbs_wb.core.continuity import (assembly_continuity, degenerate_edges, edge_continuity,
                                      join_c0, join_c1, join_c2, join_g1, join_g2,
                                      join_kahmann_g1, join_kahmann_g2, orient_for_join,
                                      restore_orientation, shared_edges)
from nurbs_wb.errors import InputError

TEAPOT = nurbs_wb.TEAPOT_BPT


def _pair(seed=0, mA=3, mB=3, n=3):
    rng = np.random.default_rng(seed)
    u = np.linspace(0, 1, mA + 1)[:, None]
    v = np.linspace(0, 1, n + 1)[None, :]
    A = np.stack(np.broadcast_arrays(u, v, 0.3 * u * v), -1) + 0.05 * rng.normal(size=(mA + 1, n + 1, 3))
    u = np.linspace(1, 2, mB + 1)[:, None]
    B = np.stack(np.broadcast_arrays(u, v, 0.2 * u), -1) + 0.05 * rng.normal(size=(mB + 1, n + 1, 3))
    return A, B


def _edge_derivs(A, B, order=2):
    w = np.linspace(0, 1, 11)
    return (bezier_surface_derivatives(A, np.ones_like(w), w, order),
            bezier_surface_derivatives(B, np.zeros_like(w), w, order), w)


@pytest.mark.parametrize("edge", EDGES)
@pytest.mark.parametrize("side", ["a", "b"])
def test_orientation_round_trip(edge, side):
    net = np.random.default_rng(1).normal(size=(4, 5, 3))
    T = orient_for_join(net, edge, side)
    row = T[-1] if side == "a" else T[0]
    expected = {"u0": net[0], "u1": net[-1], "v0": net[:, 0], "v1": net[:, -1]}[edge]
    assert np.array_equal(row, expected)
    assert np.array_equal(restore_orientation(T, edge, side), net)


def test_c0_c1_c2_with_unequal_cross_degrees():
    A, B = _pair(2, mA=3, mB=4)
    for join, order in ((join_c0, 0), (join_c1, 1), (join_c2, 2)):
        Bj = join(A, B)
        dA, dB, _ = _edge_derivs(A, Bj)
        assert np.allclose(dA[0], dB[0], atol=1e-13)
        if order >= 1:
            assert np.allclose(dA[1], dB[1], atol=1e-12)          # S_u equal
        else:
            assert not np.allclose(dA[1], dB[1], atol=1e-3)
        if order >= 2:
            assert np.allclose(dA[3], dB[3], atol=1e-11)          # S_uu equal
        else:
            assert not np.allclose(dA[3], dB[3], atol=1e-3)


def test_simple_g1_g2():
    A, B = _pair(3)
    Bg1 = join_g1(A, B, 2.0)
    dA, dB, _ = _edge_derivs(A, Bg1)
    assert np.allclose(dB[1], 2.0 * dA[1], atol=1e-12)
    m1 = edge_continuity(A, "u1", Bg1, "u0")
    assert m1["c0_gap"] < 1e-14 and m1["g1_angle_deg"] < 1e-9
    assert m1["curvature_mismatch"] > 1e-3          # G1 only
    Bg2 = join_g2(A, B, 2.0, eta=0.7)
    dA, dB, _ = _edge_derivs(A, Bg2)
    assert np.allclose(dB[3], 4.0 * dA[3] + 0.7 * dA[1], atol=1e-11)   # (7.7)
    m2 = edge_continuity(A, "u1", Bg2, "u0")
    assert m2["curvature_mismatch"] < 1e-9 * max(1.0, m2["max_curvature"])
    with pytest.raises(InputError):
        join_g1(A, B, -1.0)


def test_kahmann_g1_and_g2_satisfy_the_derivative_conditions():
    A, B = _pair(4)
    al, be, ga = 1.3, 0.4, -0.25
    Bk = join_kahmann_g1(A, B, al, be, ga)
    dA, dB, w = _edge_derivs(A, Bk)
    q = be * (1 - w) + ga * w
    assert np.allclose(dB[1], al * dA[1] + q[:, None] * dA[2], atol=1e-12)   # (7.8)
    assert edge_continuity(A, "u1", Bk, "u0")["g1_angle_deg"] < 1e-8
    Bk2 = join_kahmann_g2(A, B, al, be, ga)
    dA, dB, w = _edge_derivs(A, Bk2)
    expect = al ** 2 * dA[3] + 2 * al * q[:, None] * dA[4] + (q ** 2)[:, None] * dA[5]
    assert np.allclose(dB[3], expect, atol=1e-11)                             # (7.10), "+" signs
    m = edge_continuity(A, "u1", Bk2, "u0")
    assert m["curvature_mismatch"] < 1e-8 * max(1.0, m["max_curvature"])
    # general r, s terms
    Bk3 = join_kahmann_g2(A, B, al, be, ga, eta=0.3, sigma=0.2, nu=-0.1)
    dA, dB, w = _edge_derivs(A, Bk3)
    s = 0.2 * (1 - w) - 0.1 * w
    assert np.allclose(dB[3], expect + 0.3 * dA[1] + s[:, None] * dA[2], atol=1e-11)


def test_degree_mismatch_along_edge_refused():
    A, _ = _pair(5)
    with pytest.raises(InputError, match="degree-elevate"):
        join_c1(A, np.zeros((4, 5, 3)))


def test_shared_edges_of_a_split_surface():
    net = np.random.default_rng(6).normal(size=(4, 4, 3))
    left, right = bezier_surface_split(net, 0.4, "u")
    res = shared_edges([left, right])
    assert res == [(0, "u1", 1, "u0", False)]
    m = edge_continuity(left, "u1", right, "u0")
    assert m["c0_gap"] < 1e-14 and m["g1_angle_deg"] < 1e-8
    assert m["curvature_mismatch"] < 1e-8 * max(1.0, m["max_curvature"])
    # transposed / reversed / degree-elevated copy of the right patch
    other = bezier_surface_elevate(right.transpose(1, 0, 2)[::-1], 1, 0)   # edge "v0", reversed
    res = shared_edges([left, other])
    assert res == [(0, "u1", 1, "v0", True)]
    m2 = edge_continuity(left, "u1", other, "v0")
    assert m2["reversed"] and m2["c0_gap"] < 1e-14 and m2["g1_angle_deg"] < 1e-8


def test_crease_angle_measured():
    u = np.linspace(0, 1, 4)[:, None, None]
    v = np.linspace(0, 1, 4)[None, :, None]
    A = np.concatenate(np.broadcast_arrays(u - 1, v, 0 * u), -1)           # z = 0, x in [-1,0]
    t = np.radians(30)
    B = np.concatenate(np.broadcast_arrays(u * np.cos(t), v, u * np.sin(t)), -1)
    m = edge_continuity(A, "u1", B, "u0")
    assert m["c0_gap"] < 1e-15
    assert abs(m["g1_angle_deg"] - 30.0) < 1e-9
    # orientation-independent: swap roles and flip B's orientation
    m2 = edge_continuity(B[::-1], "u1", A, "u1")
    assert abs(m2["g1_angle_deg"] - 30.0) < 1e-9


def test_degenerate_edges_are_skipped():
    net = np.random.default_rng(7).normal(size=(4, 4, 3))
    net[0, :] = net[0, 0]                                   # collapse edge u0
    other = net.copy()
    assert (0, "u0") in degenerate_edges([net, other])
    pairs = shared_edges([net, other])
    assert all("u0" not in (p[1], p[3]) for p in pairs)


@pytest.mark.skipif(not os.path.exists(TEAPOT), reason="teapot data not available")
def test_teapot_shared_edges_are_c0():
    try:
        from nurbs_wb.io.bpt import read_bpt
        nets = read_bpt(TEAPOT)
    except ImportError:   # pragma: no cover - reader written in parallel
        with open(TEAPOT) as fh:
            tok = [l.strip() for l in fh if l.strip()]
        np_ = int(tok[0])
        idx = [[int(x) for x in l.split(",")] for l in tok[1:np_ + 1]]
        verts = np.array([[float(x) for x in l.split(",")] for l in tok[np_ + 2:]])
        nets = [verts[np.array(i) - 1].reshape(4, 4, 3) for i in idx]
    res = assembly_continuity(nets)
    assert len(nets) == 32
    assert len(res) >= 48           # the 32 patches share 52 edges
    assert max(r[5]["c0_gap"] for r in res) == 0.0
    assert len(degenerate_edges(nets)) == 8       # lid apex and bottom centre
    assert max(r[5]["g1_angle_deg"] for r in res) < 1e-6

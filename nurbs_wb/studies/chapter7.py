"""Thesis Chapter 7 study: N-sided G1 fills (docs/methods.md#study-chapter7), and our fill side
by side with
FreeCAD's own Surface Filling (``Surface::Filling``, OCC ``BRepFill_Filling`` / GeomPlate).

Part A (core only) tests the G1 algorithm of thesis §7.5 on a regular N-gon whose
patches are lifted by ``z = 0.3x² − 0.2y² + 0.15xy + 0.1x`` with random interior
perturbations and non-planar first spoke legs; maximum normal angle across the internal edges
before and after, Πα, det, and the G2 diagnostic; even N reports the singular system.

Part B (needs FreeCAD) fills the same 3- and 5-sided holes bounded by B-spline edges with
:func:`nurbs_wb.features.nsided_fill.make_nsided_fill` and with ``Surface::Filling`` and
applies the same measurements to both:

* **boundary gap** — max distance from 33 points per source edge to the result's surface(s)
  (projection on the untrimmed surface: a trimmed face contains its edges by definition);
* **internal piece boundaries** — for ours the N spokes (patch edges), for Surface Filling
  the interior knot lines of its single B-spline surface (inside the trimmed face), each
  measured with :func:`nurbs_wb.core.continuity.continuity_from_derivatives`: C0 gap, max
  normal angle, max normal-curvature jump (tangent, perpendicular and diagonal directions);
* size of the result (faces, degree, poles) and the distance between the two results.

Run ``/usr/bin/python3 -m nurbs_wb.studies.chapter7``.
"""
import math
import os
import sys
import time

import numpy as np

from nurbs_wb.core.continuity import continuity_from_derivatives
from nurbs_wb.core.nsided import (alphas_betas, central_normal, cyclic_determinant,
                                  g1_nsided, g2_diagnostic, initial_patches,
                                  internal_continuity, kahmann_residuals, spoke_legs)
from nurbs_wb.errors import MethodDomainError
from nurbs_wb.studies.freecad_env import ensure_freecad

EDGE_SAMPLES = 33


# -- part A: the G1 algorithm on a lifted regular N-gon -----------------------------------


def lift(p):
    """``z = 0.3x² − 0.2y² + 0.15xy + 0.1x``: the lift of the test assembly."""
    x, y = p[..., 0], p[..., 1]
    return np.stack([x, y, 0.3 * x ** 2 - 0.2 * y ** 2 + 0.15 * x * y + 0.1 * x], -1)


def regular_sides(N, bulge=0.15):
    """N lifted cubic sides of the regular N-gon of radius 1 (loop order)."""
    ang = 2 * np.pi * np.arange(N) / N
    C = np.stack([np.cos(ang), np.sin(ang), np.zeros(N)], -1)
    sides = []
    for k in range(N):
        a, b = C[k], C[(k + 1) % N]
        out = (a + b) / np.linalg.norm(a + b)
        sides.append(lift(np.array([a, a + (b - a) / 3 + 0.5 * bulge * out,
                                    a + 2 * (b - a) / 3 + 0.5 * bulge * out, b])))
    return np.array(sides)


def test_assembly(N, seed=0):
    """Initial patches of the regular N-gon, lifted, with random interior perturbations and
    non-planar first legs ((7.11) kept)."""
    rng = np.random.default_rng(seed)
    nets = initial_patches(regular_sides(N)).nets.copy()
    nets[..., 2] = lift(nets)[..., 2]
    for k in range(N):
        nets[k, 1:3, 1:3] += 0.05 * rng.normal(size=(2, 2, 3))
        nets[k, 1, 0, 2] += 0.05 * rng.uniform(-1, 1)
    for k in range(N):
        nets[(k - 1) % N, 0, :] = nets[k, :, 0]
    return nets


def g1_algorithm_rows(Ns=(3, 4, 5, 6, 7), seed=0):
    """Before/after normal angles, Πα, det, Kahmann residual and the G2 verdict per N."""
    rows = []
    for N in Ns:
        nets0 = test_assembly(N, seed)
        before = max(m["g1_angle_deg"] for m in internal_continuity(nets0))
        E = spoke_legs(nets0)
        n = central_normal(E)
        a, b = alphas_betas(E - np.outer(E @ n, n), n)
        row = {"N": N, "before_deg": before, "prod_alpha": float(np.prod(a)),
               "det": cyclic_determinant(a), "alpha_range": (float(a.min()), float(a.max())),
               "beta_range": (float(b.min()), float(b.max()))}
        try:
            nets, info = g1_nsided(nets0)
        except MethodDomainError as exc:
            row.update(after_deg=float("nan"), kahmann=float("nan"), g2="-",
                       error="MethodDomainError: even N, det = 0 and the right-hand side is "
                             "inconsistent: no G1 solution" if "inconsistent" in str(exc)
                       else "MethodDomainError: %s" % exc)
        else:
            meas = internal_continuity(nets)
            g2 = g2_diagnostic(nets, info["alphas"], info["betas"])
            row.update(after_deg=max(m["g1_angle_deg"] for m in meas),
                       gap=max(m["c0_gap"] for m in meas),
                       kahmann=max(kahmann_residuals(nets, info["alphas"], info["betas"])),
                       g2=("consistent" if g2["consistent"] else "no solution")
                       + " (det %.1e, rank %d/%d)" % (g2["det"], g2["rank"], g2["size"]),
                       error="")
        rows.append(row)
    return rows


def format_g1_rows(rows):
    head = "%3s %12s %12s %10s %10s %11s %s" % ("N", "before(deg)", "after(deg)", "prod(a)-1",
                                                "det", "Kahmann res", "G2 / error")
    out = [head]
    for r in rows:
        out.append("%3d %12.4g %12.3g %10.1e %10.3g %11.2e %s" % (
            r["N"], r["before_deg"], r["after_deg"], r["prod_alpha"] - 1, r["det"],
            r["kahmann"], r["error"] or r["g2"]))
    return "\n".join(out)


# -- part B: our fill vs Surface Filling (FreeCAD) --------------------------------------


def _lift_scalar(x, y):
    return 0.3 * x * x - 0.2 * y * y + 0.15 * x * y + 0.1 * x


def boundary_feature(doc, N, multi_span=False, radius=10.0, name=None):
    """``Part::Feature`` with N B-spline edges around a bulged, lifted N-gon.

    ``multi_span=False``: one cubic span per edge (our fill represents it exactly);
    ``True``: interpolating B-splines through 7 points (several spans; approximated).
    """
    import FreeCAD
    import Part
    edges = []
    for k in range(N):
        a0, a1 = 2 * math.pi * k / N, 2 * math.pi * (k + 1) / N
        pts = []
        for t in np.linspace(0, 1, 7 if multi_span else 4):
            ang = a0 + (a1 - a0) * t
            r = radius * (1 + 0.08 * math.sin(math.pi * t))
            x, y = r * math.cos(ang), r * math.sin(ang)
            pts.append(FreeCAD.Vector(x, y, radius * _lift_scalar(x / radius, y / radius)))
        bs = Part.BSplineCurve()
        if multi_span:
            bs.interpolate(Points=pts)
        else:
            bs.buildFromPolesMultsKnots(pts, [4, 4], [0.0, 1.0], False, 3)
        edges.append(bs.toShape())
    obj = doc.addObject("Part::Feature", name or "Boundary%d" % N)
    obj.Shape = Part.Compound(edges)
    doc.recompute()
    return obj


def _surface_gap(surfaces, p):
    """Distance from point ``p`` (Vector) to the nearest of the untrimmed ``surfaces``."""
    best = float("inf")
    for s in surfaces:
        u, v = s.parameter(p)
        best = min(best, (s.value(u, v) - p).Length)
    return best


def boundary_gap(src, surfaces, samples=EDGE_SAMPLES):
    """Max distance from sample points of every source edge to the result surfaces."""
    gap = 0.0
    for e in src.Shape.Edges:
        for t in np.linspace(e.FirstParameter, e.LastParameter, samples):
            gap = max(gap, _surface_gap(surfaces, e.valueAt(float(t))))
    return gap


def _derivs(s, u, v, swap):
    """(S, S_cross, S_along, S_cc, S_ca, S_aa) as (3,) arrays at (u, v)."""
    def vec(x):
        return np.array([x.x, x.y, x.z])
    S = vec(s.value(u, v))
    Su, Sv = vec(s.getDN(u, v, 1, 0)), vec(s.getDN(u, v, 0, 1))
    Suu, Suv, Svv = vec(s.getDN(u, v, 2, 0)), vec(s.getDN(u, v, 1, 1)), vec(s.getDN(u, v, 0, 2))
    if swap:
        return S, Sv, Su, Svv, Suv, Suu
    return S, Su, Sv, Suu, Suv, Svv


def knot_line_continuity(face, samples=EDGE_SAMPLES, rel_delta=1e-12):
    """Continuity across every interior knot line of a B-spline face, inside the face.

    Sides evaluated at ``knot ± δ``; only sample points inside the trimmed face count.
    Returns a list of measurement dicts (one per knot line with samples inside).
    """
    s = face.Surface
    u0, u1, v0, v1 = s.bounds()
    out = []
    for direction, knots, lo, hi, olo, ohi in (("u", s.getUKnots(), u0, u1, v0, v1),
                                               ("v", s.getVKnots(), v0, v1, u0, u1)):
        delta = rel_delta * (hi - lo)
        for k in knots[1:-1]:
            dA, dB = [], []
            for w in np.linspace(olo, ohi, samples):
                uv = (k, w) if direction == "u" else (w, k)
                if not face.isPartOfDomain(*uv):
                    continue
                if direction == "u":
                    a, b = _derivs(s, k - delta, w, False), _derivs(s, k + delta, w, False)
                else:
                    a, b = _derivs(s, w, k - delta, True), _derivs(s, w, k + delta, True)
                dA.append(a)
                dB.append(b)
            if len(dA) < 2:
                continue
            A = tuple(np.array([d[i] for d in dA]) for i in range(6))
            B = tuple(np.array([d[i] for d in dB]) for i in range(6))
            m = continuity_from_derivatives(A, B, max(1.0, face.BoundBox.DiagonalLength))
            m["line"] = "%s=%.4g" % (direction, k)
            out.append(m)
    return out


def _lift_deviation(points, radius=10.0):
    """Max |z - radius f(x/radius, y/radius)|: distance (in z) from the generating lift."""
    P = np.asarray(points, dtype=float)
    z = radius * _lift_scalar(P[:, 0] / radius, P[:, 1] / radius)
    return float(np.max(np.abs(P[:, 2] - z)))


def _face_points(face, n=15):
    """Points of a face's surface on an n×n parameter grid, inside the trimmed face."""
    u0, u1, v0, v1 = face.ParameterRange
    pts = []
    for u in np.linspace(u0, u1, n):
        for v in np.linspace(v0, v1, n):
            if face.isPartOfDomain(float(u), float(v)):
                p = face.Surface.value(float(u), float(v))
                pts.append((p.x, p.y, p.z))
    return pts


def _max(ms, key):
    vals = [m[key] for m in ms if np.isfinite(m[key])]
    return max(vals) if vals else float("nan")


def compare(doc, N, multi_span=False):
    """Two result dicts (ours, Surface Filling) for one boundary."""
    import Surface  # noqa: F401  (registers Surface::Filling)
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    src = boundary_feature(doc, N, multi_span, name="Boundary%d%s" % (N, "m" if multi_span else ""))
    links = [(src, "Edge%d" % (i + 1)) for i in range(N)]
    label = "%d-sided, %s" % (N, "multi-span B-splines" if multi_span else "cubic B-splines")

    t0 = time.perf_counter()
    ours = make_nsided_fill(links, doc=doc, name="Fill%d" % N)
    t_ours = time.perf_counter() - t0
    if not ours.isValid():
        raise RuntimeError("our fill failed: %s" % ours.getStatusString())
    from nurbs_wb.core.nsided import fill_nsided
    from nurbs_wb.fc.fill_sources import boundary_sides
    _, sides, _, _ = boundary_sides(links)
    nets, rec = fill_nsided(sides)
    our_surfaces = [f.Surface for f in ours.Shape.Faces]
    r_ours = {"boundary": label, "method": "ours (N bicubic Bezier, G1)",
              "faces": len(ours.Shape.Faces), "degree": "3x3",
              "poles": 16 * len(ours.Shape.Faces), "pieces": len(rec.internal),
              "c0": rec.max_gap, "g1": rec.max_angle_deg,
              "curv": _max(rec.internal, "curvature_mismatch"),
              "kmax": _max(rec.internal, "max_curvature"),
              "gap": boundary_gap(src, our_surfaces),
              "lift": _lift_deviation([p for f in ours.Shape.Faces for p in _face_points(f)]),
              "time": t_ours}

    t0 = time.perf_counter()
    fill = doc.addObject("Surface::Filling", "SurfaceFilling%d" % N)
    fill.BoundaryEdges = links
    doc.recompute()
    t_fill = time.perf_counter() - t0
    if not fill.isValid():
        raise RuntimeError("Surface Filling failed")
    face = fill.Shape.Faces[0]
    s = face.Surface
    lines = knot_line_continuity(face)
    mults = list(s.getUMultiplicities())[1:-1] + list(s.getVMultiplicities())[1:-1]
    cont = min(s.UDegree, s.VDegree) - (max(mults) if mults else 0)
    r_fill = {"boundary": label,
              "method": "Surface::Filling (1 B-spline, C%d at knots)" % cont,
              "faces": len(fill.Shape.Faces), "degree": "%dx%d" % (s.UDegree, s.VDegree),
              "poles": s.NbUPoles * s.NbVPoles, "pieces": len(lines),
              "c0": _max(lines, "c0_gap"), "g1": _max(lines, "g1_angle_deg"),
              "curv": _max(lines, "curvature_mismatch"), "kmax": _max(lines, "max_curvature"),
              "gap": boundary_gap(src, [s]), "lift": _lift_deviation(_face_points(face, 25)),
              "time": t_fill}
    # distance between the two results: our patch grid points to the Filling surface
    grid = np.linspace(0, 1, 7)
    diff = 0.0
    for f in ours.Shape.Faces:
        for u in grid:
            for v in grid:
                diff = max(diff, _surface_gap([s], f.Surface.value(float(u), float(v))))
    r_ours["difference"] = r_fill["difference"] = diff
    return r_ours, r_fill


def comparison_rows():
    """Rows for the 3-sided and 5-sided cubic boundaries and a 5-sided multi-span one."""
    FreeCAD = ensure_freecad()
    doc = FreeCAD.newDocument("Chapter7Study")
    try:
        rows = []
        for N, multi in ((3, False), (5, False), (5, True)):
            rows.extend(compare(doc, N, multi))
        return rows
    finally:
        FreeCAD.closeDocument(doc.Name)


COLUMNS = (("boundary", "%s"), ("method", "%s"), ("faces", "%d"), ("degree", "%s"),
           ("poles", "%d"), ("pieces", "%d"), ("c0", "%.2e"), ("g1", "%.2e"), ("curv", "%.3g"),
           ("kmax", "%.3g"), ("gap", "%.2e"), ("lift", "%.3g"), ("difference", "%.3g"),
           ("time", "%.3f"))
HEADERS = {"boundary": "boundary", "method": "method", "faces": "faces", "degree": "degree",
           "poles": "poles", "pieces": "internal piece edges",
           "c0": "max C0 gap (internal)", "g1": "max normal angle (deg, internal)",
           "curv": "max normal-curvature jump (internal)", "kmax": "max |kappa_n| seen",
           "gap": "max boundary gap", "lift": "max |z - lift(x,y)|", "difference": "ours vs Filling (max dist)",
           "time": "build time (s)"}


def format_comparison(rows):
    out = [" | ".join(HEADERS[c] for c, _ in COLUMNS)]
    for r in rows:
        out.append(" | ".join(f % r[c] for c, f in COLUMNS))
    return "\n".join(out)


def _plot(rows, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.6))
    ok = [r for r in rows if np.isfinite(r["after_deg"])]
    x = np.arange(len(ok))
    ax.bar(x - 0.2, [r["before_deg"] for r in ok], 0.4, label="initial patches")
    ax.bar(x + 0.2, [max(r["after_deg"], 1e-16) for r in ok], 0.4, label="after G1 algorithm")
    ax.set_yscale("log")
    ax.set_xticks(x)
    ax.set_xticklabels(["N=%d" % r["N"] for r in ok])
    ax.set_ylabel("max normal angle across internal edges (deg)")
    ax.legend(loc="center right")
    fig.tight_layout()
    name = "chapter7_g1_angles.png"
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    plt.close(fig)
    return name


def _html_table(headers, rows):
    head = "".join("<th>%s</th>" % h for h in headers)
    body = "".join("<tr>%s</tr>" % "".join("<td>%s</td>" % c for c in r) for r in rows)
    return "<table border='1' cellspacing='0'><tr>%s</tr>%s</table>" % (head, body)


def report_section(out_dir):
    """HTML fragment: the G1 algorithm table, the comparison with Surface Filling, a plot."""
    os.makedirs(out_dir, exist_ok=True)
    g1 = g1_algorithm_rows()
    g1_table = _html_table(
        ["N", "max normal angle before (deg)", "after (deg)", "prod(alpha) - 1",
         "det", "Kahmann residual", "G2 diagnostic / error"],
        [[r["N"], "%.4g" % r["before_deg"], "%.3g" % r["after_deg"],
          "%.1e" % (r["prod_alpha"] - 1), "%.3g" % r["det"], "%.2e" % r["kahmann"],
          r["error"] or r["g2"]] for r in g1])
    parts = [
        "<p>G1 algorithm of thesis §7.5 (docs/methods.md#fill-nsided-g1) on a regular N-gon "
        "lifted by z = 0.3x&sup2; &minus; 0.2y&sup2; + 0.15xy + 0.1x with random interior "
        "perturbations and non-planar first spoke legs. Expected: for odd N the normal "
        "mismatch drops to round-off and det = 2; for even N the system is singular "
        "(det = 0, docs/thesis_errata.md#erratum-prod-alpha).</p>", g1_table,
        "<p><img src='%s'></p>" % _plot(g1, out_dir)]
    try:
        rows = comparison_rows()
    except Exception as exc:  # FreeCAD missing: the core part still reports
        parts.append("<p class='na'>Comparison with Surface Filling not available: %s</p>"
                     % exc)
    else:
        parts.append(
            "<p>Same boundaries (B-spline edges), same measurements. Internal piece edges: "
            "the N spokes of our fill; the interior knot lines (inside the trimmed face) of "
            "Surface Filling's single B-spline surface. Boundary gap: distance from 33 points "
            "per source edge to the untrimmed result surface(s). Surface Filling's internal "
            "values are measured at knot &plusmn; &delta; (&delta; = 1e-12 of the parameter "
            "range), so its C0 gap and normal angle are that evaluation floor, i.e. zero: its "
            "surface is C1 at the knots; our spokes are G1 (normal angle at round-off), "
            "neither is G2 (normal-curvature jumps). The boundaries lie on the lift z = 10 f(x/10, y/10) "
            "of part A; the distance of each result from it shows how the two fills differ in "
            "shape.</p>")
        parts.append(_html_table([HEADERS[c] for c, _ in COLUMNS],
                                 [[f % r[c] for c, f in COLUMNS] for r in rows]))
    return {"title": "Chapter 7: N-sided G1 fills and Surface Filling", "html": "\n".join(parts)}


def main(argv=None):
    print("Chapter 7 - G1 algorithm on a lifted regular N-gon")
    print(format_g1_rows(g1_algorithm_rows()))
    print()
    print("Chapter 7 - our N-sided fill vs FreeCAD Surface Filling (same boundaries)")
    print(format_comparison(comparison_rows()))
    return 0


if __name__ == "__main__":
    sys.exit(main())

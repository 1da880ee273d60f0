"""Fills that meet their neighbours (docs/methods.md#study-fill-neighbours): our multi-span
N-sided fill (docs/methods.md#fill-neighbours) side by side with FreeCAD's Surface Filling
(``Surface::Filling``, OCC ``BRepFill_Filling``) in G1 mode on the same boundary edges and
faces.

The holes (3, 5 and 7 sides) are cut from

* a free-form bicubic B-spline surface, with sides along straight lines of its parameter
  plane: exact degree-6 B-splines (an odd-sided hole cannot have only iso-parametric sides,
  so its sides are not cubic; polynomial all the same, so both fills can keep them);
* a sphere (R = 10), with great-circle sides (rational: approximated by our fill within
  its tolerance);
* a torus (R = 10, r = 3), on its outer (K > 0) and inner (K < 0) part, with sides along
  straight lines of its parameter plane.

Part A (core only): :func:`core_rows` fills every hole with
:func:`nurbs_wb.core.nsided_bspline.fill_nsided_bspline` and measures the normal angle to the
analytic neighbour normals.  Part B (FreeCAD): :func:`comparison_rows` builds each surface's
face with the hole (``generalFuse`` of the face with the boundary wire, so the face owns
the edges), runs both fills on its hole edges and that face, and measures both the same way
with OCC (:mod:`nurbs_wb.fc.fill_measure`): normal angle across every boundary edge
(``>= 20`` samples per edge, atan2 of cross and dot) and every internal edge, boundary gap,
poles and time.

Run ``/usr/bin/python3 -m nurbs_wb.studies.fill_neighbours``.
"""
import math
import time
from dataclasses import dataclass, field

import numpy as np

from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
from nurbs_wb.core.bspline_surface import BSplineSurface
from nurbs_wb.core.fill_sides import ExactSide, SampledSide, TangentPlanes
from nurbs_wb.core.nsided_bspline import fill_nsided_bspline
from nurbs_wb.core.spline_spaces import represent
from nurbs_wb.core.surface_curvature import elementary_derivatives

SPHERE_RADIUS = 10.0
TORUS_RADII = (10.0, 3.0)
#: the surfaces of the study, in table order
SURFACES = ("freeform", "sphere", "torus outer", "torus inner")


@dataclass
class Hole:
    """An N-sided hole in a surface: core sides and neighbour planes in loop order, the
    surface (``kind`` and parameters for FreeCAD), and the hole's parameter polygon."""
    name: str
    kind: str
    sides: list
    planes: list
    surface: object
    params: dict = field(default_factory=dict)
    uv: np.ndarray = None


def freeform_surface(seed=3):
    """Bicubic B-spline surface on 7 × 7 poles over [0, 10]², random heights (σ = 1.5)."""
    rng = np.random.default_rng(seed)
    n = 7
    g = np.linspace(0.0, 10.0, n)
    P = np.zeros((n, n, 3))
    P[..., 0], P[..., 1] = g[:, None], g[None, :]
    P[..., 2] = rng.normal(scale=1.5, size=(n, n))
    U = clamped_knots(3, np.linspace(0, 1, n - 2)[1:-1])
    return BSplineSurface(3, 3, U, U, P)


def polygon_uv(N, centre, radius, rotation=0.3):
    """Vertices of a regular N-gon in a parameter plane (``radius`` a number or a pair of
    semi-axes along u and v)."""
    a = rotation + 2 * np.pi * np.arange(N) / N
    ru, rv = np.broadcast_to(np.asarray(radius, dtype=float), (2,))
    return np.stack([centre[0] + ru * np.cos(a), centre[1] + rv * np.sin(a)], -1)


def line_jets(derivs, a, b):
    """Jets (order <= 2) of ``S(a + s (b - a))`` for a partial-derivative evaluator."""
    d = b - a

    def jets(s, order=1):
        uv = a + np.asarray(s, float)[:, None] * d
        D = derivs(uv[:, 0], uv[:, 1])
        out = [D[:, 0, 0]]
        if order >= 1:
            out.append(D[:, 1, 0] * d[0] + D[:, 0, 1] * d[1])
        if order >= 2:
            out.append(D[:, 2, 0] * d[0] ** 2 + 2 * D[:, 1, 1] * d[0] * d[1]
                       + D[:, 0, 2] * d[1] ** 2)
        if order > 2:
            raise ValueError("jets of order > 2 are not needed here")
        return np.stack(out, 1)

    def normals(s):
        uv = a + np.asarray(s, float)[:, None] * d
        D = derivs(uv[:, 0], uv[:, 1])
        return np.cross(D[:, 1, 0], D[:, 0, 1])
    return jets, normals


def _crossings(a, b, knots_u, knots_v):
    """Parameters in (0, 1) where the segment a -> b crosses interior knot lines."""
    d = b - a
    out = []
    for j, kn in ((0, np.unique(knots_u)[1:-1]), (1, np.unique(knots_v)[1:-1])):
        if abs(d[j]) > 1e-14:
            out.extend(x for x in (kn - a[j]) / d[j] if 1e-9 < x < 1 - 1e-9)
    return sorted(out)


def freeform_hole(N, seed=3):
    """N-sided hole around (0.5, 0.5) of :func:`freeform_surface`; each side is the exact
    degree-6 B-spline ``S(a + s (b - a))`` (C2 where it crosses a knot line)."""
    srf = freeform_surface(seed)
    uv = polygon_uv(N, (0.5, 0.5), 0.3)
    sides, planes = [], []
    for k in range(N):
        a, b = uv[k], uv[(k + 1) % N]
        jets, normals = line_jets(lambda u, v: srf.derivatives(u, v, 2), a, b)
        U = clamped_knots(6, [x for x in _crossings(a, b, srf.knots_u, srf.knots_v)
                              for _ in range(4)])
        P = represent(lambda s: jets(s, 0)[:, 0], 6, U, 10.0)
        sides.append(ExactSide(BSplineCurve(6, U, P), "side %d" % k))
        planes.append(TangentPlanes(normals, "side %d" % k))
    return Hole("%d-sided, free-form B-spline" % N, "freeform", sides, planes, srf, {}, uv)


def great_arc_jets(A, B, R):
    th = math.acos(max(-1.0, min(1.0, float(A @ B))))
    W = B - (A @ B) * A
    W = W / np.linalg.norm(W)

    def jets(s, order=1):
        s = np.asarray(s, float)
        c, sn = np.cos(th * s)[:, None], np.sin(th * s)[:, None]
        rows = [(c, sn), (-sn, c), (-c, -sn), (sn, -c)]
        return np.stack([R * th ** k * (rows[k][0] * A + rows[k][1] * W)
                         for k in range(order + 1)], 1)
    return jets


def sphere_vertices(N, R=SPHERE_RADIUS, axis=(-0.3, -0.5, 0.2), opening_deg=35.0):
    """Corners of a spherical N-gon around ``axis`` (angular radius ``opening_deg``)."""
    z = np.asarray(axis, float) / np.linalg.norm(axis)
    x = np.cross(z, [0.0, 0.0, 1.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    t = math.radians(opening_deg)
    a = 0.3 + 2 * np.pi * np.arange(N) / N
    dirs = math.cos(t) * z + math.sin(t) * (np.cos(a)[:, None] * x + np.sin(a)[:, None] * y)
    return R * dirs


def sphere_hole(N, R=SPHERE_RADIUS):
    """N-sided hole in the sphere of radius ``R`` bounded by great-circle arcs."""
    Vt = sphere_vertices(N, R) / R
    sides, planes = [], []
    for k in range(N):
        side = SampledSide(great_arc_jets(Vt[k], Vt[(k + 1) % N], R), "side %d" % k)
        sides.append(side)
        planes.append(TangentPlanes(lambda s, side=side: side.jets(s, 0)[:, 0], "side %d" % k))
    return Hole("%d-sided, sphere" % N, "sphere", sides, planes, None, {"radius": R},
                Vt * R)


def torus_hole(N, inner=False, radii=TORUS_RADII):
    """N-sided hole of radius about 2 in the torus (OCC parameterisation), centred at
    ``u = 2``, ``v = 0.75`` (outer part, K > 0) or ``v = π`` (inner part, K < 0), sides along
    parameter lines (the parameter polygon is an ellipse that is round in space; it crosses
    neither seam nor the circles K = 0)."""
    R, r = radii

    def derivs(u, v):
        return elementary_derivatives("torus", u, v, radius=R, minor_radius=r)
    v0 = math.pi if inner else 0.75
    uv = polygon_uv(N, (2.0, v0), (2.0 / (R + r * math.cos(v0)), 2.0 / r))
    sides, planes = [], []
    for k in range(N):
        jets, normals = line_jets(derivs, uv[k], uv[(k + 1) % N])
        sides.append(SampledSide(jets, "side %d" % k))
        planes.append(TangentPlanes(normals, "side %d" % k))
    return Hole("%d-sided, torus %s" % (N, "inner (K<0)" if inner else "outer (K>0)"),
                "torus", sides, planes, None, {"radius": R, "minor_radius": r}, uv)


def hole(surface, N):
    """The hole of :data:`SURFACES` ``surface`` with N sides."""
    if surface == "freeform":
        return freeform_hole(N)
    if surface == "sphere":
        return sphere_hole(N)
    if surface in ("torus outer", "torus inner"):
        return torus_hole(N, inner=surface == "torus inner")
    raise ValueError("unknown surface %r" % surface)


# -- part A: core only -------------------------------------------------------------------


def core_rows(Ns=(3, 5, 7)):
    """One row per (surface, N): our fill's neighbour / internal angles, boundary deviation,
    poles and time (core measurements, analytic neighbour normals)."""
    rows = []
    for surface in SURFACES:
        for N in Ns:
            h = hole(surface, N)
            t0 = time.perf_counter()
            patches, rec = fill_nsided_bspline(h.sides, neighbours=h.planes)
            dt = time.perf_counter() - t0
            rows.append({"hole": h.name, "degree": rec.degree,
                         "poles": sum(a * b for a, b in rec.poles),
                         "neighbour_deg": rec.max_neighbour_angle_deg,
                         "internal_deg": rec.max_angle_deg,
                         "boundary": rec.max_boundary_deviation / rec.size,
                         "exact": all(a is None for a in rec.side_approximation),
                         "time": dt})
    return rows


def format_core_rows(rows):
    head = ("hole | degree | poles | max normal angle to neighbours (deg) | max internal "
            "angle (deg) | boundary deviation / size | sides kept exactly | time (s)")
    out = [head]
    for r in rows:
        out.append("%s | %d | %d | %.2e | %.2e | %.2e | %s | %.2f"
                   % (r["hole"], r["degree"], r["poles"], r["neighbour_deg"], r["internal_deg"],
                      r["boundary"], "yes" if r["exact"] else "no (approximated)", r["time"]))
    return "\n".join(out)


# -- part B: FreeCAD, side by side with Surface Filling -----------------------------------


def part_edges(h):
    """``(edges, face, edge_tolerance)``: Part edges of the hole's sides and the untrimmed
    surface face.  Circles stay circles; other sides that are no polynomial B-splines are
    replaced by B-splines within 1e-12 of the size (``edge_tolerance``)."""
    import Part
    from nurbs_wb.core.fill_sides import approximate_side
    from nurbs_wb.fc.convert import curve_to_part, surface_to_part, to_vector
    tol = 0.0
    if h.kind == "freeform":
        face = Part.Face(surface_to_part(h.surface))
        edges = [curve_to_part(s.exact).toShape() for s in h.sides]
        return edges, face, tol
    if h.kind == "sphere":
        face = Part.Sphere()
        face.Radius = h.params["radius"]
        face = Part.Face(face)
        edges = []
        for s in h.sides:
            p = s.jets(np.array([0.0, 0.5, 1.0]), 0)[:, 0]
            edges.append(Part.Arc(*[to_vector(x) for x in p]).toShape())
        return edges, face, tol
    tor = Part.Toroid()
    tor.MajorRadius, tor.MinorRadius = h.params["radius"], h.params["minor_radius"]
    face = Part.Face(tor)
    edges = []
    for s in h.sides:
        c, info = approximate_side(s, 5, tolerance=1e-12 * 20.0)
        tol = max(tol, info["deviation"])
        edges.append(curve_to_part(c).toShape())
    return edges, face, tol


def neighbour_object(doc, h, name):
    """``(obj, edge_names, "Face1", edge_tolerance)``: a ``Part::Feature`` whose shape is the
    surface's face with the hole (``generalFuse`` of the face with the boundary wire, so
    the face owns the hole's edges)."""
    import Part
    edges, face, tol = part_edges(h)
    res, _ = face.generalFuse([Part.Wire(edges)], 0.0)
    faces = res.Faces
    holed = [f for f in faces if not all(any(e.isSame(g) for g in edges) or
                                         _same_edge(e, edges) for e in f.Edges)]
    if len(holed) != 1:
        raise RuntimeError("cutting the hole gave %d faces around it" % len(holed))
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = holed[0]
    names = []
    for e in edges:
        i = next(i for i, g in enumerate(obj.Shape.Edges) if _same_edge(g, [e]))
        names.append("Edge%d" % (i + 1))
    return obj, names, "Face1", tol


def _same_edge(e, edges, tol=1e-7):
    c = e.CenterOfMass
    return any(abs(e.Length - g.Length) < tol * max(1.0, g.Length)
               and (c - g.CenterOfMass).Length < tol * max(1.0, g.Length) for g in edges)


def compare(doc, surface, N):
    """Two result dicts (ours, Surface Filling) for one hole, measured alike with OCC."""
    import Surface  # noqa: F401  (registers Surface::Filling)
    from nurbs_wb.features.nsided_fill import make_nsided_fill
    from nurbs_wb.fc.fill_measure import boundary_angles, internal_angles
    from nurbs_wb.studies.chapter7 import knot_line_continuity
    h = hole(surface, N)
    tag = "%s%d" % (surface.replace(" ", ""), N)
    obj, names, fname, tol = neighbour_object(doc, h, "Around_" + tag)
    links = [(obj, n) for n in names]
    nb = obj.Shape.Faces[0]
    edges = [obj.Shape.getElement(n) for n in names]
    rows = []
    t0 = time.perf_counter()
    ours = make_nsided_fill(links, faces=[(obj, fname)], doc=doc, name="Fill_" + tag)
    dt = time.perf_counter() - t0
    angles, gaps = boundary_angles(ours.Shape, edges, [nb] * N)
    inner = [a for _, a in internal_angles(ours.Shape)]
    rows.append({"hole": h.name, "method": "ours (multi-span, degree %d)" % ours.Degree,
                 "ok": True, "boundary_deg": max(angles), "internal_deg": max(inner),
                 "gap": max(gaps), "edge_tol": tol,
                 "poles": sum(a * b for a, b in zip(ours.PatchPoles[::2],
                                                    ours.PatchPoles[1::2])),
                 "faces": len(ours.Shape.Faces), "time": dt})
    t0 = time.perf_counter()
    fill = doc.addObject("Surface::Filling", "SurfaceFilling_" + tag)
    fill.BoundaryEdges = links
    fill.BoundaryFaces = [fname] * N
    fill.BoundaryOrder = [1] * N
    doc.recompute()
    dt = time.perf_counter() - t0
    row = {"hole": h.name, "method": "Surface::Filling (G1)", "edge_tol": tol, "time": dt}
    if not fill.isValid() or fill.Shape.isNull():
        row.update(ok=False, boundary_deg=float("nan"), internal_deg=float("nan"),
                   gap=float("nan"), poles=0, faces=0)
    else:
        face = fill.Shape.Faces[0]
        angles, gaps = boundary_angles(fill.Shape, edges, [nb] * N)
        lines = knot_line_continuity(face, samples=41)
        s = face.Surface
        row.update(ok=True, boundary_deg=max(angles),
                   internal_deg=max([m["g1_angle_deg"] for m in lines] or [0.0]),
                   gap=max(gaps), poles=s.NbUPoles * s.NbVPoles, faces=1,
                   method="Surface::Filling (G1, degree %dx%d)" % (s.UDegree, s.VDegree))
    rows.append(row)
    return rows


def comparison_rows(surfaces=SURFACES, Ns=(3, 5, 7)):
    """Rows of :func:`compare` for every surface and N (a fresh document)."""
    from nurbs_wb.studies.freecad_env import ensure_freecad
    FreeCAD = ensure_freecad()
    doc = FreeCAD.newDocument("FillNeighboursStudy")
    try:
        rows = []
        for surface in surfaces:
            for N in Ns:
                rows.extend(compare(doc, surface, N))
        return rows
    finally:
        FreeCAD.closeDocument(doc.Name)


def format_comparison(rows):
    head = ("hole | method | max normal angle to the neighbour (deg) | max internal angle "
            "(deg) | max boundary gap | edges off the true surface | faces | poles | time (s)")
    out = [head]
    for r in rows:
        if not r["ok"]:
            out.append("%s | %s | failed (no valid shape) | | | | | | %.2f"
                       % (r["hole"], r["method"], r["time"]))
            continue
        out.append("%s | %s | %.2e | %.2e | %.2e | %.1e | %d | %d | %.2f"
                   % (r["hole"], r["method"], r["boundary_deg"], r["internal_deg"], r["gap"],
                      r["edge_tol"], r["faces"], r["poles"], r["time"]))
    return "\n".join(out)


def _html(text):
    """The ``|``-separated table text of the formatters as an HTML table."""
    from nurbs_wb.studies.comparison import html_table
    lines = text.split("\n")
    return html_table([c.strip() for c in lines[0].split("|")],
                      [[c.strip() for c in line.split("|")] for line in lines[1:]])


def report_section(out_dir):
    """HTML fragment: the core table and the comparison with Surface Filling."""
    parts = ["<p>Holes with 3, 5 and 7 sides in a free-form B-spline surface, a sphere and a "
             "torus (docs/methods.md#study-fill-neighbours). Part A: our fill, measured "
             "against the analytic neighbour normals.</p>", _html(format_core_rows(core_rows()))]
    try:
        rows = comparison_rows()
    except ImportError as exc:
        parts.append("<p>Part B not available: %s</p>" % exc)
    else:
        parts.append("<p>Part B: our fill and Surface Filling in G1 mode on the same edges and "
                     "face, both measured with OCC (41 points per edge, atan2 angles).</p>")
        parts.append(_html(format_comparison(rows)))
    return {"title": "Fills that meet their neighbours, and Surface Filling",
            "html": "\n".join(parts)}


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--core-only", action="store_true", help="part A only (no FreeCAD)")
    args = ap.parse_args(argv)
    print(format_core_rows(core_rows()))
    if not args.core_only:
        print()
        print(format_comparison(comparison_rows()))


if __name__ == "__main__":
    main()

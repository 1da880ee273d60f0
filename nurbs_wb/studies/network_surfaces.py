"""Curve-network surfaces side by side with another Gordon surface
(docs/methods.md#study-network-surfaces).

Our :func:`nurbs_wb.core.network.network_surface` is run on a set of networks (a 3 x 3 and a
10 x 10 height-field grid, a car-hood-like patch, a wing-like set of closed profiles with
spanwise guides, the hood shuffled and reversed, guides that overshoot, curves that miss
each other by 1e-3).  A *peer* -- any ``build(u_curves, v_curves) -> Part.Face`` taking lists
of ``Part.BSplineCurve`` -- can be run on the same networks; the benchmark harness
``benchmarks/bench_network_vs_curveswb.py`` passes the Curves workbench's Gordon surface
(the study itself imports nothing of it).  Measured on every result with OCC:

* **curve deviation**: the largest distance from 60 points per network curve to their
  projection on the result's surface, relative to the network's size;
* **poles** of the result (u x v) and **time** (median of 3 builds, ms);
* the **crease**: the largest normal angle (deg, atan2 of cross and dot products) between
  the two sides (parameter +-1e-9) of every interior iso-line of a network curve, 41 points
  per line -- where curves were reparameterised linearly the surface is only C0 there
  (docs/methods.md#decision-network-compatibility); the evaluation floor is ~1e-7 deg;
* with **boundary faces** (a bumped patch of a polynomial sheet, the sheet around it as
  four faces, some of them linked): the largest normal angle to each face along its
  boundary curve, 41 points, atan2 of cross and dot products
  (docs/methods.md#decision-network-faces).

Run ``/usr/bin/python3 -m nurbs_wb.studies.network_surfaces`` (needs FreeCAD).
"""
import sys

import numpy as np

from nurbs_wb.core.bspline import BSplineCurve
from nurbs_wb.core.interpolate import interpolate_curve
from nurbs_wb.core.intersections import closest_points
from nurbs_wb.studies import surface_cases as cases
from nurbs_wb.studies.comparison import html_table, markdown_table, timed
from nurbs_wb.studies.freecad_env import ensure_freecad

REPEATS = 3
#: one-sided offset (parameter) at which the two sides of an iso-line are compared
SIDE = 1e-9


def _height(x, y):
    return 2 * np.sin(.3 * x) * np.cos(.25 * y)


def _trimmed(curve, first, last):
    """``curve`` cut at its crossings with ``first`` and ``last`` (the part on a surface)."""
    from nurbs_wb.core.compatibility import segment
    a, b = sorted([closest_points(first, curve)[0].t, closest_points(last, curve)[0].t])
    return segment(curve, a, b)


def networks():
    """``{name: (u_curves, v_curves, curves to measure or None)}`` of core curves."""
    rng = np.random.default_rng(4)
    hood_u, hood_v = cases.hood_network()
    order_u, order_v = rng.permutation(len(hood_u)), rng.permutation(len(hood_v))
    shuffled = ([hood_u[i].reversed() if i % 2 else hood_u[i] for i in order_u],
                [hood_v[j].reversed() if j % 3 == 0 else hood_v[j] for j in order_v])
    gu, gv = cases.grid_network(_height, [0, 5, 10], [0, 5, 10])
    longer = [interpolate_curve([(x, y, _height(x, y)) for x in
                                 np.unique(np.r_[np.linspace(-2, 12, 15), 0, 5, 10])],
                                parameterisation="CL", magnitudes="TCL")[0] for y in (0, 5, 10)]
    missed = [BSplineCurve(c.degree, c.knots, c.poles + [0, 0, 1e-3 * (k == 1)])
              for k, c in enumerate(gv)]
    return {
        "3 x 3 height-field grid": (gu, gv, None),
        "10 x 10 height-field grid": cases.grid_network(_height, np.linspace(0, 10, 10),
                                                        np.linspace(0, 10, 10), n=21) + (None,),
        "car hood: 6 x 5 patch": (hood_u, hood_v, None),
        "wing: 5 closed profiles x 4 guides": cases.wing_network() + (None,),
        "car hood shuffled and reversed": shuffled + (None,),
        "3 x 3 grid, guides overshoot": (gu, longer,
                                         gu + [_trimmed(c, gu[0], gu[-1]) for c in longer]),
        "3 x 3 grid, one guide 1e-3 off": (gu, missed, None),
    }


def _crease(surface, record):
    """Largest normal angle (deg) across the interior iso-lines of reparameterised curves."""
    w = np.linspace(0.02, 0.98, 41)
    worst = 0.0
    lines = ([("u", x) for x in record.parameters_u[1:-1]]
             + [("v", x) for x in record.parameters_v[1:-1]])
    for d, x in lines:
        if d == "u":
            a, b = (surface.normal(np.full(41, x + s), w) for s in (-SIDE, SIDE))
        else:
            a, b = (surface.normal(w, np.full(41, x + s)) for s in (-SIDE, SIDE))
        ang = np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1),
                                    np.einsum("ij,ij->i", a, b)))
        worst = max(worst, float(ang.max()))
    return worst


def ours(u_curves, v_curves, **options):
    from nurbs_wb.core.network import network_surface
    from nurbs_wb.fc.surface_shapes import surface_face
    surface, record = network_surface(u_curves, v_curves, **options)
    return surface_face(surface)[1], surface, record


def comparison_rows(peer=None, peer_name="peer"):
    """One row per (network, method): deviation (relative), poles, time, crease, error."""
    ensure_freecad()
    from nurbs_wb.fc.convert import curve_to_part
    from nurbs_wb.fc.curve_checks import curve_deviations, size_of
    rows = []
    for name, (uc, vc, measured) in networks().items():
        pu, pv = [curve_to_part(c) for c in uc], [curve_to_part(c) for c in vc]
        check = pu + pv if measured is None else [curve_to_part(c) for c in measured]
        size = size_of(check)
        methods = [("ours: curves, smooth", {}),
                   ("ours: curves, linear", dict(reparameterisation="linear")),
                   ("ours: CL, smooth", dict(parameterisation="CL"))]
        for label, opts in methods:
            try:
                (face, surface, record), ms = timed(lambda: ours(uc, vc, **opts), REPEATS)
                dev = curve_deviations(face.Surface, check, core=surface).max() / size
                rows.append(dict(network=name, method=label, deviation=float(dev),
                                 poles="%d x %d" % surface.n_poles, ms=ms,
                                 crease=_crease(surface, record), error=""))
            except Exception as exc:
                rows.append(dict(network=name, method=label, error=str(exc)[:160]))
        if peer is not None:
            try:
                face, ms = timed(lambda: peer([c.copy() for c in pu], [c.copy() for c in pv]),
                                 REPEATS)
                s = face.Surface
                dev = curve_deviations(s, check).max() / size
                rows.append(dict(network=name, method=peer_name, deviation=float(dev),
                                 poles="%d x %d" % (s.NbUPoles, s.NbVPoles), ms=ms,
                                 crease=None, error=""))
            except Exception as exc:
                rows.append(dict(network=name, method=peer_name,
                                 error=("%s: %s" % (type(exc).__name__, exc))[:160]))
    return rows


def sheet_neighbours(width=3.0):
    """The sheet around the patch of :func:`~nurbs_wb.studies.surface_cases.sheet_network`
    as ``Part.Face`` strips ``width`` wide, along the first/last u-curve (x = 0, x = L) and
    the first/last v-curve (y = 0, y = W)."""
    ensure_freecad()
    from nurbs_wb.fc.surface_shapes import surface_face
    L, W, d = cases.SHEET_L, cases.SHEET_W, width
    boxes = [(-d, 0, 0, W), (L, L + d, 0, W), (0, L, -d, 0), (0, L, W, W + d)]
    return [surface_face(cases.sheet_patch(*b))[1] for b in boxes]


#: which of the four boundaries (x = 0, x = L, y = 0, y = W) get their face, per row
FACE_SETS = (("no faces", ()), ("faces along the u-curves", (0, 1)),
             ("faces along u- and v-curves", (0, 1, 2, 3)),
             ("faces along x = 0 and y = 0", (0, 2)))
#: points per boundary at which the normal angle to its face is measured (OCC)
ANGLE_POINTS = 41


def face_rows():
    """The sheet patch with faces on some boundaries: per boundary the largest normal angle
    (deg, OCC, atan2) to the sheet's face there, curve deviation, poles, time."""
    ensure_freecad()
    from nurbs_wb.fc.convert import curve_to_part
    from nurbs_wb.fc.curve_checks import curve_deviations, edge_samples, size_of
    from nurbs_wb.fc.neighbour_faces import cross_tangents, normal_angles
    uc, vc = cases.sheet_network()
    faces = sheet_neighbours()
    keys = [("u", 0), ("u", len(uc) - 1), ("v", 0), ("v", len(vc) - 1)]
    bounds = [uc[0], uc[-1], vc[0], vc[-1]]
    check = [curve_to_part(c) for c in uc + vc]
    rows = []
    for label, which in FACE_SETS:
        tangents = {keys[k]: cross_tangents(faces[k]) for k in which}
        (face, surface, record), ms = timed(
            lambda: ours(uc, vc, boundary_tangents=tangents), REPEATS)
        angles = [float(normal_angles(face, f, edge_samples(c, ANGLE_POINTS)).max())
                  for f, c in zip(faces, bounds)]
        dev = curve_deviations(face.Surface, check, core=surface).max() / size_of(check)
        rows.append(dict(faces=label, which=which, angles=angles, deviation=float(dev),
                         poles="%d x %d" % surface.n_poles, ms=ms))
    return rows


FACE_HEADER = ("faces", "x = 0 (deg)", "x = L", "y = 0", "y = W", "curve deviation (rel.)",
               "poles", "time (ms)")


def face_cells(r):
    ang = ["%.2g%s" % (a, "" if k in r["which"] else " (no face)")
           for k, a in enumerate(r["angles"])]
    return [r["faces"]] + ang + ["%.2e" % r["deviation"], r["poles"], "%.0f" % r["ms"]]


HEADER = ("network", "method", "curve deviation (rel.)", "poles", "time (ms)",
          "crease (deg)")


def _cells(r):
    if r["error"]:
        return [r["network"], r["method"], "refused/failed: " + r["error"], "", "", ""]
    crease = "-" if r["crease"] is None else "%.3g" % r["crease"]
    return [r["network"], r["method"], "%.2e" % r["deviation"], r["poles"], "%.1f" % r["ms"],
            crease]


def format_rows(rows):
    return markdown_table(HEADER, [_cells(r) for r in rows])


def report_section(out_dir):
    html = ("<p>Curve-network surfaces (docs/methods.md#study-network-surfaces); the comparison "
            "with the Curves workbench runs in benchmarks/bench_network_vs_curveswb.py.</p>"
            + html_table(HEADER, [_cells(r) for r in comparison_rows()])
            + "<p>A bumped patch of a polynomial sheet with the sheet around it as boundary "
              "faces: normal angle to each face along its boundary (OCC, 41 points).</p>"
            + html_table(FACE_HEADER, [face_cells(r) for r in face_rows()]))
    return {"title": "Curve-network surfaces", "html": html}


def main(argv=None):
    print("Curve-network surfaces (ours; the peer comparison: "
          "benchmarks/bench_network_vs_curveswb.py)")
    print(format_rows(comparison_rows()))
    print()
    print("Boundary faces: a bumped patch of a polynomial sheet, the sheet around it as faces")
    print(markdown_table(FACE_HEADER, [face_cells(r) for r in face_rows()]))
    return 0


if __name__ == "__main__":
    sys.exit(main())

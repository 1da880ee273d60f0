"""What a FreeCAD user waits for: one property change + ``doc.recompute()`` of every kind of
object of the workbench, against the plain job it stands for (same process, best of
``--repeat``, wall clock).

Run: ``/usr/bin/python3 benchmarks/bench_objects.py [--quick] [--repeat 3] [--clock wall|cpu]
[--only KIND ...]`` (``./run.sh bench`` runs it with the other benchmarks).

Sections:

1. **Objects.**  For each kind and size: the recompute after a property change (the two
   values alternate, so every timed recompute really rebuilds), the reference job and
   their ratio.  Reference of the interpolated curve and surface: the plain OCC macro
   ``b.interpolate(...); b.toShape()`` on pre-built vectors; of the objects without an OCC
   equivalent (resampled curve, approximation, GCS, fill, comb, teaching objects): their own
   core build, the same computation on plain arrays without the document.  Where an
   object's OCC cross-check runs after the recompute (``CrossCheck = AfterRecompute``,
   the default) its time is printed in the last column (it is done in the GUI when FreeCAD
   is idle again, by a factory before it returns the object, or on request).
2. **Point count by tolerance** (resampled curve, the task panel's default tolerances, on a
   5-pole B-spline edge): the search time divided by one resampling at the count found.
3. **Preview** of the curve task panel (headless: the panel's own preview path, set the
   property, recompute, refresh the summary) at 10^3 and 10^5 points.
4. **Save / open** of a document holding a 10^5-point interpolated curve: times and file
   size.

The numbers depend on the machine and its load; ratios are what to compare.
"""
import argparse
import os
import sys
import tempfile
import time

os.environ.setdefault("FREECAD_USER_HOME", tempfile.mkdtemp(prefix="nurbswb-bench-"))
for _lib in ("/usr/lib/freecad-python3/lib", "/usr/lib/freecad/lib"):
    if os.path.isdir(_lib) and _lib not in sys.path:
        sys.path.append(_lib)
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, ROOT)

import numpy as np  # noqa: E402

import FreeCAD  # noqa: E402
import Part  # noqa: E402
import Points  # noqa: E402

V = FreeCAD.Vector
#: stop repeating a measurement once one run took this long (seconds)
SLOW = 3.0
#: the clock (``--clock cpu``: this process's CPU time, for a loaded machine)
CLOCK = {"now": time.perf_counter}


def best(fn, repeat, between=None):
    """Best wall-clock time of ``fn()`` over ``repeat`` runs (fewer if a run is slow);
    ``between()`` runs untimed after each run."""
    times = []
    for _ in range(repeat):
        t0 = CLOCK["now"]()
        fn()
        times.append(CLOCK["now"]() - t0)
        if between is not None:
            between()
        if times[-1] > SLOW:
            break
    return min(times)


def vectors(P):
    return list(map(V, *np.asarray(P, float).T.tolist()))


def spiral(n):
    t = np.linspace(0, 20 * np.pi, n)
    return np.c_[np.cos(t) * (1 + 0.1 * t), np.sin(t) * (1 + 0.1 * t), 0.05 * t]


def wavy_grid(n):
    u = np.linspace(0, 10, n)
    X, Y = np.meshgrid(u, u, indexing="ij")
    return np.dstack([X, Y, np.sin(X) * np.cos(Y)])


def finish_crosschecks(doc):
    """Run the cross-checks left for after the recompute; seconds taken (0 if the version
    under test has no deferred cross-checks)."""
    try:
        from nurbs_wb.features.deferred import run_pending
    except ImportError:
        return 0.0
    t0 = CLOCK["now"]()
    run_pending(doc)
    return CLOCK["now"]() - t0


class Case:
    """One row: ``change(i)`` sets the i-th alternating value; ``reference()`` the job."""

    def __init__(self, kind, size, obj, change, reference, ref_name, doc):
        self.kind, self.size, self.obj, self.change = kind, size, obj, change
        self.reference, self.ref_name, self.doc = reference, ref_name, doc

    def run(self, repeat):
        doc, state = self.doc, {"i": 0}
        finish_crosschecks(doc)
        check = []

        def one():
            state["i"] += 1
            self.change(state["i"])
            doc.recompute()

        def after():
            if not self.obj.isValid():
                raise RuntimeError("%s %s invalid: %s" % (self.kind, self.size,
                                                          self.obj.getStatusString()))
            check.append(finish_crosschecks(doc))
        ours = best(one, repeat, after)
        ref = best(self.reference, repeat)
        return ours, ref, (min(check) if check else 0.0)


def new_doc(name):
    return FreeCAD.newDocument(name)


# -- the cases ------------------------------------------------------------------------------

def curve_case(n):
    import nurbs_wb as nw
    doc = new_doc("curve%d" % n)
    P = spiral(n)
    vecs = vectors(P)
    pts = doc.addObject("Points::Feature", "Pts")
    pts.Points = Points.Points(vecs)
    doc.recompute()
    vecs = pts.Points.Points            # the (single precision) points the object reads
    obj = nw.make_interpolated_curve(pts, doc=doc)
    doc.recompute()

    def change(i):
        obj.Parameterisation = ("CL", "W1")[i % 2]

    def macro():
        b = Part.BSplineCurve()
        b.interpolate(Points=vecs)
        b.toShape()
    return Case("interpolated curve (Points object)", "%d" % n, obj, change, macro,
                "OCC macro", doc)


def surface_case(n):
    import nurbs_wb as nw
    doc = new_doc("surf%d" % n)
    G = wavy_grid(n)
    obj = nw.make_interpolated_surface(grid=G, doc=doc)
    doc.recompute()
    rows = [vectors(G[i]) for i in range(n)]

    def change(i):
        obj.Twist = ("adini", "improved")[i % 2]

    def macro():
        b = Part.BSplineSurface()
        b.interpolate(rows)
        b.toShape()
    return Case("interpolated surface (grid)", "%dx%d" % (n, n), obj, change, macro,
                "OCC macro", doc)


def bspline_edge(doc, name="Edge5"):
    """A 5-pole planar B-spline edge, about 82 mm long."""
    poles = [V(0, 0, 0), V(18, 24, 0), V(36, -10, 0), V(54, 26, 0), V(70, 4, 0)]
    b = Part.BSplineCurve()
    b.buildFromPoles(poles)
    feat = doc.addObject("Part::Feature", name)
    feat.Shape = b.toShape()
    doc.recompute()
    return feat


def resampled_case(n):
    import nurbs_wb as nw
    from nurbs_wb.features.resampled_curve import resample_edge
    doc = new_doc("res%d" % n)
    src = bspline_edge(doc)
    obj = nw.make_resampled_curve(src, doc=doc, spacing="distance", count_mode="fixed",
                                  count=n)
    doc.recompute()
    edge = src.Shape.Edges[0]

    def change(i):
        obj.Parameterisation = ("CL", "W1")[i % 2]
    return Case("resampled curve (distance, fixed)", "%d" % n, obj, change,
                lambda: resample_edge(edge, "distance", "fixed", n, parameterisation="CL"),
                "core build", doc)


def approximated_case(n):
    import nurbs_wb as nw
    from nurbs_wb.core.approximate import approximate_curve
    from nurbs_wb.fc.convert import curve_to_part
    doc = new_doc("approx%d" % n)
    P = spiral(n)
    pts = doc.addObject("Points::Feature", "Pts")
    pts.Points = Points.Points(vectors(P))
    doc.recompute()
    n_poles = max(8, n // 10)
    obj = nw.make_approximated_curve(pts, doc=doc, n_poles=n_poles)
    doc.recompute()
    Q = np.array([[v.x, v.y, v.z] for v in pts.Points.Points])

    def change(i):
        obj.Parameterisation = ("Cent", "CL")[i % 2]

    def core():
        c, _ = approximate_curve(Q, n_poles, parameterisation="Cent")
        curve_to_part(c).toShape()
    return Case("approximated curve (Points object)", "%d pts" % n, obj, change, core,
                "core build", doc)


def gcs_case(_n):
    import nurbs_wb as nw
    from nurbs_wb.features.gcs_curve import build_gcs_shape
    doc = new_doc("gcs")
    obj = nw.make_gcs_curve(doc=doc, S=10.0, r=0.0, k0=0.0, k1=0.5)
    doc.recompute()

    def change(i):
        obj.Kappa1 = (0.6, 0.5)[i % 2]
    return Case("GCS curve", "tol %g" % obj.Tolerance, obj, change,
                lambda: build_gcs_shape(10.0, 0.0, 0.0, 0.6, obj.Tolerance), "core build",
                doc)


def fill_case(nsides):
    import nurbs_wb as nw
    from nurbs_wb.features.nsided_fill import build_fill
    doc = new_doc("fill%d" % nsides)
    ang = np.linspace(0, 2 * np.pi, nsides + 1)
    corners = [V(10 * np.cos(a), 10 * np.sin(a), 2 * np.sin(3 * a)) for a in ang[:-1]]
    feats = []
    for k in range(nsides):
        a, b = corners[k], corners[(k + 1) % nsides]
        mid = (a + b) * 0.5 + V(0, 0, 1.5)
        arc = Part.Arc(a, mid, b).toShape()
        f = doc.addObject("Part::Feature", "E%d" % k)
        f.Shape = arc
        feats.append(f)
    doc.recompute()
    links = [(f, "Edge1") for f in feats]
    obj = nw.make_nsided_fill(links, doc=doc)
    doc.recompute()

    def change(i):
        obj.SplitParameters = [(0.45, 0.5)[i % 2]] * nsides
    return Case("N-sided fill", "%d sides" % nsides, obj, change,
                lambda: build_fill(obj.Edges, None, [0.45] * nsides, int(obj.Samples)),
                "core build", doc)


def comb_case(n):
    import nurbs_wb as nw
    from nurbs_wb.fc import comb_data
    doc = new_doc("comb%d" % n)
    curve = nw.make_interpolated_curve(points=vectors(spiral(n)), doc=doc)
    doc.recompute()
    obj = nw.make_curvature_comb(curve, doc=doc)
    obj.Density = n
    doc.recompute()
    shapes = [curve.Shape]

    def change(i):
        obj.Scale = obj.Scale * (1.1, 1 / 1.1)[i % 2]
    return Case("curvature comb (Scale)", "%d samples" % n, obj, change,
                lambda: comb_data.shape_comb(shapes, n, obj.Scale, obj.IsoCurves),
                "core build", doc)


def _curve_feature(doc, name, pts):
    c = Part.BSplineCurve()
    c.interpolate(vectors(pts))
    obj = doc.addObject("Part::Feature", name)
    obj.Shape = c.toShape()
    return obj


def _wave(x, y):
    return 2 * np.sin(.3 * x) * np.cos(.25 * y)


def section_case(nsec):
    import nurbs_wb as nw
    from nurbs_wb.core.skinning import skin_sections
    from nurbs_wb.fc.curve_inputs import curves_from_links
    from nurbs_wb.fc.surface_shapes import surface_face
    doc = new_doc("sec%d" % nsec)
    y = np.linspace(0, 10, 40)
    feats = [_curve_feature(doc, "S%d" % k, np.c_[np.full_like(y, x), y, _wave(x, y)])
             for k, x in enumerate(np.linspace(0, 10, nsec))]
    doc.recompute()
    obj = nw.make_section_surface(feats, doc=doc)
    doc.recompute()
    curves = [c for c, _ in curves_from_links(obj.Sections, "section")]

    def change(i):
        obj.Parameterisation = ("CL", "W1")[i % 2]

    def core():
        surface_face(skin_sections(curves, parameterisation="CL")[0])
    return Case("section surface (40-point sections)", "%d sections" % nsec, obj, change,
                core, "core build", doc)


def network_case(n):
    import nurbs_wb as nw
    from nurbs_wb.core.network import network_surface
    from nurbs_wb.fc.curve_inputs import curves_from_links
    from nurbs_wb.fc.surface_shapes import surface_face
    doc = new_doc("net%d" % n)
    xs = np.linspace(0, 10, n)
    t = np.unique(np.r_[np.linspace(0, 10, 21), xs])
    u = [_curve_feature(doc, "U%d" % i, np.c_[np.full_like(t, x), t, _wave(x, t)])
         for i, x in enumerate(xs)]
    v = [_curve_feature(doc, "V%d" % j, np.c_[t, np.full_like(t, y), _wave(t, y)])
         for j, y in enumerate(xs)]
    doc.recompute()
    obj = nw.make_network_surface(u, v_curves=v, doc=doc)
    doc.recompute()
    uc = [c for c, _ in curves_from_links(obj.UCurves, "u-curve")]
    vc = [c for c, _ in curves_from_links(obj.VCurves, "v-curve")]

    def change(i):
        obj.Parameterisation = ("CL", "W1")[i % 2]

    def core():
        surface_face(network_surface(uc, vc, parameterisation="CL")[0])
    return Case("network surface", "%dx%d curves" % (n, n), obj, change, core, "core build",
                doc)


def blend_case(_n):
    import nurbs_wb as nw
    doc = new_doc("blend")
    a = _curve_feature(doc, "A", [(-30, 4, 0), (-20, 1, 1), (-10, 2, 0), (0, 0, 0)])
    b = _curve_feature(doc, "B", [(20, 10, 3), (30, 14, 2), (40, 12, 0), (50, 16, 1)])
    doc.recompute()
    obj = nw.make_blend_curve([(a, "Edge1"), (b, "Edge1")], doc=doc)
    doc.recompute()

    def change(i):
        obj.Degree = (6, 7)[i % 2]
    return Case("blend curve", "G2/G2", obj, change, lambda: obj.Proxy.build(obj),
                "own build", doc)


def teaching_cases():
    import nurbs_wb as nw
    cases = []
    doc = new_doc("teach")
    poles = [V(i, np.sin(i), 0) for i in range(12)]
    cp = nw.make_control_polygon_curve(poles, doc=doc, curve_type="BSpline", degree=3)
    doc.recompute()

    def cp_change(i):
        cp.Degree = (4, 3)[i % 2]

    cases.append(Case("control-polygon curve (B-spline)", "12 poles", cp, cp_change,
                      lambda: cp.Proxy.build(cp), "own build", doc))
    doc = new_doc("teapot")
    pot = nw.make_teapot(doc=doc)
    doc.recompute()

    def pot_change(i):
        pot.Sew = (False, True)[i % 2]
    cases.append(Case("Bezier patches (teapot)", "32 patches", pot, pot_change,
                      lambda: pot.Proxy.build(pot), "own build", doc))
    return cases


# -- sections -------------------------------------------------------------------------------

def object_table(args):
    curve_sizes = [1000, 10000] if args.quick else [1000, 10000, 100000]
    surf_sizes = [50, 100] if args.quick else [50, 100, 200, 500, 1000]
    makers = [("curve", curve_case, curve_sizes), ("surface", surface_case, surf_sizes),
              ("resampled", resampled_case, [100, 1000]),
              ("approximated", approximated_case, [1000, 10000]),
              ("gcs", gcs_case, [0]), ("fill", fill_case, [4, 6]),
              ("comb", comb_case, [1000, 10000]), ("section", section_case, [5, 20]),
              ("network", network_case, [3, 6]), ("blend", blend_case, [0])]
    print("%-38s %12s %12s %12s %8s %-10s %12s" % ("object", "size", "recompute ms",
                                                   "reference ms", "ratio", "reference",
                                                   "x-check ms"))
    for key, maker, sizes in makers:
        if args.only and key not in args.only:
            continue
        for n in sizes:
            row(maker(n), args.repeat)
    if not args.only or "teaching" in args.only:
        try:
            cases = teaching_cases()
        except (ImportError, AttributeError) as exc:
            print("  teaching objects: not measured (%s)" % exc)
            cases = []
        for case in cases:
            row(case, args.repeat)


def row(case, repeat):
    try:
        ours, ref, check = case.run(repeat)
    except Exception as exc:    # report and go on: one broken kind must not hide the rest
        print("%-38s %12s  failed: %s" % (case.kind, case.size, exc))
        return
    print("%-38s %12s %12.1f %12.2f %8.1f %-10s %12s" % (
        case.kind, case.size, ours * 1e3, ref * 1e3, ours / ref, case.ref_name,
        "%.1f" % (check * 1e3) if check else "-"), flush=True)
    FreeCAD.closeDocument(case.doc.Name)


def tolerance_section(args):
    from nurbs_wb.features.resampled_curve import resample_edge
    from nurbs_wb.gui.spacing_taskpanel import (DEFAULT_CURVATURE_TOLERANCE,
                                                DEFAULT_POSITIONAL_FRACTION)
    doc = new_doc("tol")
    edge = bspline_edge(doc).Shape.Edges[0]
    ptol = float("%.2g" % (DEFAULT_POSITIONAL_FRACTION * edge.Length))
    print("\nPoint count by tolerance on a 5-pole B-spline edge (%.1f mm), positional %g, "
          "curvature %g %%:" % (edge.Length, ptol, DEFAULT_CURVATURE_TOLERANCE))
    print("%-10s %6s %12s %14s %8s" % ("spacing", "N", "search s", "one at N s", "ratio"))
    for spacing in (["distance"] if args.quick else ["distance", "icpd", "cpd"]):
        t0 = time.perf_counter()
        try:
            res, _ = resample_edge(edge, spacing, "tolerance", positional_tol=ptol,
                                   curvature_tol=DEFAULT_CURVATURE_TOLERANCE)
        except Exception as exc:
            print("%-10s failed: %s" % (spacing, exc))
            continue
        search = time.perf_counter() - t0
        one = best(lambda: resample_edge(edge, spacing, "fixed", res.n), 2)
        print("%-10s %6d %12.2f %14.3f %8.1f" % (spacing, res.n, search, one, search / one),
              flush=True)
    FreeCAD.closeDocument(doc.Name)


def preview_section(args):
    import nurbs_wb as nw
    from nurbs_wb.gui.curve_taskpanel import summary_text
    sizes = [1000] if args.quick else [1000, 100000]
    print("\nCurve task-panel preview, headless (the panel's preview path: set the property, "
          "recompute the object, refresh the summary):")
    for n in sizes:
        doc = new_doc("prev%d" % n)
        obj = nw.make_interpolated_curve(points=vectors(spiral(n)), doc=doc)
        finish_crosschecks(doc)
        state = {"i": 0}

        def preview():
            state["i"] += 1
            obj.Parameterisation = ("CL", "W1")[state["i"] % 2]
            obj.recompute()
            summary_text(obj)
        t = best(preview, args.repeat, lambda: finish_crosschecks(doc))
        print("  %6d points: %.1f ms per preview" % (n, t * 1e3), flush=True)
        FreeCAD.closeDocument(doc.Name)
    gui_preview(sizes)


def gui_preview(sizes):
    """The same in FreeCAD's GUI under Xvfb (benchmarks/gui_preview.py), if available."""
    import shutil
    import subprocess
    if not (shutil.which("xvfb-run") and shutil.which("freecad")):
        print("  GUI preview: not measured (xvfb-run or freecad missing)")
        return
    home = tempfile.mkdtemp(prefix="nurbswb-bench-gui-")
    os.makedirs(os.path.join(home, "Mod"))
    os.symlink(ROOT, os.path.join(home, "Mod", "NurbsWB"))
    env = dict(os.environ, FREECAD_USER_HOME=home, QTWEBENGINE_DISABLE_SANDBOX="1",
               NURBS_WB_PREVIEW_SIZES=",".join(str(n) for n in sizes))
    try:
        out = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24", "freecad",
                              os.path.join(ROOT, "benchmarks", "gui_preview.py")],
                             env=env, capture_output=True, text=True, timeout=900).stdout
    except subprocess.TimeoutExpired:
        out = ""
    lines = [ln for ln in out.splitlines() if ln.startswith("PREVIEW")]
    print("Curve task-panel preview in the GUI (xvfb-run freecad benchmarks/gui_preview.py):")
    for ln in lines or ["PREVIEW: no result"]:
        print("  " + ln[len("PREVIEW "):])


def save_open_section(args):
    import nurbs_wb as nw
    n = 10000 if args.quick else 100000
    doc = new_doc("save")
    pts = doc.addObject("Points::Feature", "Pts")
    pts.Points = Points.Points(vectors(spiral(n)))
    doc.recompute()
    nw.make_interpolated_curve(pts, doc=doc)
    doc.recompute()
    finish_crosschecks(doc)
    path = os.path.join(tempfile.mkdtemp(prefix="nurbswb-bench-"), "curve.FCStd")
    t0 = time.perf_counter()
    doc.saveAs(path)
    t_save = time.perf_counter() - t0
    FreeCAD.closeDocument(doc.Name)
    t0 = time.perf_counter()
    doc2 = FreeCAD.openDocument(path)
    t_open = time.perf_counter() - t0
    ok = all(o.isValid() for o in doc2.Objects)
    FreeCAD.closeDocument(doc2.Name)
    print("\nDocument with a %d-point curve (from a Points object): save %.0f ms, open %.0f ms, "
          "file %.2f MB%s" % (n, t_save * 1e3, t_open * 1e3, os.path.getsize(path) / 1e6,
                              "" if ok else " (objects invalid after opening!)"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="small sizes only")
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--clock", choices=("wall", "cpu"), default="wall",
                    help="wall clock (default) or this process's CPU time (a loaded machine)")
    ap.add_argument("--only", nargs="*", default=None,
                    help="curve surface resampled approximated gcs fill comb section network "
                         "blend teaching tolerance preview save")
    args = ap.parse_args(argv)
    if args.clock == "cpu":
        CLOCK["now"] = time.process_time
    sections = [("objects", object_table), ("tolerance", tolerance_section),
                ("preview", preview_section), ("save", save_open_section)]
    for key, fn in sections:
        if args.only and key not in args.only and not (key == "objects" and set(args.only)
                                                        - {"tolerance", "preview", "save"}):
            continue
        fn(args)


if __name__ == "__main__":
    main()

"""The course report's demonstrations ("Teapot surface"), recomputed with the workbench core.

* conics from one quadratic rational segment (weights 0, 0.5, 1, 2);
* the exact NURBS circle versus the same polygon as a plain B-spline;
* the Runge phenomenon: equispaced interpolation of 1/(1+25x^2), degrees 1..50, against
  Chebyshev nodes, degrees 1..40 (max error, semilog);
* local control: moving (3,4) to (3,-1) changes the Bézier curve everywhere, the B-spline
  only locally ("BEZIERAPP");
* de Casteljau on the report's 3-D example (9 control points);
* polynomial least squares (polyfit) on the report's five points, and least-squares
  B-spline residuals against the number of control points.

Run ``/usr/bin/python3 -m nurbs_wb.studies.course_demos [--out DIR]`` (prints the tables;
with ``--out`` also writes the plots); ``report_section(out_dir)`` gives the HTML.
"""
import argparse
import html
import os

import numpy as np

from nurbs_wb.core import conics
from nurbs_wb.core.approximate import (REPORT_POLYFIT_X, REPORT_POLYFIT_Y, approximate_curve,
                                       polyfit)
from nurbs_wb.core.bezier import bezier_eval, de_casteljau
from nurbs_wb.core.bspline import BSplineCurve

LOCAL_POLYGON = np.array([(3, 4), (5, 3), (7, 2), (4, -5), (-3, 3), (1, 1)], dtype=float)
LOCAL_MOVED = np.vstack([[3.0, -1.0], LOCAL_POLYGON[1:]])
P9 = np.array([[1, .5, .5], [2, 2, 2], [3, 5, 6], [8, 1, 6], [5, 1, 6], [10, 9, 6],
               [16, 5, 7], [2, 3, 4], [15, 16, 17]], dtype=float)


def runge(x):
    return 1.0 / (1.0 + 25.0 * x * x)


def _interp_error(nodes, fine):
    """Max |p(x) - f(x)| of the polynomial interpolant at ``nodes`` (barycentric form)."""
    from scipy.interpolate import BarycentricInterpolator
    p = BarycentricInterpolator(nodes, runge(nodes))
    return float(np.max(np.abs(p(fine) - runge(fine))))


def runge_errors(max_equi=50, max_cheb=40, fine_points=2001):
    """``(degrees_e, err_e, degrees_c, err_c)``: max interpolation error against degree.

    Degree ``n`` uses ``n + 1`` nodes: equispaced on [-1, 1], or Chebyshev
    ``x_i = cos((2i - 1) pi / (2(n + 1)))``, ``i = 1..n+1``.
    """
    fine = np.linspace(-1.0, 1.0, fine_points)
    de = np.arange(1, max_equi + 1)
    ee = [_interp_error(np.linspace(-1.0, 1.0, n + 1), fine) for n in de]
    dc = np.arange(1, max_cheb + 1)
    ec = [_interp_error(np.cos((2 * np.arange(1, n + 2) - 1) * np.pi / (2 * (n + 1))), fine)
          for n in dc]
    return de, np.array(ee), dc, np.array(ec)


def local_control(degree=3, samples=201):
    """Shift of every curve point when (3,4) moves to (3,-1): Bézier vs clamped B-spline."""
    t = np.linspace(0.0, 1.0, samples)
    out = {"t": t}
    bez = [bezier_eval(P, t) for P in (LOCAL_POLYGON, LOCAL_MOVED)]
    out["bezier"] = (bez[0], bez[1], np.linalg.norm(bez[0] - bez[1], axis=1))
    n, p = len(LOCAL_POLYGON), degree
    knots = np.concatenate([np.zeros(p + 1), np.arange(1, n - p) / (n - p), np.ones(p + 1)])
    bs = [BSplineCurve(p, knots, P).evaluate(t)[:, :2] for P in (LOCAL_POLYGON, LOCAL_MOVED)]
    out["bspline"] = (bs[0], bs[1], np.linalg.norm(bs[0] - bs[1], axis=1))
    out["knots"] = knots
    return out


def circle_errors(samples=2001):
    """Max | |C - (2,2)| - 1 | of the report's NURBS circle and of the plain B-spline."""
    t = np.linspace(0.0, 1.0, samples)
    exact = conics.report_circle().evaluate(t)
    rounded = conics.report_rounded_bspline().evaluate(t)
    e = np.abs(np.linalg.norm(exact - conics.REPORT_CIRCLE_CENTRE, axis=1) - 1.0)
    r = np.abs(np.linalg.norm(rounded - conics.REPORT_CIRCLE_CENTRE, axis=1) - 1.0)
    return exact, rounded, float(e.max()), float(r.max())


def lsq_table(poles=(4, 6, 8, 12, 16, 24)):
    """Least-squares B-spline residuals on a noisy teapot-like profile vs number of poles."""
    rng = np.random.default_rng(7)
    s = np.linspace(0.0, 1.0, 80)
    profile = np.column_stack([1.0 + 0.5 * np.sin(np.pi * s) + 0.2 * np.sin(3 * np.pi * s),
                               3.0 * s])
    noisy = profile + rng.normal(scale=0.005, size=profile.shape)
    rows = []
    for n in poles:
        _, rec = approximate_curve(noisy, n, degree=3, parameterisation="CL")
        rows.append((n, rec.max_residual, rec.rms_residual))
    return noisy, rows


def tables():
    """Printable text lines of every table of the study."""
    lines = ["Conics on P = (0,1), (2,3), (4,1), weights (1, w, 1):"]
    for name, w in sorted(conics.REPORT_CONIC_WEIGHTS.items(), key=lambda kv: kv[1]):
        mid = conics.conic_points(weight=w, t=np.array([0.5]))[0]
        lines.append("  w = %-4g %-9s  C(1/2) = (%.4f, %.4f)" % (w, conics.classify_conic(w),
                                                                 mid[0], mid[1]))
    _, _, e, r = circle_errors()
    lines.append("Circle radius 1 about (2,2): NURBS max radius error %.2e; same polygon as "
                 "a uniform B-spline: %.4f" % (e, r))
    de, ee, dc, ec = runge_errors()
    lines.append("Runge 1/(1+25x^2), max interpolation error:")
    for n in (5, 10, 20, 30, 40, 50):
        cheb = ("%.3e" % ec[n - 1]) if n <= len(dc) else "-"
        lines.append("  degree %2d  equispaced %.3e  Chebyshev %s" % (n, ee[n - 1], cheb))
    lc = local_control()
    for key in ("bezier", "bspline"):
        moved = lc[key][2] > 1e-12
        lines.append("Moving (3,4) to (3,-1): %-7s curve moves on %5.1f%% of [0,1] (max %.3f)"
                     % (key, 100.0 * np.mean(moved), lc[key][2].max()))
    fit = polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, 4)
    lines.append("polyfit degree 4 on x=%s: coefficients %s, max residual %.2e"
                 % (REPORT_POLYFIT_X.tolist(), np.array2string(fit.coefficients, precision=4),
                    fit.max_residual))
    for d in (1, 2, 3):
        f = polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, d)
        lines.append("polyfit degree %d: RMS residual %.4f" % (d, f.rms_residual))
    _, rows = lsq_table()
    lines.append("Least-squares cubic B-spline, 80 noisy points (sigma 0.005), CL parameters:")
    for n, mx, rms in rows:
        lines.append("  %2d poles  max %.4f  RMS %.4f" % (n, mx, rms))
    return lines


# -- plots ------------------------------------------------------------------------------


def _plt():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def plots(out_dir):
    """Write the figures into ``out_dir``; return their file names."""
    plt = _plt()
    os.makedirs(out_dir, exist_ok=True)
    names = []
    t = np.linspace(0.0, 1.0, 201)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    P = conics.REPORT_CONIC_POLES
    ax.plot(P[:, 0], P[:, 1], "k--o", lw=1, label="control polygon")
    for name, w in sorted(conics.REPORT_CONIC_WEIGHTS.items(), key=lambda kv: kv[1]):
        pts = conics.conic_points(weight=w, t=t)
        ax.plot(pts[:, 0], pts[:, 1], lw=2, label="w = %g (%s)" % (w, name))
    ax.set_aspect("equal")
    ax.legend(fontsize=8)
    ax.set_title("Conics from one quadratic rational segment")
    names.append(_save(fig, out_dir, "course_conics.png"))

    exact, rounded, e, r = circle_errors()
    fig, ax = plt.subplots(figsize=(5, 5))
    C = conics.REPORT_CIRCLE_POLES
    ax.plot(C[:, 0], C[:, 1], "k--o", lw=1, label="control polygon")
    ax.plot(exact[:, 0], exact[:, 1], lw=2, label="NURBS (weights 1, .5, ...): exact")
    ax.plot(rounded[:, 0], rounded[:, 1], lw=2, label="B-spline (weights 1): max err %.3f" % r)
    ax.set_aspect("equal")
    ax.legend(fontsize=8, loc="lower right")
    ax.set_title("Circle of radius 1 about (2, 2)")
    names.append(_save(fig, out_dir, "course_circle.png"))

    de, ee, dc, ec = runge_errors()
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogy(de, ee, "o-", ms=3, label="equispaced nodes")
    ax.semilogy(dc, ec, "s-", ms=3, label="Chebyshev nodes")
    ax.set_xlabel("degree")
    ax.set_ylabel("max |p(x) - f(x)|")
    ax.set_title("Runge phenomenon: f(x) = 1/(1+25x^2)")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    names.append(_save(fig, out_dir, "course_runge.png"))

    lc = local_control()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, key, title in zip(axes, ("bezier", "bspline"),
                              ("Bézier: global control", "cubic B-spline: local control")):
        a, b, _ = lc[key]
        ax.plot(LOCAL_POLYGON[:, 0], LOCAL_POLYGON[:, 1], "k--o", lw=1, ms=4)
        ax.plot(LOCAL_MOVED[:, 0], LOCAL_MOVED[:, 1], ":", color="gray", lw=1)
        ax.plot(a[:, 0], a[:, 1], lw=2, label="original")
        ax.plot(b[:, 0], b[:, 1], lw=2, label="(3,4) moved to (3,-1)")
        ax.set_title(title)
        ax.set_aspect("equal")
        ax.legend(fontsize=8)
    names.append(_save(fig, out_dir, "course_local_control.png"))

    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    Q = P9[:, :2]
    pt, levels = de_casteljau(Q, 0.5)
    curve = bezier_eval(Q, t)
    ax.plot(curve[:, 0], curve[:, 1], lw=2, label="Bézier curve (x, y)")
    for k, lv in enumerate(levels[:-1]):
        ax.plot(lv[:, 0], lv[:, 1], "-o", ms=3, lw=1, alpha=0.8 if k == 0 else 0.6)
    ax.plot(pt[0], pt[1], "r*", ms=12, label="C(1/2)")
    ax.legend(fontsize=8)
    ax.set_title("de Casteljau at t = 1/2 (report's 9 points, xy)")
    names.append(_save(fig, out_dir, "course_de_casteljau.png"))

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    x = np.linspace(-60, 70, 300)
    axes[0].plot(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, "ko", label="data")
    for d in (1, 2, 4):
        axes[0].plot(x, polyfit(REPORT_POLYFIT_X, REPORT_POLYFIT_Y, d)(x), label="degree %d" % d)
    axes[0].legend(fontsize=8)
    axes[0].set_title("polyfit / polyval")
    noisy, rows = lsq_table()
    axes[1].semilogy([r[0] for r in rows], [r[1] for r in rows], "o-", label="max residual")
    axes[1].semilogy([r[0] for r in rows], [r[2] for r in rows], "s-", label="RMS residual")
    axes[1].set_xlabel("control points")
    axes[1].legend(fontsize=8)
    axes[1].set_title("least-squares cubic B-spline, 80 noisy points")
    names.append(_save(fig, out_dir, "course_least_squares.png"))
    return names


def _save(fig, out_dir, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    import matplotlib.pyplot as plt
    plt.close(fig)
    return name


def comparison_rows():
    """The report's Bézier / B-spline / NURBS comparison, with the evidence measured here."""
    lc = local_control()
    _, _, exact, rounded = circle_errors()
    moved_b = 100.0 * np.mean(lc["bezier"][2] > 1e-12)
    moved_s = 100.0 * np.mean(lc["bspline"][2] > 1e-12)
    return [
        ("Convex hull property", "yes", "yes", "yes (weights >= 0)"),
        ("Degree tied to the number of control points", "yes (n - 1)", "no", "no"),
        ("Touches the first/last control point", "yes", "clamped knots only",
         "clamped knots only"),
        ("Local control (moving (3,4) to (3,-1))",
         "no: %.1f%% of the curve moves" % moved_b,
         "yes: %.1f%% moves (cubic)" % moved_s, "yes"),
        ("Exact circles and ellipses", "no (polynomial)",
         "no: radius error %.3f" % rounded, "yes: radius error %.1e" % exact),
    ]


def report_section(out_dir):
    """HTML fragment with the tables and the figures (written into ``out_dir``)."""
    names = plots(out_dir)
    rows = "".join("<tr>%s</tr>" % "".join("<td>%s</td>" % html.escape(c) for c in r)
                   for r in comparison_rows())
    body = ["<p>The course report's constructions recomputed with the workbench core "
            "(nurbs_wb.core.bezier, conics, approximate).</p>",
            "<table border='1'><tr><th>property</th><th>Bézier</th><th>B-spline</th>"
            "<th>NURBS</th></tr>%s</table>" % rows,
            "<pre>%s</pre>" % html.escape("\n".join(tables()))]
    body += ["<p><img src='%s'></p>" % n for n in names]
    return {"title": "Course demos: Bézier, B-spline, NURBS, least squares",
            "html": "\n".join(body)}


def main(argv=None):
    ap = argparse.ArgumentParser(description="Course report demos (conics, circle, Runge, "
                                             "local control, least squares)")
    ap.add_argument("--out", help="also write the plots into this folder")
    args = ap.parse_args(argv)
    for line in tables():
        print(line)
    if args.out:
        for name in plots(args.out):
            print("wrote", os.path.join(args.out, name))


if __name__ == "__main__":
    main()

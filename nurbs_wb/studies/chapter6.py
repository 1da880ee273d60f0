"""Thesis Chapter 6: twist-vector estimation on four primitives (docs/methods.md#study-chapter6).

Set-up (thesis §6.4; the dimensions and configurations are only in the missing
figures 6.6/6.7, so the ones below are this study's own):

* primitives, metres: cylinder (r = 1, quarter turn, height 2); cone (half-angle
  30°, radii 0.5 .. 1.65, quarter turn); sphere (R = 1, longitude 0..90°,
  latitude -40..40°, poles avoided so no grid row degenerates); torus (R = 2,
  r = 0.5, quarter turn × half tube).
* each is sampled 6 × 6 in its own parameters ``(α, β)`` ∈ [0, 1]² mapped by one of
  six configurations (:data:`CONFIGS`): (a) natural (grid aligned with the
  iso-lines), (b) skewed grid, (c) boundaries angled by rotating the grid 20°,
  (d) non-uniform spacing (``x^1.3``), (e) trapezoidal (converging boundaries),
  (f) skewed + rotated + non-uniform.
* interpolation parameters: chord length per row and column, arithmetic average
  (2.47)-(2.48).
* "true" surface: the *unconstrained* cubic interpolant (natural knots) of the
  data plus extra points at the parametric mid-points between the first/second and
  penultimate/last data of every row and column (8 × 8), so its knots are the 6
  data parameters.  The constrained data (points, cross-boundary derivatives) are
  taken from it; the constrained interpolant with its true twists reproduces it.
* error = distance between the corner sub-patch mid-points of the estimated and the
  true surface, for the twist methods zero, Adini, Bessel and Improved
  (λ_s (6.18); the thesis's limit λ (6.21) is shown as "improved∞").

Run ``/usr/bin/python3 -m nurbs_wb.studies.chapter6 [--json]``.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from nurbs_wb.core import twist as tw
from nurbs_wb.core.knots import make_knots
from nurbs_wb.core import methods as _methods
from nurbs_wb.core.surface_interpolate import (interpolate_surface, reconcile_parameters,
                                               unconstrained_surface)

#: every twist method of the registry, and the improved one again with the limit λ (6.21)
METHODS = _methods.ids("twist") + ("improved_limit",)
N_DATA = 6


# -- primitives: (α, β) in [0, 1]^2 -> points ------------------------------------------
def cylinder(a, b):
    th = 0.5 * math.pi * a
    return np.stack([np.cos(th), np.sin(th), 2.0 * b], axis=-1)


def cone(a, b):
    th = 0.5 * math.pi * a
    h = 2.0 * b
    r = 0.5 + h * math.tan(math.radians(30.0))
    return np.stack([r * np.cos(th), r * np.sin(th), h], axis=-1)


def sphere(a, b):
    th = 0.5 * math.pi * a
    ph = np.radians(-40.0 + 80.0 * b)
    return np.stack([np.cos(ph) * np.cos(th), np.cos(ph) * np.sin(th), np.sin(ph)], axis=-1)


def torus(a, b):
    th = 0.5 * math.pi * a
    ph = math.pi * b
    rr = 2.0 + 0.5 * np.cos(ph)
    return np.stack([rr * np.cos(th), rr * np.sin(th), 0.5 * np.sin(ph)], axis=-1)


def plane(a, b):
    return np.stack([3.0 * a, 2.0 * b, 0.0 * a + 0.5], axis=-1)


PRIMITIVES = {"cylinder": cylinder, "cone": cone, "sphere": sphere, "torus": torus}


# -- configurations: (x, y) grid in [0,1]^2 -> (α, β) ------------------------------------
def _rotate(x, y, deg):
    c, s = math.cos(math.radians(deg)), math.sin(math.radians(deg))
    xc, yc = x - 0.5, y - 0.5
    return 0.5 + 0.8 * (c * xc - s * yc), 0.5 + 0.8 * (s * xc + c * yc)


CONFIGS = {
    "a": ("natural", lambda x, y: (x, y)),
    "b": ("skewed", lambda x, y: (0.75 * x + 0.25 * y, y)),
    "c": ("angled 20°", lambda x, y: _rotate(x, y, 20.0)),
    "d": ("non-uniform", lambda x, y: (x ** 1.3, y ** 1.3)),
    "e": ("trapezoidal", lambda x, y: (0.15 * y + x * (1.0 - 0.3 * y), y)),
    "f": ("skewed+angled+non-uniform",
          lambda x, y: _rotate(0.8 * x ** 1.2 + 0.2 * y, y ** 1.2, 12.0)),
}


def corner_errors(func, config="a", parameterisation="CL"):
    """Errors of every twist method at the four corners for one primitive/configuration.

    ``func(α, β)`` -> points; returns ``{method: (4,) errors}`` plus ``"true_twists"``.
    """
    mapping = CONFIGS[config][1] if isinstance(config, str) else config
    x = np.linspace(0.0, 1.0, N_DATA)
    X, Y = np.meshgrid(x, x, indexing="ij")
    A, B = mapping(X, Y)
    Q = func(A, B)
    s, t, _ = reconcile_parameters(Q, parameterisation=parameterisation)
    # 8 x 8 "true" data: extra points at the parametric mid-points next to the ends
    xm = np.concatenate([[x[0], 0.5 * (x[0] + x[1])], x[1:-1], [0.5 * (x[-2] + x[-1]), x[-1]]])
    X8, Y8 = np.meshgrid(xm, xm, indexing="ij")
    Q8 = func(*mapping(X8, Y8))

    def extend(p):
        return np.concatenate([[p[0], 0.5 * (p[0] + p[1])], p[1:-1],
                               [0.5 * (p[-2] + p[-1]), p[-1]]])
    s8, t8 = extend(s), extend(t)
    true = unconstrained_surface(Q8, s8, t8, (3, 3), make_knots(s8, 3, "natural", False),
                                 make_knots(t8, 3, "natural", False))
    uu, vv = np.meshgrid(s, t, indexing="ij")
    Qd = true.evaluate(uu, vv)
    Du = np.stack([true.partial(np.full(len(t), s[0]), t, 1, 0),
                   true.partial(np.full(len(t), s[-1]), t, 1, 0)])
    Dv = np.stack([true.partial(s, np.full(len(s), t[0]), 0, 1),
                   true.partial(s, np.full(len(s), t[-1]), 0, 1)], axis=1)
    mid = tw.corner_midparams(s, t)
    b_true = true.evaluate(mid[:, 0], mid[:, 1])
    out = {"true_twists": np.array([true.twist(s[-1] if a else s[0], t[-1] if b else t[0])
                                    for a, b in tw.CORNERS])}
    for m in METHODS:
        surf, _ = interpolate_surface(Qd, parameters=(s, t), cross_derivatives=(Du, Dv),
                                      twist=m.replace("_limit", ""),
                                      lambda_limit=m.endswith("_limit"))
        out[m] = np.linalg.norm(surf.evaluate(mid[:, 0], mid[:, 1]) - b_true, axis=1)
    return out


def run():
    """Rows ``{surface, config, corner, zero, adini, bessel, improved, improved_limit}``."""
    rows = []
    for name, func in PRIMITIVES.items():
        for key in CONFIGS:
            res = corner_errors(func, key)
            for c, label in enumerate(tw.CORNER_LABELS):
                row = {"surface": name, "config": key, "corner": label}
                row.update({m: float(res[m][c]) for m in METHODS})
                rows.append(row)
    return rows


def summary(rows, a="adini", b="improved"):
    """Ratio statistics ``error[a] / error[b]`` (the thesis reports mean 4.95, min 0.0,
    max 61.8 for Adini/Improved) and the number of cases where ``b`` beats ``a``."""
    ea = np.array([r[a] for r in rows])
    eb = np.array([r[b] for r in rows])
    tiny = 1e-13
    ok = (ea > tiny) | (eb > tiny)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.where(eb[ok] > tiny, ea[ok] / np.maximum(eb[ok], tiny), np.inf)
    finite = ratio[np.isfinite(ratio)]
    return {"cases": int(len(rows)), "nonzero_cases": int(ok.sum()),
            "wins": int(np.sum(eb[ok] < ea[ok])), "exact_%s" % b: int(np.sum(eb[ok] <= tiny)),
            "mean_ratio": float(np.mean(finite)) if finite.size else float("nan"),
            "median_ratio": float(np.median(finite)) if finite.size else float("nan"),
            "min_ratio": float(np.min(finite)) if finite.size else float("nan"),
            "max_ratio": float(np.max(finite)) if finite.size else float("nan")}


def per_surface(rows, a="adini", b="improved"):
    """``{surface: summary(...)}`` of the ratio ``a/b`` over its 6 configurations × 4 corners."""
    return {name: summary([r for r in rows if r["surface"] == name], a, b)
            for name in PRIMITIVES}


def format_table(rows):
    head = "%-9s %-3s %-5s " % ("surface", "cfg", "corner") + " ".join(
        "%12s" % m for m in METHODS)
    lines = [head, "-" * len(head)]
    for r in rows:
        lines.append("%-9s %-3s %-5s " % (r["surface"], r["config"], r["corner"])
                     + " ".join("%12.4e" % r[m] for m in METHODS))
    lines.append("")
    lines.append("configurations: " + "; ".join("(%s) %s" % (k, v[0]) for k, v in CONFIGS.items()))
    for name, sm in per_surface(rows).items():
        lines.append("%-9s adini/improved: improved better in %d of %d non-zero cases; ratio "
                     "mean %.3g, min %.3g, max %.3g" % (name, sm["wins"], sm["nonzero_cases"],
                                                       sm["mean_ratio"], sm["min_ratio"],
                                                       sm["max_ratio"]))
    for a, b in (("adini", "improved"), ("adini", "improved_limit"), ("adini", "bessel"),
                 ("zero", "adini")):
        sm = summary(rows, a, b)
        lines.append("%s/%s: %s beats %s in %d of %d non-zero cases; ratio mean %.3g, "
                     "median %.3g, min %.3g, max %.3g"
                     % (a, b, b, a, sm["wins"], sm["nonzero_cases"], sm["mean_ratio"],
                        sm["median_ratio"], sm["min_ratio"], sm["max_ratio"]))
    return "\n".join(lines)


def _plot(rows, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(10, 4))
    x = np.arange(len(rows))
    for m, style in zip(("zero", "adini", "bessel", "improved"), ("x", "o", "^", "s")):
        ax.semilogy(x, [max(r[m], 1e-17) for r in rows], style, ms=3, label=m)
    ticks = list(range(0, len(rows), 24))
    ax.set_xticks([i + 12 for i in ticks])
    ax.set_xticklabels([rows[i]["surface"] for i in ticks])
    ax.set_ylabel("corner mid-point error (m)")
    ax.legend(fontsize=8)
    ax.set_title("Chapter 6: corner sub-patch mid-point errors "
                 "(4 primitives x 6 configurations x 4 corners)")
    fig.tight_layout()
    name = "chapter6_errors.png"
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    plt.close(fig)
    return name


def demo_torus_grid():
    """The demo's 6 x 6 points on a torus patch (R = 2, r = 0.5), skewed in the parameters."""
    x = np.linspace(0.0, 1.0, 6)
    X, Y = np.meshgrid(x, x, indexing="ij")
    th = 0.5 * math.pi * (0.75 * X + 0.25 * Y)
    ph = math.pi * Y
    rr = 2.0 + 0.5 * np.cos(ph)
    return np.stack([rr * np.cos(th), rr * np.sin(th), 0.5 * np.sin(ph)], axis=-1)


def torus_deviation_rows(samples=101):
    """Per twist method, the demo's grid interpolated as the workbench does by default (W1,
    FO, natural knots): largest and RMS distance of the surface from the true torus
    (docs/methods.md#analysis-maps; the maps are the screenshot ``twist_deviation.png``)."""
    grid = demo_torus_grid()
    u = np.linspace(0.0, 1.0, samples)
    rows = []
    for m in _methods.ids("twist"):
        surf, _ = interpolate_surface(grid, twist=m)
        (a, b), (c, d) = surf.domain
        P = surf.evaluate_grid(a + (b - a) * u, c + (d - c) * u).reshape(-1, 3)
        dist = np.abs(np.hypot(np.hypot(P[:, 0], P[:, 1]) - 2.0, P[:, 2]) - 0.5)
        rows.append({"method": m, "max": float(dist.max()),
                     "rms": float(np.sqrt(np.mean(dist ** 2)))})
    return rows


def report_section(out_dir):
    """HTML fragment: the error table, ratio summaries and one plot."""
    os.makedirs(out_dir, exist_ok=True)
    rows = run()
    cells = "".join("<th>%s</th>" % h for h in ("surface", "config", "corner") + METHODS)
    body = []
    for r in rows:
        body.append("<tr><td>%s</td><td>%s</td><td>%s</td>%s</tr>" % (
            r["surface"], r["config"], r["corner"],
            "".join("<td>%.3e</td>" % r[m] for m in METHODS)))
    stats = []
    for a, b in (("adini", "improved"), ("adini", "improved_limit"), ("adini", "bessel")):
        sm = summary(rows, a, b)
        stats.append("<li>%s vs %s: %s better in %d of %d non-zero cases; ratio %s/%s mean "
                     "%.3g, median %.3g, min %.3g, max %.3g</li>"
                     % (b, a, b, sm["wins"], sm["nonzero_cases"], a, b, sm["mean_ratio"],
                        sm["median_ratio"], sm["min_ratio"], sm["max_ratio"]))
    html = "\n".join([
        "<p>Constrained bicubic interpolation of 6&times;6 data, chord-length parameters "
        "averaged per row/column, natural knots; true surface = unconstrained interpolant of "
        "the data plus the extra mid-points (8&times;8). Error = distance between corner "
        "sub-patch mid-points (m). Configurations: %s. The thesis reports (for its own "
        "configurations) Improved better than Adini in all 96 cases, ratio mean 4.95, "
        "min 0.0, max 61.8.</p>" % "; ".join("(%s) %s" % (k, v[0]) for k, v in CONFIGS.items()),
        "<ul>%s</ul>" % "".join(stats),
        "<table border='1' cellspacing='0'><tr><th>surface</th><th>improved better</th>"
        "<th>mean Adini/Improved</th><th>min</th><th>max</th></tr>%s</table>" % "".join(
            "<tr><td>%s</td><td>%d / %d</td><td>%.3g</td><td>%.3g</td><td>%.3g</td></tr>"
            % (n, sm["wins"], sm["nonzero_cases"], sm["mean_ratio"], sm["min_ratio"],
               sm["max_ratio"]) for n, sm in per_surface(rows).items()),
        "<p><img src='%s'></p>" % _plot(rows, out_dir),
        "<p>The demo's skewed 6&times;6 torus grid interpolated with each twist method (W1, "
        "FO, natural knots): the four surfaces look the same, their distances from the true "
        "torus do not (deviation maps of the demo, one colour range for all four).</p>",
        "".join("<figure style='display:inline-block;margin:4px'><img src='screens/%s' "
                "width='420'><figcaption>%s</figcaption></figure>" % (f, m)
                for m, f in (("twists: %s" % m, "twist_deviation_%s.png" % m)
                             for m in _methods.ids("twist"))
                if os.path.isfile(os.path.join(out_dir, "screens", f))),
        "<table border='1' cellspacing='0'><tr><th>twist</th><th>max distance from the "
        "torus</th><th>RMS</th></tr>%s</table>" % "".join(
            "<tr><td>%s</td><td>%.3e</td><td>%.3e</td></tr>" % (r["method"], r["max"], r["rms"])
            for r in torus_deviation_rows()),
        "<table border='1' cellspacing='0'><tr>%s</tr>%s</table>" % (cells, "".join(body)),
    ])
    return {"title": "Chapter 6: twist vector estimation", "html": html}


def main(argv=None):
    ap = argparse.ArgumentParser(description="Thesis Chapter 6 twist-vector study")
    ap.add_argument("--json", action="store_true", help="print the rows as JSON")
    args = ap.parse_args(argv)
    rows = run()
    if args.json:
        json.dump(rows, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        print(format_table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())

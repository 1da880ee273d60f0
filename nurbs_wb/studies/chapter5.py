"""Thesis Chapter 5: spacing and number of data points (docs/methods.md#study-chapter5).

Experiments (all interpolated with W1 + FO, exact unit tangents at the points,
constrained cubic, natural knots; errors from :mod:`nurbs_wb.core.quality`:
positional error (4.1)-(4.7), T = 129, and relative curvature error (4.9)):

* test 1 — non-inflecting GCS of Table 5.1 (S=1.393465, r=−0.952602,
  κ0=0.000002, κ1=20.587628), 8 points, every spacing method;
* test 2 — inflecting GCS of Table 5.2 (S=24, r=−0.58, κ0=0.16, κ1=−0.65),
  10 points, every method except MIA (not convex);
* test 3 — damped oscillation (5.10) sampled at x = 0, 0.1, …, 12 (121 points),
  reduced to 15 of them (nearest sample to each method's solution on the point
  string; tangents (1, y') from the analytic derivative); errors against the
  analytic curve, at the analytic arc lengths of the chosen samples;
* Table 5.3 — GCS S=3.141, r=1, κ0=1, κ1 ∈ {0.1, …, 2.0}: N from the rule (5.12)
  and N−1 (and the thesis's N where it differs,
  docs/thesis_errata.md#erratum-table-5-4), CPD spacing.

The thesis gives the spacing results only as figures
(docs/thesis_errata.md#erratum-ch5-figures-only), so the
numbers here are measurements, not reproductions.

Run ``/usr/bin/python3 -m nurbs_wb.studies.chapter5 [--json]``.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from nurbs_wb.core import methods as _methods

from nurbs_wb.errors import NurbsError

TABLE_5_1 = (1.393465, -0.952602, 0.000002, 20.587628)
TABLE_5_2 = (24.0, -0.58, 0.16, -0.65)
TABLE_5_3_K1 = (0.1, 0.3, 0.5, 0.7, 1.0, 1.4, 2.0)
#: N column of the thesis's table where it differs from (5.12)
#: (docs/thesis_errata.md#erratum-table-5-4).
TABLE_5_3_THESIS_N = {0.3: 4, 0.5: 5}
METHODS = _methods.ids("spacing")
CURVATURE_VARIANT = "unsigned-denominator"


# ----------------------------------------------------------------------- data
def damped_oscillation():
    """The curve (5.10) as an analytic source on 0 <= x <= 12 (parameter x)."""
    from nurbs_wb.core.curve_source import AnalyticCurve
    a, q = -0.5, math.sqrt(3) / 2
    A0, B0 = -1.0, 19 / math.sqrt(3)      # y = 1 + e^{ax} (A cos qx + B sin qx)

    def diff(A, B):
        return a * A + q * B, a * B - q * A
    A1, B1 = diff(A0, B0)
    A2, B2 = diff(A1, B1)

    def term(x, A, B):
        return np.exp(a * x) * (A * np.cos(q * x) + B * np.sin(q * x))

    def f(x):
        return np.stack([x, 1 + term(x, A0, B0)], 1)

    def d1(x):
        return np.stack([np.ones_like(x), term(x, A1, B1)], 1)

    def d2(x):
        return np.stack([np.zeros_like(x), term(x, A2, B2)], 1)
    return AnalyticCurve(f, d1, d2, 0.0, 12.0, panels=512)


def damped_samples():
    """121 samples of (5.10) and their analytic tangents (1, y')."""
    src = damped_oscillation()
    x = np.linspace(0.0, 12.0, 121)
    points, _, derivatives, _ = src.jet_at_parameter(x)
    return x, points, derivatives, src


def _row(method, res=None, error=None, **extra):
    r = {"method": method}
    if res is None:
        r.update(positional_error=None, curvature_error_percent=None, condition=None,
                 lengths=None, error=error)
    else:
        r.update(positional_error=res.max_positional_error,
                 curvature_error_percent=res.max_curvature_error,
                 condition=res.spacing_record.condition,
                 condition_name=res.spacing_record.condition_name,
                 lengths=[float(v) for v in res.spacing_record.lengths],
                 warnings=res.warnings, _res=res)
    r.update(extra)
    return r


def run_spiral_test(params, n):
    """Every spacing method on a GCS with ``n`` points."""
    from nurbs_wb.core.gcs import GCS
    from nurbs_wb.core.point_count import resample
    g = GCS(*params)
    rows = []
    for m in METHODS:
        try:
            rows.append(_row(m, resample(g, n, spacing=m)[1]))
        except NurbsError as e:
            rows.append(_row(m, error=str(e)))
    return g, rows


def run_damped_test(n=15):
    """Data reduction 121 -> ``n`` points of (5.10), every applicable method."""
    from nurbs_wb.core.curve_source import PointString
    from nurbs_wb.core.point_count import resample
    x, pts, tng, truth = damped_samples()
    ps = PointString(pts, tangents=tng)
    rows = []
    for m in METHODS:
        try:
            from nurbs_wb.core.spacing import space_points
            idx = space_points(ps, n, spacing=m)[1].indices
            res = resample(ps, n, spacing=m, truth=truth,
                           truth_lengths=truth.length_at_parameter(x[idx]))[1]
            rows.append(_row(m, res, x_chosen=[float(v) for v in x[idx]]))
        except NurbsError as e:
            rows.append(_row(m, error=str(e)))
    return truth, rows


def run_table_5_3():
    """Number-of-points study: N from (5.12), N−1 and the thesis's N, CPD, W1 + FO."""
    from nurbs_wb.core.gcs import GCS
    from nurbs_wb.core.point_count import resample, winding_rule_count
    rows = []
    for k1 in TABLE_5_3_K1:
        g = GCS(3.141, 1.0, 1.0, k1)
        n_rule = winding_rule_count(g).n
        counts = [n_rule, n_rule - 1]
        tn = TABLE_5_3_THESIS_N.get(k1)
        if tn is not None and tn not in counts:
            counts.append(tn)
        for n in counts:
            res = resample(g, n, spacing="cpd")[1]
            rows.append({"kappa1": k1, "winding_deg": math.degrees(g.winding()),
                         "n_rule": n_rule, "n_thesis": tn or n_rule, "n": n,
                         "positional_error": res.max_positional_error,
                         "curvature_error_percent": res.max_curvature_error})
    return rows


def run_all():
    out = {}
    g, out["test1"] = run_spiral_test(TABLE_5_1, 8)
    g, out["test2"] = run_spiral_test(TABLE_5_2, 10)
    t, out["test3"] = run_damped_test(15)
    out["table_5_3"] = run_table_5_3()
    return out


def public(rows):
    return [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]


# ----------------------------------------------------------------------- text output
TITLES = {
    "test1": "Test 1: GCS Table 5.1 (S=1.393465, r=-0.952602, k0=2e-6, k1=20.587628), 8 points",
    "test2": "Test 2: GCS Table 5.2 (S=24, r=-0.58, k0=0.16, k1=-0.65), 10 points",
    "test3": "Test 3: damped oscillation (5.10), 121 samples -> 15 points",
    "table_5_3": "Table 5.3: GCS S=3.141, r=1, k0=1; N from (5.12), N-1 (and the thesis N); CPD",
}


def _fmt(x, spec):
    return "-" if x is None else format(x, spec)


def format_method_table(key, rows):
    lines = [TITLES[key], "%-9s %12s %10s %10s  %s" % ("method", "pos.error", "curv.%",
                                                      "condition", "points (xi or x)")]
    for r in rows:
        pts = r.get("x_chosen") or r["lengths"]
        lines.append("%-9s %12s %10s %10s  %s" % (
            r["method"], _fmt(r["positional_error"], ".4e"),
            _fmt(r["curvature_error_percent"], ".2f"), _fmt(r["condition"], ".1e"),
            " ".join("%.4g" % v for v in pts) if pts else r.get("error", "")))
    return "\n".join(lines)


def format_table_5_3(rows):
    lines = [TITLES["table_5_3"], "%6s %10s %6s %8s %4s %12s %10s" % (
        "k1", "winding", "N rule", "N thesis", "N", "pos.error", "curv.%")]
    for r in rows:
        lines.append("%6.1f %10.2f %6d %8d %4d %12.4e %10.2f" % (
            r["kappa1"], r["winding_deg"], r["n_rule"], r["n_thesis"], r["n"],
            r["positional_error"], r["curvature_error_percent"]))
    return "\n".join(lines)


# ----------------------------------------------------------------------- report
def _html_method_table(rows):
    head = ("<tr><th>method</th><th>max positional error</th><th>max curvature error %</th>"
            "<th>condition</th><th>points</th></tr>")
    body = []
    for r in rows:
        pts = r.get("x_chosen") or r["lengths"]
        body.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>" % (
            r["method"], _fmt(r["positional_error"], ".4e"),
            _fmt(r["curvature_error_percent"], ".2f"), _fmt(r["condition"], ".1e"),
            ", ".join("%.4g" % v for v in pts) if pts else r.get("error", "")))
    return "<table border='1' cellspacing='0' cellpadding='3'>%s%s</table>" % (
        head, "".join(body))


def _html_table_5_3(rows):
    head = ("<tr><th>&kappa;1</th><th>winding &deg;</th><th>N (5.12)</th><th>N thesis</th>"
            "<th>N</th><th>max positional error</th><th>max curvature error %</th></tr>")
    body = ["<tr><td>%.1f</td><td>%.2f</td><td>%d</td><td>%d</td><td>%d</td><td>%.4e</td>"
            "<td>%.2f</td></tr>" % (r["kappa1"], r["winding_deg"], r["n_rule"], r["n_thesis"],
                                    r["n"], r["positional_error"],
                                    r["curvature_error_percent"]) for r in rows]
    return "<table border='1' cellspacing='0' cellpadding='3'>%s%s</table>" % (
        head, "".join(body))


def _plots(key, source, rows, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if "_res" in r]
    names = []
    fig, axes = plt.subplots(1, len(ok), figsize=(3.2 * len(ok), 3.4))
    axes = np.atleast_1d(axes)
    dense = source.point_at_length(np.linspace(0, source.length, 600))
    for ax, r in zip(axes, ok):
        ax.plot(dense[:, 0], dense[:, 1], "k-", lw=1)
        p = r["_res"].spacing_record.points
        ax.plot(p[:, 0], p[:, 1], "o", ms=4)
        ax.set_title("%s\n%.3e" % (r["method"], r["positional_error"]), fontsize=9)
        ax.set_aspect("equal", adjustable="datalim")
        ax.tick_params(labelsize=6)
    fig.tight_layout()
    names.append("chapter5_%s_points.png" % key)
    fig.savefig(os.path.join(out_dir, names[-1]), dpi=80)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(9, 4))
    for r in ok:
        pos = r["_res"].positional
        ax.semilogy(pos.xi.ravel(), np.maximum(pos.errors.ravel(), 1e-12), lw=1,
                    label=r["method"])
    ax.set_xlabel("true arc length ξ")
    ax.set_ylabel("positional error")
    ax.set_title(TITLES[key], fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    names.append("chapter5_%s_error.png" % key)
    fig.savefig(os.path.join(out_dir, names[-1]), dpi=80)
    plt.close(fig)
    return names


def report_section(out_dir):
    """HTML fragment: a table and two plots per test, and the Table 5.3 study."""
    os.makedirs(out_dir, exist_ok=True)
    parts = ["<p>W1 + FO, exact tangents at the points, constrained cubic, natural knots. "
             "Positional error (4.1)-(4.7), T=129; curvature error (4.9), variant %s. "
             "'condition' = how well each method's defining condition holds (CPD: relative "
             "spread of d+e; after snapping to samples in test 3). The thesis gives these "
             "results only as figures.</p>" % CURVATURE_VARIANT]
    g1, r1 = run_spiral_test(TABLE_5_1, 8)
    g2, r2 = run_spiral_test(TABLE_5_2, 10)
    t3, r3 = run_damped_test(15)
    for key, src, rows in (("test1", g1, r1), ("test2", g2, r2), ("test3", t3, r3)):
        parts.append("<h3>%s</h3>" % TITLES[key])
        parts.append(_html_method_table(rows))
        for name in _plots(key, src, rows, out_dir):
            parts.append("<p><img src='%s'></p>" % name)
    parts.append("<h3>%s</h3>" % TITLES["table_5_3"])
    parts.append(_html_table_5_3(run_table_5_3()))
    parts.append("<p>(5.12) with the 179.97&deg; winding counted as 180&deg;; the thesis "
                 "lists N=4 and 5 for &kappa;1=0.3 and 0.5 where (5.12) gives 3 and 4 "
                 "(docs/thesis_errata.md#erratum-table-5-4), so those counts are measured "
                 "too.</p>")
    return {"title": "Chapter 5: spacing and number of data points",
            "html": "\n".join(parts)}


def main(argv=None):
    ap = argparse.ArgumentParser(description="Thesis Chapter 5 spacing study")
    ap.add_argument("--json", action="store_true", help="print the results as JSON")
    args = ap.parse_args(argv)
    out = run_all()
    if args.json:
        json.dump({k: public(v) for k, v in out.items()}, sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    for key in ("test1", "test2", "test3"):
        print(format_method_table(key, out[key]))
        print()
    print(format_table_5_3(out["table_5_3"]))
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Thesis Chapter 4: numerical testing of the parameterisations.

Cases (docs/methods.md#study-chapter4): 1 = 6 points evenly on the unit semicircle (4.10);
2 = 6 points on the semicircle with exponentially growing spacing (4.12); 4 = 10 points on
the inflecting GCS S=10, r=2, κ0=0.4, κ1=−0.4, spaced by CPD (the thesis does not give the
points, docs/methods.md#decision-study-case4-points).
Case 3 is not reproducible (its GCS is not given) and is omitted.

Every row of Tables 4.1a/4.1b: each parameterisation with its own magnitude method, each W
method again with FO.  Constrained cubic, natural knots (2.45), exact end tangent
directions, exact tangents at every point for the methods that need them (W family).
Measures: positional error (4.1)-(4.7) and relative curvature error (4.9) from
:mod:`nurbs_wb.core.quality`.

Run ``/usr/bin/python3 -m nurbs_wb.studies.chapter4 --case 1 [--json]``.

Departures from the thesis's method (see :data:`DEPARTURES`).
"""
import argparse
import json
import math
import os
import sys

import numpy as np

from nurbs_wb.errors import NurbsError

#: The parameterisations in the order of thesis Tables 4.1a/4.1b (CO last).
TABLE_ORDER = ("ES", "CL", "Cent", "Geom", "Harm", "CA", "FSimp", "W0", "W0RP", "W0RC", "W1",
               "W2a", "W2b", "W2c", "CO")


def table_rows(order=TABLE_ORDER):
    """``(parameterisation, magnitudes)`` rows: each method with its thesis pairing
    (:mod:`nurbs_wb.core.methods`), each segment method with its own values again with FO."""
    from nurbs_wb.core import methods
    rows = []
    for ident in order:
        m = methods.get("param", ident)
        rows.append((m.id, m.pairing))
        if m.family == "segment" and m.pairing == "Own":
            rows.append((m.id, "FO"))
    return rows


#: (parameterisation, magnitudes) in the order of thesis Tables 4.1a/4.1b.
ROWS = table_rows()

CASES = (1, 2, 4)
CURVATURE_VARIANT = "unsigned-denominator"

#: Where this study departs from (or has to guess) the thesis's method.
DEPARTURES = (
    "Case 3 is omitted: its GCS parameters and points are not in the text "
    "(docs/thesis_errata.md#erratum-missing-case-data).",
    "Case 4 points are placed by CPD (docs/methods.md#decision-study-case4-points); the thesis "
    "does not list them, so its numbers are reproducible only approximately.",
    "CO's own end magnitudes are undefined in the thesis (Table 4.1b '(CO)'); the core uses "
    "the W=0 end values with circle-derived tangents (docs/methods.md#decision-co-magnitudes); "
    "the interpolated end tangent directions are still the exact ones. On circle data this "
    "equals W=0.",
    "Curvature error (4.9): unsigned curvature, inflection guard (rho+|k|)/2 on the "
    "denominator only, rho = 0.05 max|k_true| of the true curve (the thesis leaves this "
    "open, docs/methods.md#decision-curvature-guard); the JSON also gives the other variants. "
    "No variant reproduces the thesis's case-4 curvature column of about 28 % (here 31-52 %).",
    "Positional error: the thesis iteration (4.4)-(4.6) with T=129 and tol 1e-4 (chord-based "
    "geometric parameterisation of each span), for all spans at once; the dense inversion "
    "and T=257 change the maxima by < 2e-4 relative.",
    "Tables 4.2-4.5 are not compared number by number here: the numbers are checked only "
    "against identities (equal methods give equal rows) and the Chapter 4 conclusion (W=0 "
    "and W=1 beat CL on positional error in every case).",
    "Tangents: exact tangents of the true curve at every data point for the W methods; the "
    "point-only methods get none (they do not use them).",
)


class CaseData:
    """Data of one test case: the true curve, the data arc lengths, points and tangents."""

    def __init__(self, number, title, source, lengths):
        self.number, self.title, self.source = number, title, source
        self.lengths = np.asarray(lengths, dtype=float)
        self.points = np.asarray(source.point_at_length(self.lengths), dtype=float)
        self.tangents = np.asarray(source.tangent_at_length(self.lengths), dtype=float)


def case_data(number):
    """The data of case 1, 2 or 4 (docs/methods.md#study-chapter4)."""
    from nurbs_wb.core.curve_source import CircleArc
    k = np.arange(6)
    if number == 1:
        return CaseData(1, "Case 1: 6 points evenly spaced on the unit semicircle (4.10)",
                        CircleArc((0, 0, 0), 1.0, 0.0, math.pi), math.pi * k / 5)
    if number == 2:
        ang = math.pi * (np.exp(k / 5.0) - 1.0) / (math.e - 1.0)
        return CaseData(2, "Case 2: 6 exponentially spaced points on the unit semicircle "
                           "(4.12)", CircleArc((0, 0, 0), 1.0, 0.0, math.pi), ang)
    if number == 4:
        from nurbs_wb.core.gcs import GCS
        from nurbs_wb.core.spacing import space_points
        src = GCS(10.0, 2.0, 0.4, -0.4)
        sp = space_points(src, 10, spacing="cpd")[1]
        return CaseData(4, "Case 4: 10 CPD-spaced points on the inflecting GCS "
                           "S=10, r=2, k0=0.4, k1=-0.4", src, sp.lengths)
    raise NurbsError("unknown Chapter 4 case %r: choose 1, 2 or 4 (case 3 has no data "
                     "in the thesis)" % (number,))


def run_row(data, parameterisation, magnitudes, samples=129, keep=False):
    """Interpolate one row and measure it; returns a JSON-able dict (plus ``_``-keys when
    ``keep``: the curve and the error results, for plots)."""
    from nurbs_wb.core.interpolate import interpolate_curve
    from nurbs_wb.core import quality
    row = {"case": data.number, "parameterisation": parameterisation,
           "magnitudes": magnitudes}
    from nurbs_wb.core import methods
    needs = methods.get("param", parameterisation).needs_tangents
    tangents = data.tangents if needs else None
    try:
        curve, build = interpolate_curve(
            data.points, degree=3, parameterisation=parameterisation, magnitudes=magnitudes,
            knots="natural", tangents=tangents,
            end_tangents=(data.tangents[0], data.tangents[-1]), constrained=True)
    except NurbsError as exc:
        row.update(positional_error=None, curvature_error_percent=None, parameters=None,
                   tau0=None, tau1=None, error="%s: %s" % (type(exc).__name__, exc))
        return row
    params = np.asarray(build.parameters, dtype=float)
    pos = quality.positional_error(curve, data.source, params, data.lengths, samples=samples)
    by_variant = {v: quality.curvature_error(curve, data.source, params, data.lengths,
                                             samples=samples, variant=v, positional=pos)
                  for v in quality.CURVATURE_VARIANTS if v != "none"}
    curv = by_variant[CURVATURE_VARIANT]
    row.update(
        positional_error=pos.max,
        curvature_error_percent=curv.max_percent,
        parameters=[float(x) for x in params],
        tau0=float(build.tau0), tau1=float(build.tau1),
        positional_error_per_span=[float(x) for x in pos.per_span],
        curvature_error_variant=curv.description,
        curvature_error_by_variant={v: r.max_percent for v, r in by_variant.items()},
        warnings=[str(w) for w in getattr(build, "warnings", []) or []],
        samples_method=pos.method)
    if keep:
        row.update(_curve=curve, _pos=pos, _curv=curv)
    return row


def run_case(number, samples=129, keep=False, rows=ROWS):
    """All rows of Tables 4.1a/4.1b on one case."""
    data = case_data(number)
    return [run_row(data, p, m, samples, keep) for p, m in rows]


def public(rows):
    """Rows without the ``_`` (non-JSON) keys."""
    return [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]


def _fmt(x, spec):
    return "-" if x is None else format(x, spec)


def format_table(number, rows):
    """A readable table of one case."""
    data_title = case_data(number).title
    lines = [data_title,
             "%-6s %-6s %12s %10s %9s %9s  %s" % ("param", "mag", "pos.error", "curv.%",
                                                "tau0", "tau1", "parameters")]
    for r in rows:
        par = " ".join("%.4f" % x for x in (r["parameters"] or []))
        lines.append("%-6s %-6s %12s %10s %9s %9s  %s" % (
            r["parameterisation"], r["magnitudes"], _fmt(r["positional_error"], ".4e"),
            _fmt(r["curvature_error_percent"], ".3f"), _fmt(r["tau0"], ".5f"),
            _fmt(r["tau1"], ".5f"), par or r.get("error", "")))
    lines.append("curvature error: " + next((r["curvature_error_variant"] for r in rows
                                             if r.get("curvature_error_variant")), "-"))
    return "\n".join(lines)


def departures_text():
    return "Departures from the thesis:\n" + "\n".join("  * " + d for d in DEPARTURES)


# ---------------------------------------------------------------------------------------
# report section (matplotlib, Agg)

def _html_table(rows):
    head = ("<tr><th>parameterisation</th><th>magnitudes</th><th>max positional error</th>"
            "<th>max curvature error %</th><th>&tau;0</th><th>&tau;1</th><th>parameters</th></tr>")
    body = []
    for r in rows:
        par = ", ".join("%.4f" % x for x in (r["parameters"] or [])) or r.get("error", "")
        body.append("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td><td>%s</td>"
                    "<td>%s</td></tr>" % (
                        r["parameterisation"], r["magnitudes"],
                        _fmt(r["positional_error"], ".4e"),
                        _fmt(r["curvature_error_percent"], ".3f"), _fmt(r["tau0"], ".5f"),
                        _fmt(r["tau1"], ".5f"), par))
    return "<table border='1' cellspacing='0' cellpadding='3'>%s%s</table>" % (
        head, "".join(body))


def _plots(number, rows, out_dir):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ok = [r for r in rows if "_pos" in r]
    names = []
    # positional error along the curve, one line per method
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.5), sharey=True)
    for r in ok:
        ax = axes[0] if r["magnitudes"] != "FO" else axes[1]
        ax.semilogy(r["_pos"].xi.ravel(), np.maximum(r["_pos"].errors.ravel(), 1e-12),
                    lw=1, label="%s/%s" % (r["parameterisation"], r["magnitudes"]))
    for ax, t in zip(axes, ("own magnitudes", "FO magnitudes")):
        ax.set_xlabel("true arc length ξ")
        ax.set_title("Case %d: positional error, %s" % (number, t))
        ax.legend(fontsize=7, ncol=2)
    axes[0].set_ylabel("|G(ξ) − C(u)|")
    fig.tight_layout()
    names.append("chapter4_case%d_error.png" % number)
    fig.savefig(os.path.join(out_dir, names[-1]), dpi=80)
    plt.close(fig)
    # curvature profiles
    fig, ax = plt.subplots(figsize=(9, 4.5))
    first = ok[0] if ok else None
    if first is not None:
        src = case_data(number).source
        xi = np.linspace(0, src.length, 400)
        ax.plot(xi, src.curvature_at_length(xi), "k", lw=2.5, label="true")
    for r in ok:
        if r["parameterisation"] in ("CL", "CA", "FSimp", "W0", "W1", "W2b", "CO", "ES"):
            ax.plot(r["_pos"].xi.ravel(),
                    r["_curve"].signed_curvature(r["_pos"].u.ravel()), lw=1,
                    label="%s/%s" % (r["parameterisation"], r["magnitudes"]))
    ax.set_xlabel("true arc length ξ")
    ax.set_ylabel("signed curvature")
    ax.set_title("Case %d: curvature profiles" % number)
    ax.legend(fontsize=7, ncol=3)
    fig.tight_layout()
    names.append("chapter4_case%d_curvature.png" % number)
    fig.savefig(os.path.join(out_dir, names[-1]), dpi=80)
    plt.close(fig)
    # parameter distributions
    fig, ax = plt.subplots(figsize=(9, 0.28 * len(ok) + 1.2))
    for i, r in enumerate(ok):
        p = r["parameters"]
        ax.plot(p, [i] * len(p), "|", ms=10, mew=1.5)
    ax.set_yticks(range(len(ok)))
    ax.set_yticklabels(["%s/%s" % (r["parameterisation"], r["magnitudes"]) for r in ok],
                       fontsize=7)
    ax.set_xlabel("data parameter s_k")
    ax.set_title("Case %d: parameter distributions" % number)
    fig.tight_layout()
    names.append("chapter4_case%d_parameters.png" % number)
    fig.savefig(os.path.join(out_dir, names[-1]), dpi=80)
    plt.close(fig)
    return names


def report_section(out_dir):
    """HTML fragment: one table and three plots per case."""
    os.makedirs(out_dir, exist_ok=True)
    parts = ["<p>Constrained cubic interpolation, natural knots, exact end tangent "
             "directions (exact tangents at every point for the W methods). Positional "
             "error: thesis (4.1)-(4.7), T=129 samples per span, iteration to 1e-4. "
             "Curvature error (4.9), variant: %s. Case 3 is omitted (no data in the "
             "thesis).</p>" % CURVATURE_VARIANT,
             "<p>Departures from the thesis:</p><ul>%s</ul>"
             % "".join("<li>%s</li>" % d for d in DEPARTURES)]
    for n in CASES:
        rows = run_case(n, keep=True)
        parts.append("<h3>%s</h3>" % case_data(n).title)
        parts.append(_html_table(rows))
        for name in _plots(n, rows, out_dir):
            parts.append("<p><img src='%s'></p>" % name)
    return {"title": "Chapter 4: parameterisation methods", "html": "\n".join(parts)}


def main(argv=None):
    ap = argparse.ArgumentParser(description="Thesis Chapter 4 parameterisation study")
    ap.add_argument("--case", type=int, choices=CASES, action="append",
                    help="case number (repeatable; default all)")
    ap.add_argument("--json", action="store_true", help="print a JSON list of rows")
    ap.add_argument("--samples", type=int, default=129, help="samples per span (T)")
    args = ap.parse_args(argv)
    cases = args.case or list(CASES)
    if args.json:
        out = []
        for n in cases:
            out.extend(public(run_case(n, args.samples)))
        json.dump(out, sys.stdout, indent=1)
        sys.stdout.write("\n")
    else:
        for n in cases:
            print(format_table(n, run_case(n, args.samples)))
            print()
        print(departures_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""Golden cases: every core builder on the test data sets, with every option defined there.

``cases()`` lists ``(case_id, builder, data, options)``; ``build(case)`` runs it and
returns a flat ``{field: value}`` dict (arrays, numbers, strings, lists of strings).
``record.py`` stores the values of the tree it runs on (``golden.json.gz``);
``tests/core/test_golden.py`` rebuilds every case and compares (1e-12 relative).

Errors are outcomes too: a case that raises stores ``{"error": <exception class>}``.
"""
import math
import os

import numpy as np

from nurbs_wb.errors import NurbsError

HERE = os.path.dirname(os.path.abspath(__file__))
GOLDEN = os.path.join(HERE, "golden.json.gz")
REPO = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))

PARAMETERISATIONS = ("ES", "CL", "Cent", "Geom", "Harm", "CA", "FSimp", "W0", "W0RP",
                     "W0RC", "CO", "W1", "W2a", "W2b", "W2c", "Custom")
MAGNITUDES = ("TCL", "TAL", "FSimp", "Own", "FO", "Custom")
KNOTS = ("natural", "averaged", "uniform")
TANGENT_METHODS = ("circle", "bessel")
TWISTS = ("zero", "adini", "bessel", "improved")
SPACINGS = ("distance", "angle", "weighted", "mia", "cpd", "icpd")


# ----------------------------------------------------------------------------- data sets
def _spiral(n=11, closed=False):
    a = np.linspace(0, 2 * np.pi if closed else 1.6 * np.pi, n, endpoint=not closed)
    r = 1 + 0.25 * np.sin(3 * a) if closed else 1 + 0.1 * a
    return np.c_[r * np.cos(a), r * np.sin(a), 0.2 * np.sin(a)]


def _semicircle():
    a = math.pi * np.arange(6) / 5
    return np.c_[np.cos(a), np.sin(a), np.zeros(6)]


def _wave():
    """Planar, inflecting, uneven spacing."""
    x = np.linspace(0.0, 6.0, 9) ** 1.1
    return np.c_[x, np.sin(x), np.zeros_like(x)]


def _file(name):
    from nurbs_wb.io.points_file import read_points
    return read_points(os.path.join(REPO, "nurbs_wb", "demos", "data", name))


def curve_data():
    return {"spiral": _spiral(), "semicircle": _semicircle(), "wave": _wave(),
            "demo_csv": _file("curve_points.csv")}


def closed_data():
    return {"closed_spiral": _spiral(12, True), "closed_loop": _file("closed_loop.txt")}


def _wavy_grid(R=6, C=7):
    x = np.linspace(0, 1, R) ** 1.15
    y = np.linspace(0, 1, C) ** 0.9
    X, Y = np.meshgrid(3 * x, 2 * y, indexing="ij")
    Z = 0.3 * np.sin(1.3 * X) * np.cos(1.1 * Y) + 0.1 * X * Y
    return np.stack([X + 0.1 * Y, Y, Z], axis=-1)


def _saddle():
    return np.array([[(10.0 * i, 10.0 * j, (i - 2) ** 2 - (j - 2) ** 2) for j in range(6)]
                     for i in range(5)])


def grid_data():
    return {"wavy": _wavy_grid(), "saddle": _saddle(), "small": _wavy_grid(3, 4)}


def approx_data():
    t = np.linspace(0, 2 * np.pi, 60)
    return {"helixish": np.column_stack([np.cos(t) * (1 + 0.3 * np.sin(3 * t)), np.sin(t),
                                         0.2 * t])}


def sources():
    from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
    from nurbs_wb.core.curve_source import AnalyticCurve, CircleArc, PointString, SplineSource
    from nurbs_wb.core.gcs import GCS
    a, b = 3.0, 1.0
    ellipse = AnalyticCurve(lambda t: np.stack([a * np.cos(t), b * np.sin(t)], 1),
                            lambda t: np.stack([-a * np.sin(t), b * np.cos(t)], 1),
                            lambda t: np.stack([-a * np.cos(t), -b * np.sin(t)], 1),
                            0.0, 0.8 * np.pi)
    P = np.array([[0, 0, 0], [1, 1, 0], [2, 1, 0], [3, -1, 0], [4, -1, 0], [5, 0, 0]], float)
    x = np.linspace(0.0, 4.0, 41)
    string_pts = np.c_[x, np.exp(-0.3 * x) * np.cos(2 * x), np.zeros_like(x)]
    dy = -0.3 * np.exp(-0.3 * x) * np.cos(2 * x) - 2 * np.exp(-0.3 * x) * np.sin(2 * x)
    return {
        "T51": GCS(1.393465, -0.952602, 0.000002, 20.587628),
        "T52": GCS(24.0, -0.58, 0.16, -0.65),
        "gcs_circle": GCS(3.141, 1.0, 1.0, 1.0),
        "ellipse": ellipse,
        "s_spline": SplineSource(BSplineCurve(3, clamped_knots(3, [1 / 3, 2 / 3]), P)),
        "arc": CircleArc((1.0, 2.0, 0.5), 2.0, 0.3, -2.5),
        "string": PointString(string_pts),
        "string_t": PointString(string_pts, np.c_[np.ones_like(x), dy, np.zeros_like(x)]),
    }


# ----------------------------------------------------------------------------- the cases
def cases():
    out = []
    cd = curve_data()
    for dname in cd:
        for par in PARAMETERISATIONS:
            for mag in MAGNITUDES:
                out.append(("curve/%s/%s/%s" % (dname, par, mag), "curve", dname,
                            dict(parameterisation=par, magnitudes=mag)))
    for dname in ("spiral", "wave"):
        for par in ("CL", "Cent", "W1", "CA"):
            for knots in KNOTS:
                for degree in (1, 2, 3, 4, 5):
                    for constrained in (True, False):
                        out.append(("curve/%s/%s/%s/p%d/%s" % (
                            dname, par, knots, degree, "c" if constrained else "u"),
                            "curve", dname, dict(parameterisation=par, knots=knots,
                                                 degree=degree, constrained=constrained)))
    for dname in ("spiral", "wave"):
        for par in PARAMETERISATIONS:
            out.append(("curve/%s/%s/unconstrained" % (dname, par), "curve", dname,
                        dict(parameterisation=par, constrained=False)))
            for tm in TANGENT_METHODS:
                out.append(("curve/%s/%s/tangent-%s" % (dname, par, tm), "curve", dname,
                            dict(parameterisation=par, tangent_method=tm, magnitudes="Own")))
    out.append(("curve/spiral/given-tangents", "curve", "spiral",
                dict(parameterisation="W1", tangents="half-nan")))
    out.append(("curve/spiral/end-tangents", "curve", "spiral",
                dict(parameterisation="W2b", end_tangents=[(1, 0, 0), (0, 1, 0.2)])))
    out.append(("curve/spiral/end-derivatives-custom", "curve", "spiral",
                dict(parameterisation="CL", magnitudes="Custom",
                     end_tangents=[(2, 0, 0), (0, 3, 0.2)])))
    out.append(("curve/spiral/knot-vector", "curve", "spiral",
                dict(parameterisation="CL", knots="vector")))
    for dname in closed_data():
        for par in PARAMETERISATIONS:
            for degree in (2, 3, 4, 5):
                out.append(("closed/%s/%s/p%d" % (dname, par, degree), "closed", dname,
                            dict(parameterisation=par, degree=degree)))
        out.append(("closed/%s/repeated-last" % dname, "closed", dname,
                    dict(parameterisation="W1", repeat_first=True)))
    gd = grid_data()
    for gname in gd:
        for par in PARAMETERISATIONS[:-1]:
            for mag in ("FO", "TCL", "TAL", "FSimp", "Own"):
                out.append(("surface/%s/%s/%s" % (gname, par, mag), "surface", gname,
                            dict(parameterisation=par, magnitudes=mag)))
        for par, mag in (("W1", "FO"), ("CL", "TCL"), ("CA", "Own")):
            for twist in TWISTS:
                out.append(("surface/%s/%s/%s/%s" % (gname, par, mag, twist), "surface",
                            gname, dict(parameterisation=par, magnitudes=mag, twist=twist)))
        out.append(("surface/%s/improved-limit" % gname, "surface", gname,
                    dict(twist="improved", lambda_limit=True)))
        for tm in TANGENT_METHODS:
            out.append(("surface/%s/tangent-%s" % (gname, tm), "surface", gname,
                        dict(tangent_method=tm)))
        for knots in KNOTS:
            out.append(("surface/%s/knots-%s" % (gname, knots), "surface", gname,
                        dict(knots=knots, parameterisation="CL")))
        for degree in ((1, 1), (2, 3), (3, 2), (2, 2)):
            out.append(("surface/%s/unconstrained-%d%d" % ((gname,) + degree), "surface",
                        gname, dict(constrained=False, degree=degree, parameterisation="CL")))
        out.append(("surface/%s/given-parameters" % gname, "surface", gname,
                    dict(parameters="given")))
        out.append(("surface/%s/given-cross" % gname, "surface", gname,
                    dict(cross_derivatives="given", twists="given")))
    out.append(("surface/wavy/quartic", "surface", "wavy", dict(degree=(4, 3))))
    for dname in approx_data():
        for par in ("ES", "CL", "Cent", "W1", "Custom"):
            for n_poles in (5, 15, 55, 60):
                for knots in ("auto", "averaging", "resampled"):
                    out.append(("approx/%s/%s/n%d/%s" % (dname, par, n_poles, knots), "approx",
                                dname, dict(parameterisation=par, n_poles=n_poles,
                                            knots=knots)))
        for degree in (1, 2, 4, 5):
            out.append(("approx/%s/p%d" % (dname, degree), "approx", dname,
                        dict(n_poles=12, degree=degree)))
        out.append(("approx/%s/free-ends-weights" % dname, "approx", dname,
                    dict(n_poles=10, interpolate_ends=False, weights="ramp")))
        out.append(("approx/%s/knot-vector" % dname, "approx", dname,
                    dict(n_poles=9, knots="vector")))
    for sname in sources():
        for sp in SPACINGS:
            for n in (5, 8, 13):
                out.append(("spacing/%s/%s/n%d" % (sname, sp, n), "spacing", sname,
                            dict(spacing=sp, n=n)))
    for sname in ("T51", "T52", "gcs_circle"):
        out.append(("gcs_bspline/%s" % sname, "gcs_bspline", sname, {}))
        out.append(("winding_count/%s" % sname, "winding_count", sname, {}))
        for sp in ("cpd", "distance"):
            out.append(("resample/%s/%s" % (sname, sp), "resample", sname,
                        dict(spacing=sp, n=9)))
    out.append(("count_for_tolerance/gcs_circle", "tolerance", "gcs_circle",
                dict(positional_tol=1e-4, curvature_tol=5.0)))
    for N in (3, 5, 7):
        out.append(("fill/regular%d" % N, "fill", N, {}))
    out.append(("fill/regular5-split-centre", "fill", 5,
                dict(split=[0.4, 0.5, 0.6, 0.5, 0.45], centre="shifted")))
    for w in (0.0, 0.5, 1.0, 2.0):
        out.append(("conic/%g" % w, "conic", None, dict(weight=w)))
    out.append(("arc/quarter", "arc", None, dict(centre=(1, 2, 3), radius=2.0, start_deg=10,
                                                  end_deg=100, normal=(0, 1, 1))))
    out.append(("arc/full-ellipse", "arc", None, dict(radius=3.0, radius2=1.5)))
    for name in ("chapter4", "chapter5", "chapter6", "chapter7_g1", "course_demos"):
        out.append(("study/%s" % name, "study", name, {}))
    return out


# ------------------------------------------------------------------------------ builders
def _curve_fields(curve, rec):
    out = {"poles": curve.poles, "knots": curve.knots, "degree": curve.degree,
           "periodic": bool(getattr(curve, "periodic", False))}
    for name in ("params", "tau0", "tau1", "end_derivatives", "tangents", "tangent_source",
                 "knot_method", "magnitudes", "parameterisation"):
        out["rec." + name] = _get(rec, name)
    out["rec.warnings"] = [str(w) for w in rec.warnings]
    return out


#: record fields renamed since the recording (recorded name -> current name)
RENAMED = {"params": "parameters", "params_u": "parameters_u", "params_v": "parameters_v",
           "method": "parameterisation"}


def _get(rec, name):
    """A record field by its recorded name."""
    return getattr(rec, RENAMED.get(name, name))


def _curve(data, opts):
    from nurbs_wb.core.interpolate import interpolate_curve
    Q = curve_data()[data]
    opts = dict(opts)
    if opts.get("parameterisation") == "Custom":
        opts["parameters"] = np.cumsum(np.r_[0.0, np.linspace(1.0, 2.0, len(Q) - 1)])
    if opts.get("magnitudes") == "Custom" and "end_tangents" not in opts:
        opts["end_magnitudes"] = (2.5, 1.5)
    if opts.get("tangents") == "half-nan":
        from nurbs_wb.core.tangents import estimate_tangents
        T = estimate_tangents(Q, tangent_method="bessel")
        T[::2] = np.nan
        opts["tangents"] = T
    if opts.get("knots") == "vector":
        opts["knots"] = np.r_[np.zeros(4), np.linspace(0.1, 0.9, len(Q) - 2), np.ones(4)]
    curve, rec = interpolate_curve(Q, **opts)
    return _curve_fields(curve, rec)


def _closed(data, opts):
    from nurbs_wb.core.interpolate import interpolate_curve
    Q = closed_data()[data]
    opts = dict(opts)
    if opts.pop("repeat_first", False):
        Q = np.vstack([Q, Q[:1]])
    if opts.get("parameterisation") == "Custom":
        opts["parameters"] = np.linspace(0.0, 3.0, len(Q) + 1) ** 1.2
    curve, rec = interpolate_curve(Q, closed=True, **opts)
    return _curve_fields(curve, rec)


def _surface(data, opts):
    from nurbs_wb.core.surface_interpolate import interpolate_surface
    Q = grid_data()[data]
    opts = dict(opts)
    R, C = Q.shape[:2]
    if opts.get("parameters") == "given":
        opts["parameters"] = (np.linspace(0, 1, R) ** 1.1, np.linspace(0, 2, C) ** 0.9)
    if opts.get("cross_derivatives") == "given":
        k = np.arange(C)[None, :, None] * np.array([0.1, 0.2, 0.3])
        l = np.arange(R)[:, None, None] * np.array([0.3, 0.1, -0.2])
        opts["cross_derivatives"] = (np.concatenate([1 + k, 2 - k]) * [[[5.0, 0, 1]]],
                                     np.concatenate([1 + l, 2 - l], axis=1) * [[[0, 4.0, 1]]])
        opts["twists"] = np.arange(12.0).reshape(4, 3) / 7.0
    surface, rec = interpolate_surface(Q, **opts)
    out = {"poles": surface.poles, "knots_u": surface.knots_u, "knots_v": surface.knots_v,
           "degree": list(surface.degree) if hasattr(surface, "degree") else
           [surface.degree_u, surface.degree_v]}
    for name in ("params_u", "params_v", "knots_u", "knots_v", "constrained",
                 "parameterisation", "magnitudes", "twist_method", "twists", "lam",
                 "adini_twists"):
        out["rec." + name] = _get(rec, name)
    cross = rec.cross_derivatives
    out["rec.cross_u"] = None if cross is None else cross[0]
    out["rec.cross_v"] = None if cross is None else cross[1]
    out["rec.warnings"] = [str(w) for w in rec.warnings]
    return out


def _approx(data, opts):
    from nurbs_wb.core.approximate import approximate_curve
    Q = approx_data()[data]
    opts = dict(opts)
    n_poles = opts.pop("n_poles")
    par = opts.pop("parameterisation", "CL")
    kw = {}
    if par == "Custom":
        kw["parameters"] = np.linspace(0.0, 1.0, len(Q)) ** 1.3
    else:
        kw["parameterisation"] = par
    knots = opts.pop("knots", "auto")
    if knots == "vector":
        kw["knots"] = np.r_[np.zeros(4), np.linspace(0.2, 0.8, n_poles - 4), np.ones(4)]
    else:
        kw["knots"] = {"averaging": "averaged-ls"}.get(knots, knots)   # renamed rule
    if opts.get("weights") == "ramp":
        opts["weights"] = np.linspace(1.0, 3.0, len(Q))
    kw.update(opts)
    curve, rec = approximate_curve(Q, n_poles, **kw)
    out = {"poles": curve.poles, "knots": curve.knots}
    for name in ("params", "residuals", "max_residual", "rms_residual", "method"):
        out["rec." + name] = _get(rec, name)
    out["rec.warnings"] = [str(w) for w in rec.warnings]
    return out


def _spacing_fields(res):
    out = {}
    for name in ("lengths", "points", "tangents", "condition", "iterations", "indices"):
        out["rec." + name] = getattr(res, name)
    out["rec.warnings"] = [str(w) for w in res.warnings]
    return out


def _spacing(data, opts):
    from nurbs_wb.core.spacing import space_points
    points, res = space_points(sources()[data], opts["n"], spacing=opts["spacing"])
    return _spacing_fields(res)


def _gcs_bspline(data, opts):
    from nurbs_wb.core.gcs import source_bspline
    curve, rec = source_bspline(sources()[data])
    return {"poles": curve.poles, "knots": curve.knots, "deviation": rec.deviation,
            "n": rec.n_points}


def _winding_count(data, opts):
    from nurbs_wb.core.point_count import winding_rule_count
    w = winding_rule_count(sources()[data])
    return {"n": w.n, "section_windings": w.section_windings,
            "section_counts": list(w.section_counts)}


def _resampled_fields(r):
    out = {"n": r.n, "poles": r.curve.poles, "knots": r.curve.knots,
           "positional": r.max_positional_error, "curvature": r.max_curvature_error,
           "warnings": [str(w) for w in r.warnings]}
    out["spacing.lengths"] = r.spacing_record.lengths
    return out


def _resample(data, opts):
    from nurbs_wb.core.point_count import resample
    curve, r = resample(sources()[data], opts["n"], spacing=opts["spacing"])
    return _resampled_fields(r)


def _tolerance(data, opts):
    from nurbs_wb.core.point_count import count_for_tolerance
    t = count_for_tolerance(sources()[data], positional_tol=opts["positional_tol"],
                            curvature_tol=opts["curvature_tol"])
    out = {"n": t.n, "met": bool(t.met)}
    out.update({"result." + k: v for k, v in _resampled_fields(t.result).items()})
    out["trials"] = [[float(n), float(p), float(c)] for n, (p, c) in sorted(t.trials.items())]
    return out


def _fill(data, opts):
    from nurbs_wb.core.nsided import fill_nsided
    from nurbs_wb.studies.chapter7 import regular_sides
    sides = regular_sides(data)
    opts = dict(opts)
    if opts.get("centre") == "shifted":
        opts["centre"] = sides[:, 0].mean(axis=0) + np.array([0.05, -0.03, 0.02])
    nets, rec = fill_nsided(sides, **opts)
    out = {"nets": nets}
    for name in ("alphas", "betas", "gammas", "det", "normal", "centre", "split",
                 "corner_angles_deg", "c1_special_case", "boundary_deviation",
                 "fit_deviation", "loop_order", "loop_flipped"):
        out["rec." + name] = getattr(rec, name)
    for i, m in enumerate(rec.internal):
        for k in sorted(m):
            out["rec.internal.%d.%s" % (i, k)] = m[k]
    out["rec.kahmann"] = [float(x) for x in np.ravel(rec.kahmann_residuals)]
    out["rec.warnings"] = [str(w) for w in rec.warnings]
    return out


def _conic(data, opts):
    from nurbs_wb.core.conics import conic_curve
    c = conic_curve(weight=opts["weight"])
    return {"poles": c.poles, "knots": c.knots, "weights": c.weights}


def _arc(data, opts):
    from nurbs_wb.core.conics import arc_curve
    c = arc_curve(**opts)
    return {"poles": c.poles, "knots": c.knots, "weights": c.weights}


def _study(name, opts):
    import json
    if name == "chapter4":
        from nurbs_wb.studies import chapter4 as m
        rows = []
        for n in m.CASES:
            rows.extend(m.public(m.run_case(n)))
        return _flatten(json.loads(json.dumps(rows)))
    if name == "chapter5":
        from nurbs_wb.studies import chapter5 as m
        out = m.run_all()
        return _flatten(json.loads(json.dumps({k: m.public(v) for k, v in out.items()})))
    if name == "chapter6":
        from nurbs_wb.studies import chapter6 as m
        return _flatten(json.loads(json.dumps(m.run())))
    if name == "chapter7_g1":
        from nurbs_wb.studies import chapter7 as m
        return _flatten(json.loads(json.dumps(m.g1_algorithm_rows())))
    if name == "course_demos":
        from nurbs_wb.studies import course_demos as m
        return {"lines": list(m.tables())}
    raise KeyError(name)


def _flatten(obj, prefix=""):
    """Nested JSON -> ``{"a.0.b": value}`` (lists of numbers stay arrays)."""
    out = {}
    if isinstance(obj, dict):
        for k, v in obj.items():
            out.update(_flatten(v, "%s%s." % (prefix, k)))
    elif isinstance(obj, (list, tuple)) and obj and all(
            isinstance(x, (int, float)) and not isinstance(x, bool) or x is None for x in obj):
        out[prefix[:-1]] = [np.nan if x is None else x for x in obj]
    elif isinstance(obj, (list, tuple)) and obj:
        for i, v in enumerate(obj):
            out.update(_flatten(v, "%s%d." % (prefix, i)))
    else:
        out[prefix[:-1]] = obj
    return out


BUILDERS = {"curve": _curve, "closed": _closed, "surface": _surface, "approx": _approx,
            "spacing": _spacing, "gcs_bspline": _gcs_bspline, "winding_count": _winding_count,
            "resample": _resample, "tolerance": _tolerance, "fill": _fill, "conic": _conic,
            "arc": _arc, "study": _study}


def build(case):
    """``{field: value}`` of one case (``{"error": class name}`` if it raises)."""
    _, kind, data, opts = case
    try:
        return _plain(BUILDERS[kind](data, opts))
    except NurbsError as exc:
        return {"error": type(exc).__name__}


def _plain(fields):
    """JSON-able values: arrays -> nested lists, numpy scalars -> Python numbers."""
    out = {}
    for k, v in fields.items():
        if isinstance(v, np.ndarray):
            v = v.tolist()
        elif isinstance(v, (np.floating, np.integer, np.bool_)):
            v = v.item()
        elif isinstance(v, (list, tuple)):
            v = [x.item() if isinstance(x, (np.floating, np.integer, np.bool_)) else
                 (x.tolist() if isinstance(x, np.ndarray) else x) for x in v]
        out[k] = v
    return out

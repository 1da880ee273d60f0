"""Test data for section and network surfaces (core only): a wing-like section set and
network, a car-hood-like curve network, networks that are hard on purpose, and a network
over a patch of a polynomial sheet whose surroundings serve as neighbouring faces.

Every network's curves cross exactly: each curve interpolates points that the curves of
the other direction also interpolate (or evaluate), so the crossings are exact to
round-off and a surface through the network can be measured against 1e-9.
"""
import numpy as np

from nurbs_wb.core.interpolate import interpolate_curve


def curve_through(points, parameterisation="CL"):
    """The interpolant of ``points`` (TCL end magnitudes)."""
    return interpolate_curve(np.asarray(points, float), parameterisation=parameterisation,
                             magnitudes="TCL")[0]


def naca4_points(code="2412", n=41, chord=1.0):
    """A closed NACA 4-digit profile as points, from the trailing edge along the upper side
    round the leading edge and back along the lower side (first point = last point, a
    sharp trailing edge: the closed-trailing-edge thickness coefficient -0.1036)."""
    m, p, t = int(code[0]) / 100.0, int(code[1]) / 10.0, int(code[2:]) / 100.0
    beta = np.linspace(0.0, np.pi, n)
    x = 0.5 * (1.0 - np.cos(beta))                       # cosine spacing, 0 .. 1
    yt = 5 * t * (0.2969 * np.sqrt(x) - 0.1260 * x - 0.3516 * x ** 2 + 0.2843 * x ** 3
                  - 0.1036 * x ** 4)
    if m > 0:
        yc = np.where(x < p, m / p ** 2 * (2 * p * x - x ** 2),
                      m / (1 - p) ** 2 * (1 - 2 * p + 2 * p * x - x ** 2))
        dyc = np.where(x < p, 2 * m / p ** 2 * (p - x), 2 * m / (1 - p) ** 2 * (p - x))
    else:
        yc, dyc = np.zeros_like(x), np.zeros_like(x)
    th = np.arctan(dyc)
    xu, yu = x - yt * np.sin(th), yc + yt * np.cos(th)
    xl, yl = x + yt * np.sin(th), yc - yt * np.cos(th)
    upper = np.stack([xu, yu], axis=1)[::-1]             # TE -> LE
    lower = np.stack([xl, yl], axis=1)[1:]               # LE -> TE
    pts = np.vstack([upper, lower]) * chord
    pts[-1] = pts[0]
    return pts


def _wing_frame(k, n_stations, span=4.0, root=1.6, tip=0.6, sweep=0.5, twist_deg=-4.0,
                dihedral=0.15):
    f = k / (n_stations - 1)
    chord = root + (tip - root) * f
    y = span * f
    x0 = sweep * f
    z0 = dihedral * f
    tw = np.radians(twist_deg * f)
    return chord, x0, y, z0, tw


def wing_section_points(n_stations=5, code="2412", n=41):
    """Points of the closed profiles of a tapered, swept, twisted wing (list of (M, 3))."""
    out = []
    for k in range(n_stations):
        chord, x0, y, z0, tw = _wing_frame(k, n_stations)
        P = naca4_points(code, n, chord)
        c, s = np.cos(tw), np.sin(tw)
        xr = 0.25 * chord + (P[:, 0] - 0.25 * chord) * c + P[:, 1] * s
        zr = -(P[:, 0] - 0.25 * chord) * s + P[:, 1] * c
        out.append(np.stack([x0 + xr, np.full(len(P), y), z0 + zr], axis=1))
    return out


def wing_sections(n_stations=5):
    """The wing's closed profiles as B-spline curves (sharp trailing edge)."""
    return [curve_through(P) for P in wing_section_points(n_stations)]


def wing_network(n_stations=5, guide_params=(0.0, 0.2, 0.5, 0.8)):
    """Closed profiles (u-curves) and spanwise guides (v-curves) through the profiles'
    points at the given profile parameters (trailing edge, upper side, leading edge,
    lower side): ``(profiles, guides)``."""
    profiles = wing_sections(n_stations)
    guides = [curve_through([c.evaluate(g) for c in profiles]) for g in guide_params]
    return profiles, guides


def hood(x, y):
    """A car-hood-like height field on [0, 10] x [0, 6]: a crowned, swept panel."""
    return (0.9 - 0.04 * (x - 6.0) ** 2 / 3.0 - 0.03 * (y - 3.0) ** 2
            + 0.15 * np.sin(0.5 * x) * np.cos(0.4 * (y - 3.0)) + 0.05 * x)


def hood_network(xs=(0.0, 2.5, 4.0, 6.5, 8.0, 10.0), ys=(0.0, 1.0, 3.0, 5.0, 6.0),
                 samples=(9, 13)):
    """A car-hood-like patch: cross sections (u-curves at fixed x, running in y) and
    lengthwise lines (v-curves at fixed y), each interpolating the height field at its
    own sample points plus every crossing, so the curves' own parameterisations differ
    from curve to curve: ``(u_curves, v_curves)``."""
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    ucs, vcs = [], []
    for i, x in enumerate(xs):
        yy = np.unique(np.concatenate([np.linspace(ys[0], ys[-1], samples[0] + i % 3), ys]))
        ucs.append(curve_through([(x + 0.3 * np.sin(y), y, hood(x + 0.3 * np.sin(y), y))
                           for y in yy]))
    for j, y in enumerate(ys):
        xx = np.unique(np.concatenate([np.linspace(xs[0], xs[-1], samples[1] + j % 4), xs]))
        vcs.append(curve_through([(x + 0.3 * np.sin(y), y, hood(x + 0.3 * np.sin(y), y))
                           for x in xx]))
    return ucs, vcs


def grid_network(f, xs, ys, n=11):
    """The plain network of ``z = f(x, y)`` on lines ``x = xs`` and ``y = ys`` (each curve
    interpolating ``n`` points plus the crossings)."""
    ucs = [curve_through([(x, y, f(x, y)) for y in np.unique(np.concatenate(
        [np.linspace(ys[0], ys[-1], n), ys]))]) for x in xs]
    vcs = [curve_through([(x, y, f(x, y)) for x in np.unique(np.concatenate(
        [np.linspace(xs[0], xs[-1], n), xs]))]) for y in ys]
    return ucs, vcs


# -- a patch inside a polynomial sheet, with the sheet around it as neighbouring faces ------
#: the patch [0, SHEET_L] x [0, SHEET_W] of the sheet
SHEET_L, SHEET_W = 10.0, 8.0


def sheet(x, y):
    """A polynomial height field of degree (3, 2): its iso-lines are exact cubics."""
    return (0.1 + 0.05 * x - 0.03 * y + 0.004 * x * x + 0.003 * x * y - 0.002 * y * y
            + 0.0002 * x ** 3 - 0.0001 * x * y * y + 0.00015 * x * x * y
            + 0.00002 * x ** 3 * y * y)


def sheet_gradient(x, y, twist=0.0):
    """``(h_x, h_y)`` of :func:`sheet`; with ``twist`` the slopes of the sheet plus
    ``twist * sin(pi x/L) sin(pi y/W) L W / pi^2``, which has the sheet's tangent planes at
    the patch's corners but a different twist there."""
    hx = (0.05 + 0.008 * x + 0.003 * y + 0.0006 * x * x - 0.0001 * y * y + 0.0003 * x * y
          + 0.00006 * x * x * y * y)
    hy = (-0.03 + 0.003 * x - 0.004 * y - 0.0002 * x * y + 0.00015 * x * x
          + 0.00004 * x ** 3 * y)
    L, W = SHEET_L, SHEET_W
    hx = hx + twist * np.cos(np.pi * x / L) * np.sin(np.pi * y / W) * W / np.pi
    hy = hy + twist * np.sin(np.pi * x / L) * np.cos(np.pi * y / W) * L / np.pi
    return hx, hy


def sheet_normals(points, twist=0.0):
    """Unit normals ``(M, 3)`` of the sheet (or of its ``twist`` variant) at the points' x, y."""
    p = np.asarray(points, float)
    hx, hy = sheet_gradient(p[:, 0], p[:, 1], twist)
    n = np.stack([-hx, -hy, np.ones(len(p))], axis=1)
    return n / np.linalg.norm(n, axis=1)[:, None]


def _cubic_bernstein():
    """Cubic Bernstein polynomials at 0, 1/3, 2/3, 1: ``(4, 4)`` (row: parameter)."""
    from math import comb
    t = np.linspace(0.0, 1.0, 4)
    return np.array([[comb(3, k) * s ** k * (1 - s) ** (3 - k) for k in range(4)] for s in t])


def sheet_patch(x0, x1, y0, y1):
    """The sheet over ``[x0, x1] x [y0, y1]`` as an exact bicubic Bézier
    :class:`~nurbs_wb.core.bspline_surface.BSplineSurface` (x, y linear in u, v)."""
    from nurbs_wb.core.bspline import clamped_knots
    from nurbs_wb.core.bspline_surface import BSplineSurface
    s = np.linspace(0.0, 1.0, 4)
    X, Y = np.meshgrid(x0 + (x1 - x0) * s, y0 + (y1 - y0) * s, indexing="ij")
    G = np.stack([X, Y, sheet(X, Y)], axis=2)                          # (4, 4, 3)
    Mi = np.linalg.inv(_cubic_bernstein())
    P = np.einsum("ik,klc,jl->ijc", Mi, G, Mi)
    K = clamped_knots(3, [])
    return BSplineSurface(3, 3, K, K, P)


def _bump(x, y, height=0.4):
    """Zero with its first derivatives on the patch's boundary."""
    L, W = SHEET_L, SHEET_W
    return height * (x * (L - x) / 25.0) ** 2 * (y * (W - y) / 16.0) ** 2 * np.cos(
        0.3 * x + 0.2 * y)


def sheet_network(xs=(0.0, 3.0, 6.5, 10.0), ys=(0.0, 2.5, 5.0, 8.0), twist=0.0):
    """A network over the patch: the boundary curves are the sheet's exact iso-cubics; the
    inner curves interpolate the sheet plus a bump and leave the boundary tangent to the
    sheet (u-curves at fixed x, running in y; v-curves at fixed y).  With ``twist`` the
    u-curves leave the first/last v-curve along the ``twist`` variant's planes instead
    (:func:`sheet_gradient`) -> ``(u_curves, v_curves)``."""
    from nurbs_wb.core.bspline import BSplineCurve, clamped_knots
    L, W = SHEET_L, SHEET_W

    def iso(f):
        pts = [f(s) for s in np.linspace(0.0, 1.0, 4)]
        return BSplineCurve(3, clamped_knots(3, []), np.linalg.solve(_cubic_bernstein(), pts))

    def inner(points, start, end):
        return interpolate_curve(np.asarray(points, float), parameterisation="CL",
                                 magnitudes="TCL", end_tangents=[start, end])[0]
    ucs, vcs = [], []
    for x in xs:
        if x in (0.0, L):
            ucs.append(iso(lambda s: (x, W * s, sheet(x, W * s))))
            continue
        yy = np.unique(np.r_[np.linspace(0, W, 13), ys])
        slope = [sheet_gradient(x, y, twist)[1] for y in (0.0, W)]
        ucs.append(inner([(x, y, sheet(x, y) + _bump(x, y)) for y in yy],
                         (0, 1, slope[0]), (0, 1, slope[1])))
    for y in ys:
        if y in (0.0, W):
            vcs.append(iso(lambda s: (L * s, y, sheet(L * s, y))))
            continue
        xx = np.unique(np.r_[np.linspace(0, L, 13), xs])
        slope = [sheet_gradient(x, y)[0] for x in (0.0, L)]
        vcs.append(inner([(x, y, sheet(x, y) + _bump(x, y)) for x in xx],
                         (1, 0, slope[0]), (1, 0, slope[1])))
    return ucs, vcs

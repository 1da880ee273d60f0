"""Colour maps, legends and zebra stripes for face analysis
(docs/methods.md#analysis-maps, docs/methods.md#analysis-zebra).

* :func:`value_range` — the range of a map: automatic (the finite values, optionally
  symmetric about 0 or clipped to percentiles) or given.
* :func:`colours` — per-value RGB in [0, 1] for a range and a scheme (``"rainbow"``: blue,
  cyan, green, yellow, red; ``"diverging"``: blue, white, red, for signed values);
  values outside the range take the end colours, NaN is grey.
* :func:`legend` — tick values and their colours for a colour bar.
* :func:`zebra_coordinate` — reflection-line stripes: the eye direction reflected in the
  normal, its angle about the stripe axis, scaled to stripe periods (a texture coordinate
  whose integer part alternates black/white).  Light tubes parallel to ``axis`` at
  infinity; the stripes are continuous across an edge iff the normals are (G1), and
  without kinks iff the surfaces are G2 there.
"""
import numpy as np

from nurbs_wb.errors import InputError

SCHEMES = {
    "rainbow": np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 1.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0],
                         [1.0, 0.0, 0.0]]),
    "diverging": np.array([[0.0, 0.0, 1.0], [1.0, 1.0, 1.0], [1.0, 0.0, 0.0]]),
}
#: colour of points without a value (degenerate points, projections that failed)
NO_VALUE = (0.5, 0.5, 0.5)


def value_range(values, *, vmin=None, vmax=None, symmetric=False, clip=0.0):
    """``(lo, hi)`` of a map: given ends where set, else the finite values (with ``clip``
    percent cut at each end, e.g. 1 to ignore spikes near a pole); ``symmetric`` makes it
    ``(-m, m)``.  An empty or constant map gets a small positive width."""
    v = np.asarray(values, dtype=float).ravel()
    v = v[np.isfinite(v)]
    if not 0.0 <= clip < 50.0:
        raise InputError("the clip percentage must be in [0, 50) (got %s)" % clip)
    if v.size:
        lo, hi = (np.percentile(v, [clip, 100 - clip]) if clip else (v.min(), v.max()))
    else:
        lo, hi = 0.0, 1.0
    lo = float(lo if vmin is None else vmin)
    hi = float(hi if vmax is None else vmax)
    if symmetric and vmin is None and vmax is None:
        m = max(abs(lo), abs(hi))
        lo, hi = -m, m
    if not hi > lo:
        if vmin is not None and vmax is not None:
            raise InputError("the range maximum (%g) must be greater than its minimum (%g)"
                             % (hi, lo))
        w = max(abs(lo), abs(hi), 1e-300) * 1e-9 + 1e-300
        lo, hi = lo - w, hi + w
    return lo, hi


def colours(values, lo, hi, scheme="rainbow"):
    """``(M, 3)`` RGB in [0, 1] of ``values`` on the range ``[lo, hi]``."""
    if scheme not in SCHEMES:
        raise InputError("unknown colour scheme %r: choose %s" % (scheme, ", ".join(SCHEMES)))
    stops = SCHEMES[scheme]
    v = np.asarray(values, dtype=float).ravel()
    t = np.clip((v - lo) / (hi - lo), 0.0, 1.0) * (len(stops) - 1)
    i = np.minimum(np.floor(np.nan_to_num(t)).astype(int), len(stops) - 2)
    f = (np.nan_to_num(t) - i)[:, None]
    out = (1 - f) * stops[i] + f * stops[i + 1]
    out[~np.isfinite(v)] = NO_VALUE
    return out


def legend(lo, hi, scheme="rainbow", ticks=5):
    """``(values (ticks,), colours (ticks, 3))`` for a colour bar from ``lo`` to ``hi``."""
    vals = np.linspace(lo, hi, int(ticks))
    return vals, colours(vals, lo, hi, scheme)


def zebra_coordinate(normals, eye=(0.0, 0.0, 1.0), axis=(1.0, 0.0, 0.0), stripes=12):
    """Texture coordinate of reflection-line stripes per unit normal ``(M, 3)``.

    ``r = 2 (n·e) n − e`` is the eye direction ``e`` reflected in the surface; its angle
    ``φ = atan2(r·b2, r·b1)`` about the stripe ``axis`` (``b1, b2`` ⟂ ``axis``) times
    ``stripes / π`` gives one black and one white stripe per ``π / stripes``.
    """
    n = np.asarray(normals, dtype=float)
    e = np.asarray(eye, dtype=float)
    a = np.asarray(axis, dtype=float)
    if np.linalg.norm(e) == 0 or np.linalg.norm(a) == 0:
        raise InputError("the eye direction and the stripe axis must be non-zero vectors")
    e, a = e / np.linalg.norm(e), a / np.linalg.norm(a)
    b1 = np.cross(a, [0.0, 0.0, 1.0] if abs(a[2]) < 0.9 else [0.0, 1.0, 0.0])
    b1 /= np.linalg.norm(b1)
    b2 = np.cross(a, b1)
    r = 2.0 * (n @ e)[:, None] * n - e
    phi = np.arctan2(r @ b2, r @ b1)
    return phi * float(stripes) / np.pi


def stripe_values(coordinate):
    """0 (black) or 1 (white) per texture coordinate (for per-vertex checks)."""
    return (np.floor(np.asarray(coordinate, dtype=float)) % 2).astype(int)

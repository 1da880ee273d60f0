"""The documented limits on sizes and magnitudes that come from input
(docs/methods.md#decision-resource-limits).

Every count that input decides (points from windings or tolerances, grid indices, .bpt
counts, spacing iterations) is checked here *before* anything is allocated, and every
coordinate array is checked for magnitudes whose squares would overflow or underflow;
both raise :class:`~nurbs_wb.errors.InputError` naming the limit and the fix.  Pure
Python + numpy.
"""
import numpy as np

from nurbs_wb.core.scale import column_ranges
from nurbs_wb.errors import InputError

#: Largest coordinate magnitude accepted: products of up to three coordinates (lengths,
#: dot and cross products, circle radii) stay finite below it.
MAX_COORDINATE = 1e100
#: Smallest extent (largest spread of a coordinate) of data with more than one point:
#: products of up to three distances stay normal doubles above it.
MIN_EXTENT = 1e-100
#: Most data points a curve built from a source or a count rule may have.
MAX_CURVE_POINTS = 10 ** 6
#: Most points a file or an index may describe (grid rows x columns, .bpt vertices).
MAX_FILE_POINTS = 10 ** 7
#: Most Bézier patches in a .bpt file.
MAX_PATCHES = 10 ** 6
#: Most iterations of an iterative spacing (fixed-point or Newton sweeps).
MAX_SPACING_ITERATIONS = 500


def check_count(n, limit, what, fix):
    """``n`` as an int, or :class:`InputError` ``"<what> would be n; the limit is limit:
    <fix>"`` when it is not finite or exceeds ``limit``."""
    try:
        value = float(n)
    except (TypeError, ValueError, OverflowError):
        raise InputError("%s is not a number (%r); %s" % (what, n, fix))
    if not np.isfinite(value) or value > limit:
        raise InputError("%s would be %s; the limit is %d: %s"
                         % (what, "%.4g" % value if np.isfinite(value) else "unbounded",
                            limit, fix))
    return int(value)


def check_coordinates(points, what="the points"):
    """Refuse coordinates beyond :data:`MAX_COORDINATE` or data whose extent is below
    :data:`MIN_EXTENT` (``points``: an array whose last axis holds coordinates; finite)."""
    a = np.asarray(points, dtype=float)
    if a.size == 0:
        return a
    big = float(np.abs(a).max())
    if big > MAX_COORDINATE:
        raise InputError("coordinates too large: %s reach %.3g, the limit is %.0e; "
                         "rescale the data (e.g. other units)" % (what, big, MAX_COORDINATE))
    flat = a.reshape(-1, a.shape[-1])
    if flat.shape[0] > 1:
        extent = float(np.max(column_ranges(flat)))
        if 0.0 < extent < MIN_EXTENT:
            raise InputError("coordinates too small: %s span only %.3g, the limit is %.0e; "
                             "rescale the data (e.g. other units)"
                             % (what, extent, MIN_EXTENT))
    return a

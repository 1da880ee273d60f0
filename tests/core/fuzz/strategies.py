"""Shared hypothesis settings and data strategies of the fuzz suite."""
import os

import numpy as np
from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

RANDOM = bool(os.environ.get("NURBS_WB_FUZZ_RANDOM"))
LONG = int(os.environ.get("NURBS_WB_FUZZ_EXAMPLES", "0"))


def fuzz_settings(examples):
    """``examples`` in the normal run (derandomised), ``NURBS_WB_FUZZ_EXAMPLES`` in a long
    one; never a deadline or an example database."""
    return settings(max_examples=LONG or examples, deadline=None, database=None,
                    derandomize=not RANDOM, print_blob=False,
                    suppress_health_check=list(HealthCheck))


#: data sizes from round-off-prone to overflow-prone (some outside the accepted range)
SCALES = st.sampled_from([1.0] * 8 + [1e-3, 1e3, 1e-9, 1e9, 1e-95, 1e95, 1e-200, 1e200])


@st.composite
def point_lists(draw, min_points=2, max_points=12):
    """Irregular point lists: steps of very different lengths (clusters next to long
    spans, the case that defeats uniform/averaged knots), zig-zags, an offset and a scale."""
    n = draw(st.integers(min_points, max_points))
    steps = np.array(draw(st.lists(st.sampled_from([1.0, 1.0, 0.3, 0.3, 1e-2, 1e-3, 1e-5, 1e-5]),
                                   min_size=n - 1, max_size=n - 1)))
    angles = np.array(draw(st.lists(st.floats(-3.2, 3.2), min_size=n - 1, max_size=n - 1)))
    z = np.array(draw(st.lists(st.floats(-1, 1), min_size=n - 1, max_size=n - 1)))
    d = np.stack([np.cos(angles), np.sin(angles), 0.3 * z], axis=1) * steps[:, None]
    P = np.vstack([np.zeros(3), np.cumsum(d, axis=0)])
    if draw(st.integers(0, 15)) == 0:                    # now and then a repeated point
        k = draw(st.integers(0, n - 1))
        P = np.insert(P, k, P[k], axis=0)
    offset = draw(st.sampled_from([0.0, 0.0, 1e3, -1e6]))
    return (P + offset) * draw(SCALES)


@st.composite
def grids(draw):
    """Small irregular grids (rows x columns x 3)."""
    R, C = draw(st.integers(2, 6)), draw(st.integers(2, 6))
    su = np.cumsum([0.0] + draw(st.lists(st.sampled_from([1.0, 0.5, 1e-3]), min_size=R - 1,
                                         max_size=R - 1)))
    sv = np.cumsum([0.0] + draw(st.lists(st.sampled_from([1.0, 0.5, 1e-3]), min_size=C - 1,
                                         max_size=C - 1)))
    h = np.array(draw(st.lists(st.floats(-1, 1), min_size=R * C, max_size=R * C)))
    G = np.stack(list(np.meshgrid(su, sv, indexing="ij")) + [h.reshape(R, C)], axis=2)
    return G * draw(SCALES)


def data_size(P):
    P = np.asarray(P, dtype=float).reshape(-1, 3)
    return float(np.max(P.max(axis=0) - P.min(axis=0)))
